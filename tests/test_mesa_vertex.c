/*
 * test_mesa_vertex.c - Mesa's own vertex colours against the reference.
 *
 * Each case draws one large GL_FLAT triangle whose last vertex (the one
 * GL_FLAT takes the colour of) sits at a chosen eye-space position with a
 * chosen normal, reads back the pixel at the centre of the viewport and
 * compares it with sl_reference_vertex_color rounded to 8 bits: at most 1
 * level apart.  The projection is placed around the triangle so that any
 * position can be tested; it does not enter the lighting (eye space).
 *
 * GL state is set here with plain GL calls, not through render.c, so this
 * test measures Mesa and the reference, not the renderer.  Tests whose
 * name contains "hard" are the numerical edge cases of issue 5; each says
 * which behaviour the reference follows where Mesa and the spec differ.
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sl_test.h"
#include "shading/headless.h"
#include "shading/reference.h"
#include "shading/render.h"
#include "shading/scene.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define VIEW 16

typedef struct vcase {
    double pos[3];    /* eye-space position of the provoking vertex */
    float normal[3];  /* object-space normal given to glNormal */
    bool back;        /* wind the triangle clockwise: a back face */
} vcase;

static void set4(float *d, float a, float b, float c, float e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

static void apply_scene(const sl_scene *s)
{
    if (!s->lighting) {
        glDisable(GL_LIGHTING);
        return;
    }
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s->model_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s->local_viewer);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s->two_side);
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &s->lights[i];
        GLenum id = GL_LIGHT0 + (GLenum)i;
        if (!l->enabled) {
            glDisable(id);
            continue;
        }
        glEnable(id);
        glLightfv(id, GL_AMBIENT, l->ambient);
        glLightfv(id, GL_DIFFUSE, l->diffuse);
        glLightfv(id, GL_SPECULAR, l->specular);
        glLightfv(id, GL_POSITION, l->position);
        glLightfv(id, GL_SPOT_DIRECTION, l->spot_direction);
        glLightf(id, GL_SPOT_CUTOFF, l->spot_cutoff);
        glLightf(id, GL_SPOT_EXPONENT, l->spot_exponent);
        glLightf(id, GL_CONSTANT_ATTENUATION, l->attenuation[0]);
        glLightf(id, GL_LINEAR_ATTENUATION, l->attenuation[1]);
        glLightf(id, GL_QUADRATIC_ATTENUATION, l->attenuation[2]);
    }
    glDisable(GL_COLOR_MATERIAL);
    const sl_material *m = &s->material;
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m->ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m->diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, m->specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, m->emission);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m->shininess);
    if (s->color_material != SL_CM_OFF) {
        static const GLenum cm[] = {0, GL_AMBIENT, GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE,
                                    GL_SPECULAR, GL_EMISSION};
        glColorMaterial(GL_FRONT_AND_BACK, cm[s->color_material]);
        glEnable(GL_COLOR_MATERIAL);
    }
}

/* Column-major 4x4 inverse of an affine matrix with a 3x3 part a. */
static void inverse_affine(const double m[16], double inv[16])
{
    double a = m[0], b = m[4], c = m[8], d = m[1], e = m[5], f = m[9], g = m[2], h = m[6],
           i = m[10];
    double det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
    double r[3][3] = {
        {(e * i - f * h) / det, -(b * i - c * h) / det, (b * f - c * e) / det},
        {-(d * i - f * g) / det, (a * i - c * g) / det, -(a * f - c * d) / det},
        {(d * h - e * g) / det, -(a * h - b * g) / det, (a * e - b * d) / det},
    };
    for (int k = 0; k < 16; k++)
        inv[k] = 0.0;
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++)
            inv[col * 4 + row] = r[row][col];
    inv[15] = 1.0;
    /* No translation in the lab's modelview. */
}

/* Set by one test: give glColor only before glBegin, as render.c does. */
static bool c_outside_begin;

/* Draws the case and returns Mesa's 8-bit colour at the viewport centre. */
static void mesa_color(const sl_scene *s, const double mv[16], const vcase *c, uint8_t rgba[4])
{
    glViewport(0, 0, VIEW, VIEW);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f); /* not a lighting result: a miss shows */
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* Window around (P.x, P.y - 10): the triangle's middle, far from P. */
    glOrtho(c->pos[0] - 1.0, c->pos[0] + 1.0, c->pos[1] - 11.0, c->pos[1] - 9.0,
            -c->pos[2] - 1000.0, -c->pos[2] + 1000.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    apply_scene(s); /* lights placed under the identity: eye space */
    glShadeModel(GL_FLAT);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    if (s->normalize == SL_NORMALIZE_ON)
        glEnable(GL_NORMALIZE);
    else if (s->normalize == SL_NORMALIZE_RESCALE)
        glEnable(GL_RESCALE_NORMAL);
    double mvf[16], inv[16];
    for (int k = 0; k < 16; k++)
        mvf[k] = mv[k];
    glLoadMatrixd(mvf);
    inverse_affine(mv, inv);
    double eye[3][3] = {
        {c->pos[0] - 1000.0, c->pos[1] - 1000.0, c->pos[2]},
        {c->pos[0] + 1000.0, c->pos[1] - 1000.0, c->pos[2]},
        {c->pos[0], c->pos[1], c->pos[2]},
    };
    if (c->back) {
        double t[3] = {eye[0][0], eye[0][1], eye[0][2]};
        for (int k = 0; k < 3; k++) {
            eye[0][k] = eye[1][k];
            eye[1][k] = t[k];
        }
    }
    glColor4fv(s->color);
    glBegin(GL_TRIANGLES);
    for (int v = 0; v < 3; v++) {
        double o[3];
        for (int k = 0; k < 3; k++)
            o[k] = inv[k] * eye[v][0] + inv[4 + k] * eye[v][1] + inv[8 + k] * eye[v][2];
        /* Only the last vertex's normal matters under GL_FLAT.  The colour
         * is given per vertex: Mesa 22.3 can miss a glColor made before
         * glBegin for GL_COLOR_MATERIAL (see
         * mesa_color_material_needs_color_per_vertex). */
        glNormal3fv(c->normal);
        if (!c_outside_begin)
            glColor4fv(s->color);
        glVertex3d(o[0], o[1], o[2]);
    }
    glEnd();
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(VIEW / 2, VIEW / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    assert_int_equal(glGetError(), GL_NO_ERROR);
}

/* Largest channel difference (RGB) between Mesa and the reference. */
static int compare_case(const sl_scene *s, const double mv[16], const vcase *c, const char *label)
{
    uint8_t got[4];
    mesa_color(s, mv, c, got);
    double n[3], col[4];
    sl_reference_eye_normal(s, mv, c->normal, n);
    sl_reference_vertex_color(s, c->pos, n, c->back, col);
    int worst = 0;
    uint8_t want[3];
    for (int k = 0; k < 3; k++) {
        want[k] = sl_reference_to_u8(col[k]);
        int d = abs((int)got[k] - (int)want[k]);
        if (d > worst)
            worst = d;
    }
    if (worst > 1 || getenv("SL_VERBOSE"))
        printf("%-40s mesa %3d %3d %3d  reference %3d %3d %3d (%.4f %.4f %.4f)  diff %d\n",
               label, got[0], got[1], got[2], want[0], want[1], want[2], col[0], col[1], col[2],
               worst);
    return worst;
}

static const double identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

static sl_headless *ctx;

static int setup(void **state)
{
    (void)state;
    char err[256];
    ctx = sl_headless_create(VIEW, VIEW, err, sizeof err);
    if (!ctx) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    sl_headless_destroy(ctx);
    return 0;
}

/* Runs a case, asserting the 1-level bound, under the identity. */
#define CHECK(s, label, ...)                                                            \
    do {                                                                                \
        vcase c_ = __VA_ARGS__;                                                         \
        assert_true(compare_case((s), identity, &c_, (label)) <= 1);                    \
    } while (0)

/* True when the reference's 8-bit colour jumps by more than a level
 * within 1e-5 of the case's normal: the sweep has landed on a
 * discontinuity of the equation (n.l = 0 with shininess 0, where the
 * specular steps from 0 to 1), where float (Mesa) and double (reference)
 * may take different sides.  The exact jumps are hard cases of their own
 * below, with inputs that are exact in float. */
static bool near_jump(const sl_scene *s, const double mv[16], const vcase *c)
{
    double n[3], col[4];
    sl_reference_eye_normal(s, mv, c->normal, n);
    sl_reference_vertex_color(s, c->pos, n, c->back, col);
    for (int k = 0; k < 6; k++) {
        double m[3] = {n[0], n[1], n[2]}, o[4];
        m[k / 2] += k % 2 ? 1e-5 : -1e-5;
        sl_reference_vertex_color(s, c->pos, m, c->back, o);
        for (int ch = 0; ch < 3; ch++)
            if (abs((int)sl_reference_to_u8(o[ch]) - (int)sl_reference_to_u8(col[ch])) > 1)
                return true;
    }
    return false;
}

/* A sweep of normals over the hemisphere facing the viewer and beyond. */
static void sweep(const sl_scene *s, const double mv[16], const double pos[3], const char *name)
{
    int worst = 0, skipped = 0;
    for (int i = 0; i <= 12; i++)
        for (int j = 0; j < 12; j++) {
            double th = i * M_PI / 12.0, ph = j * M_PI / 6.0;
            vcase c = {{pos[0], pos[1], pos[2]},
                       {(float)(sin(th) * cos(ph)), (float)(sin(th) * sin(ph)), (float)cos(th)},
                       false};
            char label[128];
            snprintf(label, sizeof label, "%.90s th=%d ph=%d", name, i, j);
            if (near_jump(s, mv, &c)) {
                if (getenv("SL_VERBOSE"))
                    printf("%-40s skipped: on a jump of the equation\n", label);
                skipped++;
                continue;
            }
            int d = compare_case(s, mv, &c, label);
            if (d > worst)
                worst = d;
        }
    /* At most one ring of the sweep (12 of its 156 normals, the equator
     * when the light is on the axis) may sit on a jump. */
    assert_true(skipped <= 12);
    assert_true(worst <= 1);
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
    sweep(&s, identity, (double[3]){0.3, -0.2, 0.9}, "lecture");
}

static void directional_specular(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    sweep(&s, identity, (double[3]){0.0, 0.0, 1.0}, "highlight");
    s.material.shininess = 5.0f;
    sweep(&s, identity, (double[3]){0.0, 0.0, 1.0}, "shininess 5");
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
    sweep(&s, identity, (double[3]){0.2, 0.4, 0.6}, "point");
    s.lights[0].attenuation[0] = 1.0f;
    s.lights[0].attenuation[1] = 0.0f;
    s.lights[0].attenuation[2] = 0.0f;
    sweep(&s, identity, (double[3]){-0.5, 0.1, 0.3}, "point unattenuated");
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

/* A directional light (w = 0) with a cone and attenuation set: GL 2.1's
 * spot factor would apply to it, Mesa computes neither for directional
 * lights, and the reference follows Mesa. */
static void directional_ignores_spot_and_attenuation(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    sl_light *l = &s.lights[0];
    l->spot_direction[0] = 1.0f;
    l->spot_direction[1] = -1.0f;
    l->spot_direction[2] = -1.0f;
    l->spot_cutoff = 30.0f;
    l->spot_exponent = 5.0f;
    l->attenuation[0] = 2.0f;
    l->attenuation[2] = 1.0f;
    sweep(&s, identity, (double[3]){0.5, 0.5, 0.5}, "directional with a cone");
    sl_scene plain;
    preset("highlight", &plain);
    double n[3] = {-0.5, 0.5, 0.7}, a[4], b[4];
    sl_reference_vertex_color(&s, (double[3]){0, 0, 0}, n, false, a);
    sl_reference_vertex_color(&plain, (double[3]){0, 0, 0}, n, false, b);
    assert_true(fabs(a[0] - b[0]) < 1e-12 && fabs(a[2] - b[2]) < 1e-12);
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
    sweep(&s, identity, (double[3]){0.1, 0.2, 0.8}, "multi");
}

static void local_viewer(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    s.local_viewer = true;
    sweep(&s, identity, (double[3]){0.4, -0.3, -2.0}, "local viewer");
    sl_scene p = point_scene();
    p.local_viewer = true;
    sweep(&p, identity, (double[3]){-0.4, 0.3, -1.0}, "local viewer point");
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
        sweep(&s, identity, (double[3]){0.0, 0.0, 0.0}, names[m]);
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
    sweep(&s, identity, (double[3]){0, 0, 0}, "shininess 0 directional");
    s.material.shininess = 128.0f;
    sweep(&s, identity, (double[3]){0, 0, 0}, "shininess 128");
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
        assert_true(compare_case(&s, identity, &c, label) <= 1);
    }
}

/* Shininess 0 with attenuation or a spotlight: Mesa's program takes
 * another path than the degenerate LIT, and its specular factor is
 * (n.l)^(n.l), not 1 as the spec's (n.h)^0 = 1 says.  The reference
 * follows Mesa; this test pins both the agreement and the difference. */
static void hard_shininess_0_attenuated(void **state)
{
    (void)state;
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
    /* Unattenuated positional light: the degenerate LIT, factor 1. */
    sweep(&s, identity, (double[3]){0, 0, 0}, "shininess 0 point");
    s.lights[0].attenuation[0] = 1.25f;
    sweep(&s, identity, (double[3]){0, 0, 0}, "shininess 0 attenuated");
    sl_scene sp = spot_scene(60.0f, 0.0f);
    sp.material = s.material;
    sp.lights[0].attenuation[0] = 1.0f;
    sp.lights[0].attenuation[1] = 0.0f;
    sp.lights[0].attenuation[2] = 0.0f;
    memcpy(sp.lights[0].ambient, s.lights[0].ambient, sizeof sp.lights[0].ambient);
    memcpy(sp.lights[0].diffuse, s.lights[0].diffuse, sizeof sp.lights[0].diffuse);
    memcpy(sp.lights[0].specular, s.lights[0].specular, sizeof sp.lights[0].specular);
    memcpy(sp.model_ambient, s.model_ambient, sizeof sp.model_ambient);
    sweep(&sp, identity, (double[3]){0, 0, 0}, "shininess 0 spot");
    /* The jump itself, exact in float: l = (0,0,1), n.l = 0 and 1e-30. */
    CHECK(&sp, "shininess 0 spot n.l = 0", {{0, 0, 0}, {1.0f, 0.0f, 0.0f}, false});
    CHECK(&sp, "shininess 0 spot n.l = 1e-30", {{0, 0, 0}, {1.0f, 0.0f, 1e-30f}, false});
    CHECK(&sp, "shininess 0 spot n.l = 0.3679", {{0, 0, 0}, {0.92987f, 0.0f, 0.36788f}, false});
    /* Where Mesa and the spec part: at n.l = 1/e the spec's factor is 1,
     * Mesa's (1/e)^(1/e) = 0.692; the reference takes Mesa's. */
    double n[3] = {0.92987, 0.0, 0.36788}, c[4];
    sl_reference_vertex_color(&sp, (double[3]){0, 0, 0}, n, false, c);
    assert_true(fabs(c[0] - pow(0.36788, 0.36788)) < 1e-3);
    assert_true(c[0] < 0.7);
}

static void hard_spot_cone_edge(void **state)
{
    (void)state;
    sl_scene s = spot_scene(90.0f, 1.0f);
    set4(s.lights[0].position, 0.0f, 0.0f, 0.0f, 1.0f);
    /* Exactly on the 90 degree cone: -l.s = 0.  Mesa keeps cos(90) as
     * the float 6.1e-17 and compares strictly, so the point is dark (the
     * global ambient alone); the spec's exact reading, cos 90 = 0 and
     * ">=", lights it: (0)^1 = 0 here, but at exponent 0 the full light.
     * The comparison itself shows at cutoff 0 below, where cos 0 = 1 is
     * exact and ">=" would light the axis. */
    CHECK(&s, "cutoff 90 on edge", {{1.0, 0.0, 0.0}, {-1.0f, 0.0f, 0.0f}, false});
    CHECK(&s, "cutoff 90 just inside", {{1.0, 0.0, -1e-3}, {-1.0f, 0.0f, 0.0f}, false});
    CHECK(&s, "cutoff 90 just outside", {{1.0, 0.0, 1e-3}, {-1.0f, 0.0f, 0.0f}, false});
    s.lights[0].spot_exponent = 0.0f;
    CHECK(&s, "cutoff 90 exp 0 on edge", {{1.0, 0.0, 0.0}, {-1.0f, 0.0f, 0.0f}, false});
    CHECK(&s, "cutoff 90 exp 0 just inside", {{1.0, 0.0, -1e-3}, {-1.0f, 0.0f, 0.0f}, false});
    /* The difference that matters: exponent 0 on the edge is dark in
     * Mesa (and the reference), fully lit by the spec's exact reading. */
    double n[3] = {-1, 0, 0}, on[4], inside[4];
    sl_reference_vertex_color(&s, (double[3]){1, 0, 0}, n, false, on);
    sl_reference_vertex_color(&s, (double[3]){1, 0, -1e-3}, n, false, inside);
    assert_true(inside[0] - on[0] > 0.3);
    /* Cutoff 0: a cone of no width, dark even on its axis, where
     * -l.s = 1 = cos 0 exactly: strict ">" (Mesa's SLT), not ">=". */
    sl_scene z = spot_scene(0.0f, 0.0f);
    CHECK(&z, "cutoff 0 on axis", {{0.0, 0.0, 0.0}, {0.0f, 0.0f, 1.0f}, false});
}

static void hard_spot_cutoff_180_and_exponents(void **state)
{
    (void)state;
    for (int e = 0; e <= 1; e++) {
        float exponent = e ? 128.0f : 0.0f;
        char name[64];
        sl_scene s = spot_scene(180.0f, exponent);
        snprintf(name, sizeof name, "cutoff 180 exp %g", (double)exponent);
        sweep(&s, identity, (double[3]){0.5, 0.5, 0.0}, name);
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

static void scaled(float sx, float sy, float sz, double mv[16])
{
    float sc[3] = {sx, sy, sz};
    sl_reference_modelview(20.0, 30.0, sc, mv);
}

static void hard_non_unit_normals(void **state)
{
    (void)state;
    sl_scene s;
    preset("highlight", &s);
    double mv[16];
    const char *modes[] = {"off", "normalize", "rescale"};
    const float scales[][3] = {{1, 1, 1}, {2, 2, 2}, {0.5f, 0.5f, 0.5f}, {1, 2, 3}, {3, 1, 0.25f}};
    for (int nm = 0; nm < 3; nm++) {
        s.normalize = (sl_normalize_mode)nm;
        for (size_t k = 0; k < sizeof scales / sizeof scales[0]; k++) {
            scaled(scales[k][0], scales[k][1], scales[k][2], mv);
            char name[80];
            snprintf(name, sizeof name, "%s scale %g,%g,%g", modes[nm], (double)scales[k][0],
                     (double)scales[k][1], (double)scales[k][2]);
            sweep(&s, mv, (double[3]){0, 0, 0}, name);
            /* A normal of length 2 and one of length 0.5. */
            vcase c2 = {{0, 0, 0}, {0.6f, 0.8f, 1.6f}, false};
            vcase ch = {{0, 0, 0}, {-0.15f, 0.2f, 0.4f}, false};
            assert_true(compare_case(&s, mv, &c2, name) <= 1);
            assert_true(compare_case(&s, mv, &ch, name) <= 1);
        }
    }
    /* RESCALE is right for uniform scale only: under (1,2,3) it leaves the
     * normal non-unit, and the reference shows the error GL makes. */
    scaled(1, 2, 3, mv);
    s.normalize = SL_NORMALIZE_RESCALE;
    double n[3];
    sl_reference_eye_normal(&s, mv, (float[3]){0.0f, 0.6f, 0.8f}, n);
    assert_true(fabs(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1.0) > 0.05);
    scaled(2, 2, 2, mv);
    sl_reference_eye_normal(&s, mv, (float[3]){0.0f, 0.6f, 0.8f}, n);
    assert_true(fabs(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1.0) < 1e-6);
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
 * glMaterial has set the tracked property again (the order render.c uses
 * every frame), does not reach the material here, while a glColor per
 * vertex does.  In shading-render the first frame is right and the second
 * is not (--frames 2 draws the material's colour).  Pinned so a change in
 * Mesa, or in the lab's way of giving the colour, is noticed. */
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
    c_outside_begin = true;
    int as_if_off = compare_case(&off, identity, &c, "glColor before glBegin, as cm off");
    int as_on = compare_case(&s, identity, &c, "glColor before glBegin, as cm on");
    c_outside_begin = false;
    assert_true(as_if_off <= 1);
    assert_true(as_on > 50);
    assert_true(compare_case(&s, identity, &c, "glColor per vertex") <= 1);
}

/* GL_FLAT's provoking vertex: the slides (slide 32: "color of last
 * vertex determines interior color") are right for GL_TRIANGLES, and GL
 * takes the FIRST vertex of a GL_POLYGON (spec 2.14.7, table 2.12). */
static void flat_color_of(GLenum prim, const float normals[3][3], uint8_t rgba[4])
{
    sl_scene s;
    preset("highlight", &s);
    glViewport(0, 0, VIEW, VIEW);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    apply_scene(&s);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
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
    assert_true(sl_render(r, &f, 0, 0, VIEW, VIEW, err, sizeof err));
    glReadPixels(VIEW / 2, VIEW / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, geo);
    f.view = SL_VIEW_REFERENCE;
    assert_true(sl_render(r, &f, 0, 0, VIEW, VIEW, err, sizeof err));
    glReadPixels(VIEW / 2, VIEW / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, ref);
    f.view = SL_VIEW_ERROR;
    assert_true(sl_render(r, &f, 0, 0, VIEW, VIEW, err, sizeof err));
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
    cmocka_unit_test(directional_ignores_spot_and_attenuation),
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
