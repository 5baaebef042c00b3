/* ini_lines.c - the line checks of the lab's INI formats (see ini_lines.h). */
#include "core/formats/ini_lines.h"

#include <errno.h>
#include <stdarg.h>
#include <ini.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/math/parse.h"

sl_ini_step sl_ini_next(sl_ini_text *t, char *str, int num, bool *cut, char *why,
                        size_t whylen)
{
    if (t->pos >= t->len)
        return SL_INI_END;
    size_t start = t->pos, end = start;
    while (end < t->len && t->text[end] != '\n')
        end++;
    t->pos = end < t->len ? end + 1 : end;
    t->line++;
    size_t n = end - start;
    if (n && t->text[start + n - 1] == '\r')
        n--;
    /* inih needs room for "\r\n\0" in its buffer. */
    size_t max = num > 3 ? (size_t)num - 3 : 0;
    if (n > max) {
        snprintf(why, whylen, "line is %zu characters long: expected at most %zu", n, max);
        return SL_INI_ERROR;
    }
    const char *src = t->text + start;
    /* A UTF-8 byte order mark, as some editors write one. */
    if (t->line == 1 && n >= 3 && memcmp(src, "\xef\xbb\xbf", 3) == 0) {
        src += 3;
        n -= 3;
    }
    /* No leading blanks: inih would continue the previous line. */
    while (n && (*src == ' ' || *src == '\t')) {
        src++;
        n--;
    }
    memcpy(str, src, n);
    str[n] = '\0';
    /* ';' and '#' start a comment anywhere: no value of the formats
     * contains either. */
    size_t c = strcspn(str, ";#");
    if (cut)
        *cut = str[c] != '\0';
    str[c] = '\0';
    for (size_t k = strlen(str); k && (str[k - 1] == ' ' || str[k - 1] == '\t');)
        str[--k] = '\0';
    return SL_INI_LINE;
}

bool sl_ini_check_pair(const char *str, char *why, size_t whylen)
{
    if (str[0] && !strchr(str, '=')) {
        snprintf(why, whylen,
                 "'%.40s' is not a key = value line: expected key = value, a [section] or a "
                 "comment",
                 str);
        return false;
    }
    if (str[0] == '=') {
        snprintf(why, whylen, "'%.40s' has no key before '=': expected key = value", str);
        return false;
    }
    return true;
}

bool sl_ini_check_colon(const char *str, char *why, size_t whylen)
{
    const char *eq = strchr(str, '=');
    if (eq && memchr(str, ':', (size_t)(eq - str))) {
        snprintf(why, whylen, "key '%.*s' contains ':': expected key = value", (int)(eq - str),
                 str);
        return false;
    }
    return true;
}

bool sl_ini_header(const char *text, char *name, size_t size, char *why, size_t whylen)
{
    char line[256];
    snprintf(line, sizeof line, "%s", text);
    char *close = strchr(line, ']');
    if (!close) {
        snprintf(why, whylen, "section header '%.40s' is not closed: expected ']'", line);
        return false;
    }
    for (const char *c = close + 1; *c; c++) {
        if (*c != ' ' && *c != '\t') {
            snprintf(why, whylen,
                     "text '%.30s' after section header: expected nothing or a comment", c);
            return false;
        }
    }
    *close = '\0';
    char *n = line + 1;
    while (*n == ' ' || *n == '\t')
        n++;
    for (char *e = close; e > n && (e[-1] == ' ' || e[-1] == '\t');)
        *--e = '\0';
    snprintf(name, size, "%s", n);
    return true;
}

void sl_ini_end_line(char *str)
{
    size_t k = strlen(str);
    str[k] = '\n';
    str[k + 1] = '\0';
}

bool sl_ini_read_file(const char *path, const char *what, size_t max, char **text, size_t *len,
                      char *err, size_t errlen)
{
    *text = NULL;
    *len = 0;
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "cannot open %s '%.200s': %s", what, path, strerror(errno));
        return false;
    }
    char *buf = malloc(max + 1);
    if (!buf) {
        fclose(f);
        snprintf(err, errlen, "out of memory reading %s '%.200s'", what, path);
        return false;
    }
    /* One byte more than allowed tells an over-long file from a full one. */
    size_t n = fread(buf, 1, max + 1, f);
    int rerr = ferror(f) ? errno : 0;
    fclose(f);
    if (rerr)
        snprintf(err, errlen, "cannot read %s '%.200s': %s", what, path, strerror(rerr));
    else if (n > max)
        snprintf(err, errlen, "%s '%.200s' is over %zu bytes: expected a small text file", what,
                 path, max);
    if (rerr || n > max) {
        free(buf);
        return false;
    }
    *text = buf;
    *len = n;
    return true;
}

void sl_ini_fail_at(sl_ini_where *w, int line, const char *fmt, ...)
{
    if (w->failed)
        return;
    w->failed = true;
    va_list ap;
    va_start(ap, fmt);
    sl_fail_at(w->err, w->errlen, w->file, line, fmt, ap);
    va_end(ap);
}

/* The state inih's reader carries: the loop and where it is in the text. */
typedef struct loop_pos {
    const sl_ini_loop *l;
    sl_ini_text t;
} loop_pos;

/* The reader inih calls for each line: cleans and checks it, then hands
 * inih a line it cannot misread (no leading blanks, so no multi-line
 * continuations; comments removed). */
static char *loop_reader(char *str, int num, void *stream)
{
    loop_pos *lp = stream;
    const sl_ini_loop *l = lp->l;
    sl_ini_where *w = l->at;
    if (w->failed)
        return NULL;
    char why[200];
    sl_ini_step step = sl_ini_next(&lp->t, str, num, &w->cut, why, sizeof why);
    w->line = lp->t.line;
    if (step == SL_INI_END)
        return NULL;
    if (step == SL_INI_ERROR) {
        sl_ini_fail_at(w, w->line, "%s", why);
        return NULL;
    }
    if (str[0] == '[') {
        l->header(l->ctx, str);
    } else if (!sl_ini_check_pair(str, why, sizeof why)) {
        sl_ini_fail_at(w, w->line, "%s", why);
    } else if (str[0] && w->section == l->no_section) {
        sl_ini_fail_at(w, w->line, "'%.40s' comes before any section: expected %s first", str,
                       l->sections);
    }
    if (w->failed)
        return NULL;
    if (!sl_ini_check_colon(str, why, sizeof why)) {
        sl_ini_fail_at(w, w->line, "%s", why);
        return NULL;
    }
    sl_ini_end_line(str);
    return str;
}

bool sl_ini_run(const sl_ini_loop *l)
{
    sl_ini_where *w = l->at;
    int line = 1;
    for (size_t i = 0; i < l->len; i++) {
        unsigned char c = (unsigned char)l->text[i];
        if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
            sl_ini_fail_at(w, line, "byte 0x%02x: this is not a text file: expected %s", c,
                           l->what);
            return false;
        }
        line += c == '\n';
    }
    loop_pos lp = {l, {l->text, l->len, 0, 0}};
    w->line = 0;
    int rc = ini_parse_stream(loop_reader, &lp, l->handler, l->ctx);
    if (w->failed)
        return false;
    if (rc != 0) {
        /* The reader turns away every line inih would reject, so this is
         * a line it let through by mistake. */
        sl_ini_fail_at(w, rc, "inih cannot parse this line: expected key = value, a [section] "
                              "or a comment");
        return false;
    }
    if (l->end)
        l->end(l->ctx);
    if (!w->failed && l->empty && l->empty(l->ctx)) {
        w->failed = true;
        sl_fail(w->err, w->errlen, "%s: %s", w->file, l->none);
    }
    return !w->failed;
}

bool sl_ini_plain_text(const char *sec, const char *key, const char *value, bool cut, size_t max,
                       char *out, char *why, size_t whylen)
{
    size_t n = strlen(value);
    if (cut)
        return sl_fail(why, whylen, "%s key '%s' = '%.40s': the text stops at a ';' or '#', which "
                       "start a comment: expected text without either, and no comment after it "
                       "on its line", sec, key, value);
    if (n == 0)
        return sl_fail(why, whylen, "%s key '%s' is empty: expected text", sec, key);
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)value[i];
        if (c < 0x20 || c > 0x7e)
            return sl_fail(why, whylen, "%s key '%s' = '%.40s': byte 0x%02x: expected printable "
                           "ASCII (the built-in font draws no other characters)", sec, key, value,
                           c);
    }
    if (n > max)
        return sl_fail(why, whylen, "%s key '%s' is %zu characters long: expected at most %zu",
                       sec, key, n, max);
    memcpy(out, value, n + 1);
    return true;
}

bool sl_ini_prose(sl_ini_where *at, const char *sec, const char *key, const char *value,
                  size_t max, char *out)
{
    char why[300];
    if (sl_ini_plain_text(sec, key, value, at->cut, max, out, why, sizeof why))
        return true;
    sl_ini_fail_at(at, at->line, "%s", why);
    return false;
}

void sl_ini_titled_header(const sl_ini_titled *f, sl_ini_where *at, int *title_line, void *ctx,
                          const char *text)
{
    char name[256], why[200];
    if (!sl_ini_header(text, name, sizeof name, why, sizeof why)) {
        sl_ini_fail_at(at, at->line, "%s", why);
        return;
    }
    bool title = strcmp(name, f->title) == 0;
    if (!title && strcmp(name, f->item) != 0) {
        sl_ini_fail_at(at, at->line, "unknown section '[%.40s]': expected [%s] or [%s]", name,
                       f->title, f->item);
        return;
    }
    f->end(ctx);
    if (at->failed)
        return;
    if (title) {
        if (*title_line) {
            sl_ini_fail_at(at, at->line, "section [%s] appears twice (first on line %d): "
                           "expected it once", f->title, *title_line);
            return;
        }
        *title_line = at->line;
    } else {
        f->begin(ctx);
    }
    at->section = title ? f->title_sec : f->item_sec;
}
