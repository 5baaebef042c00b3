/* test_mesh_slide61.c - slide 61's other two methods of subdivision,
 * computing the centre and bisecting the angles (mesh_variants.h): their
 * counts, their vertices on the sphere, their winding, no degenerate
 * triangle at the deepest depth, the bisectors' arithmetic against a
 * triangle worked by hand, and the depth cap the flags, the file and the
 * keys share. */
#include "sl_test.h"

#include <math.h>
#include <stdlib.h>

#include "core/formats/state_file.h"
#include "core/geom/mesh.h"
#include "core/geom/mesh_variants.h"
#include "core/lab/lab.h"
#include "core/state/frame.h"

static const sl_subdivision methods[2] = {SL_SUBDIV_CENTRE, SL_SUBDIV_ANGLES};

static sl_mesh build(sl_solid s, sl_subdivision sub, int depth)
{
    sl_mesh m;
    char err[256];
    if (!sl_mesh_variant(s, sub, depth, &m, err, sizeof err))
        fail_msg("%s %s d%d: %s", sl_solid_name(s), sl_subdivision_name(sub), depth, err);
    return m;
}

static uint64_t faces_of(sl_solid s)
{
    return s == SL_SOLID_ICOSAHEDRON ? 20 : s == SL_SOLID_OCTAHEDRON ? 8 : 4;
}

/* The counts worked out here, apart from mesh_variants.c's: F n^d
 * triangles; closed, V = F n^d / 2 + 2 (Euler: E = 3T / 2, V = E - T + 2);
 * angles from depth 3, each level adds 3 feet and an incentre for every
 * triangle it splits, none shared. */
static uint64_t want_triangles(sl_solid s, sl_subdivision sub, int d)
{
    uint64_t t = faces_of(s);
    for (int i = 0; i < d; i++)
        t *= sub == SL_SUBDIV_CENTRE ? 3 : 6;
    return t;
}

static uint64_t want_vertices(sl_solid s, sl_subdivision sub, int d)
{
    if (sub == SL_SUBDIV_CENTRE || d <= 2)
        return want_triangles(s, sub, d) / 2 + 2;
    return want_vertices(s, sub, d - 1) + 4 * want_triangles(s, sub, d - 1);
}

/* Twice the area of triangle t, in double from its float corners, and
 * the sign of its winding seen from outside: the normal against the
 * centroid's direction. */
static double twice_area(const sl_mesh *m, uint32_t t, double *outward)
{
    const uint32_t *c = &m->indices[3 * t];
    double p[3][3];
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 3; i++)
            p[k][i] = m->positions[3 * c[k] + i];
    double u[3], v[3], n[3], cen[3];
    for (int i = 0; i < 3; i++) {
        u[i] = p[1][i] - p[0][i];
        v[i] = p[2][i] - p[0][i];
        cen[i] = p[0][i] + p[1][i] + p[2][i];
    }
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    *outward = n[0] * cen[0] + n[1] * cen[1] + n[2] * cen[2];
    return sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

/* Every solid, both methods, every depth the picture allows: the counts
 * above, and the ones the HUD and --stats print (sl_subdiv_*). */
static void counts_follow_the_formulas(void **state)
{
    (void)state;
    /* Worked by hand: the icosahedron's 20 faces split into 3 or 6. */
    assert_int_equal(sl_subdiv_triangles(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_CENTRE, 1), 60);
    assert_int_equal(sl_subdiv_vertices(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_CENTRE, 1), 32);
    assert_int_equal(sl_subdiv_triangles(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_ANGLES, 1), 120);
    assert_int_equal(sl_subdiv_vertices(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_ANGLES, 1), 62);
    /* Depth 3: 362 at depth 2, plus 4 for each of its 720 triangles. */
    assert_int_equal(sl_subdiv_vertices(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_ANGLES, 3), 3242);
    for (int s = 0; s < SL_SOLID_COUNT; s++)
        for (int k = 0; k < 2; k++) {
            const sl_subdivision sub = methods[k];
            const int cap = sl_subdivision_max_depth(sub, SL_MESH_MAX_DEPTH);
            for (int d = 0; d <= cap; d++) {
                sl_mesh m = build((sl_solid)s, sub, d);
                const uint64_t t = want_triangles((sl_solid)s, sub, d);
                const uint64_t v = want_vertices((sl_solid)s, sub, d);
                if (m.triangle_count != t || m.vertex_count != v ||
                    sl_subdiv_triangles((sl_solid)s, sub, d) != t ||
                    sl_subdiv_vertices((sl_solid)s, sub, d) != v)
                    fail_msg("%s %s d%d: %u triangles, %u vertices (counted %llu, %llu), "
                             "expected %llu, %llu",
                             sl_solid_name((sl_solid)s), sl_subdivision_name(sub), d,
                             m.triangle_count, m.vertex_count,
                             (unsigned long long)sl_subdiv_triangles((sl_solid)s, sub, d),
                             (unsigned long long)sl_subdiv_vertices((sl_solid)s, sub, d),
                             (unsigned long long)t, (unsigned long long)v);
                assert_int_equal(m.depth, d);
                sl_mesh_free(&m);
            }
        }
}

/* Every vertex pushed onto the unit sphere: |v| within 4 float ulps of
 * 1 (measured up to 9.7e-8, sl_vec3_normalize's float rounding), the
 * normal the position itself. */
static void every_vertex_on_the_unit_sphere(void **state)
{
    (void)state;
    for (int k = 0; k < 2; k++)
        for (int d = 1; d <= 5; d++) {
            sl_mesh m = build(SL_SOLID_ICOSAHEDRON, methods[k], d);
            assert_ptr_equal(m.normals, m.positions);
            for (uint32_t i = 0; i < m.vertex_count; i++) {
                const float *p = &m.positions[3 * i];
                double r = sqrt((double)p[0] * p[0] + (double)p[1] * p[1] + (double)p[2] * p[2]);
                if (!(fabs(r - 1.0) <= 4.8e-7))
                    fail_msg("%s d%d: vertex %u at radius %.9f",
                             sl_subdivision_name(methods[k]), d, i, r);
            }
            sl_mesh_free(&m);
        }
}

static int cmp_u64(const void *x, const void *y)
{
    uint64_t a = *(const uint64_t *)x, b = *(const uint64_t *)y;
    return a < b ? -1 : a > b;
}

/* Each edge (a, b) at most once in each direction, and how many have no
 * reverse: none where the mesh is closed. */
static size_t open_edges(const sl_mesh *m, const char *what)
{
    size_t ne = (size_t)m->triangle_count * 3, open = 0;
    uint64_t *e = malloc(ne * sizeof *e);
    assert_non_null(e);
    for (uint32_t t = 0; t < m->triangle_count; t++)
        for (int k = 0; k < 3; k++)
            e[3 * (size_t)t + k] = (uint64_t)m->indices[3 * t + k] << 32 |
                                   m->indices[3 * t + (k + 1) % 3];
    qsort(e, ne, sizeof *e, cmp_u64);
    for (size_t i = 0; i < ne; i++) {
        if (i + 1 < ne && e[i + 1] == e[i])
            fail_msg("%s: edge %u-%u used twice the same way", what, (unsigned)(e[i] >> 32),
                     (unsigned)(e[i] & 0xffffffffu));
        uint64_t rev = (e[i] & 0xffffffffu) << 32 | e[i] >> 32;
        size_t lo = 0, hi = ne;
        while (lo < hi) {
            size_t mid = (lo + hi) / 2;
            if (e[mid] < rev)
                lo = mid + 1;
            else
                hi = mid;
        }
        open += !(lo < ne && e[lo] == rev);
    }
    free(e);
    return open;
}

/* Centre is closed at every depth (its sides never split); angles to
 * depth 2 (SL_ANGLES_SHARED_DEPTH), and at depth 3 no foot is shared: each
 * of depth 2's 1080 sides leaves 4 half-edges with no reverse, two from
 * each of its triangles (720 of them with two distinct feet, the 360 in
 * the icosahedron's mirror planes with two vertices at one point). */
static void closed_where_the_sides_agree(void **state)
{
    (void)state;
    for (int d = 0; d <= 3; d++) {
        sl_mesh c = build(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_CENTRE, d);
        assert_int_equal(open_edges(&c, "centre"), 0);
        sl_mesh_free(&c);
        sl_mesh a = build(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_ANGLES, d);
        size_t open = open_edges(&a, "angles");
        if (open != (d < 3 ? 0u : 4u * 1080u))
            fail_msg("angles d%d: %zu half-edges with no reverse", d, open);
        sl_mesh_free(&a);
    }
}

/* Every triangle wound CCW from outside (its normal towards its
 * centroid's side) and of positive area, at the deepest depth each
 * method allows (centre 10, angles 7) and every depth before it.  The
 * smallest outwardness and area measured: centre's slivers along the
 * icosahedron's edges, which stay chords, stand almost edge-on. */
static void wound_outward_none_degenerate(void **state)
{
    (void)state;
    for (int k = 0; k < 2; k++) {
        const int cap = sl_subdivision_max_depth(methods[k], SL_MESH_MAX_DEPTH);
        for (int d = 0; d <= cap; d++) {
            sl_mesh m = build(SL_SOLID_ICOSAHEDRON, methods[k], d);
            double least_area = INFINITY, least_out = INFINITY;
            for (uint32_t t = 0; t < m.triangle_count; t++) {
                double out, area = twice_area(&m, t, &out) / 2.0;
                if (!(area > 0.0) || !(out > 0.0))
                    fail_msg("%s d%d: triangle %u has area %g, outwardness %g",
                             sl_subdivision_name(methods[k]), d, t, area, out);
                least_area = area < least_area ? area : least_area;
                least_out = out < least_out ? out : least_out;
            }
            if (getenv("SL_TEST_VERBOSE"))
                print_message("%s d%d: least area %.3g, least outwardness %.3g\n",
                              sl_subdivision_name(methods[k]), d, least_area, least_out);
            sl_mesh_free(&m);
        }
    }
}

static void assert_near3(const float got[3], const double want[3], double tol, const char *what)
{
    for (int i = 0; i < 3; i++)
        if (!(fabs(got[i] - want[i]) <= tol))
            fail_msg("%s[%d] = %.9f, expected %.9f", what, i, got[i], want[i]);
}

/* Worked by hand: v1 = (1,0,0), v2 = (0,1,0), v3 = (0.6,0,0.8).  The
 * sides are a = |v2 v3| = sqrt 2, b = |v3 v1| = sqrt 0.8, c = |v1 v2| =
 * sqrt 2.  On v1 v2 the foot is (a v1 + b v2) / (a + b), pushed: the
 * direction (sqrt 2, sqrt 0.8, 0) / sqrt 2.8 = (sqrt(5/7), sqrt(2/7), 0).
 * On v2 v3: (b v2 + c v3), the direction (0.6 sqrt 2, sqrt 0.8, 0.8 sqrt 2)
 * / sqrt 2.8.  On v3 v1, a = c: the midpoint, (0.8, 0, 0.4) / sqrt 0.8 =
 * (2, 0, 1) / sqrt 5.  The incentre a v1 + b v2 + c v3 = (1.6 sqrt 2,
 * sqrt 0.8, 0.8 sqrt 2), length sqrt 7.2: (1.6, 2/3 sqrt 0.9 ..) worked
 * out as (1.6 / sqrt 3.6, 1/3, 0.8 / sqrt 3.6).  Swapping a and b in the
 * first foot would give (sqrt(2/7), sqrt(5/7), 0): the test bites. */
static void bisectors_against_a_worked_triangle(void **state)
{
    (void)state;
    const float v1[3] = {1, 0, 0}, v2[3] = {0, 1, 0}, v3[3] = {0.6f, 0, 0.8f};
    const double d3[3] = {0.6, 0.0, 0.8};
    float feet[3][3], in[3];
    assert_true(sl_angles_points(v1, v2, v3, feet, in));
    const double f12[3] = {sqrt(5.0 / 7.0), sqrt(2.0 / 7.0), 0.0};
    const double f23[3] = {0.6 * sqrt(5.0 / 7.0), sqrt(2.0 / 7.0), 0.8 * sqrt(5.0 / 7.0)};
    const double f31[3] = {2.0 / sqrt(5.0), 0.0, 1.0 / sqrt(5.0)};
    const double inc[3] = {1.6 / sqrt(3.6), 1.0 / 3.0, 0.8 / sqrt(3.6)};
    assert_near3(feet[0], f12, 3e-7, "foot on v1 v2");
    assert_near3(feet[1], f23, 3e-7, "foot on v2 v3");
    assert_near3(feet[2], f31, 3e-7, "foot on v3 v1");
    assert_near3(in, inc, 3e-7, "incentre");
    /* The foot is on the bisector: before the push, the angle at v3
     * between v3->v1 and v3->foot equals the one between v3->foot and
     * v3->v2 (in double, from the unpushed foot, which is the pushed one
     * scaled back onto the chord v1 v2: x + y = 1 there). */
    double s = f12[0] + f12[1], f[3] = {f12[0] / s, f12[1] / s, 0.0};
    double u[3], w[3], g[3];
    for (int i = 0; i < 3; i++) {
        u[i] = v1[i] - d3[i];
        w[i] = v2[i] - d3[i];
        g[i] = f[i] - d3[i];
    }
    double lu = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    double lw = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    double lg = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    double cos1 = (u[0] * g[0] + u[1] * g[1] + u[2] * g[2]) / (lu * lg);
    double cos2 = (w[0] * g[0] + w[1] * g[1] + w[2] * g[2]) / (lw * lg);
    assert_true(fabs(cos1 - cos2) < 1e-12);
}

static bool finite3(const float *p)
{
    return isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]);
}

/* A very thin triangle: two corners 1e-6 rad apart (the float spacing
 * near 1 is 6e-8) and one a quarter turn away.  No NaN, every point on
 * the sphere, the six children still CCW.  A zero side has no bisector:
 * false and zeros, never a NaN. */
static void thin_and_degenerate_triangles(void **state)
{
    (void)state;
    const float e = 1e-6f;
    const float v1[3] = {1, 0, 0}, v2[3] = {cosf(e), sinf(e), 0}, v3[3] = {0, 0, 1};
    float feet[3][3], in[3];
    assert_true(sl_angles_points(v1, v2, v3, feet, in));
    const float *pts[4] = {feet[0], feet[1], feet[2], in};
    for (int i = 0; i < 4; i++) {
        assert_true(finite3(pts[i]));
        double r = sqrt((double)pts[i][0] * pts[i][0] + (double)pts[i][1] * pts[i][1] +
                        (double)pts[i][2] * pts[i][2]);
        assert_true(fabs(r - 1.0) < 4.8e-7);
    }
    float pos[7][3];
    memcpy(pos[0], v1, sizeof v1);
    memcpy(pos[1], v2, sizeof v2);
    memcpy(pos[2], v3, sizeof v3);
    memcpy(pos[3], feet[0], sizeof feet[0]);
    memcpy(pos[4], feet[1], sizeof feet[1]);
    memcpy(pos[5], feet[2], sizeof feet[2]);
    memcpy(pos[6], in, sizeof in);
    const uint32_t kids[6][3] = {{0, 3, 6}, {3, 1, 6}, {1, 4, 6}, {4, 2, 6}, {2, 5, 6}, {5, 0, 6}};
    sl_mesh m = {.positions = &pos[0][0], .indices = (uint32_t *)kids, .vertex_count = 7,
                 .triangle_count = 6};
    for (uint32_t t = 0; t < 6; t++) {
        double out, area = twice_area(&m, t, &out);
        if (!(out > 0.0) || !(area > 0.0))
            fail_msg("thin triangle's child %u: area %g, outwardness %g", t, area, out);
    }
    /* Degenerate: v1 twice. */
    assert_false(sl_angles_points(v1, v1, v3, feet, in));
    for (int i = 0; i < 3; i++) {
        assert_true(feet[0][i] == 0.0f && feet[1][i] == 0.0f && feet[2][i] == 0.0f);
        assert_true(in[i] == 0.0f);
    }
    /* A corner at the origin pushes nothing onto the sphere. */
    const float zero[3] = {0, 0, 0}, minus[3] = {-1, 0, 0};
    bool ok = sl_angles_points(v1, zero, minus, feet, in);
    assert_true(finite3(feet[0]) && finite3(feet[1]) && finite3(feet[2]) && finite3(in));
    assert_false(ok);
}

/* The cap: 6^d <= 4^push_depth, so 7 for the picture's 10 and 6 for the
 * window's 8; the other methods keep push's.  Too deep is refused with
 * the depth, the method and the range, by the builder, the flags' check,
 * a state file's [view] and the + key. */
static void the_angles_depth_cap(void **state)
{
    (void)state;
    assert_int_equal(sl_subdivision_max_depth(SL_SUBDIV_ANGLES, 10), 7);
    assert_int_equal(sl_subdivision_max_depth(SL_SUBDIV_ANGLES, 8), 6);
    assert_int_equal(sl_subdivision_max_depth(SL_SUBDIV_ANGLES, 0), 0);
    assert_int_equal(sl_subdivision_max_depth(SL_SUBDIV_CENTRE, 10), 10);
    assert_int_equal(sl_subdivision_max_depth(SL_SUBDIV_PUSH, 8), 8);
    char err[256];
    assert_true(sl_subdivision_depth_ok(SL_SUBDIV_ANGLES, 7, 10, err, sizeof err));
    assert_false(sl_subdivision_depth_ok(SL_SUBDIV_ANGLES, 8, 10, err, sizeof err));
    assert_non_null(strstr(err, "depth 8 is too deep for subdivision angles: expected 0 to 7"));
    assert_null(strchr(err, '\n'));
    sl_mesh m;
    assert_false(sl_mesh_variant(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_ANGLES, 8, &m, err, sizeof err));
    assert_non_null(strstr(err, "expected 0 to 7"));

    static const char text[] = "[view]\nsubdivision = angles\ndepth = 8\n";
    sl_scene scene;
    sl_view view;
    assert_false(
        sl_scene_load_text_view("state.ini", text, strlen(text), &scene, &view, err, sizeof err));
    assert_non_null(strstr(err, "state.ini: [view] depth and subdivision: depth 8 is too deep "
                                "for subdivision angles: expected 0 to 7"));
    static const char fine[] = "[view]\nsubdivision = angles\ndepth = 7\n";
    assert_true(
        sl_scene_load_text_view("state.ini", fine, strlen(fine), &scene, &view, err, sizeof err));

    sl_lab lab;
    sl_lab_init(&lab);
    lab.s.mode = SL_MODE_SUBDIVIDE;
    lab.s.subdivision = SL_SUBDIV_ANGLES;
    lab.s.depth = 6;
    sl_action a = sl_lab_key(&lab, '+');
    assert_int_equal(lab.s.depth, 6);
    assert_non_null(a.message);
    assert_non_null(strstr(a.message, "depth 7 is too deep for subdivision angles: expected 0 "
                                      "to 6"));
    lab.s.subdivision = SL_SUBDIV_PUSH;
    sl_lab_key(&lab, '+');
    assert_int_equal(lab.s.depth, 7);
}

/* M walks the three ways of bisecting the sides, then slide 61's other
 * two, each named in the slide's words with the picture's triangle count;
 * into angles past its cap it takes the cap and says so. */
static void m_names_the_methods_and_counts(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    lab.s.mode = SL_MODE_SUBDIVIDE;
    lab.s.depth = 3;
    lab.s.subdivision = SL_SUBDIV_ADAPTIVE;
    sl_action a = sl_lab_key(&lab, 'M');
    assert_int_equal(lab.s.subdivision, SL_SUBDIV_CENTRE);
    assert_string_equal(a.message, "computing center (slide 61): 3 triangles from each, at its "
                                   "centroid, pushed: 540 triangles at depth 3");
    assert_int_equal(sl_frame_count(&(sl_frame){.solid = SL_SOLID_ICOSAHEDRON,
                                                .subdivision = SL_SUBDIV_CENTRE,
                                                .depth = 3,
                                                .scene = &lab.s.scene})
                         .triangles,
                     540);
    a = sl_lab_key(&lab, 'M');
    assert_int_equal(lab.s.subdivision, SL_SUBDIV_ANGLES);
    assert_string_equal(a.message, "bisecting angles (slide 61): 6 triangles from each, by its "
                                   "angle bisectors, pushed: 4320 triangles at depth 3");
    a = sl_lab_key(&lab, 'M');
    assert_int_equal(lab.s.subdivision, SL_SUBDIV_PUSH);

    lab.s.subdivision = SL_SUBDIV_CENTRE;
    lab.s.depth = 8;
    a = sl_lab_key(&lab, 'M');
    assert_int_equal(lab.s.depth, 6);
    assert_non_null(strstr(a.message, "933120 triangles at depth 6 (depth 8 is past its cap)"));
    /* Where the mode draws the 20 faces, the message says depth 0 has none. */
    lab.s.mode = SL_MODE_FLAT;
    lab.s.subdivision = SL_SUBDIV_ADAPTIVE;
    a = sl_lab_key(&lab, 'M');
    assert_non_null(strstr(a.message, "computing center (slide 61): depth 0 has none"));
}

static const struct CMUnitTest mesh_slide61_tests[] = {
    cmocka_unit_test(counts_follow_the_formulas),
    cmocka_unit_test(every_vertex_on_the_unit_sphere),
    cmocka_unit_test(closed_where_the_sides_agree),
    cmocka_unit_test(wound_outward_none_degenerate),
    cmocka_unit_test(bisectors_against_a_worked_triangle),
    cmocka_unit_test(thin_and_degenerate_triangles),
    cmocka_unit_test(the_angles_depth_cap),
    cmocka_unit_test(m_names_the_methods_and_counts),
};

SL_TEST_MAIN(mesh_slide61_tests)
