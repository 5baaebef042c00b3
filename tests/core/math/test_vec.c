/* test_vec.c - the guarded vector operations of vec.h. */
#include "sl_test.h"

#include <float.h>
#include <math.h>

#include "core/math/vec.h"

static double len3f(const float v[3])
{
    return sqrt((double)v[0] * v[0] + (double)v[1] * v[1] + (double)v[2] * v[2]);
}

static void normalize_unit_lengths(void **state)
{
    (void)state;
    float v[3] = {3.0f, -4.0f, 12.0f};
    assert_true(sl_vec3_normalize(v));
    assert_true(fabs(len3f(v) - 1.0) < 2e-7);
    assert_true(fabs(v[0] - 3.0 / 13.0) < 1e-7);
    assert_true(fabs(v[1] + 4.0 / 13.0) < 1e-7);
}

/* The fast path must be the lecture's formula bit for bit (slide 56), or
 * the shared mesh would differ from the slides' recursion. */
static void normalize_matches_slide_formula(void **state)
{
    (void)state;
    const float in[4][3] = {{0.1f, 0.2f, 0.3f}, {-0.7f, 0.01f, 0.5f}, {1e3f, 2e3f, -3e3f},
                            {0.525731f, 0.0f, 0.850651f}};
    for (int i = 0; i < 4; i++) {
        float a[3] = {in[i][0], in[i][1], in[i][2]}, b[3];
        float d = (float)sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        for (int k = 0; k < 3; k++)
            b[k] = a[k] / d;
        assert_true(sl_vec3_normalize(a));
        assert_memory_equal(a, b, sizeof a);
    }
}

static void normalize_zero_reports_no_direction(void **state)
{
    (void)state;
    float v[3] = {0.0f, -0.0f, 0.0f};
    assert_false(sl_vec3_normalize(v));
    assert_true(v[0] == 0.0f && v[1] == 0.0f && v[2] == 0.0f);
}

static void normalize_non_finite_reports_no_direction(void **state)
{
    (void)state;
    float v[3] = {NAN, 1.0f, 0.0f};
    assert_false(sl_vec3_normalize(v));
    float w[3] = {INFINITY, 1.0f, 0.0f};
    assert_false(sl_vec3_normalize(w));
    assert_true(w[0] == 0.0f);
}

/* 1e-20 squares to 1e-40, below FLT_MIN: the plain formula loses it. */
static void normalize_tiny_huge_denormal(void **state)
{
    (void)state;
    const float cases[4][3] = {
        {1e-20f, 2e-20f, -2e-20f}, {1e30f, -2e30f, 2e30f}, {FLT_TRUE_MIN, 0.0f, 0.0f},
        {3 * FLT_TRUE_MIN, 4 * FLT_TRUE_MIN, 0.0f}};
    for (int i = 0; i < 4; i++) {
        float v[3] = {cases[i][0], cases[i][1], cases[i][2]};
        assert_true(sl_vec3_normalize(v));
        for (int k = 0; k < 3; k++)
            assert_true(isfinite(v[k]));
        assert_true(fabs(len3f(v) - 1.0) < 2e-7);
    }
    float v[3] = {3 * FLT_TRUE_MIN, 4 * FLT_TRUE_MIN, 0.0f};
    sl_vec3_normalize(v);
    assert_true(fabs(v[0] - 0.6) < 1e-7 && fabs(v[1] - 0.8) < 1e-7);
}

static void normalize_to_may_alias(void **state)
{
    (void)state;
    float v[3] = {0.0f, 5.0f, 0.0f}, d[3];
    assert_true(sl_vec3_normalize_to(v, d));
    assert_true(v[1] == 5.0f && d[1] == 1.0f);
    assert_true(sl_vec3_normalize_to(v, v));
    assert_true(v[1] == 1.0f);
}

static void dnormalize_guards(void **state)
{
    (void)state;
    double z[3] = {0, 0, 0};
    assert_false(sl_dvec3_normalize(z));
    double t[3] = {1e-300, 1e-300, 0};
    assert_true(sl_dvec3_normalize(t));
    assert_true(fabs(t[0] - sqrt(0.5)) < 1e-15);
    double h[3] = {1e300, 0, 1e300};
    assert_true(sl_dvec3_normalize(h));
    assert_true(fabs(h[2] - sqrt(0.5)) < 1e-15);
}

/* Counter-clockwise seen from +z gives +z (slide 55's formula). */
static void face_normal_ccw_points_out(void **state)
{
    (void)state;
    const float a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};
    float n[3];
    assert_true(sl_face_normal(a, b, c, n));
    assert_true(n[0] == 0.0f && n[1] == 0.0f && n[2] == 1.0f);
    assert_true(sl_face_normal(a, c, b, n));
    assert_true(n[2] == -1.0f);
}

static void face_normal_degenerate(void **state)
{
    (void)state;
    const float a[3] = {0, 0, 0}, b[3] = {1, 1, 1}, c[3] = {2, 2, 2};
    float n[3] = {7, 7, 7};
    assert_false(sl_face_normal(a, b, c, n));
    assert_true(n[0] == 0.0f && n[1] == 0.0f && n[2] == 0.0f);
    const float d[3] = {0, 0, 0};
    assert_false(sl_face_normal(a, d, a, n));
}

/* A tiny but valid triangle (edges 1e-4, the scale of depth 10) keeps an
 * accurate normal: its cross product is 1e-8, well inside float. */
static void face_normal_tiny_triangle(void **state)
{
    (void)state;
    const float a[3] = {0.3f, 0.4f, 0.0f}, b[3] = {0.3001f, 0.4f, 0.0f}, c[3] = {0.3f, 0.4001f, 0.0f};
    float n[3];
    assert_true(sl_face_normal(a, b, c, n));
    assert_true(fabs(n[2] - 1.0) < 1e-6);
    assert_true(fabs(n[0]) < 1e-3 && fabs(n[1]) < 1e-3);
}

static void dangle_small_and_large(void **state)
{
    (void)state;
    const double x[3] = {1, 0, 0};
    const double e[3] = {1, 1e-12, 0};
    /* acos(dot / |a||b|) would give 0 here: the cosine rounds to 1. */
    assert_true(fabs(sl_dangle(x, e) - 1e-12) < 1e-24);
    const double m[3] = {-1, 1e-12, 0};
    assert_true(fabs(sl_dangle(x, m) - (3.14159265358979323846 - 1e-12)) < 1e-15);
    const double y[3] = {0, 2, 0};
    assert_true(fabs(sl_dangle(x, y) - 3.14159265358979323846 / 2) < 1e-15);
    const double z[3] = {0, 0, 0};
    assert_true(sl_dangle(x, z) == 0.0);
}

static const struct CMUnitTest vec_tests[] = {
    cmocka_unit_test(normalize_unit_lengths),
    cmocka_unit_test(normalize_matches_slide_formula),
    cmocka_unit_test(normalize_zero_reports_no_direction),
    cmocka_unit_test(normalize_non_finite_reports_no_direction),
    cmocka_unit_test(normalize_tiny_huge_denormal),
    cmocka_unit_test(normalize_to_may_alias),
    cmocka_unit_test(dnormalize_guards),
    cmocka_unit_test(face_normal_ccw_points_out),
    cmocka_unit_test(face_normal_degenerate),
    cmocka_unit_test(face_normal_tiny_triangle),
    cmocka_unit_test(dangle_small_and_large),
};

SL_TEST_MAIN(vec_tests)
