/* decimal.c - shortest decimals that read back exactly (see decimal.h). */
#include "core/math/decimal.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The shortest decimal for v that `back` accepts: fixed notation with the
 * fewest decimals for magnitudes a person reads as plain numbers, else
 * the fewest significant digits in exponent form. */
static void shortest(double v, char buf[SL_DECIMAL_MAX], int max_digits,
                     bool (*back)(const char *, double))
{
    double a = fabs(v);
    if (a == 0.0 || (a >= 1e-4 && a < 1e9)) {
        for (int d = 1; d <= max_digits + 4; d++) {
            snprintf(buf, SL_DECIMAL_MAX, "%.*f", d, v);
            if (back(buf, v))
                return;
        }
    }
    for (int p = 1; p <= max_digits; p++) {
        snprintf(buf, SL_DECIMAL_MAX, "%.*g", p, v);
        if (back(buf, v))
            break;
    }
    if (!strpbrk(buf, ".enai"))
        strcat(buf, ".0");
}

/* The compiler reads a literal as a double and converts it to float,
 * and so does the scene-file reader, so the check goes the same way. */
static bool back_float(const char *s, double v)
{
    return (float)strtod(s, NULL) == (float)v;
}

static bool back_double(const char *s, double v)
{
    return strtod(s, NULL) == v;
}

const char *sl_decimal_float(float v, char buf[SL_DECIMAL_MAX])
{
    shortest((double)v, buf, 9, back_float);
    return buf;
}

const char *sl_decimal_double(double v, char buf[SL_DECIMAL_MAX])
{
    shortest(v, buf, 17, back_double);
    return buf;
}
