/* parse.c - strict value parsers and the message helper (see parse.h). */
#include "core/math/parse.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool sl_fail(char *err, size_t errlen, const char *fmt, ...)
{
    if (err && errlen) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, errlen, fmt, ap);
        va_end(ap);
    }
    return false;
}

void sl_fail_at(char *err, size_t errlen, const char *file, int line, const char *fmt, va_list ap)
{
    if (!err || !errlen)
        return;
    int n = snprintf(err, errlen, "%s:%d: ", file, line);
    if (n < 0 || (size_t)n >= errlen)
        return;
    vsnprintf(err + n, errlen - (size_t)n, fmt, ap);
}

void sl_list_add(char *buf, size_t size, size_t *len, const char *name)
{
    if (*len >= size)
        return;
    int n = snprintf(buf + *len, size - *len, "%s%s", *len ? ", " : "", name);
    if (n > 0)
        *len += (size_t)n;
}

const char *sl_list_names(char *buf, size_t size, int count, const char *(*name)(int i))
{
    size_t len = 0;
    if (size)
        buf[0] = '\0';
    for (int i = 0; i < count; i++)
        sl_list_add(buf, size, &len, name(i));
    return buf;
}

bool sl_whole_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (!*s || *end || errno == ERANGE || v < lo || v > hi)
        return false;
    *out = v;
    return true;
}

bool sl_whole_double(const char *s, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (!*s || *end || errno == ERANGE || !isfinite(v) || v < lo || v > hi)
        return false;
    *out = v;
    return true;
}

bool sl_parse_bool(const char *s, bool *out)
{
    static const char *const yes[] = {"true", "on", "yes", "1"};
    static const char *const no[] = {"false", "off", "no", "0"};
    for (int i = 0; i < 4; i++) {
        if (strcmp(s, yes[i]) == 0 || strcmp(s, no[i]) == 0) {
            *out = strcmp(s, yes[i]) == 0;
            return true;
        }
    }
    return false;
}

bool sl_parse_numbers(const char *value, float *out, int n, const char *what, char *why,
                      size_t whylen)
{
    int count = 0;
    const char *s = value;
    for (;;) {
        while (*s == ' ' || *s == '\t' || *s == ',')
            s++;
        if (!*s)
            break;
        char *end;
        errno = 0;
        double v = strtod(s, &end);
        size_t toklen = strcspn(s, " \t,");
        int shown = (int)(toklen > 20 ? 20 : toklen);
        if (end == s || (size_t)(end - s) != toklen)
            return sl_fail(why, whylen, "'%.*s' is not a number: expected %d number%s (%s)", shown,
                           s, n, n == 1 ? "" : "s", what);
        if (!isfinite(v) || fabs(v) > 3.4e38)
            return sl_fail(why, whylen,
                           "'%.*s' is not finite (NaN or infinity): expected %d finite "
                           "number%s (%s)",
                           shown, s, n, n == 1 ? "" : "s", what);
        if (count < n)
            out[count] = (float)v;
        count++;
        s = end;
    }
    if (count != n)
        return sl_fail(why, whylen, "%d number%s: expected %d (%s)", count, count == 1 ? "" : "s",
                       n, what);
    return true;
}
