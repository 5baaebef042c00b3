/* flag_values.c - the values of command-line flags (see flag_values.h). */
#include "core/formats/flag_values.h"

#include <string.h>

#include "core/image/image.h"
#include "core/math/parse.h"

#define FAIL(...) return sl_fail(err, errlen, __VA_ARGS__)

bool sl_parse_int(const char *flag, const char *s, long lo, long hi, long *out, char *err,
                  size_t errlen)
{
    if (!sl_whole_long(s, lo, hi, out))
        FAIL("%s '%.40s' is not valid: expected an integer from %ld to %ld", flag, s, lo, hi);
    return true;
}

bool sl_parse_float(const char *flag, const char *s, double lo, double hi, double *out, char *err,
                    size_t errlen)
{
    if (!sl_whole_double(s, lo, hi, out))
        FAIL("%s '%.40s' is not valid: expected a number from %g to %g", flag, s, lo, hi);
    return true;
}

bool sl_parse_size(const char *flag, const char *s, int *w, int *h, char *err, size_t errlen)
{
    const char *x = strchr(s, 'x');
    char wbuf[32];
    size_t wl = x ? (size_t)(x - s) : 0;
    long lw, lh;
    char dummy[256]; /* the caller words its own message */
    if (!x || wl == 0 || wl >= sizeof wbuf)
        FAIL("%s '%.40s' is not valid: expected WIDTHxHEIGHT, for example 512x512", flag, s);
    memcpy(wbuf, s, wl);
    wbuf[wl] = '\0';
    if (!sl_parse_int(flag, wbuf, 1, SL_IMAGE_MAX_DIM, &lw, dummy, sizeof dummy) ||
        !sl_parse_int(flag, x + 1, 1, SL_IMAGE_MAX_DIM, &lh, dummy, sizeof dummy))
        FAIL("%s '%.40s' is not valid: expected WIDTHxHEIGHT, each from 1 to %d", flag, s,
             SL_IMAGE_MAX_DIM);
    if ((unsigned long long)lw * (unsigned long long)lh * 3ull > SL_IMAGE_MAX_BYTES)
        FAIL("%s '%.40s' is too large: expected at most %u MiB of RGB (for example 8192x8192)",
             flag, s, SL_IMAGE_MAX_BYTES >> 20);
    *w = (int)lw;
    *h = (int)lh;
    return true;
}

bool sl_flag_value(int argc, char **argv, int *i, const char *name, const char **val, char *err,
                   size_t errlen)
{
    const char *arg = argv[*i];
    size_t n = strlen(name);
    if (arg[n] == '=') {
        *val = arg + n + 1;
        return true;
    }
    if (*i + 1 >= argc)
        FAIL("%s needs a value: see --help", name);
    *val = argv[++*i];
    return true;
}

bool sl_flag_is(const char *arg, const char *name)
{
    size_t n = strlen(name);
    return strncmp(arg, name, n) == 0 && (arg[n] == '\0' || arg[n] == '=');
}

