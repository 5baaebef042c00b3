/*
 * flag_values.h - the values of command-line flags: "--flag value" or
 * "--flag=value", and the strict number parsers whose messages name the
 * flag and the value (cli.h's rules: exit 2 in main).
 */
#ifndef SHADING_FLAG_VALUES_H
#define SHADING_FLAG_VALUES_H

#include <stdbool.h>
#include <stddef.h>

/* True when arg is the flag name, alone or as "name=value". */
bool sl_flag_is(const char *arg, const char *name);
/* The value of argv[*i], the flag name: after its '=', or the next
 * argument (*i moves on to it); false with "NAME needs a value". */
bool sl_flag_value(int argc, char **argv, int *i, const char *name, const char **val, char *err,
                   size_t errlen);
/* The whole string is the number, finite and within [lo, hi]; the
 * message names the flag and the value. */
bool sl_parse_int(const char *flag, const char *s, long lo, long hi, long *out, char *err,
                  size_t errlen);
bool sl_parse_float(const char *flag, const char *s, double lo, double hi, double *out, char *err,
                    size_t errlen);
/* "WxH" within the image limits, checked before anything is allocated. */
bool sl_parse_size(const char *flag, const char *s, int *w, int *h, char *err, size_t errlen);

#endif
