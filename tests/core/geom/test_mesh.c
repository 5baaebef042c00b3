/* test_mesh.c - icosahedron tables, subdivision, faceted copies, UV sphere,
 * geometric error and the mesh cache. */
#include "sl_test.h"

#include <math.h>
#include <stdlib.h>

#include "core/geom/mesh.h"
#include "core/geom/mesh_cache.h"
#include "core/math/vec.h"

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Outward test in double: the face normal against the centroid. */
static double outwardness(const float *a, const float *b, const float *c)
{
    double da[3], db[3], dc[3], n[3], cen[3];
    for (int i = 0; i < 3; i++) {
        da[i] = a[i];
        db[i] = b[i];
        dc[i] = c[i];
        cen[i] = (da[i] + db[i] + dc[i]) / 3.0;
    }
    if (!sl_dface_normal(da, db, dc, n))
        return 0.0;
    return dot3(n, cen);
}

static void ico_vertices_on_unit_sphere(void **state)
{
    (void)state;
    for (int i = 0; i < 12; i++) {
        const float *v = sl_ico_vertices[i];
        double r = sqrt((double)v[0] * v[0] + (double)v[1] * v[1] + (double)v[2] * v[2]);
        assert_true(fabs(r - 1.0) < 1e-7);
    }
    /* The slide's X (.52573112119133606) lacks a digit: it is 9e-9 off. */
    assert_true(fabs(SL_ICO_X * SL_ICO_X + SL_ICO_Z * SL_ICO_Z - 1.0) < 1e-15);
    assert_true(fabs(0.52573112119133606 - SL_ICO_X) > 9e-9);
}

static void ico_faces_wound_outward(void **state)
{
    (void)state;
    for (int f = 0; f < 20; f++) {
        const uint32_t *t = sl_ico_faces[f];
        double o = outwardness(sl_ico_vertices[t[0]], sl_ico_vertices[t[1]], sl_ico_vertices[t[2]]);
        if (o <= 0.5)
            fail_msg("face %d {%u,%u,%u} is wound inward (n.c = %f)", f, t[0], t[1], t[2], o);
    }
}

/* The slides print the third face as {4,9,5}; the check above must catch
 * exactly that face as it is printed. */
static void slide_table_third_face_is_miswound(void **state)
{
    (void)state;
    const uint32_t printed[3] = {4, 9, 5};
    assert_true(outwardness(sl_ico_vertices[printed[0]], sl_ico_vertices[printed[1]],
                            sl_ico_vertices[printed[2]]) < -0.5);
    /* The corrected face is the same triangle. */
    const uint32_t *fixed = sl_ico_faces[2];
    int found = 0;
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++)
            found += fixed[i] == printed[k];
    assert_int_equal(found, 3);
}

static int cmp(const void *x, const void *y)
{
    uint64_t a = *(const uint64_t *)x, b = *(const uint64_t *)y;
    return (a > b) - (a < b);
}

/* Every directed edge appears once and its reverse once: a closed,
 * consistently wound surface (the winding check alone misses a face listed
 * twice). */
static void check_watertight(const sl_mesh *m)
{
    const size_t ne = (size_t)m->triangle_count * 3;
    uint64_t *e = malloc(ne * sizeof *e);
    assert_non_null(e);
    for (size_t t = 0; t < m->triangle_count; t++)
        for (int k = 0; k < 3; k++) {
            uint64_t a = m->indices[3 * t + k], b = m->indices[3 * t + (k + 1) % 3];
            assert_true(a != b);
            e[3 * t + k] = a << 32 | b;
        }

    qsort(e, ne, sizeof *e, cmp);
    for (size_t i = 1; i < ne; i++)
        if (e[i] == e[i - 1])
            fail_msg("directed edge %llu->%llu appears twice", (unsigned long long)(e[i] >> 32),
                     (unsigned long long)(e[i] & 0xffffffffu));
    for (size_t i = 0; i < ne; i++) {
        uint64_t rev = (e[i] & 0xffffffffu) << 32 | e[i] >> 32;
        if (!bsearch(&rev, e, ne, sizeof *e, cmp))
            fail_msg("edge %llu->%llu has no opposite: a hole", (unsigned long long)(e[i] >> 32),
                     (unsigned long long)(e[i] & 0xffffffffu));
    }
    free(e);
}

static void ico_is_closed_and_consistent(void **state)
{
    (void)state;
    sl_mesh m;
    assert_true(sl_mesh_icosphere(0, &m, NULL, 0));
    check_watertight(&m);
    sl_mesh_free(&m);
}

static void counts_exact_to_depth_8(void **state)
{
    (void)state;
    for (int d = 0; d <= 8; d++) {
        sl_mesh m;
        char err[128];
        assert_true(sl_mesh_icosphere(d, &m, err, sizeof err));
        assert_int_equal(m.triangle_count, 20ull << (2 * d));
        assert_int_equal(m.vertex_count, (10ull << (2 * d)) + 2);
        assert_int_equal(m.triangle_count, sl_icosphere_triangles(d));
        assert_int_equal(m.vertex_count, sl_icosphere_vertices(d));
        assert_int_equal(m.depth, d);
        sl_mesh_free(&m);
    }
}

static void subdivision_watertight_outward_unit(void **state)
{
    (void)state;
    for (int d = 1; d <= 5; d++) {
        sl_mesh m;
        assert_true(sl_mesh_icosphere(d, &m, NULL, 0));
        check_watertight(&m);
        /* Every vertex is used, on the sphere, and a normal. */
        char *used = calloc(m.vertex_count, 1);
        for (size_t i = 0; i < (size_t)m.triangle_count * 3; i++) {
            assert_true(m.indices[i] < m.vertex_count);
            used[m.indices[i]] = 1;
        }
        for (uint32_t v = 0; v < m.vertex_count; v++) {
            assert_true(used[v]);
            const float *p = &m.positions[3 * v];
            double r = sqrt((double)p[0] * p[0] + (double)p[1] * p[1] + (double)p[2] * p[2]);
            assert_true(fabs(r - 1.0) < 2e-7);
        }
        free(used);
        assert_ptr_equal(m.normals, m.positions);
        for (uint32_t t = 0; t < m.triangle_count; t++) {
            const uint32_t *i = &m.indices[3 * t];
            assert_true(outwardness(&m.positions[3 * i[0]], &m.positions[3 * i[1]],
                                    &m.positions[3 * i[2]]) > 0.5);
        }
        sl_mesh_free(&m);
    }
}

/* The slides' recursion (slides 62-63), run here independently of the
 * mesh builder, emits the same triangles in the same order, bit for bit. */
typedef struct emit {
    float *out;
    size_t n;
} emit;

static void slide_normalize(float v[3])
{
    float d = (float)sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= d;
    v[1] /= d;
    v[2] /= d;
}

static void slide_subdivide(const float *v1, const float *v2, const float *v3, int depth, emit *e)
{
    if (depth == 0) {
        memcpy(&e->out[9 * e->n], v1, 12);
        memcpy(&e->out[9 * e->n + 3], v2, 12);
        memcpy(&e->out[9 * e->n + 6], v3, 12);
        e->n++;
        return;
    }
    float v12[3], v23[3], v31[3];
    for (int i = 0; i < 3; i++) {
        v12[i] = (v1[i] + v2[i]) / 2.0;
        v23[i] = (v2[i] + v3[i]) / 2.0;
        v31[i] = (v3[i] + v1[i]) / 2.0;
    }
    slide_normalize(v12);
    slide_normalize(v23);
    slide_normalize(v31);
    slide_subdivide(v1, v12, v31, depth - 1, e);
    slide_subdivide(v2, v23, v12, depth - 1, e);
    slide_subdivide(v3, v31, v23, depth - 1, e);
    slide_subdivide(v12, v23, v31, depth - 1, e);
}

static void matches_slide_recursion(void **state)
{
    (void)state;
    for (int d = 0; d <= 5; d++) {
        sl_mesh m;
        assert_true(sl_mesh_icosphere(d, &m, NULL, 0));
        emit e = {malloc((size_t)m.triangle_count * 9 * sizeof(float)), 0};
        for (int f = 0; f < 20; f++)
            slide_subdivide(sl_ico_vertices[sl_ico_faces[f][0]], sl_ico_vertices[sl_ico_faces[f][1]],
                            sl_ico_vertices[sl_ico_faces[f][2]], d, &e);
        assert_int_equal(e.n, m.triangle_count);
        for (size_t t = 0; t < m.triangle_count; t++)
            for (int k = 0; k < 3; k++)
                if (memcmp(&e.out[9 * t + 3 * k], &m.positions[3 * m.indices[3 * t + k]], 12) != 0)
                    fail_msg("depth %d triangle %zu vertex %d differs from the recursion", d, t, k);
        free(e.out);
        sl_mesh_free(&m);
    }
}

static int cmp_vec(const void *x, const void *y)
{
    return memcmp(x, y, 12);
}

/* Shared midpoints: no two vertices at the same place. */
static void no_duplicate_vertices(void **state)
{
    (void)state;
    sl_mesh m;
    assert_true(sl_mesh_icosphere(4, &m, NULL, 0));
    float *p = malloc((size_t)m.vertex_count * 12);
    memcpy(p, m.positions, (size_t)m.vertex_count * 12);
    qsort(p, m.vertex_count, 12, cmp_vec);
    for (uint32_t i = 1; i < m.vertex_count; i++)
        assert_true(memcmp(&p[3 * i], &p[3 * (i - 1)], 12) != 0);
    free(p);
    sl_mesh_free(&m);
}

static void depth_out_of_range_is_refused(void **state)
{
    (void)state;
    sl_mesh m;
    char err[128] = "";
    assert_false(sl_mesh_icosphere(SL_MESH_MAX_DEPTH + 1, &m, err, sizeof err));
    assert_non_null(strstr(err, "depth 11"));
    assert_non_null(strstr(err, "expected 0 to 10"));
    assert_null(m.positions);
    assert_false(sl_mesh_icosphere(-1, &m, err, sizeof err));
    assert_non_null(strstr(err, "depth -1"));
}

static void faceted_has_face_normals(void **state)
{
    (void)state;
    sl_mesh s, f;
    assert_true(sl_mesh_icosphere(2, &s, NULL, 0));
    assert_true(sl_mesh_faceted(&s, &f, NULL, 0));
    assert_int_equal(f.triangle_count, s.triangle_count);
    assert_int_equal(f.vertex_count, 3 * s.triangle_count);
    assert_ptr_not_equal(f.normals, f.positions);
    for (uint32_t t = 0; t < s.triangle_count; t++) {
        float n[3];
        const float *a = &s.positions[3 * s.indices[3 * t]], *b = &s.positions[3 * s.indices[3 * t + 1]],
                    *c = &s.positions[3 * s.indices[3 * t + 2]];
        assert_true(sl_face_normal(a, b, c, n));
        for (int k = 0; k < 3; k++) {
            assert_memory_equal(&f.normals[9 * t + 3 * k], n, sizeof n);
            assert_memory_equal(&f.positions[3 * f.indices[3 * t + k]],
                                &s.positions[3 * s.indices[3 * t + k]], 12);
        }
    }
    sl_mesh_free(&f);
    sl_mesh_free(&s);
}

/* The copy is bit for bit sl_triangle_normal's per triangle, whatever
 * number of threads writes it: at depth 6 (81920 triangles, above
 * SL_FACETED_THREAD_MIN) and on a mesh of that size with degenerate and
 * non-finite triangles spread through every thread's range, which take
 * the guarded path inside the threads. */
static void assert_faceted_is_per_triangle(const sl_mesh *s, const sl_mesh *f)
{
    assert_int_equal(f->triangle_count, s->triangle_count);
    assert_int_equal(f->vertex_count, 3 * s->triangle_count);
    for (uint32_t t = 0; t < s->triangle_count; t++) {
        const float *v[3];
        for (int k = 0; k < 3; k++) {
            v[k] = &s->positions[3 * (size_t)s->indices[3 * t + k]];
            assert_int_equal(f->indices[3 * t + k], 3 * t + k);
            assert_memory_equal(&f->positions[9 * (size_t)t + 3 * k], v[k], 12);
        }
        float n[3];
        sl_triangle_normal(v[0], v[1], v[2], n);
        for (int k = 0; k < 3; k++)
            if (memcmp(&f->normals[9 * (size_t)t + 3 * k], n, sizeof n) != 0)
                fail_msg("triangle %u corner %d: normal differs from sl_triangle_normal", t, k);
    }
}

static void faceted_threads_write_the_same_bits(void **state)
{
    (void)state;
    sl_mesh s, f;
    assert_true(sl_mesh_icosphere(6, &s, NULL, 0));
    assert_true(s.triangle_count >= SL_FACETED_THREAD_MIN);
    assert_true(sl_mesh_faceted(&s, &f, NULL, 0));
    assert_faceted_is_per_triangle(&s, &f);
    for (int n = 1; n <= SL_FACETED_MAX_THREADS; n++) {
        sl_mesh g;
        assert_true(sl_mesh_faceted_threads(&s, n, &g, NULL, 0));
        assert_memory_equal(g.positions, f.positions, (size_t)f.vertex_count * 3 * sizeof(float));
        assert_memory_equal(g.normals, f.normals, (size_t)f.vertex_count * 3 * sizeof(float));
        assert_memory_equal(g.indices, f.indices, (size_t)f.triangle_count * 3 * sizeof(uint32_t));
        sl_mesh_free(&g);
    }
    sl_mesh_free(&f);

    /* Every 997th triangle made degenerate (two corners the same), every
     * 1499th non-finite (a corner at infinity or NaN). */
    const uint32_t nv = s.vertex_count + 2;
    float *pos = malloc((size_t)nv * 3 * sizeof *pos);
    uint32_t *idx = malloc((size_t)s.triangle_count * 3 * sizeof *idx);
    assert_non_null(pos);
    assert_non_null(idx);
    memcpy(pos, s.positions, (size_t)s.vertex_count * 3 * sizeof *pos);
    memcpy(idx, s.indices, (size_t)s.triangle_count * 3 * sizeof *idx);
    float *inf = &pos[3 * (size_t)s.vertex_count], *nan = inf + 3;
    inf[0] = INFINITY; inf[1] = 0.0f; inf[2] = 1.0f;
    nan[0] = NAN; nan[1] = 0.5f; nan[2] = 0.5f;
    for (uint32_t t = 0; t < s.triangle_count; t++) {
        if (t % 997 == 0)
            idx[3 * t + 1] = idx[3 * t];
        if (t % 1499 == 0)
            idx[3 * t + 2] = t % 2998 ? s.vertex_count : s.vertex_count + 1;
    }
    sl_mesh bad = {pos, pos, idx, nv, s.triangle_count, -1};
    for (int n = 1; n <= SL_FACETED_MAX_THREADS; n++) {
        assert_true(sl_mesh_faceted_threads(&bad, n, &f, NULL, 0));
        assert_faceted_is_per_triangle(&bad, &f);
        sl_mesh_free(&f);
    }
    free(pos);
    free(idx);
    sl_mesh_free(&s);
}

/* From 8 MiB up the builders' arrays are advised onto huge pages (mesh.c
 * big_alloc).  Depth 7's faceted copy (11.8 MB per array) takes that path,
 * so it is checked there against the per-triangle construction. */
static void faceted_big_arrays_match_per_triangle(void **state)
{
    (void)state;
    sl_mesh s, f;
    assert_true(sl_mesh_icosphere(7, &s, NULL, 0));
    assert_true(sl_mesh_faceted(&s, &f, NULL, 0));
    assert_true((size_t)f.vertex_count * 3 * sizeof(float) >= ((size_t)8 << 20));
    assert_faceted_is_per_triangle(&s, &f);
    sl_mesh_free(&f);
    sl_mesh_free(&s);
}

static void faceted_degenerate_triangle_gets_finite_normal(void **state)
{
    (void)state;
    float pos[9] = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 1.0f, 1.0f, 1.0f};
    uint32_t idx[3] = {0, 1, 2};
    sl_mesh src = {pos, pos, idx, 3, 1, -1}, f;
    assert_true(sl_mesh_faceted(&src, &f, NULL, 0));
    for (int i = 0; i < 9; i++)
        assert_true(isfinite(f.normals[i]));
    assert_true(fabs(f.normals[0] - 1.0 / sqrt(3.0)) < 1e-6);
    sl_mesh_free(&f);
}

static void uv_sphere_counts_and_winding(void **state)
{
    (void)state;
    const int cases[3][2] = {{3, 2}, {8, 6}, {32, 17}};
    for (int c = 0; c < 3; c++) {
        int sl = cases[c][0], st = cases[c][1];
        sl_mesh m;
        assert_true(sl_mesh_uv_sphere(sl, st, &m, NULL, 0));
        assert_int_equal(m.triangle_count, 2 * sl * (st - 1));
        assert_int_equal(m.vertex_count, sl * (st - 1) + 2);
        check_watertight(&m);
        for (uint32_t t = 0; t < m.triangle_count; t++) {
            const uint32_t *i = &m.indices[3 * t];
            assert_true(outwardness(&m.positions[3 * i[0]], &m.positions[3 * i[1]],
                                    &m.positions[3 * i[2]]) > 0.0);
        }
        sl_mesh_free(&m);
    }
    sl_mesh m;
    char err[128];
    assert_false(sl_mesh_uv_sphere(2, 5, &m, err, sizeof err));
    assert_non_null(strstr(err, "slices 2"));
    assert_false(sl_mesh_uv_sphere(5, 1, &m, err, sizeof err));
    assert_non_null(strstr(err, "stacks 1"));
}

/* docs/design.md's figures: d0 0.2053 / 37.4 deg, d3 4.53e-3 / 5.45 deg,
 * d5 2.85e-4 / 1.37 deg; eps ~ 0.292 * 4^-d. */
static void sphere_error_matches_measured_figures(void **state)
{
    (void)state;
    const struct {
        int d;
        double radial, deg;
    } want[] = {{0, 0.2053, 37.38}, {3, 4.53e-3, 5.45}, {5, 2.85e-4, 1.37}};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        sl_mesh m;
        assert_true(sl_mesh_icosphere(want[i].d, &m, NULL, 0));
        sl_mesh_error e = sl_mesh_sphere_error(&m);
        if (fabs(e.radial / want[i].radial - 1.0) > 0.01 || fabs(e.normal_deg / want[i].deg - 1.0) > 0.01)
            fail_msg("depth %d: radial %g (want %g), normal %g deg (want %g)", want[i].d, e.radial,
                     want[i].radial, e.normal_deg, want[i].deg);
        sl_mesh_free(&m);
    }
    /* The icosahedron's exact inradius gap: 1 - sqrt((5 + 2 sqrt 5) / 15). */
    sl_mesh m;
    sl_mesh_icosphere(0, &m, NULL, 0);
    assert_true(fabs(sl_mesh_sphere_error(&m).radial - (1.0 - sqrt((5.0 + 2.0 * sqrt(5.0)) / 15.0))) < 1e-7);
    sl_mesh_free(&m);
}

static void cache_builds_once_per_depth(void **state)
{
    (void)state;
    sl_mesh_cache c;
    sl_mesh_cache_init(&c);
    char err[128];
    bool built;
    const sl_mesh *a = sl_mesh_cache_get(&c, SL_MESH_SMOOTH, 3, &built, err, sizeof err);
    assert_non_null(a);
    assert_true(built);
    const sl_mesh *b = sl_mesh_cache_get(&c, SL_MESH_SMOOTH, 3, &built, err, sizeof err);
    assert_ptr_equal(a, b);
    assert_false(built);
    assert_int_equal(c.builds[SL_MESH_SMOOTH][3], 1);
    const sl_mesh *f = sl_mesh_cache_get(&c, SL_MESH_FACETED, 3, &built, err, sizeof err);
    assert_non_null(f);
    assert_int_equal(c.builds[SL_MESH_SMOOTH][3], 1);
    assert_int_equal(c.builds[SL_MESH_FACETED][3], 1);
    assert_int_equal(c.bytes, sl_mesh_bytes(a) + sl_mesh_bytes(f));
    assert_null(sl_mesh_cache_get(&c, SL_MESH_SMOOTH, 11, &built, err, sizeof err));
    assert_non_null(strstr(err, "depth 11"));
    sl_mesh_cache_free(&c);
    assert_int_equal(c.bytes, 0);
}

static void cache_evicts_least_recent_over_limit(void **state)
{
    (void)state;
    sl_mesh_cache c;
    sl_mesh_cache_init(&c);
    char err[128];
    sl_mesh tmp;
    sl_mesh_icosphere(4, &tmp, NULL, 0);
    c.limit = sl_mesh_bytes(&tmp) + sl_mesh_bytes(&tmp) / 2; /* room for one depth-4 mesh */
    sl_mesh_free(&tmp);
    assert_non_null(sl_mesh_cache_get(&c, SL_MESH_SMOOTH, 2, NULL, err, sizeof err));
    assert_non_null(sl_mesh_cache_get(&c, SL_MESH_SMOOTH, 4, NULL, err, sizeof err));
    assert_true(c.bytes <= c.limit);
    assert_true(c.built[SL_MESH_SMOOTH][4]);
    assert_non_null(sl_mesh_cache_get(&c, SL_MESH_SMOOTH, 4, NULL, err, sizeof err));
    assert_int_equal(c.builds[SL_MESH_SMOOTH][4], 1);
    /* A mesh larger than the limit is still returned: it is the one asked for. */
    c.limit = 1;
    assert_non_null(sl_mesh_cache_get(&c, SL_MESH_SMOOTH, 3, NULL, err, sizeof err));
    assert_true(c.built[SL_MESH_SMOOTH][3]);
    assert_false(c.built[SL_MESH_SMOOTH][4]);
    sl_mesh_cache_free(&c);
}

static const struct CMUnitTest mesh_tests[] = {
    cmocka_unit_test(ico_vertices_on_unit_sphere),
    cmocka_unit_test(ico_faces_wound_outward),
    cmocka_unit_test(slide_table_third_face_is_miswound),
    cmocka_unit_test(ico_is_closed_and_consistent),
    cmocka_unit_test(counts_exact_to_depth_8),
    cmocka_unit_test(subdivision_watertight_outward_unit),
    cmocka_unit_test(matches_slide_recursion),
    cmocka_unit_test(no_duplicate_vertices),
    cmocka_unit_test(depth_out_of_range_is_refused),
    cmocka_unit_test(faceted_has_face_normals),
    cmocka_unit_test(faceted_degenerate_triangle_gets_finite_normal),
    cmocka_unit_test(faceted_threads_write_the_same_bits),
    cmocka_unit_test(faceted_big_arrays_match_per_triangle),
    cmocka_unit_test(uv_sphere_counts_and_winding),
    cmocka_unit_test(sphere_error_matches_measured_figures),
    cmocka_unit_test(cache_builds_once_per_depth),
    cmocka_unit_test(cache_evicts_least_recent_over_limit),
};

SL_TEST_MAIN(mesh_tests)
