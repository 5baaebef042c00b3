/*
 * test_mesa_vertex.c - Mesa's own vertex colours against the reference.
 *
 * Each case draws one large GL_FLAT triangle whose last vertex (the one
 * GL_FLAT takes the colour of) sits at a chosen eye-space position with a
 * chosen normal, reads back the pixel at the centre of the viewport and
 * compares it with the reference rounded to 8 bits: at most 1 level
 * apart.  The projection is placed around the triangle so that any
 * position can be tested; it does not enter the lighting (eye space).
 *
 * The GL state is the renderer's own (mesa_probe.h: render.c sets the
 * lights, the material, the light model and the normal mode for the
 * frame, the probe only adds its triangle), so this checks the lab's
 * renderer and Mesa against the reference, not a copy of the GL calls.
 * Tests whose name contains "hard" are the numerical edge cases; each
 * says what the specification, Mesa and the reference do there.  Where
 * Mesa departs from the specification the test asserts the departure
 * (reference.h's SL_DEPARTURE_*): it fails when Mesa changes.
 *
 * Over 500 lines: one case per term and edge of the equation.
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesa_probe.h"
#include "sl_test.h"
#include "platform/headless.h"
#include "core/light/reference.h"
#include "gl/lab_frame.h"
#include "gl/pixel_views.h"
#include "gl/render.h"
#include "core/scene/scene.h"
#include "core/formats/state_file.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define VIEW 16

typedef probe_vertex vcase;

static void set4(float *d, float a, float b, float c, float e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

static sl_headless *ctx;
static sl_renderer *renderer;

/* The frame a case is drawn in: the scene, rotated by (rx, ry). */
static sl_frame frame_of(const sl_scene *s, float rx, float ry)
{
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = s;
    f.rot_x = rx;
    f.rot_y = ry;
    f.path = SL_DRAW_IMMEDIATE;
    return f;
}

/* The cases give lights and vertices in one space, eye coordinates, as
 * the slides' code sets its lights (at the identity, before any camera):
 * so the lights are set in the eye frame (camera.h), and a light "at the
 * vertex" is at the vertex. */
static sl_scene in_eye(const sl_scene *s)
{
    sl_scene e = *s;
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        e.lights[i].frame = SL_LIGHT_FRAME_EYE;
    return e;
}

/* Mesa's 8-bit colour of the case, through the renderer's state. */
static void mesa_color(const sl_scene *scene, float rx, float ry, const vcase *c,
                       const probe_options *opt, uint8_t rgba[4])
{
    sl_scene e = in_eye(scene);
    const sl_scene *s = &e;
    sl_frame f = frame_of(s, rx, ry);
    mesa_probe_pixel(renderer, &f, c, opt, rgba);
}

/* Largest channel difference (RGB) between Mesa and the reference with
 * the given departures evaluated the driver's way (0: the spec). */
static int compare_case(const sl_scene *scene, float rx, float ry, const vcase *c,
                        unsigned departures, const char *label)
{
    sl_scene e = in_eye(scene);
    const sl_scene *s = &e;
    uint8_t got[4];
    mesa_color(s, rx, ry, c, NULL, got);
    double mv[16], col[4];
    mesa_probe_modelview(s, rx, ry, mv);
    mesa_probe_reference(s, mv, c, departures, col);
    int worst = mesa_probe_diff_u8(got, col, false);
    if (worst > 1 || getenv("SL_VERBOSE"))
        printf("%-40s mesa %3d %3d %3d  reference %3d %3d %3d (%.4f %.4f %.4f)  diff %d\n",
               label, got[0], got[1], got[2], sl_reference_to_u8(col[0]),
               sl_reference_to_u8(col[1]), sl_reference_to_u8(col[2]), col[0], col[1], col[2],
               worst);
    return worst;
}

/* The 8-bit reference colour of a case (with departures as above). */
static void reference_u8(const sl_scene *scene, const vcase *c, unsigned departures,
                         uint8_t out[3])
{
    sl_scene e = in_eye(scene);
    const sl_scene *s = &e;
    double mv[16], col[4];
    mesa_probe_modelview(s, 0.0, 0.0, mv);
    mesa_probe_reference(s, mv, c, departures, col);
    for (int k = 0; k < 3; k++)
        out[k] = sl_reference_to_u8(col[k]);
}

static int setup(void **state)
{
    (void)state;
    char err[256];
    ctx = sl_headless_create(VIEW, VIEW, err, sizeof err);
    if (!ctx) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    renderer = sl_renderer_create();
    return renderer ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    sl_renderer_destroy(renderer, true);
    sl_headless_destroy(ctx);
    return 0;
}

/* Runs a case unrotated, asserting the 1-level bound against the spec;
 * CHECK_AS against the reference with departures evaluated Mesa's way. */
#define CHECK(s, label, ...) CHECK_AS(s, 0u, label, __VA_ARGS__)
#define CHECK_AS(s, dep, label, ...)                                                    \
    do {                                                                                \
        vcase c_ = __VA_ARGS__;                                                         \
        assert_true(compare_case((s), 0.0f, 0.0f, &c_, (dep), (label)) <= 1);           \
    } while (0)

/* A sweep of normals over the hemisphere facing the viewer and beyond,
 * at one position, under the rotation (rx, ry).  A normal that lands on a
 * discontinuity of the equation (mesa_probe_near_jump) is skipped. */
static void sweep_as(const sl_scene *scene, float rx, float ry, const double pos[3],
                     unsigned departures, const char *name)
{
    sl_scene e = in_eye(scene);
    const sl_scene *s = &e;
    int worst = 0, skipped = 0;
    double mv[16];
    mesa_probe_modelview(s, rx, ry, mv);
    for (int i = 0; i <= 12; i++)
        for (int j = 0; j < 12; j++) {
            double th = i * M_PI / 12.0, ph = j * M_PI / 6.0;
            vcase c = {{pos[0], pos[1], pos[2]},
                       {(float)(sin(th) * cos(ph)), (float)(sin(th) * sin(ph)), (float)cos(th)},
                       false};
            char label[128];
            snprintf(label, sizeof label, "%.90s th=%d ph=%d", name, i, j);
            if (mesa_probe_near_jump(s, mv, &c, departures)) {
                if (getenv("SL_VERBOSE"))
                    printf("%-40s skipped: on a jump of the equation\n", label);
                skipped++;
                continue;
            }
            int d = compare_case(s, rx, ry, &c, departures, label);
            if (d > worst)
                worst = d;
        }
    /* At most one ring of the sweep (12 of its 156 normals, the equator
     * when the light is on the axis) may sit on a jump. */
    assert_true(skipped <= 12);
    assert_true(worst <= 1);
}

static void sweep(const sl_scene *s, const double pos[3], const char *name)
{
    sweep_as(s, 0.0f, 0.0f, pos, 0u, name);
}

static void preset(const char *name, sl_scene *s)
{
    assert_true(sl_scene_preset(name, s));
}

/* --- every light type -------------------------------------------------- */

static void directional_lecture(void **state)
{
    (void)state;
    sl_scene s;
    preset("lecture", &s);
    sweep(&s, (double[3]){0.3, -0.2, 0.9}, "lecture");
}

static void directional_specular(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    sweep(&s, (double[3]){0.0, 0.0, 1.0}, "highlight");
    s.material.shininess = 5.0f;
    sweep(&s, (double[3]){0.0, 0.0, 1.0}, "shininess 5");
}

static sl_scene point_scene(void)
{
    sl_scene s;
    sl_scene_gl_defaults(&s);
    sl_light *l = &s.lights[0];
    l->enabled = true;
    set4(l->position, 1.5f, 2.0f, 3.0f, 1.0f);
    set4(l->ambient, 0.1f, 0.2f, 0.3f, 1.0f);
    set4(l->diffuse, 0.9f, 0.8f, 0.7f, 1.0f);
    set4(s.material.specular, 0.6f, 0.6f, 0.6f, 1.0f);
    s.material.shininess = 30.0f;
    l->attenuation[0] = 0.5f;
    l->attenuation[1] = 0.2f;
    l->attenuation[2] = 0.05f;
    return s;
}

static void point_light(void **state)
{
    (void)state;
    sl_scene s = point_scene();
    sweep(&s, (double[3]){0.2, 0.4, 0.6}, "point");
    s.lights[0].attenuation[0] = 1.0f;
    s.lights[0].attenuation[1] = 0.0f;
    s.lights[0].attenuation[2] = 0.0f;
    sweep(&s, (double[3]){-0.5, 0.1, 0.3}, "point unattenuated");
}

static sl_scene spot_scene(float cutoff, float exponent)
{
    sl_scene s = point_scene();
    sl_light *l = &s.lights[0];
    set4(l->position, 0.0f, 0.0f, 3.0f, 1.0f);
    l->spot_direction[0] = 0.0f;
    l->spot_direction[1] = 0.0f;
    l->spot_direction[2] = -1.0f;
    l->spot_cutoff = cutoff;
    l->spot_exponent = exponent;
    return s;
}

static void spot_light(void **state)
{
    (void)state;
    sl_scene s = spot_scene(30.0f, 10.0f);
    /* Points at every angle from the axis, inside and outside the cone. */
    for (int i = 0; i < 20; i++) {
        double r = i * 0.25;
        char label[64];
        snprintf(label, sizeof label, "spot r=%.2f", r);
        CHECK(&s, label, {{r, 0.0, 0.0}, {0.0f, 0.0f, 1.0f}, false});
        CHECK(&s, label, {{0.0, r, 0.5}, {0.3f, -0.2f, 0.9f}, false});
    }
}

/* A directional light (w = 0) with a cone and attenuation set.  Spec
 * 2.14.1: the spot factor applies to every light, the distance
 * attenuation to positional ones only; Mesa (ffvertex_prog.c computes the
 * spot for every light and skips only the distance term when w = 0)
 * agrees.  The cone decides: pointing away from the light's direction it
 * darkens the sphere, pointing back along it it changes nothing. */
static void directional_spot_and_attenuation(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    sl_light *l = &s.lights[0]; /* position (-1, 1, 1, 0) */
    l->spot_direction[0] = 1.0f;
    l->spot_direction[1] = -1.0f;
    l->spot_direction[2] = -1.0f; /* -l.s = 1: the axis */
    l->spot_cutoff = 30.0f;
    l->spot_exponent = 5.0f;
    l->attenuation[0] = 2.0f;
    l->attenuation[2] = 1.0f;
    sweep(&s, (double[3]){0.5, 0.5, 0.5}, "directional, on the cone's axis");
    sl_scene plain;
    preset("highlight", &plain);
    vcase c = {{0, 0, 0}, {-0.5f, 0.5f, 0.7f}, false};
    uint8_t a[3], b[3];
    reference_u8(&s, &c, 0u, a);
    reference_u8(&plain, &c, 0u, b);
    assert_memory_equal(a, b, 3); /* (-l.s)^5 = 1, attenuation ignored */
    /* Off the axis: -l.s = 1/3, outside a 30 degree cone (cos = 0.866)
     * and inside a 75 degree one (cos = 0.259), at (1/3)^5 = 0.0041. */
    l->spot_direction[0] = 1.0f;
    l->spot_direction[1] = 1.0f;
    l->spot_direction[2] = -1.0f;
    sweep(&s, (double[3]){0.5, 0.5, 0.5}, "directional, outside the cone");
    uint8_t outside[4];
    mesa_color(&s, 0.0f, 0.0f, &c, NULL, outside);
    l->spot_cutoff = 75.0f;
    sweep(&s, (double[3]){0.5, 0.5, 0.5}, "directional, inside a wide cone");
    /* Outside the cone only the global ambient is left: 0.2 * (0.1,
     * 0.5, 0.8) = (5, 26, 41) of 255. */
    assert_true(abs(outside[0] - 5) <= 1 && abs(outside[1] - 26) <= 1 &&
                abs(outside[2] - 41) <= 1);
}

/* Two scenes the scene parser accepts, directional spotlights on GL's
 * defaults (material ambient 0.2, diffuse 0.8, no specular): light 0 at
 * (0,0,1,0) with a 30 degree cone along +x leaves the sphere's centre
 * (n = l = (0,0,1)) outside the cone, so only the global ambient is left,
 * 0.2 * 0.2 = 0.04 (10 of 255; a reference without the directional spot
 * factor gave 0.84, 214).  Along (0.3,0,-1), cutoff 60, exponent 20:
 * -l.s = 1/sqrt(1.09) = 0.958, 0.04 + 0.958^20 * 0.8 = 0.378 (96; 214
 * without the factor). */
static void directional_spot_reproductions(void **state)
{
    (void)state;
    static const char *const files[] = {
        "[light0]\nposition = 0 0 1 0\nspot_cutoff = 30\nspot_direction = 1 0 0\n",
        "[light0]\nposition = 0 0 1 0\nspot_cutoff = 60\nspot_exponent = 20\n"
        "spot_direction = 0.3 0 -1\n",
    };
    static const int want_centre[] = {10, 96};
    for (int k = 0; k < 2; k++) {
        sl_scene s;
        char err[256];
        assert_true(sl_scene_load_text("directional-spot.ini", files[k], strlen(files[k]), &s, err,
                                       sizeof err));
        vcase centre = {{0, 0, 1}, {0.0f, 0.0f, 1.0f}, false};
        uint8_t got[4], want[3];
        mesa_color(&s, 0.0f, 0.0f, &centre, NULL, got);
        reference_u8(&s, &centre, 0u, want);
        printf("directional spot %d: mesa %d %d %d, reference %d %d %d\n", k, got[0], got[1],
               got[2], want[0], want[1], want[2]);
        assert_true(mesa_probe_diff_u8(got, (double[4]){want[0] / 255.0, want[1] / 255.0,
                                                        want[2] / 255.0, 1.0},
                                       false) <= 1);
        assert_true(abs(want[0] - want_centre[k]) <= 1);
        sweep(&s, (double[3]){0.2, -0.3, 0.9}, "directional spot");
    }
}

static void multi_light(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    sl_light *l1 = &s.lights[1], *l2 = &s.lights[2];
    sl_light_gl_defaults(l1, 1);
    l1->enabled = true;
    set4(l1->diffuse, 0.6f, 0.1f, 0.1f, 1.0f);
    set4(l1->specular, 0.5f, 0.5f, 0.0f, 1.0f);
    set4(l1->position, 2.0f, -1.0f, 2.0f, 1.0f);
    l1->attenuation[1] = 0.3f;
    sl_light_gl_defaults(l2, 2);
    l2->enabled = true;
    set4(l2->diffuse, 0.1f, 0.1f, 0.7f, 1.0f);
    set4(l2->position, 0.0f, 3.0f, 1.0f, 1.0f);
    l2->spot_direction[1] = -1.0f;
    l2->spot_direction[2] = 0.0f;
    l2->spot_cutoff = 45.0f;
    l2->spot_exponent = 2.0f;
    sweep(&s, (double[3]){0.1, 0.2, 0.8}, "multi");
}

static void local_viewer(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    s.local_viewer = true;
    sweep(&s, (double[3]){0.4, -0.3, -2.0}, "local viewer");
    sl_scene p = point_scene();
    p.local_viewer = true;
    sweep(&p, (double[3]){-0.4, 0.3, -1.0}, "local viewer point");
}

static void two_sided_back_faces(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    s.two_side = true;
    /* A back face lit with -n: the normal points away from the light. */
    CHECK(&s, "two-side back", {{0, 0, 0}, {0.3f, -0.3f, -0.9f}, true});
    CHECK(&s, "two-side front", {{0, 0, 0}, {0.3f, -0.3f, -0.9f}, false});
    CHECK(&s, "two-side back lit side", {{0, 0, 0}, {-0.4f, 0.4f, 0.8f}, true});
    s.two_side = false;
    CHECK(&s, "one-side back", {{0, 0, 0}, {0.3f, -0.3f, -0.9f}, true});
    CHECK(&s, "one-side back lit side", {{0, 0, 0}, {-0.4f, 0.4f, 0.8f}, true});
}

static void color_material_and_emission(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    set4(s.color, 0.9f, 0.3f, 0.1f, 1.0f);
    set4(s.material.emission, 0.1f, 0.0f, 0.2f, 1.0f);
    const char *names[] = {"cm off", "cm ambient", "cm diffuse", "cm ambient+diffuse",
                           "cm specular", "cm emission"};
    for (int m = SL_CM_OFF; m <= SL_CM_EMISSION; m++) {
        s.color_material = (sl_color_material)m;
        sweep(&s, (double[3]){0.0, 0.0, 0.0}, names[m]);
    }
    s.lighting = false;
    CHECK(&s, "lighting off", {{0, 0, 0}, {0.0f, 0.0f, 1.0f}, false});
}

/* --- the hard cases ---------------------------------------------------- */

static void hard_ndotl_zero_and_just_below(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    /* Light along +x, viewer along +z: h = (0.707, 0, 0.707). */
    set4(s.lights[0].position, 1.0f, 0.0f, 0.0f, 0.0f);
    s.material.shininess = 1.0f;
    /* n.l = 0 exactly: n.h = 0.707, yet the specular must be 0 (the f_i
     * factor of spec 2.14.1; Mesa's LIT tests n.l > 0). */
    CHECK(&s, "n.l = 0", {{0, 0, 0}, {0.0f, 0.0f, 1.0f}, false});
    CHECK(&s, "n.l = -1e-7", {{0, 0, 0}, {-1e-7f, 0.0f, 1.0f}, false});
    CHECK(&s, "n.l = -FLT_MIN", {{0, 0, 0}, {-FLT_MIN, 0.0f, 1.0f}, false});
    CHECK(&s, "n.l = +1e-3", {{0, 0, 0}, {1e-3f, 0.0f, 1.0f}, false});
    s.material.shininess = 0.0f;
    CHECK(&s, "shininess 0 n.l = 0", {{0, 0, 0}, {0.0f, 0.0f, 1.0f}, false});
    CHECK(&s, "shininess 0 n.l = +1e-30", {{0, 0, 0}, {1e-30f, 0.0f, 1.0f}, false});
    CHECK(&s, "shininess 0 n.l = -1e-30", {{0, 0, 0}, {-1e-30f, 0.0f, 1.0f}, false});
    s.material.shininess = 1.0f;
    /* The specular jump at n.l = 0 is real: 0 at -1e-7, 0.7 at 1e-3. */
    double n0[3] = {-1e-7, 0.0, 1.0}, n1[3] = {1e-3, 0.0, 1.0}, c0[4], c1[4];
    sl_reference_vertex_color(&s, (double[3]){0, 0, 0}, n0, false, c0);
    sl_reference_vertex_color(&s, (double[3]){0, 0, 0}, n1, false, c1);
    assert_true(c1[0] - c0[0] > 0.5);
}

static void hard_shininess_0_and_128(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    s.material.shininess = 0.0f;
    sweep(&s, (double[3]){0, 0, 0}, "shininess 0 directional");
    s.material.shininess = 128.0f;
    sweep(&s, (double[3]){0, 0, 0}, "shininess 128");
    /* Near the highlight's peak, where (n.h)^128 falls fastest. */
    for (int i = 0; i < 40; i++) {
        float a = (float)(i * 0.005);
        char label[64];
        snprintf(label, sizeof label, "shininess 128 a=%.3f", (double)a);
        float n[3] = {-0.4f + a, 0.4f, 0.8f};
        vcase c = {{0, 0, 0}, {n[0], n[1], n[2]}, false};
        double nn[3] = {n[0], n[1], n[2]};
        double len = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        for (int k = 0; k < 3; k++)
            c.normal[k] = (float)(nn[k] / len);
        assert_true(compare_case(&s, 0.0f, 0.0f, &c, 0u, label) <= 1);
    }
}

/* Shininess 0.  The spec: (n.h)^0 = 1 wherever n.l > 0, for every light,
 * and the reference says so.  Mesa agrees for a light it does not
 * attenuate (its "degenerate LIT"); for a light it attenuates (a
 * positional light with coefficients other than (1,0,0), or any spot,
 * directional ones included) its program puts n.l into LIT's exponent
 * slot and the factor is (n.l)^(n.l): the departure
 * SL_DEPARTURE_SHININESS_0.  The test pins both: Mesa matches the
 * departure's model everywhere, and is off the spec where the model says. */
static sl_scene shininess_0_scene(void)
{
    sl_scene s = point_scene();
    s.material.shininess = 0.0f;
    set4(s.material.specular, 1.0f, 1.0f, 1.0f, 1.0f);
    set4(s.lights[0].specular, 1.0f, 1.0f, 1.0f, 1.0f);
    set4(s.lights[0].diffuse, 0.0f, 0.0f, 0.0f, 1.0f);
    set4(s.lights[0].ambient, 0.0f, 0.0f, 0.0f, 1.0f);
    set4(s.model_ambient, 0.0f, 0.0f, 0.0f, 1.0f);
    s.lights[0].attenuation[0] = 1.0f;
    s.lights[0].attenuation[1] = 0.0f;
    s.lights[0].attenuation[2] = 0.0f;
    return s;
}

static void hard_shininess_0_attenuated(void **state)
{
    (void)state;
    const unsigned dep = SL_DEPARTURE_SHININESS_0;
    sl_scene s = shininess_0_scene();
    /* Unattenuated positional light: Mesa and the spec agree, factor 1. */
    sweep(&s, (double[3]){0, 0, 0}, "shininess 0 point");
    assert_int_equal(sl_reference_departures(&s) & dep, 0);
    s.lights[0].attenuation[0] = 1.25f;
    sweep_as(&s, 0.0f, 0.0f, (double[3]){0, 0, 0}, dep, "shininess 0 attenuated");
    assert_true(sl_reference_departures(&s) & dep);
    sl_scene sp = shininess_0_scene();
    set4(sp.lights[0].position, 0.0f, 0.0f, 3.0f, 1.0f);
    sp.lights[0].spot_direction[2] = -1.0f;
    sp.lights[0].spot_cutoff = 60.0f;
    sweep_as(&sp, 0.0f, 0.0f, (double[3]){0, 0, 0}, dep, "shininess 0 spot");
    /* A directional spot too: Mesa attenuates it by its spot factor. */
    sl_scene ds = shininess_0_scene();
    set4(ds.lights[0].position, 0.0f, 0.0f, 1.0f, 0.0f);
    ds.lights[0].spot_direction[2] = -1.0f;
    ds.lights[0].spot_cutoff = 60.0f;
    sweep_as(&ds, 0.0f, 0.0f, (double[3]){0, 0, 0}, dep, "shininess 0 directional spot");
    assert_true(sl_reference_departures(&ds) & dep);
    /* The jump itself, exact in float: l = (0,0,1), n.l = 0 and 1e-30:
     * both sides agree there, 0 and (1e-30)^(1e-30) = 1. */
    CHECK(&sp, "shininess 0 spot n.l = 0", {{0, 0, 0}, {1.0f, 0.0f, 0.0f}, false});
    CHECK(&sp, "shininess 0 spot n.l = 1e-30", {{0, 0, 0}, {1.0f, 0.0f, 1e-30f}, false});
    /* Where they part most: at n.l = 1/e the spec's factor is 1, Mesa's
     * (1/e)^(1/e) = 0.692: 255 and 176 for the unattenuated spots. */
    const vcase at = {{0, 0, 0}, {0.92987f, 0.0f, 0.36788f}, false};
    const sl_scene *cases[] = {&sp, &ds, &s};
    for (int k = 0; k < 3; k++) {
        uint8_t got[4], spec[3], mesa[3];
        mesa_color(cases[k], 0.0f, 0.0f, &at, NULL, got);
        reference_u8(cases[k], &at, 0u, spec);
        reference_u8(cases[k], &at, dep, mesa);
        printf("shininess 0 case %d at n.l = 1/e: mesa %d, spec %d, departure %d\n", k, got[0],
               spec[0], mesa[0]);
        assert_true(abs(got[0] - mesa[0]) <= 1);
        assert_true(spec[0] - got[0] > 30);
    }
    /* The two spots see l = (0,0,1): n.l = 0.36788 exactly there. */
    uint8_t got[4];
    mesa_color(&sp, 0.0f, 0.0f, &at, NULL, got);
    assert_true(abs(got[0] - 176) <= 1);
}

/* A point exactly on a cone's edge, -l.s = cos(cutoff).  The spec's spot
 * factor is 0 only where -l.s < cos(cutoff): the edge is inside, and the
 * reference says so.  Mesa compares strictly against its float cosine
 * (-l.s > cos), so the edge is dark: the departure SL_DEPARTURE_SPOT_EDGE.
 * Exact cases: cutoff 0 on the axis (cos 0 = 1 exactly) and cutoff 90
 * with exponent 0 on the boundary plane (-l.s = 0 exactly; (0)^0 = 1). */
static void hard_spot_cone_edge(void **state)
{
    (void)state;
    const unsigned dep = SL_DEPARTURE_SPOT_EDGE;
    sl_scene s = spot_scene(90.0f, 1.0f);
    set4(s.lights[0].position, 0.0f, 0.0f, 0.0f, 1.0f);
    /* Exponent 1: on the edge (0)^1 = 0, spec and Mesa agree. */
    CHECK(&s, "cutoff 90 on edge", {{1.0, 0.0, 0.0}, {-1.0f, 0.0f, 0.0f}, false});
    CHECK(&s, "cutoff 90 just inside", {{1.0, 0.0, -1e-3}, {-1.0f, 0.0f, 0.0f}, false});
    CHECK(&s, "cutoff 90 just outside", {{1.0, 0.0, 1e-3}, {-1.0f, 0.0f, 0.0f}, false});
    s.lights[0].spot_exponent = 0.0f;
    CHECK(&s, "cutoff 90 exp 0 just inside", {{1.0, 0.0, -1e-3}, {-1.0f, 0.0f, 0.0f}, false});
    CHECK(&s, "cutoff 90 exp 0 just outside", {{1.0, 0.0, 1e-3}, {-1.0f, 0.0f, 0.0f}, false});
    CHECK_AS(&s, dep, "cutoff 90 exp 0 on edge, as Mesa",
             {{1.0, 0.0, 0.0}, {-1.0f, 0.0f, 0.0f}, false});
    /* The departure: on the edge the spec lights the point fully, Mesa
     * leaves it dark (the global ambient alone). */
    const vcase edge = {{1.0, 0.0, 0.0}, {-1.0f, 0.0f, 0.0f}, false};
    uint8_t got[4], spec[3], inside[4];
    mesa_color(&s, 0.0f, 0.0f, &edge, NULL, got);
    reference_u8(&s, &edge, 0u, spec);
    mesa_color(&s, 0.0f, 0.0f, &(vcase){{1.0, 0.0, -1e-3}, {-1.0f, 0.0f, 0.0f}, false}, NULL,
               inside);
    printf("cutoff 90 exp 0 on the edge: mesa %d, spec %d, just inside %d\n", got[0], spec[0],
           inside[0]);
    assert_true(inside[0] - got[0] > 50);       /* Mesa: dark on the edge */
    assert_true(abs(spec[0] - inside[0]) <= 1); /* the spec: lit as inside */
    /* Cutoff 0: a cone of no width.  The spec lights its axis (-l.s = 1 =
     * cos 0), Mesa nothing. */
    sl_scene z = spot_scene(0.0f, 0.0f);
    const vcase axis = {{0.0, 0.0, 0.0}, {0.0f, 0.0f, 1.0f}, false};
    CHECK_AS(&z, dep, "cutoff 0 on axis, as Mesa", {{0.0, 0.0, 0.0}, {0.0f, 0.0f, 1.0f}, false});
    mesa_color(&z, 0.0f, 0.0f, &axis, NULL, got);
    reference_u8(&z, &axis, 0u, spec);
    printf("cutoff 0 on the axis: mesa %d, spec %d\n", got[0], spec[0]);
    assert_true(spec[0] - got[0] > 50);
    /* A directional spot on its edge is the whole sphere: the scene names it. */
    sl_scene d = spot_scene(0.0f, 0.0f);
    set4(d.lights[0].position, 0.0f, 0.0f, 1.0f, 0.0f);
    assert_true(sl_reference_departures(&d) & dep);
    mesa_color(&d, 0.0f, 0.0f, &(vcase){{0.3, 0.2, 0.5}, {0.0f, 0.6f, 0.8f}, false}, NULL, got);
    reference_u8(&d, &(vcase){{0.3, 0.2, 0.5}, {0.0f, 0.6f, 0.8f}, false}, 0u, spec);
    assert_true(spec[0] - got[0] > 50);
    d.lights[0].spot_cutoff = 1.0f;
    assert_int_equal(sl_reference_departures(&d) & dep, 0);
}

static void hard_spot_cutoff_180_and_exponents(void **state)
{
    (void)state;
    for (int e = 0; e <= 1; e++) {
        float exponent = e ? 128.0f : 0.0f;
        char name[64];
        sl_scene s = spot_scene(180.0f, exponent);
        snprintf(name, sizeof name, "cutoff 180 exp %g", (double)exponent);
        sweep(&s, (double[3]){0.5, 0.5, 0.0}, name);
        s = spot_scene(90.0f, exponent);
        for (int i = 0; i < 16; i++) {
            double r = i * 0.4;
            snprintf(name, sizeof name, "cutoff 90 exp %g r=%.1f", (double)exponent, r);
            CHECK(&s, name, {{r, 0.1, 0.0}, {0.0f, 0.0f, 1.0f}, false});
            CHECK(&s, name, {{r, 0.1, 2.9}, {0.0f, 0.0f, 1.0f}, false});
            /* Behind the light: -l.s < 0, outside any cone. */
            CHECK(&s, name, {{r, 0.1, 4.0}, {0.0f, 0.0f, 1.0f}, false});
        }
    }
}

static void hard_attenuation_extremes(void **state)
{
    (void)state;
    sl_scene s = point_scene();
    const float values[] = {1e-6f, 1e-3f, 1.0f, 1e3f, 1e6f, 1e30f};
    for (int k = 0; k < 3; k++)
        for (size_t v = 0; v < sizeof values / sizeof values[0]; v++) {
            s.lights[0].attenuation[0] = s.lights[0].attenuation[1] = 0.0f;
            s.lights[0].attenuation[2] = 0.0f;
            s.lights[0].attenuation[k] = values[v];
            char label[64];
            snprintf(label, sizeof label, "attenuation[%d] = %g", k, (double)values[v]);
            CHECK(&s, label, {{0.2, 0.4, 0.6}, {0.3f, 0.4f, 0.866f}, false});
            CHECK(&s, label, {{1.4, 1.9, 2.9}, {0.3f, 0.4f, 0.866f}, false});
        }
}

/* q = 0: a positional light at the vertex itself.  The spec leaves the
 * direction undefined; Mesa normalizes a zero vector (0 * inf = NaN) and
 * the NaN colour saturates to 0.  The reference returns 0 too. */
static void hard_light_at_vertex(void **state)
{
    (void)state;
    sl_scene s = point_scene();
    CHECK(&s, "q = 0", {{1.5, 2.0, 3.0}, {0.0f, 0.0f, 1.0f}, false});
    s.lights[0].attenuation[0] = 1.0f;
    s.lights[0].attenuation[1] = 0.0f;
    s.lights[0].attenuation[2] = 0.0f;
    CHECK(&s, "q = 0 unattenuated", {{1.5, 2.0, 3.0}, {0.0f, 0.0f, 1.0f}, false});
    CHECK(&s, "q = 1e-3", {{1.5, 2.0, 2.999}, {0.0f, 0.0f, 1.0f}, false});
}


static void hard_non_unit_normals(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    const char *modes[] = {"off", "normalize", "rescale"};
    const float scales[][3] = {{1, 1, 1}, {2, 2, 2}, {0.5f, 0.5f, 0.5f}, {1, 2, 3}, {3, 1, 0.25f}};
    for (int nm = 0; nm < 3; nm++) {
        s.normalize = (sl_normalize_mode)nm;
        for (size_t k = 0; k < sizeof scales / sizeof scales[0]; k++) {
            memcpy(s.scale, scales[k], sizeof s.scale);
            char name[80];
            snprintf(name, sizeof name, "%s scale %g,%g,%g", modes[nm], (double)scales[k][0],
                     (double)scales[k][1], (double)scales[k][2]);
            /* The renderer's rotation (20, 30) and glScalef(scale). */
            sweep_as(&s, 20.0f, 30.0f, (double[3]){0, 0, 0}, 0u, name);
            /* A normal of length 2 and one of length 0.5. */
            vcase c2 = {{0, 0, 0}, {0.6f, 0.8f, 1.6f}, false};
            vcase ch = {{0, 0, 0}, {-0.15f, 0.2f, 0.4f}, false};
            assert_true(compare_case(&s, 20.0f, 30.0f, &c2, 0u, name) <= 1);
            assert_true(compare_case(&s, 20.0f, 30.0f, &ch, 0u, name) <= 1);
        }
    }
    /* RESCALE is right for uniform scale only: under (1,2,3) it leaves the
     * normal non-unit, and the reference shows the error GL makes. */
    double mv[16], n[3];
    s.normalize = SL_NORMALIZE_RESCALE;
    sl_reference_modelview(20.0, 30.0, (const float[3]){1, 2, 3}, mv);
    sl_reference_eye_normal(&s, mv, (float[3]){0.0f, 0.6f, 0.8f}, n);
    assert_true(fabs(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1.0) > 0.05);
    sl_reference_modelview(20.0, 30.0, (const float[3]){2, 2, 2}, mv);
    sl_reference_eye_normal(&s, mv, (float[3]){0.0f, 0.6f, 0.8f}, n);
    assert_true(fabs(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1.0) < 1e-6);
}

/* A normal longer than 1 (GL_NORMALIZE off under a shrinking scale) takes
 * (n.h)^s far past float's range: 12^90 = 1e97.  The spec's arithmetic is
 * exact: a specular colour channel of 0 adds 0 there.  Mesa's float LIT
 * gives infinity, and infinity times that 0 is NaN, which clamps to 1:
 * the departure SL_DEPARTURE_FLOAT_OVERFLOW (the spec lets float range be
 * the implementation's; the reference keeps exact arithmetic). */
static void hard_float_overflow(void **state)
{
    (void)state;
    const unsigned dep = SL_DEPARTURE_FLOAT_OVERFLOW;
    sl_scene s;
    preset("highlight", &s); /* light (-1,1,1,0), specular white */
    /* No green anywhere but in the light: ambient, diffuse and specular
     * material have none. */
    set4(s.material.ambient, 0.1f, 0.0f, 0.8f, 1.0f);
    set4(s.material.diffuse, 0.1f, 0.0f, 0.8f, 1.0f);
    set4(s.material.specular, 1.0f, 0.0f, 1.0f, 1.0f);
    s.material.shininess = 90.0f;
    s.scale[0] = s.scale[1] = s.scale[2] = 1.0f / 12.0f; /* normals 12 long */
    s.normalize = SL_NORMALIZE_OFF;
    assert_true(sl_reference_departures(&s) & dep);
    /* n along h = normalize(l + (0,0,1)): n.h = 12. */
    double h[3] = {-1.0, 1.0, 1.0 + sqrt(3.0)}, len = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    vcase c = {{0, 0, 0}, {(float)(h[0] / len), (float)(h[1] / len), (float)(h[2] / len)}, false};
    uint8_t got[4], spec[3], mesa[3];
    mesa_color(&s, 0.0f, 0.0f, &c, NULL, got);
    double mv[16], col[4];
    mesa_probe_modelview(&s, 0.0, 0.0, mv);
    mesa_probe_reference(&s, mv, &c, 0u, col);
    for (int k = 0; k < 3; k++)
        spec[k] = sl_reference_to_u8(col[k]);
    mesa_probe_reference(&s, mv, &c, dep, col);
    for (int k = 0; k < 3; k++)
        mesa[k] = sl_reference_to_u8(col[k]);
    printf("n.h = 12, shininess 90: mesa %d %d %d, spec %d %d %d, departure %d %d %d\n", got[0],
           got[1], got[2], spec[0], spec[1], spec[2], mesa[0], mesa[1], mesa[2]);
    assert_true(mesa_probe_diff_u8(got, col, false) <= 1);
    assert_int_equal(got[1], 255);           /* NaN, clamped to 1 */
    assert_int_equal(spec[1], 0);            /* exact: no green at all */
    /* With GL_NORMALIZE the normal is unit and nothing overflows. */
    s.normalize = SL_NORMALIZE_ON;
    assert_int_equal(sl_reference_departures(&s) & dep, 0);
    CHECK(&s, "n.h = 1 normalized", {{0, 0, 0}, {c.normal[0], c.normal[1], c.normal[2]}, false});
}

static void hard_denormal_and_tiny_normals(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    const float tiny[] = {1e-40f, FLT_MIN / 4, 1e-20f, 1e-30f};
    for (int nm = 0; nm < 2; nm++) {
        s.normalize = (sl_normalize_mode)nm;
        for (size_t k = 0; k < sizeof tiny / sizeof tiny[0]; k++) {
            char label[64];
            snprintf(label, sizeof label, "normal %g normalize %d", (double)tiny[k], nm);
            CHECK(&s, label, {{0, 0, 0}, {-tiny[k], tiny[k], tiny[k]}, false});
            CHECK(&s, label, {{0, 0, 0}, {0.0f, 0.0f, tiny[k]}, false});
        }
        CHECK(&s, "zero normal", {{0, 0, 0}, {0.0f, 0.0f, 0.0f}, false});
        /* Huge: the squares overflow float, GL_NORMALIZE scales by 0. */
        CHECK(&s, "huge normal", {{0, 0, 0}, {-1e30f, 1e30f, 1e30f}, false});
        CHECK(&s, "huge normal", {{0, 0, 0}, {0.0f, 0.0f, 1e30f}, false});
        CHECK(&s, "large normal", {{0, 0, 0}, {-1e15f, 1e15f, 1e15f}, false});
    }
}

/* Mesa 22.3.6 and GL_COLOR_MATERIAL: a glColor given before glBegin, after
 * glMaterial has set the tracked property again and colour material is
 * enabled once more, does not reach the material, while a glColor per
 * vertex does (Mesa skips a glColor equal to the current one, and
 * enabling colour material does not copy the current colour).  The
 * renderer works around it (render.c sets the tracked property to the
 * colour itself); the replay below makes the calls the plain way, to pin
 * Mesa's behaviour, so a change in Mesa is noticed. */
static void replay_color_material(const sl_scene *s)
{
    static const GLenum cm[] = {0, GL_AMBIENT, GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE, GL_SPECULAR,
                                GL_EMISSION};
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, s->material.ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, s->material.diffuse);
    glColorMaterial(GL_FRONT_AND_BACK, cm[s->color_material]);
    glEnable(GL_COLOR_MATERIAL);
    glColor4fv(s->color);
}

static void mesa_color_material_needs_color_per_vertex(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    set4(s.color, 0.9f, 0.3f, 0.1f, 1.0f);
    s.color_material = SL_CM_AMBIENT_AND_DIFFUSE;
    sl_scene off = s;
    off.color_material = SL_CM_OFF;
    vcase c = {{0, 0, 0}, {0.0f, 0.0f, 1.0f}, false};
    double mv[16], on_ref[4], off_ref[4];
    mesa_probe_modelview(&s, 0.0, 0.0, mv);
    mesa_probe_reference(&s, mv, &c, 0u, on_ref);
    mesa_probe_reference(&off, mv, &c, 0u, off_ref);
    uint8_t got[4];
    /* The renderer's state, its glColor before glBegin only: right. */
    const probe_options before = {true, NULL};
    mesa_color(&s, 0.0f, 0.0f, &c, &before, got);
    assert_true(mesa_probe_diff_u8(got, on_ref, false) <= 1);
    /* The plain calls: the material's own colours, as if off. */
    const probe_options replay = {true, replay_color_material};
    mesa_color(&s, 0.0f, 0.0f, &c, &replay, got);
    assert_true(mesa_probe_diff_u8(got, off_ref, false) <= 1);
    assert_true(mesa_probe_diff_u8(got, on_ref, false) > 50);
    /* A glColor per vertex after the same calls: right again. */
    const probe_options per_vertex = {false, replay_color_material};
    mesa_color(&s, 0.0f, 0.0f, &c, &per_vertex, got);
    assert_true(mesa_probe_diff_u8(got, on_ref, false) <= 1);
}

/* GL_FLAT's provoking vertex: the slides (slide 32: "color of last
 * vertex determines interior color") are right for GL_TRIANGLES, and GL
 * takes the FIRST vertex of a GL_POLYGON (spec 2.14.7, table 2.12). */
static void flat_color_of(GLenum prim, const float normals[3][3], uint8_t rgba[4])
{
    sl_scene s;
    preset("highlight", &s);
    sl_frame f = frame_of(&s, 0.0f, 0.0f);
    double mv[16], proj[16];
    mesa_probe_state(renderer, &f, VIEW, VIEW, mv, proj);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    /* The lights are placed; the triangle at eye z = 0, where diff_to's
     * reference has it (the light is directional: only n matters). */
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    const float v[3][2] = {{-3, -3}, {3, -3}, {0, 3}};
    glBegin(prim);
    for (int i = 0; i < 3; i++) {
        glNormal3fv(normals[i]);
        glVertex2fv(v[i]);
    }
    glEnd();
    glFinish();
    glReadPixels(VIEW / 2, VIEW / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
}

static int diff_to(const uint8_t got[4], const float n[3])
{
    sl_scene s;
    preset("highlight", &s);
    double nd[3] = {n[0], n[1], n[2]}, c[4];
    sl_reference_vertex_color(&s, (double[3]){0, 0, 0}, nd, false, c);
    int worst = 0;
    for (int k = 0; k < 3; k++) {
        int d = abs((int)got[k] - (int)sl_reference_to_u8(c[k]));
        worst = d > worst ? d : worst;
    }
    return worst;
}

static void flat_takes_last_vertex_of_triangle_first_of_polygon(void **state)
{
    (void)state;
    const float n[3][3] = {{0.0f, 0.0f, 1.0f}, {0.6f, 0.0f, 0.8f}, {-0.6f, 0.6f, 0.52915f}};
    uint8_t tri[4], poly[4];
    flat_color_of(GL_TRIANGLES, n, tri);
    flat_color_of(GL_POLYGON, n, poly);
    printf("GL_TRIANGLES %d %d %d  GL_POLYGON %d %d %d\n", tri[0], tri[1], tri[2], poly[0],
           poly[1], poly[2]);
    assert_true(diff_to(tri, n[2]) <= 1);
    assert_true(diff_to(tri, n[0]) > 10);
    assert_true(diff_to(poly, n[0]) <= 1);
    assert_true(diff_to(poly, n[2]) > 10);
}

/* The reference and error views of a scene without a sphere (the fan)
 * draw the scene as it is: a key in the window must not stop the lab. */
static void views_without_a_sphere_draw_the_scene(void **state)
{
    (void)state;
    sl_scene s;
    preset("fan", &s);
    sl_renderer *r = sl_renderer_create();
    assert_non_null(r);
    char err[256];
    uint8_t geo[4], ref[4], er[4];
    sl_frame f = {.scene = &s, .path = SL_DRAW_IMMEDIATE};
    assert_true(sl_render_view(r, &f, 0, 0, VIEW, VIEW, err, sizeof err));
    glReadPixels(VIEW / 2, VIEW / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, geo);
    f.view = SL_VIEW_REFERENCE;
    assert_true(sl_render_view(r, &f, 0, 0, VIEW, VIEW, err, sizeof err));
    glReadPixels(VIEW / 2, VIEW / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, ref);
    f.view = SL_VIEW_ERROR;
    assert_true(sl_render_view(r, &f, 0, 0, VIEW, VIEW, err, sizeof err));
    glReadPixels(VIEW / 2, VIEW / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, er);
    assert_memory_equal(geo, ref, 3);
    assert_memory_equal(geo, er, 3);
    sl_error_figures fig;
    assert_false(sl_render_error_figures(r, &f, VIEW, VIEW, &fig, err, sizeof err));
    assert_non_null(strstr(err, "sphere"));
    sl_renderer_destroy(r, true);
}

static const struct CMUnitTest mesa_vertex_tests[] = {
    cmocka_unit_test(views_without_a_sphere_draw_the_scene),
    cmocka_unit_test(flat_takes_last_vertex_of_triangle_first_of_polygon),
    cmocka_unit_test(directional_lecture),
    cmocka_unit_test(directional_specular),
    cmocka_unit_test(point_light),
    cmocka_unit_test(spot_light),
    cmocka_unit_test(directional_spot_and_attenuation),
    cmocka_unit_test(directional_spot_reproductions),
    cmocka_unit_test(multi_light),
    cmocka_unit_test(local_viewer),
    cmocka_unit_test(two_sided_back_faces),
    cmocka_unit_test(color_material_and_emission),
    cmocka_unit_test(hard_ndotl_zero_and_just_below),
    cmocka_unit_test(hard_shininess_0_and_128),
    cmocka_unit_test(hard_shininess_0_attenuated),
    cmocka_unit_test(hard_spot_cone_edge),
    cmocka_unit_test(hard_spot_cutoff_180_and_exponents),
    cmocka_unit_test(hard_attenuation_extremes),
    cmocka_unit_test(hard_light_at_vertex),
    cmocka_unit_test(hard_non_unit_normals),
    cmocka_unit_test(hard_float_overflow),
    cmocka_unit_test(hard_denormal_and_tiny_normals),
    cmocka_unit_test(mesa_color_material_needs_color_per_vertex),
};

int main(int argc, char **argv)
{
    if (setup(NULL) != 0)
        return 1;
    int rc = sl_test_main(argc, argv, mesa_vertex_tests,
                          sizeof mesa_vertex_tests / sizeof mesa_vertex_tests[0],
                          "mesa_vertex_tests");
    teardown(NULL);
    return rc;
}
