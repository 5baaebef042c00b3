/*
 * decimal.h - numbers as the shortest decimal text that reads back as the
 * same number (no GL).
 *
 * The GL-call panel, the C export and saved state files print floats this
 * way: a C compiler reading the text as a double literal and converting it
 * to float, or a scene file read with strtod and the same conversion, gets
 * exactly the float that was printed, so an exported program or a reopened
 * state draws the same image.  Fixed notation for magnitudes a person reads
 * as plain numbers (1e-4 to 1e9), else the fewest significant digits in
 * exponent form; whole numbers get ".0" so they read as C floating
 * literals: "0.2", "1.0", "-1.5", "1e-05".
 */
#ifndef SHADING_DECIMAL_H
#define SHADING_DECIMAL_H

/* Bytes the buffers below need. */
#define SL_DECIMAL_MAX 32

/* The shortest decimal that reads back, through a double, as the float v.
 * Returns buf. */
const char *sl_decimal_float(float v, char buf[SL_DECIMAL_MAX]);
/* The same for a double (the projection's glOrtho arguments). */
const char *sl_decimal_double(double v, char buf[SL_DECIMAL_MAX]);

#endif
