/*
 * parse.h - the strict value parsers every input of the lab shares (flags,
 * scene files, [view], tours), and the one way a message is written.
 *
 * A value is the whole string: "2.5" is not an integer, "3x" not a number,
 * NaN and infinity never a value.  Messages say what was expected; the
 * caller names the flag or "FILE:LINE: [section] key" in front.
 */
#ifndef SHADING_PARSE_H
#define SHADING_PARSE_H

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>

#include "os/printf.h" /* SL_PRINTF: gnu_printf's checks under mingw too */

/* Writes the message into err (when err and errlen allow) and returns
 * false, so a failing parser ends with `return sl_fail(err, errlen, ...)`. */
bool sl_fail(char *err, size_t errlen, const char *fmt, ...) SL_PRINTF(3, 4);
/* "FILE:LINE: " and the message, for the INI formats' readers. */
void sl_fail_at(char *err, size_t errlen, const char *file, int line, const char *fmt,
                va_list ap);
/* Appends name to the list of names in buf (size bytes, a string of *len
 * of them so far), ", " before all but the first: the lists a message
 * offers ("expected one of ...").  Past size the list is cut short, and
 * stays a string. */
void sl_list_add(char *buf, size_t size, size_t *len, const char *name);
/* The list (sl_list_add's) of a table's count names, name(i) for each i,
 * into buf; buf, a string even when count is 0. */
const char *sl_list_names(char *buf, size_t size, int count, const char *(*name)(int i));

/* The whole string is an integer within [lo, hi]. */
bool sl_whole_long(const char *s, long lo, long hi, long *out);
/* The whole string is a finite number within [lo, hi]. */
bool sl_whole_double(const char *s, double lo, double hi, double *out);
/* true on off yes no 1 0: true or false. */
bool sl_parse_bool(const char *s, bool *out);
/* Exactly n finite numbers (within float range) separated by blanks or
 * commas; false with a reason that names the bad token and says "expected
 * n numbers (what)". */
bool sl_parse_numbers(const char *value, float *out, int n, const char *what, char *why,
                      size_t whylen);

#endif
