/* test_mesh_variants.c - the other solids, bisection alone and averaged
 * normals (mesh_variants.h), their mesh-cache kinds, the frame's counts,
 * the faceted mode, the V M S keys and the [view] keys that save them.
 *
 * Over 500 lines: one feature through the modules it touches, each case a
 * test of its own.
 */
#include "sl_test.h"

#include <math.h>
#include <stdlib.h>

#include "core/state/frame.h"
#include "core/lab/lab.h"
#include "core/geom/mesh.h"
#include "core/geom/mesh_cache.h"
#include "core/geom/mesh_variants.h"
#include "core/scene/scene.h"
#include "core/formats/state_file.h"
#include "core/math/vec.h"
#include "core/formats/scene_file.h"

static const char *const solid_label[SL_SOLID_COUNT] = {"icosahedron", "octahedron",
                                                        "tetrahedron"};

static sl_mesh build(sl_solid s, sl_subdivision sub, int depth)
{
    sl_mesh m;
    char err[256];
    if (!sl_mesh_variant(s, sub, depth, &m, err, sizeof err))
        fail_msg("%s d%d: %s", solid_label[s], depth, err);
    return m;
}

/* The face normal (double) against the direction of the centroid: 1 for a
 * face of a regular solid wound outward, -1 wound inward. */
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
    double len = sqrt(cen[0] * cen[0] + cen[1] * cen[1] + cen[2] * cen[2]);
    return (n[0] * cen[0] + n[1] * cen[1] + n[2] * cen[2]) / len;
}

static double dist_between(const float *a, const float *b)
{
    double d = 0.0;
    for (int i = 0; i < 3; i++)
        d += ((double)a[i] - b[i]) * ((double)a[i] - b[i]);
    return sqrt(d);
}

/* Every face of each base solid's table is wound outward (CCW from
 * outside), as the icosahedron's is in test_mesh.c, and every vertex is on
 * the unit sphere.  A regular solid's face normal is its centroid's
 * direction: the outwardness is 1. */
static void solid_tables_wound_outward(void **state)
{
    (void)state;
    for (int s = 0; s < SL_SOLID_COUNT; s++) {
        const float(*v)[3];
        const uint32_t(*f)[3];
        uint32_t nv, nf;
        assert_true(sl_solid_table((sl_solid)s, &v, &f, &nv, &nf));
        assert_int_equal(nf, sl_solid_triangles((sl_solid)s, 0));
        assert_int_equal(nv, sl_solid_vertices((sl_solid)s, 0));
        for (uint32_t i = 0; i < nv; i++) {
            double r = sqrt((double)v[i][0] * v[i][0] + (double)v[i][1] * v[i][1] +
                            (double)v[i][2] * v[i][2]);
            if (fabs(r - 1.0) > 1e-7)
                fail_msg("%s vertex %u is at radius %.9f", solid_label[s], i, r);
        }
        for (uint32_t i = 0; i < nf; i++) {
            double o = outwardness(v[f[i][0]], v[f[i][1]], v[f[i][2]]);
            if (fabs(o - 1.0) > 1e-6)
                fail_msg("%s face %u {%u,%u,%u}: outwardness %.7f, expected 1 (wound outward)",
                         solid_label[s], i, f[i][0], f[i][1], f[i][2], o);
        }
    }
    /* The check bites: a face turned round is inward. */
    const float(*v)[3];
    const uint32_t(*f)[3];
    uint32_t nv, nf;
    assert_true(sl_solid_table(SL_SOLID_OCTAHEDRON, &v, &f, &nv, &nf));
    assert_true(outwardness(v[f[3][0]], v[f[3][2]], v[f[3][1]]) < -0.99);
}

/* Each edge of the mesh is used once in each direction: closed and
 * consistently wound. */
static void check_closed(const sl_mesh *m, const char *what)
{
    size_t ne = (size_t)m->triangle_count * 3;
    uint64_t *e = malloc(ne * sizeof *e);
    assert_non_null(e);
    for (uint32_t t = 0; t < m->triangle_count; t++)
        for (int k = 0; k < 3; k++) {
            uint64_t a = m->indices[3 * t + k], b = m->indices[3 * t + (k + 1) % 3];
            e[3 * (size_t)t + k] = a << 32 | b;
        }
    for (size_t i = 0; i < ne; i++) {
        uint64_t rev = (e[i] & 0xffffffffu) << 32 | e[i] >> 32;
        size_t same = 0, back = 0;
        /* Quadratic, on meshes of at most a few thousand edges. */
        for (size_t j = 0; j < ne; j++) {
            same += e[j] == e[i];
            back += e[j] == rev;
        }
        if (same != 1 || back != 1)
            fail_msg("%s: edge %u-%u used %zu times, reversed %zu", what,
                     (unsigned)(e[i] >> 32), (unsigned)(e[i] & 0xffffffffu), same, back);
    }
    free(e);
}

/* Every solid, pushed or bisected, to depth 3: the counts mesh_variants.h
 * gives, closed, every triangle outward, no vertex twice. */
static void variants_closed_outward_with_their_counts(void **state)
{
    (void)state;
    /* Slide 61's other two methods have counts and tests of their own
     * (test_mesh_slide61.c). */
    for (int s = 0; s < SL_SOLID_COUNT; s++)
        for (int sub = 0; sub <= SL_SUBDIV_BISECT; sub++)
            for (int d = 0; d <= 3; d++) {
                sl_mesh m = build((sl_solid)s, (sl_subdivision)sub, d);
                char what[64];
                snprintf(what, sizeof what, "%s %s d%d", solid_label[s],
                         sl_subdivision_name((sl_subdivision)sub), d);
                assert_int_equal(m.triangle_count, sl_solid_triangles((sl_solid)s, d));
                assert_int_equal(m.vertex_count, sl_solid_vertices((sl_solid)s, d));
                assert_int_equal(m.depth, d);
                check_closed(&m, what);
                for (uint32_t t = 0; t < m.triangle_count; t++) {
                    const uint32_t *i = &m.indices[3 * t];
                    double o = outwardness(&m.positions[3 * i[0]], &m.positions[3 * i[1]],
                                           &m.positions[3 * i[2]]);
                    /* Bisected, a corner triangle of a tetrahedron's face
                     * is seen 70.5 degrees off its normal (cos 0.33). */
                    if (o < (sub == SL_SUBDIV_BISECT ? 0.3 : 0.5))
                        fail_msg("%s: triangle %u is wound inward (%f)", what, t, o);
                }
                for (uint32_t a = 0; a < m.vertex_count; a++) {
                    /* The normals are the sphere's: unit, along the position. */
                    const float *p = &m.positions[3 * a], *n = &m.normals[3 * a];
                    double r = sqrt((double)p[0] * p[0] + (double)p[1] * p[1] +
                                    (double)p[2] * p[2]);
                    for (int k = 0; k < 3; k++)
                        assert_true(fabs(n[k] - p[k] / r) < 1e-6);
                    for (uint32_t b = a + 1; b < m.vertex_count; b++)
                        if (dist_between(p, &m.positions[3 * b]) < 1e-6)
                            fail_msg("%s: vertices %u and %u coincide", what, a, b);
                }
                sl_mesh_free(&m);
            }
}

/* The icosahedron pushed is the lecture's mesh, bit for bit. */
static void icosahedron_pushed_is_the_icosphere(void **state)
{
    (void)state;
    sl_mesh a = build(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_PUSH, 3), b;
    assert_true(sl_mesh_icosphere(3, &b, NULL, 0));
    assert_int_equal(a.vertex_count, b.vertex_count);
    assert_memory_equal(a.positions, b.positions, (size_t)b.vertex_count * 3 * sizeof(float));
    assert_memory_equal(a.indices, b.indices, (size_t)b.triangle_count * 3 * sizeof(uint32_t));
    sl_mesh_free(&a);
    sl_mesh_free(&b);
}

/* Largest angle in degrees between a's and b's normals, and the largest
 * component difference; atan2 of |cross| and dot stays exact near 0,
 * where acos of the dot loses half the digits. */
static double max_angle_deg(const sl_mesh *a, const sl_mesh *b, double *max_diff)
{
    double worst = 0.0;
    *max_diff = 0.0;
    for (uint32_t v = 0; v < a->vertex_count; v++) {
        const float *n = &a->normals[3 * v], *m = &b->normals[3 * v];
        double c[3] = {(double)n[1] * m[2] - (double)n[2] * m[1],
                       (double)n[2] * m[0] - (double)n[0] * m[2],
                       (double)n[0] * m[1] - (double)n[1] * m[0]};
        double dot = (double)n[0] * m[0] + (double)n[1] * m[1] + (double)n[2] * m[2];
        double deg = atan2(sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), dot) * 180.0 /
                     3.14159265358979323846;
        worst = deg > worst ? deg : worst;
        for (int k = 0; k < 3; k++)
            if (fabs((double)n[k] - m[k]) > *max_diff)
                *max_diff = fabs((double)n[k] - m[k]);
    }
    return worst;
}

static sl_mesh averaged(const sl_mesh *src)
{
    sl_mesh a;
    char err[256];
    if (!sl_mesh_average_normals(src, &a, err, sizeof err))
        fail_msg("%s", err);
    return a;
}

/* Slides 46-47 on the icosahedron: the five faces round each vertex are
 * symmetric about its axis, so their averaged normal is the sphere normal
 * (measured: equal to the last bit at depth 0, 6e-8 at depth 1, where
 * every vertex has a symmetric ring too).  Subdivided, the rings are not
 * symmetric and the average leans: measured largest angles 0.760 deg at
 * depth 2, 0.474 at 3, 0.249 at 4, about halving with each depth. */
static void averaged_normals_against_sphere_normals(void **state)
{
    (void)state;
    static const double measured[5] = {0.0, 0.0, 0.760, 0.474, 0.249};
    for (int d = 0; d <= 4; d++) {
        sl_mesh m = build(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_PUSH, d);
        sl_mesh a = averaged(&m);
        assert_ptr_not_equal(a.normals, a.positions);
        assert_memory_equal(a.positions, m.positions, (size_t)m.vertex_count * 3 * sizeof(float));
        assert_memory_equal(a.indices, m.indices, (size_t)m.triangle_count * 3 * sizeof(uint32_t));
        double diff, deg = max_angle_deg(&a, &m, &diff);
        if (d <= 1) {
            if (diff > 1e-6)
                fail_msg("depth %d: averaged normals %.3g from the sphere's, expected < 1e-6", d,
                         diff);
        } else if (fabs(deg - measured[d]) > 0.005) {
            fail_msg("depth %d: averaged normals up to %.4f deg from the sphere's, measured %.3f",
                     d, deg, measured[d]);
        }
        for (uint32_t v = 0; v < a.vertex_count; v++) {
            const float *n = &a.normals[3 * v];
            assert_true(fabs(sqrt((double)n[0] * n[0] + (double)n[1] * n[1] +
                                  (double)n[2] * n[2]) - 1.0) < 1e-6);
        }
        sl_mesh_free(&a);
        sl_mesh_free(&m);
    }
}

/* Bisected alone (slides 60-61), every vertex stays in the plane of the
 * icosahedron's face it descends from (triangle t at depth d is a child
 * of face t >> 2d, the slides' order), so the geometric error against the
 * sphere, the gap at the silhouette included, stays the icosahedron's
 * 0.2053 at any depth, while the pushed mesh's falls about 4x a depth. */
static void bisection_stays_on_the_faces(void **state)
{
    (void)state;
    const double ico = sl_mesh_sphere_error(&(sl_mesh){.positions = (float *)sl_ico_vertices,
                                                       .normals = (float *)sl_ico_vertices,
                                                       .indices = (uint32_t *)sl_ico_faces,
                                                       .vertex_count = 12,
                                                       .triangle_count = 20,
                                                       .depth = 0})
                           .radial;
    assert_true(fabs(ico - 0.2053) < 1e-4);
    double pushed_before = ico;
    for (int d = 1; d <= 5; d++) {
        sl_mesh m = build(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_BISECT, d);
        double worst = 0.0;
        for (uint32_t t = 0; t < m.triangle_count; t++) {
            const uint32_t *face = sl_ico_faces[t >> (2 * d)];
            double n[3], a[3], b[3], c[3];
            for (int i = 0; i < 3; i++) {
                a[i] = sl_ico_vertices[face[0]][i];
                b[i] = sl_ico_vertices[face[1]][i];
                c[i] = sl_ico_vertices[face[2]][i];
            }
            assert_true(sl_dface_normal(a, b, c, n));
            for (int k = 0; k < 3; k++) {
                const float *p = &m.positions[3 * m.indices[3 * t + k]];
                double dist = fabs(n[0] * (p[0] - a[0]) + n[1] * (p[1] - a[1]) +
                                   n[2] * (p[2] - a[2]));
                worst = dist > worst ? dist : worst;
            }
        }
        if (worst >= 1e-6)
            fail_msg("bisect d%d: a vertex is %.3g off its face's plane", d, worst);
        sl_mesh_error e = sl_mesh_sphere_error(&m);
        if (e.radial < ico - 1e-6)
            fail_msg("bisect d%d: radial error %.5f fell below the icosahedron's %.5f", d,
                     e.radial, ico);
        sl_mesh_free(&m);
        sl_mesh p = build(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_PUSH, d);
        double pushed = sl_mesh_sphere_error(&p).radial;
        assert_true(pushed < pushed_before / 3.0);
        pushed_before = pushed;
        sl_mesh_free(&p);
    }
}

/* Why the lecture starts from the icosahedron.  The radial error of a
 * pushed solid falls as 1/N (N triangles), so at the same N the ratio of
 * errors is that of radial * N.  The solids' triangle counts never meet
 * (20, 8, 4 times 4^d), so the icosahedron's error at the other solid's N
 * is interpolated between its depths in log N, log error.  Measured, at
 * depths 1-6 of the octahedron and 2-6 of the tetrahedron: radial error
 * 1.31-1.37x (octahedron) and 2.32-2.74x (tetrahedron) the icosahedron's;
 * radial * N tends to 5.84 (icosahedron), 8.00 and 15.98.  The normal
 * error (degrees) is 1.15-1.17x and 1.54-1.66x. */
static double ico_at(const double *log_n, const double *log_err, double n)
{
    double x = log(n);
    for (int d = 0; d < 6; d++)
        if (x >= log_n[d] && x <= log_n[d + 1]) {
            double t = (x - log_n[d]) / (log_n[d + 1] - log_n[d]);
            return exp(log_err[d] + t * (log_err[d + 1] - log_err[d]));
        }
    fail_msg("%g triangles is outside the icosahedron's depths 0-6", n);
    return 0.0;
}

static void other_solids_are_further_at_the_same_count(void **state)
{
    (void)state;
    double log_n[7], log_rad[7], log_deg[7];
    for (int d = 0; d <= 6; d++) {
        sl_mesh m = build(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_PUSH, d);
        sl_mesh_error e = sl_mesh_sphere_error(&m);
        log_n[d] = log((double)m.triangle_count);
        log_rad[d] = log(e.radial);
        log_deg[d] = log(e.normal_deg);
        sl_mesh_free(&m);
    }
    static const double min_rad[SL_SOLID_COUNT] = {0, 1.3, 2.3};
    static const double min_deg[SL_SOLID_COUNT] = {0, 1.14, 1.5};
    for (int s = SL_SOLID_OCTAHEDRON; s < SL_SOLID_COUNT; s++)
        for (int d = s == SL_SOLID_OCTAHEDRON ? 1 : 2; d <= 6; d++) {
            sl_mesh m = build((sl_solid)s, SL_SUBDIV_PUSH, d);
            sl_mesh_error e = sl_mesh_sphere_error(&m);
            double n = (double)m.triangle_count;
            double rad = e.radial / ico_at(log_n, log_rad, n);
            double deg = e.normal_deg / ico_at(log_n, log_deg, n);
            if (rad < min_rad[s] || deg < min_deg[s])
                fail_msg("%s d%d (%g triangles): radial %.3gx, normal %.3gx the icosahedron's at "
                         "that count, expected at least %.2fx and %.2fx",
                         solid_label[s], d, n, rad, deg, min_rad[s], min_deg[s]);
            sl_mesh_free(&m);
        }
}

/* The cache: each (solid, subdivision, normals) its own kind, the faceted
 * and averaged ones derived from their smooth one, as mesh_cache.h says. */
static void cache_kinds_build_the_variants(void **state)
{
    (void)state;
    sl_mesh_cache *c = malloc(sizeof *c);
    assert_non_null(c);
    sl_mesh_cache_init(c);
    char err[256];
    bool seen[SL_MESH_KIND_COUNT] = {false};
    assert_int_equal(sl_mesh_kind_of(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_PUSH, SL_NORMALS_SPHERE),
                     SL_MESH_SMOOTH);
    assert_int_equal(sl_mesh_kind_of(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_PUSH, SL_NORMALS_MODE),
                     SL_MESH_SMOOTH);
    assert_int_equal(sl_mesh_kind_of(SL_SOLID_ICOSAHEDRON, SL_SUBDIV_PUSH, SL_NORMALS_FACE),
                     SL_MESH_FACETED);
    for (int s = 0; s < SL_SOLID_COUNT; s++)
        for (int sub = 0; sub < SL_SUBDIV_COUNT; sub++)
            for (int n = SL_NORMALS_FACE; n < SL_NORMALS_COUNT; n++) {
                sl_mesh_kind k = sl_mesh_kind_of((sl_solid)s, (sl_subdivision)sub, (sl_normals)n);
                assert_true(k >= 0 && k < SL_MESH_KIND_COUNT);
                assert_false(seen[k]);
                seen[k] = true;
                const sl_mesh *m = sl_mesh_cache_get(c, k, 2, NULL, err, sizeof err);
                if (!m)
                    fail_msg("%s", err);
                uint64_t tris = sl_subdiv_triangles((sl_solid)s, (sl_subdivision)sub, 2);
                assert_int_equal(m->triangle_count, tris);
                assert_int_equal(m->vertex_count,
                                 n == SL_NORMALS_FACE
                                     ? 3 * tris
                                     : sl_subdiv_vertices((sl_solid)s, (sl_subdivision)sub, 2));
                if (n == SL_NORMALS_AVERAGE) {
                    sl_mesh ref = build((sl_solid)s, (sl_subdivision)sub, 2);
                    sl_mesh avg = averaged(&ref);
                    assert_memory_equal(m->normals, avg.normals,
                                        (size_t)avg.vertex_count * 3 * sizeof(float));
                    sl_mesh_free(&avg);
                    sl_mesh_free(&ref);
                }
            }
    sl_mesh_cache_free(c);
    free(c);
}

static sl_lab lab_with(sl_mode mode, int depth)
{
    sl_lab lab;
    sl_lab_init(&lab);
    lab.s.mode = mode;
    lab.s.depth = depth;
    return lab;
}

/* The frames and their counts: faceted mode is flat shading at the
 * state's depth, the HUD's counts follow the solid, and the normals
 * override only the normals. */
static void frames_and_counts(void **state)
{
    (void)state;
    sl_lab lab = lab_with(SL_MODE_FACETED, 3);
    sl_frame f = sl_frame_for(&lab, SL_MODE_FACETED);
    assert_true(f.faceted);
    assert_int_equal(f.depth, 3);
    assert_int_equal(sl_frame_normals(&f), SL_NORMALS_FACE);
    assert_int_equal(sl_frame_mesh_kind(&f), SL_MESH_FACETED);
    sl_frame_counts c = sl_frame_count(&f);
    assert_int_equal(c.triangles, 1280);
    assert_int_equal(c.vertices, 642);
    assert_int_equal(c.gl_vertices, 3 * 1280);

    lab.s.solid = SL_SOLID_OCTAHEDRON;
    f = sl_frame_for(&lab, SL_MODE_FACETED);
    c = sl_frame_count(&f);
    assert_int_equal(c.triangles, 512);
    assert_int_equal(c.vertices, 258);
    lab.s.solid = SL_SOLID_TETRAHEDRON;
    lab.s.mode = SL_MODE_FLAT;
    f = sl_frame_for(&lab, SL_MODE_FLAT);
    c = sl_frame_count(&f);
    assert_int_equal(c.triangles, 4);
    assert_int_equal(c.vertices, 4);

    /* Averaged normals in interpolate mode: the 20 faces, shared vertices,
     * GL_SMOOTH; in flat mode GL_FLAT still, with the state's normals. */
    lab = lab_with(SL_MODE_INTERPOLATE, 3);
    lab.s.normals = SL_NORMALS_AVERAGE;
    f = sl_frame_for(&lab, SL_MODE_INTERPOLATE);
    assert_false(f.faceted);
    assert_int_equal(f.depth, 0);
    assert_int_equal(sl_frame_mesh_kind(&f), SL_MESH_AVERAGE);
    assert_false(sl_frame_is_lecture_mesh(&f));
    assert_int_equal(sl_frame_count(&f).gl_vertices, 12);
    lab.s.normals = SL_NORMALS_SPHERE;
    f = sl_frame_for(&lab, SL_MODE_FLAT);
    assert_true(f.faceted);
    assert_int_equal(sl_frame_normals(&f), SL_NORMALS_SPHERE);
    assert_true(sl_frame_is_lecture_mesh(&f));

    /* The error view measures the compared mode's mesh, variants and all. */
    lab = lab_with(SL_MODE_ERROR, 2);
    lab.s.compared = SL_MODE_FACETED;
    lab.s.subdivision = SL_SUBDIV_BISECT;
    f = sl_frame_for(&lab, SL_MODE_ERROR);
    assert_true(f.faceted);
    assert_int_equal(f.depth, 2);
    assert_int_equal(f.subdivision, SL_SUBDIV_BISECT);
}

/* '6' picks the faceted mode; V M S cycle their state and say what they
 * did, or why nothing shows. */
static void keys_cycle_and_say_why(void **state)
{
    (void)state;
    sl_lab lab = lab_with(SL_MODE_FLAT, 2);
    sl_action a = sl_lab_key(&lab, '6');
    assert_int_equal(lab.s.mode, SL_MODE_FACETED);
    assert_true(a.flags & SL_ACT_REDRAW);
    assert_string_equal(sl_mode_name(SL_MODE_FACETED), "faceted");

    static const sl_normals cycle[] = {SL_NORMALS_FACE, SL_NORMALS_AVERAGE, SL_NORMALS_SPHERE,
                                       SL_NORMALS_MODE};
    for (int i = 0; i < 4; i++) {
        a = sl_lab_key(&lab, 'V');
        assert_int_equal(lab.s.normals, cycle[i]);
        assert_non_null(a.message);
        assert_non_null(strstr(a.message, "normals"));
    }
    a = sl_lab_key(&lab, 'M');
    assert_int_equal(lab.s.subdivision, SL_SUBDIV_BISECT);
    assert_non_null(strstr(a.message, "silhouette stays"));
    /* Adaptive: the faceted mode draws the uniform mesh and says so;
     * subdivide draws it. */
    a = sl_lab_key(&lab, 'M');
    assert_int_equal(lab.s.subdivision, SL_SUBDIV_ADAPTIVE);
    assert_non_null(strstr(a.message, "only subdivide (3)"));
    assert_false(sl_frame_for(&lab, lab.s.mode).adaptive);
    lab.s.mode = SL_MODE_SUBDIVIDE;
    assert_true(sl_frame_for(&lab, lab.s.mode).adaptive);
    lab.s.subdivision = SL_SUBDIV_BISECT;
    a = sl_lab_key(&lab, 'M');
    assert_int_equal(lab.s.subdivision, SL_SUBDIV_ADAPTIVE);
    assert_non_null(strstr(a.message, "only where the picture's error is"));
    lab.s.mode = SL_MODE_FACETED;
    /* Then slide 61's other two (test_mesh_slide61.c), and round. */
    a = sl_lab_key(&lab, 'M');
    assert_int_equal(lab.s.subdivision, SL_SUBDIV_CENTRE);
    a = sl_lab_key(&lab, 'M');
    assert_int_equal(lab.s.subdivision, SL_SUBDIV_ANGLES);
    a = sl_lab_key(&lab, 'M');
    assert_int_equal(lab.s.subdivision, SL_SUBDIV_PUSH);
    a = sl_lab_key(&lab, 'S');
    assert_int_equal(lab.s.solid, SL_SOLID_OCTAHEDRON);
    assert_non_null(strstr(a.message, "octahedron"));
    sl_lab_key(&lab, 'S');
    a = sl_lab_key(&lab, 'S');
    assert_int_equal(lab.s.solid, SL_SOLID_ICOSAHEDRON);

    /* Where they show nothing, they say why. */
    lab.s.mode = SL_MODE_INTERPOLATE;
    a = sl_lab_key(&lab, 'M');
    assert_non_null(strstr(a.message, "depth 0 has none"));
    lab.s.mode = SL_MODE_REFERENCE;
    a = sl_lab_key(&lab, 'V');
    assert_non_null(strstr(a.message, "exact sphere"));
    a = sl_lab_key(&lab, 'S');
    assert_non_null(strstr(a.message, "exact sphere"));
    a = sl_lab_key(&lab, 'M');
    assert_non_null(strstr(a.message, "not shown"));
    lab.s.mode = SL_MODE_SUBDIVIDE;
    lab.s.scene.object = SL_OBJECT_FAN;
    a = sl_lab_key(&lab, 'V');
    assert_non_null(strstr(a.message, "fan"));

    /* r returns them to the lecture's. */
    sl_lab_key(&lab, 'r');
    assert_int_equal(lab.s.normals, SL_NORMALS_MODE);
    assert_int_equal(lab.s.solid, SL_SOLID_ICOSAHEDRON);
    assert_int_equal(lab.s.subdivision, SL_SUBDIV_PUSH);
}

/* s writes normals, solid and subdivision in [view]; --scene reopens
 * them; a bad value is refused with its line and what was expected. */
static void view_keys_round_trip(void **state)
{
    (void)state;
    for (int n = 0; n < SL_NORMALS_COUNT; n++)
        for (int s = 0; s < SL_SOLID_COUNT; s++)
            for (int sub = 0; sub < SL_SUBDIV_ALL; sub++) {
                sl_lab lab = lab_with(SL_MODE_FACETED, 3);
                lab.s.normals = (sl_normals)n;
                lab.s.solid = (sl_solid)s;
                lab.s.subdivision = (sl_subdivision)sub;
                char *text = sl_state_text(&lab, 64, 64);
                assert_non_null(text);
                char line[64];
                snprintf(line, sizeof line, "solid = %s\n", sl_solid_name((sl_solid)s));
                assert_non_null(strstr(text, line));
                sl_scene scene;
                sl_view view;
                char err[512];
                if (!sl_scene_load_text_view("state.ini", text, strlen(text), &scene, &view, err,
                                             sizeof err))
                    fail_msg("%s\n%s", err, text);
                sl_lab back;
                sl_lab_init(&back);
                sl_view_apply(&view, &back);
                assert_int_equal(back.s.mode, SL_MODE_FACETED);
                assert_int_equal(back.s.normals, n);
                assert_int_equal(back.s.solid, s);
                assert_int_equal(back.s.subdivision, sub);
                free(text);
            }
    static const struct {
        const char *text, *needle;
    } bad[] = {
        {"[view]\nnormals = vertex\n", "state.ini:2: [view] key 'normals' = 'vertex'"},
        {"[view]\nsolid = cube\n", "expected one of icosahedron, octahedron, tetrahedron"},
        {"[view]\nsubdivision = extrude\n", "expected one of push, bisect"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        sl_scene scene;
        sl_view view;
        char err[512];
        assert_false(sl_scene_load_text_view("state.ini", bad[i].text, strlen(bad[i].text),
                                             &scene, &view, err, sizeof err));
        if (!strstr(err, bad[i].needle))
            fail_msg("'%s' lacks '%s'", err, bad[i].needle);
    }
}

static const struct CMUnitTest mesh_variants_tests[] = {
    cmocka_unit_test(solid_tables_wound_outward),
    cmocka_unit_test(variants_closed_outward_with_their_counts),
    cmocka_unit_test(icosahedron_pushed_is_the_icosphere),
    cmocka_unit_test(averaged_normals_against_sphere_normals),
    cmocka_unit_test(bisection_stays_on_the_faces),
    cmocka_unit_test(other_solids_are_further_at_the_same_count),
    cmocka_unit_test(cache_kinds_build_the_variants),
    cmocka_unit_test(frames_and_counts),
    cmocka_unit_test(keys_cycle_and_say_why),
    cmocka_unit_test(view_keys_round_trip),
};

SL_TEST_MAIN(mesh_variants_tests)
