/*
 * test_hard_mesh.c - numerical hard cases of the geometry: the
 * subdivision at its depth cap in float, face normals where the edges are
 * tiny, normalize at the ends of float's range, degenerate triangles and
 * nearly antipodal midpoints.  Every test names its bound; each was run
 * once with its guard removed and seen to fail (docs/accuracy.md, "Guards
 * shown to matter").
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sl_test.h"
#include "core/geom/mesh.h"
#include "core/math/vec.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef M_SQRT1_2
#define M_SQRT1_2 0.70710678118654752440
#endif

/* Unit length within this, for every vertex and every normalize result:
 * float's half ulp at 1 is 6e-8; a normalize of three rounded squares,
 * a rounded sqrt and a rounded divide stays within about 3 ulps. */
#define UNIT_TOL 2e-7

static double len3f(const float v[3])
{
    double x = v[0], y = v[1], z = v[2];
    return sqrt(x * x + y * y + z * z);
}

static bool finite3(const float v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

/* --- subdivision to the depth cap -------------------------------------- */

/* Every directed edge a->b of a closed, consistently wound mesh appears
 * exactly once and its reverse b->a exactly once: watertight (every edge
 * in exactly two triangles) and oriented.  Counted through per-vertex
 * lists of outgoing edges (CSR), 4 bytes per directed edge. */
static void check_watertight(const sl_mesh *m, long *bad_out)
{
    const size_t nv = m->vertex_count, nt = m->triangle_count;
    uint32_t *start = calloc(nv + 1, sizeof *start);
    uint32_t *fill = calloc(nv, sizeof *fill);
    uint32_t *to = malloc(3 * nt * sizeof *to);
    assert_true(start && fill && to);
    for (size_t i = 0; i < 3 * nt; i++)
        start[m->indices[i] + 1]++;
    for (size_t v = 0; v < nv; v++)
        start[v + 1] += start[v];
    for (size_t t = 0; t < nt; t++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = m->indices[3 * t + k], b = m->indices[3 * t + (k + 1) % 3];
            to[start[a] + fill[a]++] = b;
        }
    long bad = 0;
    for (size_t a = 0; a < nv; a++)
        for (uint32_t i = start[a]; i < start[a + 1]; i++) {
            uint32_t b = to[i];
            int fwd = 0, rev = 0;
            for (uint32_t j = start[a]; j < start[a + 1]; j++)
                fwd += to[j] == b;
            for (uint32_t j = start[b]; j < start[b + 1]; j++)
                rev += to[j] == (uint32_t)a;
            if (fwd != 1 || rev != 1)
                bad++;
        }
    free(start);
    free(fill);
    free(to);
    *bad_out = bad;
}

static void stability_subdivision_depth_cap_float(void **state)
{
    (void)state;
    const int d = SL_MESH_MAX_DEPTH;
    sl_mesh m;
    char err[256];
    assert_true(sl_mesh_icosphere(d, &m, err, sizeof err));
    /* Counts exact: 20 * 4^10 triangles, 10 * 4^10 + 2 vertices. */
    assert_int_equal(m.triangle_count, 20u << (2 * d));
    assert_int_equal(m.vertex_count, (10u << (2 * d)) + 2u);
    assert_int_equal(m.triangle_count, sl_icosphere_triangles(d));

    double worst_len = 0.0;
    long nan = 0;
    for (uint32_t v = 0; v < m.vertex_count; v++) {
        const float *p = &m.positions[3 * v];
        if (!finite3(p)) {
            nan++;
            continue;
        }
        double e = fabs(len3f(p) - 1.0);
        if (e > worst_len)
            worst_len = e;
    }
    /* No degenerate triangle: distinct indices, and a face normal that
     * float itself can form (what flat shading at this depth needs). */
    long degenerate = 0, bad_index = 0;
    double min_area = INFINITY;
    for (uint32_t t = 0; t < m.triangle_count; t++) {
        const uint32_t *i = &m.indices[3 * t];
        if (i[0] >= m.vertex_count || i[1] >= m.vertex_count || i[2] >= m.vertex_count ||
            i[0] == i[1] || i[1] == i[2] || i[0] == i[2]) {
            bad_index++;
            continue;
        }
        const float *a = &m.positions[3 * i[0]], *b = &m.positions[3 * i[1]],
                    *c = &m.positions[3 * i[2]];
        float n[3];
        if (!sl_face_normal(a, b, c, n) || !finite3(n))
            degenerate++;
        double u[3], w[3];
        for (int k = 0; k < 3; k++) {
            u[k] = (double)b[k] - a[k];
            w[k] = (double)c[k] - a[k];
        }
        double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2],
               cz = u[0] * w[1] - u[1] * w[0];
        double area = 0.5 * sqrt(cx * cx + cy * cy + cz * cz);
        if (area < min_area)
            min_area = area;
        /* Outward: the face normal agrees with the centroid direction. */
        if (cx * (a[0] + b[0] + c[0]) + cy * (a[1] + b[1] + c[1]) + cz * (a[2] + b[2] + c[2]) <= 0)
            degenerate++;
    }
    long open_edges;
    check_watertight(&m, &open_edges);
    printf("depth %d: %u triangles, %u vertices; max | |v| - 1 | = %.3g; min area %.3g; "
           "non-finite %ld, degenerate %ld, bad indices %ld, unpaired edges %ld\n",
           d, m.triangle_count, m.vertex_count, worst_len, min_area, nan, degenerate, bad_index,
           open_edges);
    assert_int_equal(nan, 0);
    assert_true(worst_len <= UNIT_TOL);
    assert_int_equal(bad_index, 0);
    assert_int_equal(degenerate, 0);
    assert_true(min_area > 0.0);
    assert_int_equal(open_edges, 0);
    sl_mesh_free(&m);
}

/* --- face normals where the edges are tiny ----------------------------- */

/* The face normals at depths 8 and 9 (edges about 4e-3 and 2e-3 long) in
 * float against the same triangles' normals in double.  Bound: 5e-7 rad
 * (measured worst 1.1e-7 at depth 8 and 1.3e-7 at depth 9: the float
 * differences of nearby coordinates are nearly exact (Sterbenz), so the
 * error is the cross product's and the normalize's rounding, a few float
 * ulps).  The angle is sl_dangle, atan2(|a x b|, a.b), checked here
 * against long double within 1e-6 relative + 1e-15 absolute: an acos of
 * the dot product cannot resolve angles below about 1.5e-8 and fails. */
#define FACE_NORMAL_BOUND 5e-7

static long double angle_ld(const double a[3], const double b[3])
{
    long double c0 = (long double)a[1] * b[2] - (long double)a[2] * b[1];
    long double c1 = (long double)a[2] * b[0] - (long double)a[0] * b[2];
    long double c2 = (long double)a[0] * b[1] - (long double)a[1] * b[0];
    long double dot = (long double)a[0] * b[0] + (long double)a[1] * b[1] + (long double)a[2] * b[2];
    return atan2l(sqrtl(c0 * c0 + c1 * c1 + c2 * c2), dot);
}

static void hard_face_normals_depth8(void **state)
{
    (void)state;
    for (int d = 8; d <= 9; d++) {
        sl_mesh m;
        char err[256];
        assert_true(sl_mesh_icosphere(d, &m, err, sizeof err));
        double worst = 0.0, sum = 0.0, worst_measure = 0.0;
        long nonzero = 0;
        for (uint32_t t = 0; t < m.triangle_count; t++) {
            const uint32_t *i = &m.indices[3 * t];
            float fa[3], fb[3], fc[3], nf[3];
            memcpy(fa, &m.positions[3 * i[0]], sizeof fa);
            memcpy(fb, &m.positions[3 * i[1]], sizeof fb);
            memcpy(fc, &m.positions[3 * i[2]], sizeof fc);
            assert_true(sl_face_normal(fa, fb, fc, nf));
            double a[3], b[3], c[3], nd[3], nfd[3];
            for (int k = 0; k < 3; k++) {
                a[k] = fa[k];
                b[k] = fb[k];
                c[k] = fc[k];
                nfd[k] = nf[k];
            }
            assert_true(sl_dface_normal(a, b, c, nd));
            double ang = sl_dangle(nfd, nd);
            long double truth = angle_ld(nfd, nd);
            double me = fabs(ang - (double)truth) - 1e-6 * (double)truth;
            if (me > worst_measure)
                worst_measure = me;
            nonzero += ang > 0.0;
            sum += ang;
            if (ang > worst)
                worst = ang;
        }
        printf("depth %d: float face normals vs double: worst %.3g rad, mean %.3g rad, %ld of %u "
               "nonzero; angle measure worst excess over 1e-6 relative %.3g\n",
               d, worst, sum / m.triangle_count, nonzero, m.triangle_count, worst_measure);
        assert_true(worst < FACE_NORMAL_BOUND);
        assert_true(nonzero > 0);
        /* sl_dangle resolves these 1e-10..1e-7 angles to 1e-6 relative. */
        assert_true(worst_measure < 1e-15);
        sl_mesh_free(&m);
    }
}

/* sl_dangle at the ends: a 1e-10 angle and pi - 1e-10, where acos of the
 * dot product returns exactly 0 and exactly pi. */
static void hard_angle_tiny_and_near_pi(void **state)
{
    (void)state;
    const double x[3] = {1, 0, 0}, tiny[3] = {1, 1e-10, 0}, back[3] = {-1, 1e-10, 0};
    assert_true(fabs(sl_dangle(x, tiny) - 1e-10) < 1e-16);
    assert_true(fabs(sl_dangle(x, back) - (M_PI - 1e-10)) < 1e-15);
    assert_true(sl_dangle(x, back) < M_PI);
    const double big[3] = {1e300, 1e290, 0}, small[3] = {1e-300, 0, 0};
    assert_true(fabs(sl_dangle(big, small) - 1e-10) < 1e-16);
    const double zero[3] = {0, 0, 0};
    assert_true(sl_dangle(zero, x) == 0.0);
}

/* --- normalize at the ends of float ------------------------------------ */

static void check_normalized(const float in[3], const float want[3], const char *what)
{
    float v[3] = {in[0], in[1], in[2]};
    bool ok = sl_vec3_normalize(v);
    double e = fabs(len3f(v) - 1.0);
    double dir = fabs(v[0] - want[0]) + fabs(v[1] - want[1]) + fabs(v[2] - want[2]);
    printf("%-28s -> (%.9g, %.9g, %.9g) | |v| - 1 | = %.3g\n", what, (double)v[0], (double)v[1],
           (double)v[2], e);
    assert_true(ok);
    assert_true(finite3(v));
    assert_true(e <= UNIT_TOL);
    assert_true(dir <= 3e-7);
}

static void hard_normalize_zero_tiny_huge_denormal(void **state)
{
    (void)state;
    const float r = 0.577350269f; /* 1/sqrt 3 */
    check_normalized((float[3]){1e-20f, 1e-20f, 1e-20f}, (float[3]){r, r, r}, "tiny 1e-20");
    check_normalized((float[3]){-1e-20f, 0.0f, 0.0f}, (float[3]){-1, 0, 0}, "tiny 1e-20 axis");
    check_normalized((float[3]){1e30f, 1e30f, 1e30f}, (float[3]){r, r, r}, "huge 1e30");
    check_normalized((float[3]){FLT_MAX, -FLT_MAX, 0.0f},
                     (float[3]){0.707106781f, -0.707106781f, 0}, "FLT_MAX");
    check_normalized((float[3]){1e-40f, 0.0f, 0.0f}, (float[3]){1, 0, 0}, "denormal 1e-40");
    check_normalized((float[3]){FLT_TRUE_MIN, FLT_TRUE_MIN, 0.0f},
                     (float[3]){0.707106781f, 0.707106781f, 0}, "smallest denormal");
    check_normalized((float[3]){3e-39f, 4e-39f, 0.0f}, (float[3]){0.6f, 0.8f, 0}, "denormal 3-4-5");
    check_normalized((float[3]){0.6f, 0.8f, 0.0f}, (float[3]){0.6f, 0.8f, 0}, "ordinary");

    /* No direction: false and the zero vector, never NaN or infinity. */
    const float none[][3] = {{0, 0, 0}, {-0.0f, 0, 0}, {NAN, 1, 0}, {INFINITY, 0, 0},
                             {-INFINITY, INFINITY, 1}};
    for (size_t i = 0; i < sizeof none / sizeof none[0]; i++) {
        float v[3] = {none[i][0], none[i][1], none[i][2]};
        assert_false(sl_vec3_normalize(v));
        assert_true(v[0] == 0.0f && v[1] == 0.0f && v[2] == 0.0f);
    }
    /* The double guard, the same ends. */
    double dt[3] = {1e-300, 1e-300, 0}, dh[3] = {1e300, 0, 1e300}, dz[3] = {0, 0, 0},
           dd[3] = {4.9e-324, 0, 0};
    assert_true(sl_dvec3_normalize(dt) && fabs(dt[0] - M_SQRT1_2) < 1e-15);
    assert_true(sl_dvec3_normalize(dh) && fabs(dh[2] - M_SQRT1_2) < 1e-15);
    assert_true(sl_dvec3_normalize(dd) && dd[0] == 1.0);
    assert_false(sl_dvec3_normalize(dz));
}

/* --- degenerate triangles and antipodal midpoints ---------------------- */

static void hard_degenerate_triangle_normal(void **state)
{
    (void)state;
    const float a[3] = {0.1f, 0.2f, 0.3f}, b[3] = {0.2f, 0.4f, 0.6f}, c[3] = {0.4f, 0.8f, 1.2f};
    float n[3] = {9, 9, 9};
    /* Collinear (c = 4a, b = 2a): no plane, reported, zero result. */
    assert_false(sl_face_normal(a, b, c, n));
    assert_true(n[0] == 0.0f && n[1] == 0.0f && n[2] == 0.0f);
    /* Flat shading's version falls back to the centroid's direction. */
    sl_triangle_normal(a, b, c, n);
    assert_true(finite3(n) && fabs(len3f(n) - 1.0) <= UNIT_TOL);
    assert_true(fabs(n[0] - 0.267261242f) < 1e-6); /* (1,2,3)/sqrt 14 */
    /* Coincident points, and all three at the origin. */
    assert_false(sl_face_normal(a, a, a, n));
    const float o[3] = {0, 0, 0};
    sl_triangle_normal(o, o, o, n);
    assert_true(n[0] == 0.0f && n[1] == 0.0f && n[2] == 1.0f);
    /* A sliver 1e-6 off the line still has its plane: a unit normal. */
    const float s[3] = {0.4f, 0.8f, 1.200001f};
    assert_true(sl_face_normal(a, b, s, n));
    assert_true(finite3(n) && fabs(len3f(n) - 1.0) <= UNIT_TOL);
}

static void hard_midpoint_nearly_antipodal(void **state)
{
    (void)state;
    const float a[3] = {0.6f, 0.8f, 0.0f};
    float out[3];
    /* b = -a nudged by one ulp and by 1e-6: a + b is a tiny vector of
     * rounding noise, yet the midpoint is a point of the sphere. */
    const float eps[] = {1.2e-7f, 1e-6f, 1e-3f};
    for (size_t i = 0; i < sizeof eps / sizeof eps[0]; i++) {
        float b[3] = {-0.6f, -0.8f + eps[i], eps[i]};
        sl_sphere_midpoint(a, b, out);
        printf("midpoint of a and -a + %g: (%.9g, %.9g, %.9g)\n", (double)eps[i], (double)out[0],
               (double)out[1], (double)out[2]);
        assert_true(finite3(out));
        assert_true(fabs(len3f(out) - 1.0) <= UNIT_TOL);
    }
    /* Exactly antipodal: no midpoint direction exists; the result is the
     * zero vector, defined and finite, never NaN. */
    const float b[3] = {-0.6f, -0.8f, 0.0f};
    sl_sphere_midpoint(a, b, out);
    assert_true(out[0] == 0.0f && out[1] == 0.0f && out[2] == 0.0f);
    /* Tiny inputs near the origin still land on the sphere. */
    const float t1[3] = {1e-30f, 0, 0}, t2[3] = {0, 1e-30f, 0};
    sl_sphere_midpoint(t1, t2, out);
    assert_true(fabs(len3f(out) - 1.0) <= UNIT_TOL);
}

static const struct CMUnitTest hard_mesh_tests[] = {
    cmocka_unit_test(stability_subdivision_depth_cap_float),
    cmocka_unit_test(hard_face_normals_depth8),
    cmocka_unit_test(hard_angle_tiny_and_near_pi),
    cmocka_unit_test(hard_normalize_zero_tiny_huge_denormal),
    cmocka_unit_test(hard_degenerate_triangle_normal),
    cmocka_unit_test(hard_midpoint_nearly_antipodal),
};

SL_TEST_MAIN(hard_mesh_tests)
