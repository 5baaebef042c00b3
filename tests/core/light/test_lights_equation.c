/* test_lights_equation.c - every preset and example scene file renders
 * what GL's lighting equation says, checked by hand with numbers.
 *
 * At depth >= 1 the subdivided icosahedron has a vertex at exactly
 * (0,0,1): the midpoint of the edge from (-X,0,Z) to (X,0,Z).  In a
 * 513x513 image the centre pixel's centre is x = y = 0 exactly (pixel 256
 * spans [-1.5 + 256 * 3/513, -1.5 + 257 * 3/513]), so with no rotation
 * that pixel shows the colour GL computed at that vertex, with no
 * interpolation.  The test evaluates the fixed-function equation (OpenGL
 * 2.1 section 2.14.1, with the Blinn half vector, docs/design.md) at
 * p = (0,0,1) scaled by the model's glScalef, n = the inverse transpose
 * of the scale applied to (0,0,1), in double, and compares with the
 * pixel to one level of 255, and with the reference's colour of that
 * vertex (reference.h) to 1e-6.  A scene where Mesa departs from the
 * specification (sl_reference_departures) is checked against the
 * equation through the reference only, and Mesa's pixel must show the
 * departure. */
#include "sl_test.h"

#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "platform/headless.h"
#include "core/image/image.h"
#include "core/light/reference.h"
#include "gl/render.h"
#include "core/scene/scene.h"
#include "core/formats/state_file.h"

#define SIZE 513

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void unit3(double *v)
{
    double l = sqrt(dot3(v, v));
    if (l > 0.0)
        for (int i = 0; i < 3; i++)
            v[i] /= l;
}

/* GL's colour at the vertex (0,0,1) of the unrotated model, RGB in [0,1],
 * in coordinates centred on the sphere: the world frame's, the camera at
 * home, 6 units up +z (docs/design.md). */
static void gl_equation(const sl_scene *s, double out[3])
{
    double p[3] = {0.0, 0.0, s->scale[2]};
    /* Normals go through the inverse transpose of the modelview: for
     * glScalef(a,b,c) that divides by the scale; (0,0,1) -> (0,0,1/c). */
    double n[3] = {0.0, 0.0, 1.0 / s->scale[2]};
    if (s->normalize != SL_NORMALIZE_OFF) {
        /* RESCALE uses the third row of the inverse modelview, which for
         * a scale is (0,0,1/c): the same as normalizing this normal. */
        unit3(n);
    }
    sl_material m = s->material;
    float *tracked[2] = {NULL, NULL};
    switch (s->color_material) {
    case SL_CM_AMBIENT: tracked[0] = m.ambient; break;
    case SL_CM_DIFFUSE: tracked[0] = m.diffuse; break;
    case SL_CM_AMBIENT_AND_DIFFUSE: tracked[0] = m.ambient; tracked[1] = m.diffuse; break;
    case SL_CM_SPECULAR: tracked[0] = m.specular; break;
    case SL_CM_EMISSION: tracked[0] = m.emission; break;
    default: break;
    }
    for (int t = 0; t < 2; t++)
        if (tracked[t])
            memcpy(tracked[t], s->color, sizeof s->color);
    for (int c = 0; c < 3; c++)
        out[c] = m.emission[c] + s->model_ambient[c] * m.ambient[c];
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &s->lights[i];
        if (!l->enabled)
            continue;
        double L[3], att = 1.0, spot = 1.0;
        if (l->position[3] != 0.0f) {
            double q[3];
            for (int k = 0; k < 3; k++)
                q[k] = l->position[k] / l->position[3] - p[k];
            double d = sqrt(dot3(q, q));
            memcpy(L, q, sizeof L);
            unit3(L);
            /* Distance attenuation: positional lights only. */
            att = 1.0 / (l->attenuation[0] + l->attenuation[1] * d + l->attenuation[2] * d * d);
        } else {
            for (int k = 0; k < 3; k++)
                L[k] = l->position[k];
            unit3(L);
        }
        /* The spot factor: every light, directional ones too (spec
         * 2.14.1; for w = 0, VP is the light's own direction).  Inside
         * where -l.s >= cos(cutoff). */
        if (l->spot_cutoff != 180.0f) {
            double sd[3] = {l->spot_direction[0], l->spot_direction[1], l->spot_direction[2]};
            unit3(sd);
            double cosang = -dot3(L, sd);
            spot = cosang >= cos(l->spot_cutoff * 3.14159265358979323846 / 180.0)
                       ? pow(cosang, l->spot_exponent)
                       : 0.0;
        }
        double ndotl = dot3(n, L);
        double V[3] = {0.0, 0.0, 1.0};
        if (s->local_viewer) {
            /* The local viewer's direction to the eye at (0,0,6). */
            for (int k = 0; k < 3; k++)
                V[k] = (k == 2 ? 6.0 : 0.0) - p[k];
            unit3(V);
        }
        double H[3] = {L[0] + V[0], L[1] + V[1], L[2] + V[2]};
        unit3(H);
        double ndoth = dot3(n, H);
        double spec = 0.0;
        /* (n.h)^0 = 1 wherever n.l > 0, whatever the light. */
        if (ndotl > 0.0)
            spec = m.shininess == 0.0f ? 1.0 : pow(ndoth > 0.0 ? ndoth : 0.0, m.shininess);
        for (int c = 0; c < 3; c++)
            out[c] += att * spot *
                      (l->ambient[c] * m.ambient[c] + (ndotl > 0.0 ? ndotl : 0.0) * l->diffuse[c] * m.diffuse[c] +
                       spec * l->specular[c] * m.specular[c]);
    }
    for (int c = 0; c < 3; c++)
        out[c] = out[c] < 0.0 ? 0.0 : out[c] > 1.0 ? 1.0 : out[c];
}

static void centre_pixel(const sl_scene *s, int depth, unsigned char rgb[3])
{
    char err[512];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    assert_non_null(r);
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = s;
    f.depth = depth;
    f.path = SL_DRAW_DLIST;
    if (!sl_render(r, &f, 0, 0, SIZE, SIZE, err, sizeof err))
        fail_msg("%s", err);
    sl_image img = {0};
    assert_true(sl_headless_read(ctx, &img, err, sizeof err));
    size_t at = 3 * ((size_t)(SIZE / 2) * SIZE + SIZE / 2);
    memcpy(rgb, img.pixels + at, 3);
    sl_image_free(&img);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* The reference's colour at the same vertex: the reference's own
 * modelview, lights and normal transform, for the unrotated model and the
 * camera at home (the vertex is at (0,0,c - 6) in eye space). */
static void reference_at_centre(const sl_scene *s, double out[3])
{
    const sl_camera home = {SL_PROJ_ORTHO, 0.0f, 0.0f};
    double mv[16], n[3], c[4];
    sl_scene es;
    sl_reference_eye_scene(s, &home, 0.0, 0.0, &es);
    sl_reference_modelview_camera(&home, 0.0, 0.0, s->scale, mv);
    sl_reference_eye_normal(&es, mv, (const float[3]){0.0f, 0.0f, 1.0f}, n);
    const double p[3] = {0.0, 0.0, s->scale[2] - SL_CAMERA_DISTANCE};
    sl_reference_vertex_color(&es, p, n, false, c);
    memcpy(out, c, 3 * sizeof *out);
}

static void check_scene(const sl_scene *s, const char *what)
{
    double want[3], ref[3];
    gl_equation(s, want);
    reference_at_centre(s, ref);
    for (int c = 0; c < 3; c++)
        /* Two double evaluations of one equation: 1e-6 is far above
         * their rounding and far below a level (3.9e-3). */
        if (fabs(ref[c] - want[c]) > 1e-6)
            fail_msg("%s: the reference gives (%.6f,%.6f,%.6f) at the centre vertex, the "
                     "equation (%.6f,%.6f,%.6f)",
                     what, ref[0], ref[1], ref[2], want[0], want[1], want[2]);
    if (sl_reference_departures(s) != 0) {
        /* Mesa departs here (reference.h): it must show at the pixel. */
        unsigned char got[3];
        centre_pixel(s, 1, got);
        double worst = 0.0;
        for (int c = 0; c < 3; c++)
            worst = fmax(worst, fabs(got[c] - want[c] * 255.0));
        if (worst <= 1.0)
            fail_msg("%s: Mesa's centre pixel (%d,%d,%d) follows the specification; the listed "
                     "departure '%s' has gone",
                     what, got[0], got[1], got[2], sl_reference_departure_name(s));
        return;
    }
    for (int depth = 1; depth <= 5; depth += 4) {
        unsigned char got[3];
        centre_pixel(s, depth, got);
        for (int c = 0; c < 3; c++) {
            double w = want[c] * 255.0;
            if (fabs(got[c] - w) > 1.0)
                fail_msg("%s depth %d: centre pixel (%d,%d,%d), the equation gives (%.2f,%.2f,%.2f)",
                         what, depth, got[0], got[1], got[2], want[0] * 255.0, want[1] * 255.0,
                         want[2] * 255.0);
        }
    }
}

static void check_preset(const char *name)
{
    sl_scene s;
    assert_true(sl_scene_preset(name, &s));
    check_scene(&s, name);
}

#define PRESET_TEST(fn, name)        \
    static void fn(void **state)     \
    {                                \
        (void)state;                 \
        check_preset(name);          \
    }

PRESET_TEST(lecture, "lecture")
PRESET_TEST(slide4, "slide4")
PRESET_TEST(highlight, "highlight")
PRESET_TEST(ambient, "ambient")
PRESET_TEST(directional, "directional")
PRESET_TEST(point, "point")
PRESET_TEST(attenuation, "attenuation")
PRESET_TEST(spot, "spot")
PRESET_TEST(spot_edge, "spot-edge")
PRESET_TEST(spot_outside, "spot-outside")
PRESET_TEST(slide24, "slide24")
PRESET_TEST(two_lights, "two-lights")
PRESET_TEST(color_material, "color-material")
PRESET_TEST(norm_uniform_off, "norm-uniform-off")
PRESET_TEST(norm_uniform_rescale, "norm-uniform-rescale")
PRESET_TEST(norm_uniform_normalize, "norm-uniform-normalize")
PRESET_TEST(norm_nonuniform_off, "norm-nonuniform-off")
PRESET_TEST(norm_nonuniform_rescale, "norm-nonuniform-rescale")
PRESET_TEST(norm_nonuniform_normalize, "norm-nonuniform-normalize")

/* The fan has no lighting.  With GL_SMOOTH the centre pixel is the
 * centre vertex's white.  A pixel inside the first triangle (centre,
 * i = 0 black, i = 1 blue), at radius 0.5 and 22.5 degrees, is pure blue
 * with GL_FLAT (the last vertex's colour, slide 32) and a blend with
 * GL_SMOOTH. */
static void fan_pixel(const char *preset, int row, int col, unsigned char rgb[3])
{
    sl_scene s;
    assert_true(sl_scene_preset(preset, &s));
    char err[512];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s;
    f.path = SL_DRAW_DLIST;
    assert_true(sl_render(r, &f, 0, 0, SIZE, SIZE, err, sizeof err));
    sl_image img = {0};
    assert_true(sl_headless_read(ctx, &img, err, sizeof err));
    memcpy(rgb, img.pixels + 3 * ((size_t)row * SIZE + col), 3);
    sl_image_free(&img);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* (0.5 cos 22.5, 0.5 sin 22.5) = (0.462, 0.191): column (x + 1.5) / 3 *
 * 513 = 335, row from the top (1.5 - y) / 3 * 513 = 223. */
#define FAN_ROW 223
#define FAN_COL 335

static void fan_smooth_centre_is_white(void **state)
{
    (void)state;
    unsigned char c[3], p[3];
    fan_pixel("fan-smooth", SIZE / 2, SIZE / 2, c);
    assert_true(c[0] == 255 && c[1] == 255 && c[2] == 255);
    fan_pixel("fan-smooth", FAN_ROW, FAN_COL, p);
    if (p[0] == 0 && p[1] == 0 && p[2] == 255)
        fail_msg("smooth fan is pure blue inside its first triangle");
    /* A blend of white, black and blue: red = green, blue above them. */
    assert_true(p[0] == p[1] && p[2] > p[0] && p[0] > 0);
}

static void fan_flat_takes_the_last_vertex_colour(void **state)
{
    (void)state;
    unsigned char p[3];
    fan_pixel("fan-flat", FAN_ROW, FAN_COL, p);
    if (!(p[0] == 0 && p[1] == 0 && p[2] == 255))
        fail_msg("flat fan's first triangle is (%d,%d,%d), not its last vertex's blue", p[0], p[1],
                 p[2]);
}

/* The numbers the equation gives for two presets, written out, so the
 * evaluator above is itself checked against a hand calculation. */
static void hand_numbers(void **state)
{
    (void)state;
    sl_scene s;
    double c[3];
    /* lecture: n = l = (0,0,1): 0.2*0.8 + 0.2*0.8 + 1*0.8 = 1.12 -> 1 in
     * red; green 0.2*0.6*2 + 0.6 = 0.84; blue 0.2*0.4*2 + 0.4 = 0.56. */
    assert_true(sl_scene_preset("lecture", &s));
    gl_equation(&s, c);
    assert_true(fabs(c[0] - 1.0) < 1e-6 && fabs(c[1] - 0.84) < 1e-6 && fabs(c[2] - 0.56) < 1e-6);
    /* ambient: 0.5 * (0.8, 0.6, 0.4). */
    assert_true(sl_scene_preset("ambient", &s));
    gl_equation(&s, c);
    assert_true(fabs(c[0] - 0.4) < 1e-6 && fabs(c[1] - 0.3) < 1e-6 && fabs(c[2] - 0.2) < 1e-6);
    /* spot-outside: the light adds nothing, not even its ambient, so
     * only 0.2 * (0.1, 0.5, 0.8) is left. */
    assert_true(sl_scene_preset("spot-outside", &s));
    gl_equation(&s, c);
    assert_true(fabs(c[0] - 0.02) < 1e-6 && fabs(c[1] - 0.1) < 1e-6 && fabs(c[2] - 0.16) < 1e-6);
}

/* Scenes written as scene files, the way a student gives them: GL's
 * defaults for everything left out. */
static sl_scene scene_text(const char *text)
{
    sl_scene s;
    char err[256];
    if (!sl_scene_load_text("inline.ini", text, strlen(text), &s, err, sizeof err))
        fail_msg("%s", err);
    return s;
}

/* Directional spotlights (w = 0 with a cone): the spot factor applies.
 * On GL's default material (ambient 0.2, diffuse 0.8, no specular) and
 * global ambient 0.2: */
#define DIRECTIONAL_SPOT_OUTSIDE \
    "[light0]\nposition = 0 0 1 0\nspot_cutoff = 30\nspot_direction = 1 0 0\n"
#define DIRECTIONAL_SPOT_EXPONENT                                                        \
    "[light0]\nposition = 0 0 1 0\nspot_cutoff = 60\nspot_exponent = 20\n" \
    "spot_direction = 0.3 0 -1\n"

static void directional_spot_outside(void **state)
{
    (void)state;
    sl_scene s = scene_text(DIRECTIONAL_SPOT_OUTSIDE);
    /* -l.s = 0 < cos 30: the light adds nothing, not even its ambient;
     * 0.2 * 0.2 = 0.04 is left (10 of 255).  Without the spot factor the
     * diffuse 0.8 would come in: 0.84 (214). */
    double c[3];
    gl_equation(&s, c);
    assert_true(fabs(c[0] - 0.04) < 1e-6 && fabs(c[1] - 0.04) < 1e-6 && fabs(c[2] - 0.04) < 1e-6);
    check_scene(&s, "directional spot, outside its cone");
}

static void directional_spot_exponent(void **state)
{
    (void)state;
    sl_scene s = scene_text(DIRECTIONAL_SPOT_EXPONENT);
    /* -l.s = 1/sqrt(1.09) = 0.9578 > cos 60: 0.04 + 0.8 * 1.09^-10 =
     * 0.3779 (96 of 255). */
    double c[3];
    gl_equation(&s, c);
    assert_true(fabs(c[0] - (0.04 + 0.8 * pow(1.09, -10.0))) < 1e-6);
    check_scene(&s, "directional spot, exponent 20");
}

/* Shininess 0 with a light Mesa attenuates: the spec's specular factor is
 * 1 where n.l > 0, Mesa's (n.l)^(n.l) (reference.h, the departure
 * shininess-0-attenuated).  Specular only: at the centre vertex n.l =
 * 1/sqrt(2). */
static void shininess_0_attenuated(void **state)
{
    (void)state;
    sl_scene s = scene_text("[material]\nambient = 0 0 0 1\ndiffuse = 0 0 0 1\n"
                            "specular = 1 1 1 1\nshininess = 0\n"
                            "[light0]\nposition = 1 0 2 1\nattenuation = 1 0.1 0\n");
    /* 1 / (1 + 0.1 sqrt 2) = 0.8761 of the white specular (223). */
    double c[3];
    gl_equation(&s, c);
    assert_true(fabs(c[0] - 1.0 / (1.0 + 0.1 * sqrt(2.0))) < 1e-6);
    check_scene(&s, "shininess 0, attenuated point light");
    assert_true(sl_reference_departures(&s) & SL_DEPARTURE_SHININESS_0);
}

static void shininess_0_spot(void **state)
{
    (void)state;
    sl_scene s = scene_text("[material]\nambient = 0 0 0 1\ndiffuse = 0 0 0 1\n"
                            "specular = 1 1 1 1\nshininess = 0\n"
                            "[light0]\nposition = 1 0 1 0\nspot_cutoff = 60\n"
                            "spot_direction = -1 0 -1\n");
    /* A directional spot along its own axis: spot factor 1, specular 1. */
    double c[3];
    gl_equation(&s, c);
    assert_true(fabs(c[0] - 1.0) < 1e-6);
    check_scene(&s, "shininess 0, directional spot");
    assert_true(sl_reference_departures(&s) & SL_DEPARTURE_SHININESS_0);
}

/* A negative control: the check must notice a light that GL did not
 * get.  The equation of the two-lights scene against the image of light
 * 0 alone must differ by more than a level. */
static void negative_missing_light_is_seen(void **state)
{
    (void)state;
    sl_scene both, one;
    assert_true(sl_scene_preset("two-lights", &both));
    one = both;
    one.lights[1].enabled = false;
    double want[3];
    gl_equation(&both, want);
    unsigned char got[3];
    centre_pixel(&one, 3, got);
    double worst = 0.0;
    for (int c = 0; c < 3; c++)
        worst = fmax(worst, fabs(got[c] - want[c] * 255.0));
    assert_true(worst > 10.0);
}

/* Every example scene file in scenes/ (the fan has no lighting to check). */
static void scene_files(void **state)
{
    (void)state;
    DIR *d = opendir(SL_SOURCE_DIR "/scenes");
    assert_non_null(d);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        size_t len = strlen(e->d_name);
        if (len < 5 || strcmp(e->d_name + len - 4, ".ini") != 0)
            continue;
        char path[512], err[512];
        snprintf(path, sizeof path, "%s/scenes/%s", SL_SOURCE_DIR, e->d_name);
        sl_scene s;
        if (!sl_scene_load_file(path, &s, err, sizeof err))
            fail_msg("%s", err);
        if (s.object == SL_OBJECT_FAN)
            continue;
        check_scene(&s, e->d_name);
        n++;
    }
    closedir(d);
    assert_true(n >= 4);
}

static const struct CMUnitTest lights_equation_tests[] = {
    cmocka_unit_test(hand_numbers),
    cmocka_unit_test(directional_spot_outside),
    cmocka_unit_test(directional_spot_exponent),
    cmocka_unit_test(shininess_0_attenuated),
    cmocka_unit_test(shininess_0_spot),
    cmocka_unit_test(negative_missing_light_is_seen),
    cmocka_unit_test(lecture),
    cmocka_unit_test(slide4),
    cmocka_unit_test(highlight),
    cmocka_unit_test(ambient),
    cmocka_unit_test(directional),
    cmocka_unit_test(point),
    cmocka_unit_test(attenuation),
    cmocka_unit_test(spot),
    cmocka_unit_test(spot_edge),
    cmocka_unit_test(spot_outside),
    cmocka_unit_test(slide24),
    cmocka_unit_test(two_lights),
    cmocka_unit_test(color_material),
    cmocka_unit_test(norm_uniform_off),
    cmocka_unit_test(norm_uniform_rescale),
    cmocka_unit_test(norm_uniform_normalize),
    cmocka_unit_test(norm_nonuniform_off),
    cmocka_unit_test(norm_nonuniform_rescale),
    cmocka_unit_test(norm_nonuniform_normalize),
    cmocka_unit_test(scene_files),
    cmocka_unit_test(fan_smooth_centre_is_white),
    cmocka_unit_test(fan_flat_takes_the_last_vertex_colour),
};

SL_TEST_MAIN(lights_equation_tests)
