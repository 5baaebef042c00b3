/* test_mesh_adaptive.c - the adaptive sphere mesh: crack-free and closed,
 * wound outward, on the unit sphere, refined where the error is and
 * nowhere else, fewer triangles than the uniform icosphere of equal error,
 * and bad parameters refused with a reason.
 *
 * Over 500 lines: the mesh's invariants, its error estimate against a dense
 * grid, and each bad parameter, each a test.
 */
#include "sl_test.h"

#include <math.h>
#include <stdlib.h>

#include "core/state/depth_auto.h"
#include "core/geom/mesh.h"
#include "core/state/adaptive_picks.h"
#include "core/geom/mesh_adaptive.h"
#include "core/scene/scene.h"
#include "core/math/vec.h"

/* The configurations every structural test runs on: both bench scenes at
 * several rotations and sizes, tolerances from coarse to fine. */
typedef struct config {
    const char *scene;
    float rx, ry;
    int size;
    double tol;
} config;

static const config configs[] = {
    {"lecture", 11.0f, 23.0f, 512, 4.0},  {"lecture", 0.0f, 0.0f, 256, 1.0},
    {"highlight", 11.0f, 23.0f, 512, 8.0}, {"highlight", 48.0f, 76.0f, 512, 2.0},
    {"highlight", -90.0f, 33.0f, 1024, 16.0}, {"lecture", 85.0f, 129.0f, 128, 0.5},
};
#define N_CONFIGS (sizeof configs / sizeof configs[0])

/* A frame at the camera's home with the model turned by (rx, ry). */
static sl_frame frame_of(const sl_scene *s, float rx, float ry)
{
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = s;
    f.rot_x = rx;
    f.rot_y = ry;
    return f;
}

static void params_for(const config *c, sl_adaptive_params *p)
{
    sl_scene s;
    char err[256] = "";
    assert_true(sl_scene_preset(c->scene, &s));
    sl_frame f = frame_of(&s, c->rx, c->ry);
    if (!sl_auto_adaptive_params(&f, c->size, c->size, c->tol, p, err, sizeof err))
        fail_msg("%s", err);
}

static void build(const config *c, sl_mesh *m, sl_adaptive_stats *st)
{
    sl_adaptive_params p;
    params_for(c, &p);
    char err[256] = "";
    if (!sl_mesh_adaptive(&p, m, st, err, sizeof err))
        fail_msg("%s %.0f,%.0f %d tol %g: %s", c->scene, c->rx, c->ry, c->size, c->tol, err);
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return (x > y) - (x < y);
}

typedef struct pos_key {
    uint64_t hi, lo;
    uint32_t v;
} pos_key;

static int cmp_pos(const void *a, const void *b)
{
    const pos_key *x = a, *y = b;
    if (x->hi != y->hi)
        return (x->hi > y->hi) - (x->hi < y->hi);
    return (x->lo > y->lo) - (x->lo < y->lo);
}

/* Every edge shared by exactly two triangles with the same two vertex
 * indices, once in each direction (so the triangles on its two sides are
 * wound alike: orientable), every vertex used, no two vertices at the same
 * place (which would be a crack the indices hide), and V - E + F = 2. */
static void assert_closed_orientable(const sl_mesh *m)
{
    const size_t nt = m->triangle_count;
    uint64_t *dir = malloc(nt * 3 * sizeof *dir);
    uint8_t *used = calloc(m->vertex_count, 1);
    assert_non_null(dir);
    assert_non_null(used);
    for (size_t t = 0; t < nt; t++) {
        for (int k = 0; k < 3; k++) {
            uint32_t a = m->indices[3 * t + k], b = m->indices[3 * t + (k + 1) % 3];
            assert_true(a < m->vertex_count);
            assert_true(a != b);
            used[a] = 1;
            dir[3 * t + k] = ((uint64_t)a << 32) | b;
        }
    }
    qsort(dir, nt * 3, sizeof *dir, cmp_u64);
    for (size_t i = 0; i < nt * 3; i++) {
        if (i > 0 && dir[i] == dir[i - 1])
            fail_msg("directed edge %u->%u appears twice", (unsigned)(dir[i] >> 32),
                     (unsigned)(dir[i] & 0xffffffffu));
        uint64_t rev = (dir[i] << 32) | (dir[i] >> 32);
        if (!bsearch(&rev, dir, nt * 3, sizeof *dir, cmp_u64))
            fail_msg("edge %u->%u has no twin: a T-junction or a hole",
                     (unsigned)(dir[i] >> 32), (unsigned)(dir[i] & 0xffffffffu));
    }
    for (uint32_t v = 0; v < m->vertex_count; v++)
        if (!used[v])
            fail_msg("vertex %u is used by no triangle", v);
    /* Positions as bits, sorted: no duplicate. */
    pos_key *key = malloc((size_t)m->vertex_count * sizeof *key);
    assert_non_null(key);
    for (uint32_t v = 0; v < m->vertex_count; v++) {
        uint32_t b[3];
        memcpy(b, &m->positions[3 * (size_t)v], sizeof b);
        key[v] = (pos_key){((uint64_t)b[0] << 32) | b[1], b[2], v};
    }
    qsort(key, m->vertex_count, sizeof *key, cmp_pos);
    for (uint32_t i = 1; i < m->vertex_count; i++)
        if (key[i].hi == key[i - 1].hi && key[i].lo == key[i - 1].lo)
            fail_msg("vertices %u and %u are at the same place", key[i - 1].v, key[i].v);
    int64_t V = m->vertex_count, E = (int64_t)nt * 3 / 2, F = (int64_t)nt;
    assert_int_equal(nt * 3 % 2, 0);
    assert_int_equal(V - E + F, 2);
    free(key);
    free(used);
    free(dir);
}

static void crack_free_closed_orientable(void **state)
{
    (void)state;
    for (size_t i = 0; i < N_CONFIGS; i++) {
        sl_mesh m;
        sl_adaptive_stats st;
        build(&configs[i], &m, &st);
        assert_int_equal(st.triangles, m.triangle_count);
        assert_int_equal(st.vertices, m.vertex_count);
        assert_true(st.green > 0); /* the closure's green pairs are exercised */
        assert_closed_orientable(&m);
        sl_mesh_free(&m);
    }
}

static void wound_outward_ccw(void **state)
{
    (void)state;
    for (size_t i = 0; i < N_CONFIGS; i++) {
        sl_mesh m;
        build(&configs[i], &m, NULL);
        for (uint32_t t = 0; t < m.triangle_count; t++) {
            double v[3][3], n[3], cen[3] = {0, 0, 0};
            for (int k = 0; k < 3; k++)
                for (int j = 0; j < 3; j++) {
                    v[k][j] = m.positions[3 * (size_t)m.indices[3 * t + k] + j];
                    cen[j] += v[k][j] / 3.0;
                }
            assert_true(sl_dface_normal(v[0], v[1], v[2], n));
            double out = n[0] * cen[0] + n[1] * cen[1] + n[2] * cen[2];
            if (!(out > 0.9))
                fail_msg("%s: triangle %u faces %g from outward", configs[i].scene, t, out);
        }
        sl_mesh_free(&m);
    }
}

static void vertices_on_unit_sphere_with_sphere_normals(void **state)
{
    (void)state;
    for (size_t i = 0; i < N_CONFIGS; i++) {
        sl_mesh m;
        build(&configs[i], &m, NULL);
        assert_ptr_equal(m.normals, m.positions);
        assert_int_equal(m.depth, -1);
        for (uint32_t v = 0; v < m.vertex_count; v++) {
            const float *p = &m.positions[3 * (size_t)v];
            double r = sqrt((double)p[0] * p[0] + (double)p[1] * p[1] + (double)p[2] * p[2]);
            if (!(fabs(r - 1.0) < 2.5e-7))
                fail_msg("vertex %u at radius %.9g", v, r);
        }
        sl_mesh_free(&m);
    }
}

/* Wherever it is refined to depth d, the mesh is the depth-d icosphere's:
 * every vertex is bit for bit one of the icosphere's at the deepest level. */
static void vertices_are_the_icospheres(void **state)
{
    (void)state;
    for (size_t i = 0; i < 3; i++) {
        sl_mesh m, ico;
        sl_adaptive_stats st;
        build(&configs[i], &m, &st);
        assert_true(sl_mesh_icosphere(st.deepest, &ico, NULL, 0));
        uint64_t *keys = malloc((size_t)ico.vertex_count * sizeof *keys);
        assert_non_null(keys);
        for (uint32_t v = 0; v < ico.vertex_count; v++) {
            uint32_t b[3];
            memcpy(b, &ico.positions[3 * (size_t)v], sizeof b);
            keys[v] = ((uint64_t)b[0] << 32 | b[1]) ^ ((uint64_t)b[2] * 0x9E3779B97F4A7C15ull);
        }
        qsort(keys, ico.vertex_count, sizeof *keys, cmp_u64);
        for (uint32_t v = 0; v < m.vertex_count; v++) {
            uint32_t b[3];
            memcpy(b, &m.positions[3 * (size_t)v], sizeof b);
            uint64_t k = ((uint64_t)b[0] << 32 | b[1]) ^ ((uint64_t)b[2] * 0x9E3779B97F4A7C15ull);
            if (!bsearch(&k, keys, ico.vertex_count, sizeof *keys, cmp_u64))
                fail_msg("vertex %u is not a depth-%d icosphere vertex", v, st.deepest);
        }
        free(keys);
        sl_mesh_free(&ico);
        sl_mesh_free(&m);
    }
}

static double edge_len(const float *a, const float *b)
{
    double x = (double)a[0] - b[0], y = (double)a[1] - b[1], z = (double)a[2] - b[2];
    return sqrt(x * x + y * y + z * z);
}

/* The shortest (largest: false) or the longest (true) of the depth-d
 * icosphere's triangles' longest edges. */
static double longest_edge_range(int depth, bool largest)
{
    sl_mesh m;
    assert_true(sl_mesh_icosphere(depth, &m, NULL, 0));
    double best = largest ? 0.0 : 1e9;
    for (uint32_t t = 0; t < m.triangle_count; t++) {
        double longest = 0.0;
        for (int k = 0; k < 3; k++)
            longest = fmax(longest, edge_len(&m.positions[3 * (size_t)m.indices[3 * t + k]],
                                             &m.positions[3 * (size_t)m.indices[3 * t + (k + 1) % 3]]));
        best = largest ? fmax(best, longest) : fmin(best, longest);
    }
    sl_mesh_free(&m);
    return best;
}

/* The outline of a convex mesh drawn whole is the hull of its projected
 * vertices: along a screen direction u it reaches max over vertices of
 * p.u, the sphere reaches 1.  The largest shortfall over 7200 directions,
 * in pixels: an independent measure of the outline error. */
static void unit3(const double in[3], double out[3]);

static double outline_error_px(const sl_mesh *m, const double v[3], double radius_px)
{
    double e1[3], e2[3];
    double a[3] = {fabs(v[0]) < 0.6 ? 1.0 : 0.0, fabs(v[0]) < 0.6 ? 0.0 : 1.0, 0.0};
    e1[0] = v[1] * a[2] - v[2] * a[1];
    e1[1] = v[2] * a[0] - v[0] * a[2];
    e1[2] = v[0] * a[1] - v[1] * a[0];
    unit3(e1, e1);
    e2[0] = v[1] * e1[2] - v[2] * e1[1];
    e2[1] = v[2] * e1[0] - v[0] * e1[2];
    e2[2] = v[0] * e1[1] - v[1] * e1[0];
    double worst = 0.0;
    for (int i = 0; i < 7200; i++) {
        double phi = 2.0 * 3.14159265358979323846 * i / 7200.0;
        double u[3] = {cos(phi) * e1[0] + sin(phi) * e2[0], cos(phi) * e1[1] + sin(phi) * e2[1],
                       cos(phi) * e1[2] + sin(phi) * e2[2]};
        double h = -1.0;
        for (uint32_t k = 0; k < m->vertex_count; k++) {
            const float *p = &m->positions[3 * (size_t)k];
            h = fmax(h, p[0] * u[0] + p[1] * u[1] + p[2] * u[2]);
        }
        worst = fmax(worst, (1.0 - h) * radius_px);
    }
    return worst;
}

/* The estimate the mesh was refined by holds for the result, the outline
 * is within its tolerance as the hull measures it, the hidden half stays
 * coarse: it refines where the error is. */
static void refined_where_the_error_is(void **state)
{
    (void)state;
    const config c = {"lecture", 11.0f, 23.0f, 512, 4.0};
    sl_adaptive_params p;
    params_for(&c, &p);
    sl_mesh m, d3;
    sl_adaptive_stats st;
    char err[256] = "";
    assert_true(sl_mesh_adaptive(&p, &m, &st, err, sizeof err));
    double sil, shade;
    assert_true(sl_mesh_adaptive_error(&m, &p, &sil, &shade, err, sizeof err));
    assert_true(sil <= p.silhouette_px);
    assert_true(shade <= p.tolerance);
    assert_true(fabs(sil - st.silhouette_px) < 1e-12);
    assert_true(fabs(shade - st.shading_levels) < 1e-12);
    double v[3];
    unit3(p.view, v);
    /* The hull's outline: within the tolerance (half a pixel here), where
     * the uniform depth 3 is not. */
    double hull = outline_error_px(&m, v, p.radius_px);
    assert_true(sl_mesh_icosphere(3, &d3, NULL, 0));
    double hull3 = outline_error_px(&d3, v, p.radius_px);
    print_message("outline: adaptive %.3f px (%u triangles), uniform d3 %.3f px\n", hull,
                  m.triangle_count, hull3);
    assert_true(hull <= p.silhouette_px * 1.001);
    assert_true(hull3 > p.silhouette_px);
    assert_true(hull <= sil * 1.001); /* the estimate bounds the hull's error */
    /* The hidden cap (view.p < -0.5) stays at depth <= 2, whose
     * triangles' longest edges are all at least this long. */
    double d2_shortest = longest_edge_range(2, false);
    uint32_t hidden = 0;
    for (uint32_t t = 0; t < m.triangle_count; t++) {
        double hi = -1e9, longest = 0.0;
        for (int k = 0; k < 3; k++) {
            const float *a = &m.positions[3 * (size_t)m.indices[3 * t + k]];
            const float *b = &m.positions[3 * (size_t)m.indices[3 * t + (k + 1) % 3]];
            hi = fmax(hi, a[0] * v[0] + a[1] * v[1] + a[2] * v[2]);
            longest = fmax(longest, edge_len(a, b));
        }
        if (hi < -0.5) {
            hidden++;
            if (longest < d2_shortest * (1.0 - 1e-9))
                fail_msg("hidden triangle %u refined: longest edge %g", t, longest);
        }
    }
    assert_true(hidden > 0);
    sl_mesh_free(&d3);
    sl_mesh_free(&m);
}

/* The claim of the module: for the error of a uniform depth, as the same
 * estimate measures it on the icosphere, the adaptive mesh meets it with
 * fewer triangles.  Measured here: lecture 512² d3 1280 -> 584, d4 5120 ->
 * 2066, d5 20480 -> 6470; highlight d4 5120 -> 1058. */
static void fewer_triangles_than_uniform_of_equal_error(void **state)
{
    (void)state;
    const char *scenes[2] = {"lecture", "highlight"};
    for (int sc = 0; sc < 2; sc++) {
        for (int d = 3; d <= 5; d++) {
            const config c = {scenes[sc], 11.0f, 23.0f, 512, 1.0};
            sl_adaptive_params p;
            params_for(&c, &p);
            sl_mesh ico, m;
            assert_true(sl_mesh_icosphere(d, &ico, NULL, 0));
            double usil, ushade;
            char err[256] = "";
            assert_true(sl_mesh_adaptive_error(&ico, &p, &usil, &ushade, err, sizeof err));
            p.silhouette_px = usil;
            p.tolerance = ushade;
            p.max_depth = d + 2;
            if (!sl_mesh_adaptive(&p, &m, NULL, err, sizeof err))
                fail_msg("%s d%d: %s", scenes[sc], d, err);
            double sil, shade;
            assert_true(sl_mesh_adaptive_error(&m, &p, &sil, &shade, err, sizeof err));
            print_message("%s 512² d%d: uniform %u triangles (%.3f px, %.3f levels), adaptive %u "
                          "(%.3f px, %.3f levels)\n",
                          scenes[sc], d, ico.triangle_count, usil, ushade, m.triangle_count, sil,
                          shade);
            assert_true(sil <= usil);
            assert_true(shade <= ushade);
            assert_true(m.triangle_count < ico.triangle_count);
            sl_mesh_free(&m);
            sl_mesh_free(&ico);
        }
    }
}

static void deterministic(void **state)
{
    (void)state;
    sl_mesh a, b;
    build(&configs[2], &a, NULL);
    build(&configs[2], &b, NULL);
    assert_int_equal(a.vertex_count, b.vertex_count);
    assert_int_equal(a.triangle_count, b.triangle_count);
    assert_memory_equal(a.positions, b.positions, (size_t)a.vertex_count * 3 * sizeof(float));
    assert_memory_equal(a.indices, b.indices, (size_t)a.triangle_count * 3 * sizeof(uint32_t));
    sl_mesh_free(&a);
    sl_mesh_free(&b);
}

/* Finer tolerances give more triangles, never fewer.  (Below 2 levels the
 * highlight scene needs more than depth 8 where the green channel clamps
 * at 255: across that kink Gouraud's error falls only by half a level.) */
static void tolerance_orders_the_count(void **state)
{
    (void)state;
    const double tols[] = {32.0, 8.0, 4.0, 2.0};
    uint32_t last = 0;
    for (int i = 0; i < 4; i++) {
        const config c = {"highlight", 11.0f, 23.0f, 512, tols[i]};
        sl_mesh m;
        build(&c, &m, NULL);
        assert_true(m.triangle_count >= last);
        last = m.triangle_count;
        sl_mesh_free(&m);
    }
}

static void expect_refused(const sl_adaptive_params *p, const char *what)
{
    sl_mesh m;
    sl_adaptive_stats st;
    char err[256] = "";
    memset(&m, 0x5a, sizeof m);
    assert_false(sl_mesh_adaptive(p, &m, &st, err, sizeof err));
    if (!strstr(err, what))
        fail_msg("expected '%s' in the reason, got '%s'", what, err);
    assert_null(m.positions);
    assert_null(m.indices);
    assert_int_equal(m.triangle_count, 0);
    assert_int_equal(st.triangles, 0);
}

static void degenerate_inputs_refused_with_reason(void **state)
{
    (void)state;
    sl_adaptive_params good, p;
    params_for(&configs[2], &good);

    p = good;
    p.view[0] = p.view[1] = p.view[2] = 0.0;
    expect_refused(&p, "view direction (0, 0, 0) has no direction");
    p = good;
    p.view[1] = NAN;
    expect_refused(&p, "view direction");
    p = good;
    p.view[2] = INFINITY;
    expect_refused(&p, "view direction");
    p = good;
    p.lights[0].dir[0] = p.lights[0].dir[1] = p.lights[0].dir[2] = 0.0;
    expect_refused(&p, "light 0 direction");
    p = good;
    p.lights[0].shininess = 129.0;
    expect_refused(&p, "shininess 129");
    p = good;
    p.lights[0].specular[1] = NAN;
    expect_refused(&p, "light 0 colour is not finite");
    p = good;
    p.n_lights = SL_ADAPTIVE_MAX_LIGHTS + 1;
    expect_refused(&p, "9 lights");

    p = good;
    p.tolerance = 0.0;
    expect_refused(&p, "tolerance 0 levels");
    p = good;
    p.tolerance = -1.0;
    expect_refused(&p, "tolerance -1 levels");
    p = good;
    p.tolerance = NAN;
    expect_refused(&p, "tolerance nan levels");
    p = good;
    p.tolerance = INFINITY;
    expect_refused(&p, "tolerance inf levels");
    p = good;
    p.tolerance = 1e30;
    expect_refused(&p, "above 255");
    p = good;
    p.silhouette_px = 0.0;
    expect_refused(&p, "silhouette tolerance 0 px");
    p = good;
    p.radius_px = NAN;
    expect_refused(&p, "radius nan px");
    p = good;
    p.margin_px = -1.0;
    expect_refused(&p, "margin -1 px");
    p = good;
    p.small_px2 = NAN;
    expect_refused(&p, "small-triangle area nan");
    p = good;
    p.small_px2 = -4.0;
    expect_refused(&p, "small-triangle area -4");
    p = good;
    p.max_depth = SL_MESH_MAX_DEPTH + 1;
    expect_refused(&p, "max depth 11");
    p = good;
    p.max_triangles = 19;
    expect_refused(&p, "budget of 19");

    /* Huge but finite: a radius no depth resolves is refused with the
     * figure it stopped at; a budget too small for the tolerance too. */
    p = good;
    p.radius_px = 1e12;
    p.max_depth = 6;
    expect_refused(&p, "the outline needs triangles finer than depth 6");
    p = good;
    p.tolerance = 0.01;
    p.max_depth = 5;
    expect_refused(&p, "the shading needs triangles finer than depth 5");
    p = good;
    p.max_triangles = 500;
    expect_refused(&p, "budget of 500");

    /* A huge view vector has a direction: the same mesh as a unit one. */
    sl_mesh a, b;
    char err[256] = "";
    p = good;
    for (int k = 0; k < 3; k++)
        p.view[k] *= 1e300;
    assert_true(sl_mesh_adaptive(&good, &a, NULL, err, sizeof err));
    assert_true(sl_mesh_adaptive(&p, &b, NULL, err, sizeof err));
    assert_int_equal(a.triangle_count, b.triangle_count);
    sl_mesh_free(&a);
    sl_mesh_free(&b);
    assert_false(sl_mesh_adaptive(NULL, &a, NULL, err, sizeof err));
    assert_non_null(strstr(err, "no parameters"));
}

/* No lights and no outline to speak of: the icosahedron itself. */
static void coarse_when_nothing_needs_refining(void **state)
{
    (void)state;
    sl_adaptive_params p;
    sl_adaptive_params_init(&p);
    p.radius_px = 1.0;
    p.silhouette_px = 1.0; /* d0's sagitta 0.2 px at a radius of 1 px */
    sl_mesh m;
    char err[256] = "";
    assert_true(sl_mesh_adaptive(&p, &m, NULL, err, sizeof err));
    assert_int_equal(m.triangle_count, 20);
    assert_int_equal(m.vertex_count, 12);
    assert_memory_equal(m.positions, sl_ico_vertices, sizeof sl_ico_vertices);
    assert_memory_equal(m.indices, sl_ico_faces, sizeof sl_ico_faces);
    sl_mesh_free(&m);
}

/* --- an independent, dense check of the estimate ------------------------ */

static void unit3(const double in[3], double out[3])
{
    double l = sqrt(in[0] * in[0] + in[1] * in[1] + in[2] * in[2]);
    for (int k = 0; k < 3; k++)
        out[k] = in[k] / l;
}

static double dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* GL's colour for directional lights and a distant viewer, written again
 * from spec 2.14.1 rather than taken from the module. */
static void lit_spec(const sl_adaptive_params *p, const double n[3], double out[3])
{
    double v[3];
    unit3(p->view, v);
    for (int c = 0; c < 3; c++)
        out[c] = p->base[c];
    for (int i = 0; i < p->n_lights; i++) {
        double l[3], h[3], lv[3];
        unit3(p->lights[i].dir, l);
        for (int k = 0; k < 3; k++)
            lv[k] = l[k] + v[k];
        unit3(lv, h);
        double nl = dot(n, l), nh = dot(n, h);
        if (nl <= 0.0)
            continue;
        double f = p->lights[i].shininess == 0.0 ? 1.0
                   : nh > 0.0                    ? pow(nh, p->lights[i].shininess)
                                                 : 0.0;
        for (int c = 0; c < 3; c++)
            out[c] += p->lights[i].diffuse[c] * nl + p->lights[i].specular[c] * f;
    }
    for (int c = 0; c < 3; c++)
        out[c] = out[c] < 0.0 ? 0.0 : out[c] > 255.0 ? 255.0 : out[c];
}

/* The largest Gouraud error over a 24-step barycentric grid of every
 * front-facing triangle: the pixel at a facet point against per-pixel
 * lighting of the sphere point under that pixel, away from the outline;
 * a triangle smaller on screen than small_px2 counts its error times
 * sqrt(area / small_px2), as the parameters say. */
static double dense_error(const sl_mesh *m, const sl_adaptive_params *p)
{
    enum { N = 24 };
    double v[3], worst = 0.0, rho_max = 1.0 - p->margin_px / p->radius_px;
    unit3(p->view, v);
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        double P[3][3], C[3][3], n[3];
        for (int k = 0; k < 3; k++) {
            for (int j = 0; j < 3; j++)
                P[k][j] = m->positions[3 * (size_t)m->indices[3 * t + k] + j];
            lit_spec(p, P[k], C[k]);
        }
        if (!sl_dface_normal(P[0], P[1], P[2], n) || dot(n, v) <= 0.0)
            continue;
        double weight = 1.0;
        if (p->small_px2 > 0.0) {
            double e1[3], e2[3], x[3];
            for (int k = 0; k < 3; k++) {
                e1[k] = P[1][k] - P[0][k];
                e2[k] = P[2][k] - P[0][k];
            }
            x[0] = e1[1] * e2[2] - e1[2] * e2[1];
            x[1] = e1[2] * e2[0] - e1[0] * e2[2];
            x[2] = e1[0] * e2[1] - e1[1] * e2[0];
            double area = 0.5 * fabs(dot(x, v)) * p->radius_px * p->radius_px;
            if (area < p->small_px2)
                weight = sqrt(area / p->small_px2);
        }
        for (int i = 0; i <= N; i++) {
            for (int j = 0; i + j <= N; j++) {
                double w[3] = {(double)i / N, (double)j / N, (double)(N - i - j) / N};
                double f[3], g[3], s[3], q[3], e[3];
                for (int k = 0; k < 3; k++) {
                    f[k] = w[0] * P[0][k] + w[1] * P[1][k] + w[2] * P[2][k];
                    g[k] = w[0] * C[0][k] + w[1] * C[1][k] + w[2] * C[2][k];
                }
                double fv = dot(f, v);
                for (int k = 0; k < 3; k++)
                    s[k] = f[k] - fv * v[k];
                double rho2 = dot(s, s);
                if (rho2 > rho_max * rho_max)
                    continue;
                for (int k = 0; k < 3; k++)
                    q[k] = s[k] + sqrt(1.0 - rho2) * v[k];
                lit_spec(p, q, e);
                for (int k = 0; k < 3; k++)
                    worst = fmax(worst, weight * fabs(g[k] - e[k]));
            }
        }
    }
    return worst;
}

/* The ten points and the highlight's pixel are a sparse estimate: on a
 * dense grid the result stays within a quarter of the tolerance above it
 * (measured: 12% at most).  The last case is a highlight narrower than a
 * coarse triangle's samples are apart: only the sample at the highlight's
 * own pixel finds it. */
static void dense_check_holds_the_tolerance(void **state)
{
    (void)state;
    for (size_t i = 0; i <= N_CONFIGS; i++) {
        sl_adaptive_params p;
        if (i < N_CONFIGS) {
            params_for(&configs[i], &p);
        } else {
            /* Seen along +z, the pixel at (0, -0.716) shows the sphere
             * point 0.195 rad from the nearest of the icosahedron's samples
             * (their pixels' sphere points, found by search), where
             * (n.h)^128 is 0.086: the samples see 22 levels of a 255-level
             * peak there.  The light is the view reflected about h. */
            sl_adaptive_params_init(&p);
            p.radius_px = 40.0;
            p.silhouette_px = 10.0; /* the outline is not what this is about */
            p.tolerance = 24.0;
            p.n_lights = 1;
            double h[3] = {0.0, -0.716, sqrt(1.0 - 0.716 * 0.716)};
            p.lights[0] = (sl_adaptive_light){{2 * h[2] * h[0], 2 * h[2] * h[1], 2 * h[2] * h[2] - 1.0},
                                              {0, 0, 0}, {255, 255, 255}, 128.0};
        }
        sl_mesh m;
        char err[256] = "";
        if (!sl_mesh_adaptive(&p, &m, NULL, err, sizeof err))
            fail_msg("%s", err);
        double dense = dense_error(&m, &p);
        print_message("case %zu: tolerance %g, dense max %.3f (%u triangles)\n", i, p.tolerance,
                      dense, m.triangle_count);
        assert_true(dense <= 1.25 * p.tolerance);
        sl_mesh_free(&m);
    }
}

/* For the bound's RMSE, small triangles may err more: fewer triangles at
 * the same tolerance, the same closed mesh. */
static void small_triangles_may_err_more(void **state)
{
    (void)state;
    const config c = {"highlight", 11.0f, 23.0f, 512, 4.0};
    sl_adaptive_params p;
    params_for(&c, &p);
    assert_true(p.small_px2 == SL_AUTO_ADAPTIVE_SMALL_PX2);
    sl_mesh weighted, plain;
    char err[256] = "";
    assert_true(sl_mesh_adaptive(&p, &weighted, NULL, err, sizeof err));
    p.small_px2 = 0.0;
    assert_true(sl_mesh_adaptive(&p, &plain, NULL, err, sizeof err));
    print_message("highlight 512² tolerance 4: %u triangles, %u holding every triangle to it\n",
                  weighted.triangle_count, plain.triangle_count);
    assert_true(weighted.triangle_count < plain.triangle_count);
    assert_closed_orientable(&weighted);
    sl_mesh_free(&weighted);
    sl_mesh_free(&plain);
}

/* A configuration (found by a random search: about 2% of random views,
 * lights and tolerances are like it) where a green pair exceeds the
 * tolerance its unsplit triangle met, so the last pass must split that
 * triangle again; without it the result would miss the tolerance. */
static void green_pairs_held_to_the_tolerance(void **state)
{
    (void)state;
    sl_adaptive_params p;
    sl_adaptive_params_init(&p);
    p.view[0] = -0.098707052692168895;
    p.view[1] = 0.10137581387598804;
    p.view[2] = 0.27265527461313421;
    p.radius_px = 414.0;
    p.tolerance = 2.8363496327476341;
    p.silhouette_px = 0.99927324075217983;
    p.max_depth = 7;
    p.n_lights = 1;
    p.lights[0] = (sl_adaptive_light){
        {0.47772721153578124, -0.1618484676172251, 0.38174989348358934},
        {81.119837929084824, 58.743288341790105, 250.58316379114203},
        {216.92620973192444, 194.39762068418676, 85.914371377282947},
        116.0};
    sl_mesh m;
    char err[256] = "";
    if (!sl_mesh_adaptive(&p, &m, NULL, err, sizeof err))
        fail_msg("%s", err);
    double sil, shade;
    assert_true(sl_mesh_adaptive_error(&m, &p, &sil, &shade, err, sizeof err));
    assert_true(sil <= p.silhouette_px);
    assert_true(shade <= p.tolerance);
    assert_true(dense_error(&m, &p) <= 1.25 * p.tolerance);
    assert_closed_orientable(&m);
    sl_mesh_free(&m);
}

/* The scene bridge: the view and the light in the model frame, as the
 * contract's glRotatef(rot_x, x) glRotatef(rot_y, y) and the camera put
 * them, for lights set in each frame. */
static void scene_params_in_the_model_frame(void **state)
{
    (void)state;
    sl_scene s;
    sl_adaptive_params p;
    char err[256] = "";
    assert_true(sl_scene_preset("lecture", &s));
    sl_frame f = frame_of(&s, 0.0f, 0.0f);
    assert_true(sl_auto_adaptive_params(&f, 600, 300, 1.0, &p, err, sizeof err));
    assert_true(fabs(p.view[2] - 1.0) < 1e-6 && fabs(p.view[0]) < 1e-6);
    assert_true(fabs(p.radius_px - 100.0) < 1e-9);
    assert_int_equal(p.n_lights, 1);
    /* Slide 67: GL's default position (0,0,1,0), diffuse 1, kd 0.8 0.6 0.4. */
    assert_true(fabs(p.lights[0].dir[2] - 1.0) < 1e-6);
    assert_true(fabs(p.lights[0].diffuse[0] - 255.0 * 0.8) < 1e-4);
    assert_true(fabs(p.lights[0].specular[0]) < 1e-12);
    /* rot_y 90: the model's -x faces the viewer; a world light stays with
     * the viewer here (the camera is at home), a model light turns along. */
    f = frame_of(&s, 0.0f, 90.0f);
    assert_true(sl_auto_adaptive_params(&f, 512, 512, 1.0, &p, err, sizeof err));
    assert_true(fabs(p.view[0] + 1.0) < 1e-6 && fabs(p.view[2]) < 1e-6);
    assert_true(fabs(p.lights[0].dir[0] + 1.0) < 1e-6);
    s.lights[0].frame = SL_LIGHT_FRAME_MODEL;
    assert_true(sl_auto_adaptive_params(&f, 512, 512, 1.0, &p, err, sizeof err));
    assert_true(fabs(p.lights[0].dir[2] - 1.0) < 1e-6);
    /* rot_x 90: eye +z is the model's +y (Rx(90) takes +y to +z). */
    s.lights[0].frame = SL_LIGHT_FRAME_WORLD;
    f = frame_of(&s, 90.0f, 0.0f);
    assert_true(sl_auto_adaptive_params(&f, 512, 512, 1.0, &p, err, sizeof err));
    assert_true(fabs(p.view[1] - 1.0) < 1e-6);
    /* A positional light counts from the sphere's centre: at (0,0,6) in
     * eye coordinates, the eye itself, it is straight in front. */
    s.lights[0].frame = SL_LIGHT_FRAME_EYE;
    s.lights[0].position[3] = 1.0f;
    s.lights[0].position[2] = 0.0f;
    f = frame_of(&s, 0.0f, 0.0f);
    assert_true(sl_auto_adaptive_params(&f, 512, 512, 1.0, &p, err, sizeof err));
    assert_true(fabs(p.lights[0].dir[2] / 6.0 - 1.0) < 1e-6);
    s.scale[1] = 2.0f;
    assert_false(sl_auto_adaptive_params(&f, 512, 512, 1.0, &p, err, sizeof err));
    assert_non_null(strstr(err, "unit sphere"));
    assert_false(sl_auto_adaptive_params(NULL, 512, 512, 1.0, &p, err, sizeof err));
}

/* The renderer's keeps: a mesh is rebuilt only when its parameters
 * change (sl_adaptive_params_equal), and a view's tolerance is found again
 * only for the very view it was picked for (adaptive_picks.h), the least
 * recently kept going first when all are taken. */
static void params_and_picks_are_kept_by_value(void **state)
{
    (void)state;
    sl_adaptive_params a, b;
    sl_adaptive_params_init(&a);
    a.n_lights = 1;
    a.lights[0].dir[2] = 1.0;
    a.lights[0].diffuse[0] = 200.0;
    b = a;
    assert_true(sl_adaptive_params_equal(&a, &b));
    b.lights[1].shininess = 50.0; /* past n_lights: not part of the mesh */
    assert_true(sl_adaptive_params_equal(&a, &b));
    b = a;
    b.radius_px += 1.0;
    assert_false(sl_adaptive_params_equal(&a, &b));
    b = a;
    b.lights[0].diffuse[0] = 201.0;
    assert_false(sl_adaptive_params_equal(&a, &b));

    sl_scene s;
    sl_scene_gl_defaults(&s);
    sl_frame f = {.scene = &s};
    sl_adaptive_picks p = {0};
    double tol = 0.0, rmse = 0.0;
    assert_false(sl_adaptive_picks_find(&p, &f, 512, 512, &tol, &rmse));
    for (int i = 0; i < SL_ADAPTIVE_PICKS + 1; i++) {
        f.rot_y = (float)i;
        sl_adaptive_picks_keep(&p, &f, 512, 512, 1.0 + i, 0.5);
    }
    /* The first (rot_y 0) went to make room for the last. */
    f.rot_y = 0.0f;
    assert_false(sl_adaptive_picks_find(&p, &f, 512, 512, NULL, NULL));
    f.rot_y = (float)SL_ADAPTIVE_PICKS;
    assert_true(sl_adaptive_picks_find(&p, &f, 512, 512, &tol, &rmse));
    assert_true(tol == 1.0 + SL_ADAPTIVE_PICKS && rmse == 0.5);
    f.rot_y = 3.0f;
    assert_true(sl_adaptive_picks_find(&p, &f, 512, 512, &tol, NULL));
    assert_true(tol == 4.0);
    /* Another size, another light colour: another view. */
    assert_false(sl_adaptive_picks_find(&p, &f, 512, 511, NULL, NULL));
    s.lights[0].diffuse[1] = 0.5f;
    assert_false(sl_adaptive_picks_find(&p, &f, 512, 512, NULL, NULL));
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(crack_free_closed_orientable),
    cmocka_unit_test(wound_outward_ccw),
    cmocka_unit_test(vertices_on_unit_sphere_with_sphere_normals),
    cmocka_unit_test(vertices_are_the_icospheres),
    cmocka_unit_test(refined_where_the_error_is),
    cmocka_unit_test(fewer_triangles_than_uniform_of_equal_error),
    cmocka_unit_test(dense_check_holds_the_tolerance),
    cmocka_unit_test(green_pairs_held_to_the_tolerance),
    cmocka_unit_test(small_triangles_may_err_more),
    cmocka_unit_test(deterministic),
    cmocka_unit_test(tolerance_orders_the_count),
    cmocka_unit_test(degenerate_inputs_refused_with_reason),
    cmocka_unit_test(coarse_when_nothing_needs_refining),
    cmocka_unit_test(scene_params_in_the_model_frame),
    cmocka_unit_test(params_and_picks_are_kept_by_value),
};

SL_TEST_MAIN(tests)
