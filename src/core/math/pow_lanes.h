/*
 * pow_lanes.h - x^s as exp(s ln x) in straight-line double arithmetic,
 * so that a loop over lanes runs as SIMD (libm's pow is a call per lane:
 * the specular term was a third of the highlight scene's reference
 * frame, perf).  Not pow's bits: the reference uses it only where a
 * bound on its error shows that the pixel's byte cannot change, and
 * calls pow for the rest (reference.c).
 *
 * For x in [2^-1022, 2] and s in (0, 128] (GL clamps the shininess to
 * [0, 128]): ln x = e ln 2 + ln m with m in [sqrt(1/2), sqrt(2)), and
 * ln m by its series in t = (m - 1)/(m + 1) to t^13 (|t| < 0.1716: the
 * rest is below 5.2e-13); then exp(y) = 2^k e^r, |r| <= ln 2 / 2 (ln 2 in
 * two parts, Cody and Waite), e^r by Taylor to r^10 (the rest below
 * 3.1e-13 of it).  y = s ln x is then off by at most 128 * 5.2e-13 plus
 * its roundings, so the result's relative error is below 7e-11 wherever
 * it is a normal double; test_pow_lanes sweeps it against libm.  Below
 * 2^-1022 the result is 0, or a subnormal within 2^-1022 of pow's.
 * Short series on purpose: the bound, not the last bit, is what the
 * reference needs, and each term is a step in every lane.
 */
#ifndef SHADING_POW_LANES_H
#define SHADING_POW_LANES_H

#include <stdint.h>
#include <string.h>

#include "core/math/simd.h"

/* The relative error bound the reference's certificate uses: the
 * analysis above with ten times the room. */
#define SL_POW_LANES_REL 1e-9

SL_SIMD_STAGE double sl_pow_lanes(double x, double s)
{
    /* x's exponent and mantissa (x is positive and normal: x >= 2^-1022;
     * the caller keeps the rest away). */
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    /* Integers and doubles meet through 2^52's bits, not conversions:
     * AVX2 converts no 64-bit integer to double or back, and a loop with
     * one would not be made SIMD. */
    const double two52 = 4503599627370496.0;
    const uint64_t ebits = 0x4330000000000000ull | (bits >> 52);
    double e;
    memcpy(&e, &ebits, sizeof e);
    e = (e - two52) - 1023.0;
    uint64_t mbits = (bits & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull;
    double m;
    memcpy(&m, &mbits, sizeof m);
    const int64_t big = m > 1.4142135623730951;
    m = big ? 0.5 * m : m;
    e = big ? e + 1.0 : e;
    /* ln m = 2 t (1 + u/3 + u^2/5 + ... + u^6/13), u = t^2, in Estrin's
     * order (a third of Horner's chain of dependent steps). */
    const double t = (m - 1.0) / (m + 1.0), u = t * t, u2 = u * u, u4 = u2 * u2;
    const double q = ((1.0 + u * (1.0 / 3.0)) + u2 * (1.0 / 5.0 + u * (1.0 / 7.0))) +
                     u4 * ((1.0 / 9.0 + u * (1.0 / 11.0)) + u2 * (1.0 / 13.0));
    const double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
    /* e * ln2_hi is exact (ln2_hi has 32 significant bits, |e| < 2^11). */
    const double lnx = e * ln2_hi + (2.0 * t * q + e * ln2_lo);
    const double y = s * lnx;
    /* k = round(y / ln 2) by the 1.5 * 2^52 shift (|y / ln 2| < 2^51). */
    const double shift = 6755399441055744.0;
    const double k = (y * 1.4426950408889634 + shift) - shift;
    const double r = (y - k * ln2_hi) - k * ln2_lo;
    /* e^r to r^10, in Estrin's order. */
    const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    const double p = (((1.0 + r) + r2 * (1.0 / 2.0 + r * (1.0 / 6.0))) +
                      r4 * ((1.0 / 24.0 + r * (1.0 / 120.0)) + r2 * (1.0 / 720.0 + r * (1.0 / 5040.0)))) +
                     r8 * ((1.0 / 40320.0 + r * (1.0 / 362880.0)) + r2 * (1.0 / 3628800.0));
    /* 2^k from its bits; k below -1022 gives 0, and k cannot pass 1023
     * (y <= 128 ln 2). */
    const double kk = k < -1022.0 ? -1023.0 : k;
    const double biased = (kk + 1023.0) + two52; /* its low bits: kk + 1023 */
    uint64_t sbits;
    memcpy(&sbits, &biased, sizeof sbits);
    sbits = (sbits & 0x7FFull) << 52;
    double scale;
    memcpy(&scale, &sbits, sizeof scale);
    return p * scale;
}

#endif
