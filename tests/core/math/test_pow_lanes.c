/*
 * test_pow_lanes.c - sl_pow_lanes against libm's pow over its domain (x
 * in [2^-1022, 2], s in (0, 128]): within the analysed relative error
 * where the result is a normal double, and tiny below; the certificate
 * in reference.c relies on SL_POW_LANES_REL bounding it.
 */
#include "sl_test.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "core/math/pow_lanes.h"

/* The analysis in pow_lanes.h: below 7e-11. */
#define ANALYSED_REL 7e-11

static double rel_error(double x, double s)
{
    const double want = pow(x, s), got = sl_pow_lanes(x, s);
    if (want < 0x1p-1020) {
        /* Below the normal range the result is 0 or as tiny. */
        if (!(got >= 0.0 && got < 0x1p-1019))
            fail_msg("pow_lanes(%a, %g) = %a, expected about %a", x, s, got, want);
        return 0.0;
    }
    return fabs(got - want) / want;
}

static void within_the_bound_over_the_domain(void **state)
{
    (void)state;
    static const double shininess[] = {1e-3, 0.25, 0.5, 1.5, 2.0, 5.0, 20.0, 40.0,
                                       64.0, 100.0, 127.9, 128.0};
    double worst = 0.0, worst_x = 0.0, worst_s = 0.0;
    long n = 0;
    for (size_t si = 0; si < sizeof shininess / sizeof shininess[0]; si++) {
        const double s = shininess[si];
        /* Near 1, where the highlights are: a dense sweep. */
        for (int i = 0; i <= 200000; i++) {
            const double x = 0.5 + 1.5 * i / 200000.0;
            const double e = rel_error(x, s);
            n++;
            if (e > worst)
                worst = e, worst_x = x, worst_s = s;
        }
        /* Every binade down to 2^-1022, at its ends and inside. */
        for (int b = -1022; b <= 1; b++)
            for (int k = 0; k < 64; k++) {
                const double x = ldexp(1.0 + k / 64.0, b);
                if (x > 2.0)
                    continue;
                const double e = rel_error(x, s);
                n++;
                if (e > worst)
                    worst = e, worst_x = x, worst_s = s;
            }
        /* Around sqrt(2), where the mantissa is halved, and 1/sqrt(2):
         * the eight doubles each side. */
        const double ends[2] = {1.4142135623730951, 0.7071067811865476};
        for (int j = 0; j < 2; j++) {
            double lo = ends[j], hi = ends[j];
            for (int k = 0; k < 8; k++) {
                lo = nextafter(lo, 0.0);
                hi = nextafter(hi, 2.0);
                const double xs[2] = {lo, hi};
                for (int q = 0; q < 2; q++) {
                    const double e = rel_error(xs[q], s);
                    n++;
                    if (e > worst)
                        worst = e, worst_x = xs[q], worst_s = s;
                }
            }
        }
    }
    printf("pow_lanes: %ld points, largest relative error %.3g at x = %a, s = %g "
           "(analysed bound %.1g, certificate's %.1g)\n",
           n, worst, worst_x, worst_s, ANALYSED_REL, SL_POW_LANES_REL);
    assert_true(worst <= ANALYSED_REL);
    assert_true(ANALYSED_REL * 10.0 <= SL_POW_LANES_REL);
}

/* Exact where the series are: x = 1 gives 1, and x = 2 with s = 1 gives 2. */
static void exact_at_the_simple_points(void **state)
{
    (void)state;
    assert_true(sl_pow_lanes(1.0, 40.0) == 1.0);
    assert_true(fabs(sl_pow_lanes(2.0, 1.0) - 2.0) <= 4.0 * DBL_EPSILON);
    assert_true(fabs(sl_pow_lanes(0.5, 2.0) - 0.25) <= DBL_EPSILON);
}

static const struct CMUnitTest pow_lanes_tests[] = {
    cmocka_unit_test(within_the_bound_over_the_domain),
    cmocka_unit_test(exact_at_the_simple_points),
};

SL_TEST_MAIN(pow_lanes_tests)
