/*
 * test_reference.c - the reference module against a second, deliberately
 * plain implementation written here, and its pieces one by one.
 *
 * The plain implementation knows only the spec's equation (2.14.1) with
 * the Blinn half vector and the unit sphere in eye space: rotating a unit
 * sphere changes none of its visible points or normals, and the normal at
 * an eye-space point is the point.  It shares no code with reference.c,
 * so an error in either shows as a difference.
 *
 * Over 500 lines: the plain implementation is part of the test, and the
 * reference's pieces are tested beside it.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "sl_test.h"
#include "core/lab/lab.h"
#include "core/image/png.h"
#include "core/light/reference.h"
#include "core/scene/scene.h"
#include "core/formats/state_file.h"

/* --- the plain implementation --------------------------------------- */

static double plain_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void plain_unit(double v[3])
{
    double d = sqrt(plain_dot(v, v));
    v[0] /= d;
    v[1] /= d;
    v[2] /= d;
}

/* Spec 2.14.1 for one point of the unit sphere, no color material, front
 * face, everything in world coordinates (centred on the sphere): the
 * lights already in the world (plain_world_lights), the eye at E and
 * view_back the direction the camera looks from, (0,0,1) at home.  The
 * viewer: view_back, or with a local viewer the direction from the point
 * to the eye. */
static void plain_color(const sl_scene *s, const double p[3], const double E[3],
                        const double view_back[3], double out[3])
{
    const sl_material *m = &s->material;
    for (int k = 0; k < 3; k++)
        out[k] = m->emission[k] + s->model_ambient[k] * m->ambient[k];
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *L = &s->lights[i];
        if (!L->enabled)
            continue;
        double l[3], att = 1.0, spot = 1.0;
        if (L->position[3] == 0.0f) {
            for (int k = 0; k < 3; k++)
                l[k] = L->position[k];
        } else {
            for (int k = 0; k < 3; k++)
                l[k] = L->position[k] / L->position[3] - p[k];
            double q = sqrt(plain_dot(l, l));
            att = 1.0 / (L->attenuation[0] + L->attenuation[1] * q + L->attenuation[2] * q * q);
        }
        plain_unit(l);
        /* Every light, directional ones too: the spot factor is 0 only
         * where PV.s < cos(cutoff). */
        if (L->spot_cutoff != 180.0f) {
            double d[3] = {L->spot_direction[0], L->spot_direction[1], L->spot_direction[2]};
            plain_unit(d);
            double c = -plain_dot(l, d);
            spot = c >= cos(L->spot_cutoff * 3.14159265358979323846 / 180.0)
                       ? pow(c, L->spot_exponent)
                       : 0.0;
        }
        double v[3] = {view_back[0], view_back[1], view_back[2]};
        if (s->local_viewer) {
            for (int k = 0; k < 3; k++)
                v[k] = E[k] - p[k];
            plain_unit(v);
        }
        double ndl = plain_dot(p, l);
        double h[3] = {l[0] + v[0], l[1] + v[1], l[2] + v[2]};
        plain_unit(h);
        double ndh = plain_dot(p, h);
        double dif = ndl > 0.0 ? ndl : 0.0;
        /* (n.h)^0 = 1 where n.l > 0: shininess 0 needs no special case
         * but pow(0, 0) = 1 where n.h <= 0. */
        double spe = ndl > 0.0 ? pow(ndh > 0.0 ? ndh : 0.0, m->shininess) : 0.0;
        for (int k = 0; k < 3; k++)
            out[k] += att * spot *
                      (L->ambient[k] * m->ambient[k] + dif * L->diffuse[k] * m->diffuse[k] +
                       spe * L->specular[k] * m->specular[k]);
    }
    for (int k = 0; k < 3; k++)
        out[k] = out[k] < 0.0 ? 0.0 : out[k] > 1.0 ? 1.0 : out[k];
}

/* v turned by deg degrees about axis 0 (x) or 1 (y), right-handed, as
 * glRotatef turns it. */
static void plain_turn(double v[3], double deg, int axis)
{
    double a = deg * 3.14159265358979323846 / 180.0, c = cos(a), sn = sin(a);
    int i = axis == 0 ? 1 : 2, j = axis == 0 ? 2 : 0;
    double vi = v[i], vj = v[j];
    v[i] = c * vi - sn * vj;
    v[j] = sn * vi + c * vj;
}

/* The camera's frame in the world, from docs/design.md's words: home at
 * (0,0,6) looking at the origin, orbited by yaw about y after pitch
 * about x (the pitch lifts it), so every camera vector is Ry(yaw)
 * Rx(-pitch) of its home value. */
static void plain_camera_vector(const sl_camera *c, const double home[3], double out[3])
{
    for (int k = 0; k < 3; k++)
        out[k] = home[k];
    plain_turn(out, -(double)c->pitch, 0);
    plain_turn(out, (double)c->yaw, 1);
}

/* The scene's lights in world coordinates: a world light as given, a
 * model light turned by the model's rotation (glRotatef(rx) then
 * glRotatef(ry): x of y of the vector), an eye light given relative to
 * the camera (its x, y, z along the camera's right, up and back, from the
 * eye). */
static void plain_world_lights(const sl_scene *s, const sl_camera *c, double rx, double ry,
                               sl_scene *out)
{
    *out = *s;
    const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0}, ez[3] = {0, 0, 1}, eo[3] = {0, 0, 6};
    double right[3], up[3], back[3], eye[3];
    plain_camera_vector(c, ex, right);
    plain_camera_vector(c, ey, up);
    plain_camera_vector(c, ez, back);
    plain_camera_vector(c, eo, eye);
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        sl_light *l = &out->lights[i];
        double p[3] = {l->position[0], l->position[1], l->position[2]};
        double d[3] = {l->spot_direction[0], l->spot_direction[1], l->spot_direction[2]};
        double w = l->position[3];
        if (l->frame == SL_LIGHT_FRAME_MODEL) {
            plain_turn(p, ry, 1);
            plain_turn(p, rx, 0);
            plain_turn(d, ry, 1);
            plain_turn(d, rx, 0);
        } else if (l->frame == SL_LIGHT_FRAME_EYE) {
            double pw[3], dw[3];
            for (int k = 0; k < 3; k++) {
                pw[k] = p[0] * right[k] + p[1] * up[k] + p[2] * back[k] + w * eye[k];
                dw[k] = d[0] * right[k] + d[1] * up[k] + d[2] * back[k];
            }
            memcpy(p, pw, sizeof p);
            memcpy(d, dw, sizeof d);
        }
        for (int k = 0; k < 3; k++) {
            l->position[k] = (float)p[k];
            l->spot_direction[k] = (float)d[k];
        }
        l->frame = SL_LIGHT_FRAME_WORLD;
    }
}

typedef struct plain_stats {
    double rmse;     /* over covered pixels, 8-bit levels, reference vs exact */
    double max;      /* over all covered pixels */
    long covered;
    long coverage_mismatch;
} plain_stats;

/* Compares sl_reference_image_camera with the plain evaluation at every
 * pixel centre of a w x h image: rays cast in the world from the camera's
 * own frame (not from the reference's matrices), hitting the unit sphere
 * at the origin. */
static plain_stats against_plain_cameras(const sl_scene *s, const sl_camera *cam,
                                         const sl_camera *ref_cam, double rx, double ry, int w,
                                         int h)
{
    sl_image img;
    char err[256];
    uint8_t *cov = malloc((size_t)w * (size_t)h);
    assert_non_null(cov);
    assert_true(sl_reference_image_camera(s, ref_cam, rx, ry, w, h, &img, cov, err, sizeof err));
    sl_scene ws;
    plain_world_lights(s, cam, rx, ry, &ws);
    const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0}, ez[3] = {0, 0, 1}, eo[3] = {0, 0, 6};
    double right[3], up[3], back[3], E[3];
    plain_camera_vector(cam, ex, right);
    plain_camera_vector(cam, ey, up);
    plain_camera_vector(cam, ez, back);
    plain_camera_vector(cam, eo, E);
    plain_stats st = {0};
    double sum = 0.0;
    /* The contract's +-1.5 on the shorter side, in the plane through the
     * centre (for the perspective camera, the plane 6 units in front). */
    double half_w = w >= h ? 1.5 * w / h : 1.5, half_h = w >= h ? 1.5 : 1.5 * h / w;
    for (int row = 0; row < h; row++)
        for (int col = 0; col < w; col++) {
            double x = -half_w + 2.0 * half_w * (col + 0.5) / w;
            double y = half_h - 2.0 * half_h * (row + 0.5) / h;
            double o[3], d[3];
            for (int k = 0; k < 3; k++) {
                if (cam->projection == SL_PROJ_PERSPECTIVE) {
                    o[k] = E[k];
                    d[k] = (x * right[k] + y * up[k]) / 6.0 - back[k];
                } else {
                    o[k] = E[k] + x * right[k] + y * up[k];
                    d[k] = -back[k];
                }
            }
            double a = plain_dot(d, d), b = 2.0 * plain_dot(o, d), c = plain_dot(o, o) - 1.0;
            double disc = b * b - 4.0 * a * c;
            size_t at = (size_t)row * w + col;
            bool in = disc > 0.0;
            if (in != (cov[at] != 0))
                st.coverage_mismatch++;
            if (!in)
                continue;
            st.covered++;
            double t = (-b - sqrt(disc)) / (2.0 * a), p[3], col3[3];
            for (int k = 0; k < 3; k++)
                p[k] = o[k] + t * d[k];
            plain_color(&ws, p, E, back, col3);
            for (int k = 0; k < 3; k++) {
                double dd = fabs(img.pixels[3 * at + k] - 255.0 * col3[k]);
                sum += dd * dd;
                if (dd > st.max)
                    st.max = dd;
            }
        }
    st.rmse = sqrt(sum / (3.0 * st.covered));
    sl_image_free(&img);
    free(cov);
    return st;
}

static plain_stats against_plain_camera(const sl_scene *s, const sl_camera *cam, double rx,
                                        double ry, int w, int h)
{
    return against_plain_cameras(s, cam, cam, rx, ry, w, h);
}

static plain_stats against_plain(const sl_scene *s, double rx, double ry, int w, int h)
{
    const sl_camera home = {SL_PROJ_ORTHO, 0.0f, 0.0f};
    return against_plain_camera(s, &home, rx, ry, w, h);
}

static void check_against_plain(const sl_scene *s, const char *name, double rx, double ry)
{
    /* The plain code has no color material, no scale and no back faces. */
    assert_int_equal(s->color_material, SL_CM_OFF);
    assert_true(s->scale[0] == 1.0f && s->scale[1] == 1.0f && s->scale[2] == 1.0f);
    assert_false(s->two_side);
    plain_stats st = against_plain(s, rx, ry, 256, 256);
    printf("%-28s rot %g,%g: rmse %.3f max %.3f levels over %ld pixels\n", name, rx, ry,
           st.rmse, st.max, st.covered);
    /* 8-bit rounding of an exact value: RMSE 1/sqrt(12) = 0.289, max 0.5. */
    assert_true(st.rmse <= 0.35);
    assert_true(st.max <= 1.0);
    assert_int_equal(st.coverage_mismatch, 0);
    assert_true(st.covered > 20000);
}

static void check_scene_against_plain(const char *preset, double rx, double ry)
{
    sl_scene s;
    assert_true(sl_scene_preset(preset, &s));
    check_against_plain(&s, preset, rx, ry);
}

static sl_scene scene_text(const char *text)
{
    sl_scene s;
    char err[256];
    if (!sl_scene_load_text("inline.ini", text, strlen(text), &s, err, sizeof err))
        fail_msg("%s", err);
    return s;
}

static void image_lecture_matches_plain(void **state)
{
    (void)state;
    check_scene_against_plain("lecture", 0, 0);
    check_scene_against_plain("lecture", 20, 30);
}

static void image_specular_matches_plain(void **state)
{
    (void)state;
    check_scene_against_plain("highlight", 20, 30);
}

static void image_point_matches_plain(void **state)
{
    (void)state;
    check_scene_against_plain("point", 0, 0);
    check_scene_against_plain("attenuation", 10, 250);
}

static void image_spot_matches_plain(void **state)
{
    (void)state;
    check_scene_against_plain("spot", 0, 0);
    check_scene_against_plain("spot-edge", 35, 5);
}

static void image_multi_light_matches_plain(void **state)
{
    (void)state;
    check_scene_against_plain("two-lights", 20, 30);
}

/* Directional spotlights: the spot factor applies to w = 0 lights too
 * (spec 2.14.1).  Outside the cone the whole sphere has the global
 * ambient alone; inside, (-l.s)^e of the light. */
static void image_directional_spot_matches_plain(void **state)
{
    (void)state;
    sl_scene s = scene_text("[light0]\nposition = 0 0 1 0\nspot_cutoff = 30\n"
                            "spot_direction = 1 0 0\n");
    check_against_plain(&s, "directional spot outside", 0, 0);
    s = scene_text("[light0]\nposition = 0 0 1 0\nspot_cutoff = 60\nspot_exponent = 20\n"
                   "spot_direction = 0.3 0 -1\n");
    check_against_plain(&s, "directional spot exponent 20", 20, 30);
    s = scene_text("[material]\nspecular = 1 1 1 1\nshininess = 30\n"
                   "[light0]\nposition = -1 1 1 0\nspot_cutoff = 45\nspot_exponent = 3\n"
                   "spot_direction = 1 -1 -0.8\n"
                   "[light1]\nposition = 1 0 0.2 0\ndiffuse = 0.3 0.9 0.2 1\n"
                   "spot_cutoff = 90\nspot_direction = -1 0 0\n");
    check_against_plain(&s, "two directional spots", 35, 5);
}

/* Shininess 0: (n.h)^0 = 1 wherever n.l > 0, with attenuated lights and
 * spotlights as with any other (spec 2.14.1; Mesa departs, reference.h). */
static void image_shininess_0_matches_plain(void **state)
{
    (void)state;
    sl_scene s = scene_text("[material]\ndiffuse = 0.4 0.3 0.2 1\nspecular = 0.5 0.5 0.5 1\n"
                            "shininess = 0\n"
                            "[light0]\nposition = 1 1 2 1\nattenuation = 1 0.3 0.1\n");
    check_against_plain(&s, "shininess 0 attenuated", 0, 0);
    s = scene_text("[material]\ndiffuse = 0.4 0.3 0.2 1\nspecular = 0.5 0.5 0.5 1\n"
                   "shininess = 0\n"
                   "[light0]\nposition = 0 0 3 1\nspot_cutoff = 20\nspot_exponent = 10\n"
                   "spot_direction = 0 0 -1\n");
    check_against_plain(&s, "shininess 0 spot", 10, 20);
    s = scene_text("[material]\nspecular = 1 1 1 1\nshininess = 0\n"
                   "[light0]\nposition = -1 0.5 1 0\nspot_cutoff = 60\nspot_exponent = 2\n"
                   "spot_direction = 1 -0.5 -1\n");
    check_against_plain(&s, "shininess 0 directional spot", 0, 0);
}

/* The local viewer with the eye 6 units from the centre (the camera at
 * home), and point lights. */
static void image_local_viewer_matches_plain(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("highlight", &s));
    s.local_viewer = true;
    check_against_plain(&s, "highlight, local viewer", 20, 30);
    assert_true(sl_scene_preset("attenuation", &s));
    s.local_viewer = true;
    check_against_plain(&s, "attenuation, local viewer", 0, 0);
}

/* The plain comparison bites: a light term switched off, or a mis-placed
 * ray, is far outside the bound. */
/* Both projections, orbits and every light frame, against the plain
 * evaluation in world coordinates (the spec's bound as above). */
static void check_camera_against_plain(const sl_scene *s, const char *name, sl_camera cam,
                                       double rx, double ry)
{
    plain_stats st = against_plain_camera(s, &cam, rx, ry, 240, 200);
    printf("%-28s %-11s orbit %g,%g rot %g,%g: rmse %.3f max %.3f over %ld px, %ld coverage\n",
           name, sl_projection_name(cam.projection), (double)cam.yaw, (double)cam.pitch, rx, ry,
           st.rmse, st.max, st.covered, st.coverage_mismatch);
    assert_true(st.rmse <= 0.35);
    assert_true(st.max <= 1.0);
    assert_int_equal(st.coverage_mismatch, 0);
    assert_true(st.covered > 10000);
}

static void image_cameras_and_frames_match_plain(void **state)
{
    (void)state;
    const sl_camera cams[] = {{SL_PROJ_PERSPECTIVE, 0.0f, 0.0f},
                              {SL_PROJ_ORTHO, 40.0f, 25.0f},
                              {SL_PROJ_PERSPECTIVE, 300.0f, 70.0f}};
    const char *presets[] = {"highlight", "point", "spot", "two-lights"};
    const sl_light_frame frames[] = {SL_LIGHT_FRAME_WORLD, SL_LIGHT_FRAME_EYE,
                                     SL_LIGHT_FRAME_MODEL};
    for (int p = 0; p < 4; p++)
        for (int fr = 0; fr < 3; fr++)
            for (int c = 0; c < 3; c++) {
                sl_scene s;
                assert_true(sl_scene_preset(presets[p], &s));
                for (int i = 0; i < SL_MAX_LIGHTS; i++)
                    s.lights[i].frame = frames[fr];
                /* The local viewer too, on every other case. */
                s.local_viewer = (p + fr + c) % 2 == 1;
                char name[64];
                snprintf(name, sizeof name, "%s, %s frame%s", presets[p],
                         sl_light_frame_name(frames[fr]), s.local_viewer ? ", local" : "");
                check_camera_against_plain(&s, name, cams[c], 20.0 + 10.0 * p, 30.0 * fr);
            }
}

/* The comparison bites under the camera too: the reference drawn with
 * the camera at home, or with the lights in another frame, against the
 * plain evaluation of the case is far off (the orbit and the frame
 * cases alike). */
static void image_camera_comparison_can_fail(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("highlight", &s));
    const sl_camera home = {SL_PROJ_ORTHO, 0.0f, 0.0f};
    const sl_camera cams[] = {{SL_PROJ_ORTHO, 40.0f, 25.0f}, {SL_PROJ_PERSPECTIVE, 0.0f, 0.0f}};
    for (int c = 0; c < 2; c++) {
        plain_stats st = against_plain_cameras(&s, &cams[c], &home, 20, 30, 160, 160);
        printf("plain %s %g,%g against the reference at home: rmse %.2f, coverage %ld\n",
               sl_projection_name(cams[c].projection), (double)cams[c].yaw,
               (double)cams[c].pitch, st.rmse, st.coverage_mismatch);
        assert_true(st.rmse > 3.0 || st.coverage_mismatch > 100);
    }
    /* A model-frame light evaluated as a world one. */
    sl_scene model = s;
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        model.lights[i].frame = SL_LIGHT_FRAME_MODEL;
    sl_image a, b;
    char err[256];
    assert_true(sl_reference_image_camera(&model, &cams[0], 40, 60, 160, 160, &a, NULL, err,
                                          sizeof err));
    assert_true(sl_reference_image_camera(&s, &cams[0], 40, 60, 160, 160, &b, NULL, err,
                                          sizeof err));
    int diff = 0;
    for (size_t i = 0; i < (size_t)160 * 160 * 3; i++)
        if (abs(a.pixels[i] - b.pixels[i]) > 1)
            diff++;
    assert_true(diff > 100);
    sl_image_free(&a);
    sl_image_free(&b);
}

static void image_plain_comparison_can_fail(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("highlight", &s));
    sl_scene broken = s;
    broken.material.shininess = 41.0f; /* the reference sees 41, the plain 40 */
    sl_image img;
    char err[256];
    assert_true(sl_reference_image(&broken, 0, 0, 128, 128, &img, NULL, err, sizeof err));
    sl_image good;
    assert_true(sl_reference_image(&s, 0, 0, 128, 128, &good, NULL, err, sizeof err));
    int diff = 0;
    for (size_t i = 0; i < (size_t)128 * 128 * 3; i++)
        if (abs(img.pixels[i] - good.pixels[i]) > 1)
            diff++;
    assert_true(diff > 100);
    sl_image_free(&img);
    sl_image_free(&good);
}

/* Wide and tall images keep the sphere round and centred. */
static void image_aspect_and_coverage(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("lecture", &s));
    plain_stats wide = against_plain(&s, 0, 0, 300, 120);
    plain_stats tall = against_plain(&s, 0, 0, 120, 300);
    assert_int_equal(wide.coverage_mismatch, 0);
    assert_int_equal(tall.coverage_mismatch, 0);
    /* Radius h/3 (w >= h): area pi * 40^2 = 5027 pixel centres. */
    assert_true(labs(wide.covered - 5027) < 60);
    assert_true(labs(tall.covered - 5027) < 60);
}

/* --- the pieces ------------------------------------------------------- */

static void to_u8_rounds_to_nearest(void **state)
{
    (void)state;
    assert_int_equal(sl_reference_to_u8(0.0), 0);
    assert_int_equal(sl_reference_to_u8(1.0), 255);
    assert_int_equal(sl_reference_to_u8(0.49 / 255.0), 0);
    assert_int_equal(sl_reference_to_u8(0.51 / 255.0), 1);
    assert_int_equal(sl_reference_to_u8(-3.0), 0);
    assert_int_equal(sl_reference_to_u8(7.0), 255);
    assert_int_equal(sl_reference_to_u8(INFINITY), 255);
}

/* glRotatef's sense: +90 about x takes y to z; +90 about y takes z to x;
 * the x rotation is outermost (applied last to the vertex). */
static void modelview_follows_glrotate(void **state)
{
    (void)state;
    const float one[3] = {1, 1, 1};
    double m[16];
    sl_reference_modelview(90, 0, one, m);
    assert_true(fabs(m[4 + 2] - 1.0) < 1e-15); /* column y, row z */
    sl_reference_modelview(0, 90, one, m);
    assert_true(fabs(m[8 + 0] - 1.0) < 1e-15); /* column z, row x */
    sl_reference_modelview(90, 90, one, m);
    /* z -> x by Ry, then x stays x under Rx. */
    assert_true(fabs(m[8 + 0] - 1.0) < 1e-15);
    /* x -> -z by Ry, then -z -> y under Rx(90). */
    assert_true(fabs(m[0 + 1] - 1.0) < 1e-15);
}

/* The normal is transformed by the inverse transpose: it stays
 * perpendicular to the scaled surface, and RESCALE's factor is exact for
 * a uniform scale only. */
static void eye_normal_inverse_transpose(void **state)
{
    (void)state;
    sl_scene s;
    sl_scene_gl_defaults(&s);
    const float sc[3] = {1.0f, 2.0f, 3.0f};
    double m[16], n[3];
    sl_reference_modelview(0, 0, sc, m);
    /* Tangent (0.8,-0.6,0) of the unit sphere at (0.6,0.8,0) maps to
     * (0.8,-1.2,0); the normal must stay perpendicular to it. */
    sl_reference_eye_normal(&s, m, (const float[3]){0.6f, 0.8f, 0.0f}, n);
    assert_true(fabs(n[0] * 0.8 + n[1] * -1.2) < 1e-7);
    assert_true(fabs(n[0] - 0.6) < 1e-7 && fabs(n[1] - 0.4) < 1e-7);
    s.normalize = SL_NORMALIZE_ON;
    sl_reference_eye_normal(&s, m, (const float[3]){0.6f, 0.8f, 0.0f}, n);
    assert_true(fabs(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1.0) < 1e-12);
    s.normalize = SL_NORMALIZE_RESCALE;
    const float half[3] = {0.5f, 0.5f, 0.5f};
    sl_reference_modelview(20, 30, half, m);
    sl_reference_eye_normal(&s, m, (const float[3]){0.0f, 0.6f, 0.8f}, n);
    assert_true(fabs(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1.0) < 1e-7);
    /* Off: the uniform 0.5 scale doubles the normal (slides 43-45). */
    s.normalize = SL_NORMALIZE_OFF;
    sl_reference_eye_normal(&s, m, (const float[3]){0.0f, 0.6f, 0.8f}, n);
    assert_true(fabs(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 2.0) < 1e-6);
}

static void lighting_off_gives_the_color(void **state)
{
    (void)state;
    sl_scene s;
    sl_scene_gl_defaults(&s);
    s.lighting = false;
    s.color[0] = 0.25f;
    s.color[1] = 2.0f;
    s.color[2] = -1.0f;
    double c[4];
    sl_reference_vertex_color(&s, (const double[3]){0, 0, 0}, (const double[3]){0, 0, 1}, false,
                              c);
    assert_true(fabs(c[0] - 0.25) < 1e-7 && c[1] == 1.0 && c[2] == 0.0);
}

static void fan_scene_has_no_reference(void **state)
{
    (void)state;
    sl_scene s;
    sl_scene_gl_defaults(&s);
    s.object = SL_OBJECT_FAN;
    sl_image img;
    char err[256] = "";
    assert_false(sl_reference_image(&s, 0, 0, 16, 16, &img, NULL, err, sizeof err));
    assert_non_null(strstr(err, "sphere"));
    sl_scene_gl_defaults(&s);
    s.scale[1] = 0.0f;
    assert_false(sl_reference_image(&s, 0, 0, 16, 16, &img, NULL, err, sizeof err));
    assert_non_null(strstr(err, "scale"));
}

/* --- error figures, against a separate simple loop -------------------- */

static void make_pair(sl_image *a, sl_image *b, uint8_t *ca, uint8_t *cb, int w, int h,
                      unsigned seed)
{
    char err[128];
    assert_true(sl_image_alloc(a, w, h, err, sizeof err));
    assert_true(sl_image_alloc(b, w, h, err, sizeof err));
    srand(seed);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t at = (size_t)y * w + x;
            double dx = x - w / 2.0, dy = y - h / 2.0;
            ca[at] = dx * dx + dy * dy < 0.16 * w * w;
            cb[at] = dx * dx + dy * dy < 0.15 * w * w;
            for (int k = 0; k < 3; k++) {
                int v = ca[at] ? rand() % 256 : 0;
                int e = cb[at] ? v + rand() % 7 - 3 : 0;
                a->pixels[3 * at + k] = (uint8_t)v;
                b->pixels[3 * at + k] = (uint8_t)(e < 0 ? 0 : e > 255 ? 255 : e);
            }
        }
}

/* The figures of reference.h's definitions, computed plainly. */
typedef struct simple_figures {
    double rmse, psnr, interior_rmse;
    int max, interior_max;
    long interior_px, silhouette_px;
} simple_figures;

static simple_figures simple_measure(const sl_image *a, const uint8_t *ca, const sl_image *b,
                                     const uint8_t *cb)
{
    const int w = a->width, h = a->height;
    double sum = 0, isum = 0;
    simple_figures f = {0};
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t at = (size_t)y * w + x;
            f.silhouette_px += (ca[at] != 0) != (cb[at] != 0);
            bool in = true;
            for (int dy = -2; dy <= 2; dy++)
                for (int dx = -2; dx <= 2; dx++) {
                    int xx = x + dx, yy = y + dy;
                    if (xx < 0 || yy < 0 || xx >= w || yy >= h ||
                        !ca[(size_t)yy * w + xx] || !cb[(size_t)yy * w + xx])
                        in = false;
                }
            f.interior_px += in;
            for (int k = 0; k < 3; k++) {
                int d = abs(a->pixels[3 * at + k] - b->pixels[3 * at + k]);
                sum += d * d;
                f.max = d > f.max ? d : f.max;
                if (in) {
                    isum += d * d;
                    f.interior_max = d > f.interior_max ? d : f.interior_max;
                }
            }
        }
    f.rmse = sqrt(sum / (3.0 * w * h));
    f.psnr = 20.0 * log10(255.0 / f.rmse);
    f.interior_rmse = f.interior_px ? sqrt(isum / (3.0 * f.interior_px)) : 0.0;
    return f;
}

static void error_figures_match_simple_loop(void **state)
{
    (void)state;
    const int w = 64, h = 48;
    sl_image a, b;
    uint8_t ca[64 * 48], cb[64 * 48];
    make_pair(&a, &b, ca, cb, w, h, 7);
    sl_error_figures f;
    char err[128];
    assert_true(sl_error_measure(&a, ca, &b, cb, &f, err, sizeof err));
    simple_figures g = simple_measure(&a, ca, &b, cb);
    assert_true(fabs(f.rmse - g.rmse) < 1e-12);
    assert_int_equal(f.max, g.max);
    assert_true(fabs(f.psnr - g.psnr) < 1e-9);
    assert_true(fabs(f.interior_rmse - g.interior_rmse) < 1e-12);
    assert_int_equal(f.interior_max, g.interior_max);
    assert_int_equal(f.interior_px, g.interior_px);
    assert_int_equal(f.silhouette_px, g.silhouette_px);
    assert_true(g.silhouette_px > 0 && g.interior_px > 0 && g.interior_max <= 3 && g.max > 3);
    sl_image_free(&a);
    sl_image_free(&b);
}

/* shading-render --stats --error against an independent measurement of
 * the PNG it wrote: the plain evaluation above as the reference (rounded
 * to 8 bits), the image's coverage taken from its pixels (the scenes used
 * light every covered pixel above black through the global ambient), and
 * the figures by simple_measure. */
static double stat_value(const char *text, const char *key)
{
    char pat[64];
    snprintf(pat, sizeof pat, "\n%s=", key);
    const char *p = strstr(text, pat);
    assert_non_null(p);
    return strtod(p + strlen(pat), NULL);
}

static void cli_error_figures_match_independent(const char *scene, const char *mode_args)
{
    const char *exe = getenv("SL_RENDER");
    assert_non_null(exe);
    char png[256], cmd[1024], text[8192] = "\n";
    snprintf(png, sizeof png, "%s/reference-cli-%d.png", SL_BINARY_DIR, (int)strlen(mode_args));
    snprintf(cmd, sizeof cmd, "'%s' --scene %s %s --rotate 20,30 --size 200x160 --stats --error -o '%s'",
             exe, scene, mode_args, png);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    size_t n = fread(text + 1, 1, sizeof text - 2, p);
    text[n + 1] = '\0';
    assert_int_equal(pclose(p), 0);

    sl_image img, ref;
    char err[256];
    assert_true(sl_png_read(png, &img, err, sizeof err));
    const int w = img.width, h = img.height;
    assert_true(sl_image_alloc(&ref, w, h, err, sizeof err));
    uint8_t *ci = calloc((size_t)w * h, 1), *cr = calloc((size_t)w * h, 1);
    assert_true(ci && cr);
    sl_scene s;
    assert_true(sl_scene_preset(scene, &s));
    double half_w = 1.5 * w / h, half_h = 1.5;
    for (int row = 0; row < h; row++)
        for (int col = 0; col < w; col++) {
            size_t at = (size_t)row * w + col;
            const uint8_t *px = img.pixels + 3 * at;
            ci[at] = px[0] || px[1] || px[2];
            double x = -half_w + 2.0 * half_w * (col + 0.5) / w;
            double y = half_h - 2.0 * half_h * (row + 0.5) / h;
            if (x * x + y * y >= 1.0)
                continue;
            cr[at] = 1;
            double q[3] = {x, y, sqrt(1.0 - x * x - y * y)}, c[3];
            const double eye[3] = {0, 0, 6}, back[3] = {0, 0, 1};
            plain_color(&s, q, eye, back, c);
            for (int k = 0; k < 3; k++)
                ref.pixels[3 * at + k] = (uint8_t)floor(255.0 * c[k] + 0.5);
        }
    simple_figures g = simple_measure(&img, ci, &ref, cr);
    printf("%s %s: rmse %.4f (printed %.4f) max %d interior %.4f/%d silhouette %ld\n", scene,
           mode_args, g.rmse, stat_value(text, "rmse"), g.max, g.interior_rmse, g.interior_max,
           g.silhouette_px);
    /* Printed with 4 decimals; the plain reference may round a tie the
     * other way at a pixel or two. */
    assert_true(fabs(stat_value(text, "rmse") - g.rmse) < 0.01);
    assert_true(fabs(stat_value(text, "max") - g.max) <= 1);
    assert_true(fabs(stat_value(text, "psnr") - g.psnr) < 0.01);
    assert_true(fabs(stat_value(text, "interior_rmse") - g.interior_rmse) < 0.01);
    assert_true(fabs(stat_value(text, "interior_max") - g.interior_max) <= 1);
    assert_true(fabs(stat_value(text, "silhouette_px") - g.silhouette_px) <= 2);
    free(ci);
    free(cr);
    sl_image_free(&img);
    sl_image_free(&ref);
    remove(png);
}

/* --error on a scene with no reference is bad input: exit 2, one line. */
static void cli_error_refuses_the_fan(void **state)
{
    (void)state;
    const char *exe = getenv("SL_RENDER");
    assert_non_null(exe);
    char cmd[512], line[512] = "";
    snprintf(cmd, sizeof cmd, "'%s' --scene fan --stats --error 2>&1 >/dev/null", exe);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    assert_non_null(fgets(line, sizeof line, p));
    int status = pclose(p);
    assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 2);
    assert_non_null(strstr(line, "fan"));
    assert_true(sl_reference_supports(&(sl_scene){.object = SL_OBJECT_SPHERE, .scale = {1, 2, 3}}));
    assert_false(sl_reference_supports(&(sl_scene){.object = SL_OBJECT_SPHERE, .scale = {1, 0, 3}}));
}

/* A scene where Mesa departs from the specification: --error names the
 * departure as the driver's; a scene without one prints no such line. */
static void cli_error_names_the_driver_departure(void **state)
{
    (void)state;
    const char *exe = getenv("SL_RENDER");
    assert_non_null(exe);
    char ini[256], cmd[1024], text[8192];
    snprintf(ini, sizeof ini, "%s/reference-departure.ini", SL_BINARY_DIR);
    FILE *f = fopen(ini, "w");
    assert_non_null(f);
    fputs("[material]\nspecular = 1 1 1 1\nshininess = 0\n"
          "[light0]\nposition = 1 1 2 1\nattenuation = 1 0.2 0\n",
          f);
    assert_int_equal(fclose(f), 0);
    const char *scenes[] = {ini, "highlight"};
    for (int k = 0; k < 2; k++) {
        snprintf(cmd, sizeof cmd, "'%s' --scene '%s' --mode subdivide --depth 3 --size 64x64 "
                 "--stats --error",
                 exe, scenes[k]);
        FILE *p = popen(cmd, "r");
        assert_non_null(p);
        size_t n = fread(text, 1, sizeof text - 1, p);
        text[n] = '\0';
        assert_int_equal(pclose(p), 0);
        const char *line = strstr(text, "driver_departure=");
        if (k == 0) {
            assert_non_null(line);
            assert_int_equal(strncmp(line, "driver_departure=shininess-0-attenuated\n", 40), 0);
        } else {
            assert_null(line);
        }
    }
    remove(ini);
}

/* The departure a scene shows, as the HUD and --stats name it: a pure
 * function of the scene. */
static void departures_named_for_the_scene(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("highlight", &s));
    assert_int_equal(sl_reference_departures(&s), 0);
    assert_null(sl_reference_departure(&s));
    assert_null(sl_reference_departure_name(&s));
    /* Shininess 0 with an attenuated light and a specular colour. */
    s.material.shininess = 0.0f;
    assert_null(sl_reference_departure(&s)); /* directional, no cone: Mesa's degenerate LIT */
    s.lights[0].spot_cutoff = 45.0f;         /* a directional spot: Mesa attenuates it */
    assert_int_equal(sl_reference_departures(&s), SL_DEPARTURE_SHININESS_0);
    assert_string_equal(sl_reference_departure_name(&s), "shininess-0-attenuated");
    const char *why = sl_reference_departure(&s);
    assert_non_null(why);
    assert_non_null(strstr(why, "driver"));
    assert_null(strchr(why, '\n'));
    s.material.specular[0] = s.material.specular[1] = s.material.specular[2] = 0.0f;
    assert_int_equal(sl_reference_departures(&s), 0); /* no specular: nothing shows */
    s.color_material = SL_CM_SPECULAR;               /* unless the colour is the specular */
    assert_int_equal(sl_reference_departures(&s), SL_DEPARTURE_SHININESS_0);
    s.lighting = false;
    assert_int_equal(sl_reference_departures(&s), 0);
    /* Float overflow: normals 12 long (scale 1/12, not normalized), (n.h)^90. */
    assert_true(sl_scene_preset("highlight", &s));
    s.scale[0] = s.scale[1] = s.scale[2] = 1.0f / 12.0f;
    s.material.shininess = 90.0f;
    assert_int_equal(sl_reference_departures(&s), SL_DEPARTURE_FLOAT_OVERFLOW);
    s.material.shininess = 30.0f; /* 12^30 = 2.4e32 < FLT_MAX */
    assert_int_equal(sl_reference_departures(&s), 0);
    s.material.shininess = 90.0f;
    s.normalize = SL_NORMALIZE_ON;
    assert_int_equal(sl_reference_departures(&s), 0);
    s.normalize = SL_NORMALIZE_RESCALE; /* |s_z| / min|s| = 1: unit normals */
    assert_int_equal(sl_reference_departures(&s), 0);
    /* A directional spot on its cone's edge: the whole sphere. */
    assert_true(sl_scene_preset("highlight", &s));
    const float axis[3] = {1.0f, -1.0f, -1.0f}; /* -l.s = 1 for l = (-1,1,1) */
    memcpy(s.lights[0].spot_direction, axis, sizeof axis);
    s.lights[0].spot_cutoff = 0.0f;
    assert_int_equal(sl_reference_departures(&s), SL_DEPARTURE_SPOT_EDGE);
    assert_string_equal(sl_reference_departure_name(&s), "spot-cone-edge");
    s.lights[0].spot_cutoff = 10.0f;
    assert_int_equal(sl_reference_departures(&s), 0);
    /* Every bit has a name and a sentence; other values none. */
    for (unsigned bit = 1u; bit <= SL_DEPARTURE_ALL; bit <<= 1) {
        assert_non_null(sl_departure_name(bit));
        assert_non_null(sl_departure_sentence(bit));
    }
    assert_null(sl_departure_name(0u));
    assert_null(sl_departure_name(SL_DEPARTURE_ALL));
}

static void cli_error_flat(void **state)
{
    (void)state;
    cli_error_figures_match_independent("lecture", "--mode flat");
}

static void cli_error_interpolate_highlight(void **state)
{
    (void)state;
    cli_error_figures_match_independent("highlight", "--mode interpolate");
}

static void cli_error_subdivide(void **state)
{
    (void)state;
    cli_error_figures_match_independent("highlight", "--mode subdivide --depth 3");
}

static void error_identical_and_mismatched(void **state)
{
    (void)state;
    sl_image a, b;
    uint8_t ca[32 * 32], cb[32 * 32];
    make_pair(&a, &b, ca, cb, 32, 32, 3);
    sl_error_figures f;
    char err[128];
    assert_true(sl_error_measure(&a, ca, &a, ca, &f, err, sizeof err));
    assert_true(f.rmse == 0.0 && f.max == 0 && isinf(f.psnr) && f.silhouette_px == 0);
    sl_image c;
    assert_true(sl_image_alloc(&c, 31, 32, err, sizeof err));
    assert_false(sl_error_measure(&a, ca, &c, cb, &f, err, sizeof err));
    assert_non_null(strstr(err, "31x32"));
    sl_image_free(&a);
    sl_image_free(&b);
    sl_image_free(&c);
}

/* --- the heat map ----------------------------------------------------- */

static int brightness(const uint8_t c[3])
{
    return c[0] + c[1] + c[2];
}

static void heat_scale_is_monotonic(void **state)
{
    (void)state;
    uint8_t c[3], prev[3] = {0, 0, 0};
    sl_heat_color(0, c);
    assert_int_equal(brightness(c), 0);
    for (int l = 1; l <= SL_HEAT_SCALE_LEVELS; l++) {
        sl_heat_color(l, c);
        assert_true(brightness(c) > brightness(prev));
        memcpy(prev, c, 3);
    }
    assert_int_equal(brightness(prev), 3 * 255);
    sl_heat_color(10 * SL_HEAT_SCALE_LEVELS, c);
    assert_int_equal(brightness(c), 3 * 255);
}

static void heat_map_marks_coverage_and_bar(void **state)
{
    (void)state;
    sl_image a, b, out;
    uint8_t ca[64 * 64], cb[64 * 64];
    make_pair(&a, &b, ca, cb, 64, 64, 5);
    char err[128];
    assert_true(sl_heat_map(&a, ca, &b, cb, &out, err, sizeof err));
    long cyan = 0;
    for (size_t at = 0; at < 64 * 64; at++) {
        int x = (int)(at % 64);
        if (x >= 64 - SL_HEAT_BAR_PX)
            continue;
        bool mismatch = ca[at] != cb[at];
        bool is_cyan = memcmp(out.pixels + 3 * at, sl_heat_coverage_rgb, 3) == 0;
        assert_true(mismatch == is_cyan);
        cyan += is_cyan;
        if (!ca[at] && !cb[at])
            assert_int_equal(brightness(out.pixels + 3 * at), 0);
    }
    assert_true(cyan > 0);
    /* The bar: white at the top, black at the bottom. */
    size_t top = 3 * (size_t)(64 - 1), bottom = 3 * ((size_t)63 * 64 + 63);
    assert_int_equal(brightness(out.pixels + top), 3 * 255);
    assert_int_equal(brightness(out.pixels + bottom), 0);
    sl_image_free(&a);
    sl_image_free(&b);
    sl_image_free(&out);
}

/* --- the lab's reference and error modes ----------------------------- */

static void lab_compared_mode_follows_the_user(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    assert_int_equal(lab.s.compared, SL_MODE_SUBDIVIDE); /* before any choice */
    sl_lab_key(&lab, '1');
    sl_lab_key(&lab, '5');
    assert_int_equal(lab.s.mode, SL_MODE_ERROR);
    assert_int_equal(lab.s.compared, SL_MODE_FLAT);
    sl_lab_key(&lab, '4'); /* error -> reference: still flat */
    sl_lab_key(&lab, '5');
    assert_int_equal(lab.s.compared, SL_MODE_FLAT);
    sl_lab_key(&lab, '2');
    sl_lab_key(&lab, '4'); /* left interpolate for the reference */
    assert_int_equal(lab.s.mode, SL_MODE_REFERENCE);
    assert_int_equal(lab.s.compared, SL_MODE_INTERPOLATE);
    /* m runs through all five and back; subdivide -> reference sets it. */
    sl_lab_key(&lab, '3');
    int seen = 0;
    for (int i = 0; i < SL_MODE_COUNT; i++) {
        sl_lab_key(&lab, 'm');
        seen |= 1 << lab.s.mode;
    }
    assert_int_equal(seen, (1 << SL_MODE_COUNT) - 1);
    assert_int_equal(lab.s.mode, SL_MODE_SUBDIVIDE);
    assert_int_equal(lab.s.compared, SL_MODE_SUBDIVIDE);
    /* e toggles the HUD figures, which r keeps (a window choice); r puts
     * the compared mode back to subdivide. */
    sl_lab_key(&lab, '1');
    sl_lab_key(&lab, '5');
    sl_lab_key(&lab, 'e');
    assert_true(lab.ov.error_hud);
    sl_lab_key(&lab, 'r');
    assert_true(lab.ov.error_hud);
    assert_int_equal(lab.s.compared, SL_MODE_SUBDIVIDE);
    assert_true(sl_mode_is_geometry(SL_MODE_FLAT) && !sl_mode_is_geometry(SL_MODE_ERROR));
    sl_mode m;
    assert_true(sl_mode_parse("reference", &m) && m == SL_MODE_REFERENCE);
    assert_true(sl_mode_parse("error", &m) && m == SL_MODE_ERROR);
}

static const struct CMUnitTest reference_tests[] = {
    cmocka_unit_test(lab_compared_mode_follows_the_user),
    cmocka_unit_test(image_lecture_matches_plain),
    cmocka_unit_test(image_specular_matches_plain),
    cmocka_unit_test(image_point_matches_plain),
    cmocka_unit_test(image_spot_matches_plain),
    cmocka_unit_test(image_multi_light_matches_plain),
    cmocka_unit_test(image_directional_spot_matches_plain),
    cmocka_unit_test(image_shininess_0_matches_plain),
    cmocka_unit_test(image_local_viewer_matches_plain),
    cmocka_unit_test(image_cameras_and_frames_match_plain),
    cmocka_unit_test(image_camera_comparison_can_fail),
    cmocka_unit_test(image_plain_comparison_can_fail),
    cmocka_unit_test(image_aspect_and_coverage),
    cmocka_unit_test(to_u8_rounds_to_nearest),
    cmocka_unit_test(modelview_follows_glrotate),
    cmocka_unit_test(eye_normal_inverse_transpose),
    cmocka_unit_test(lighting_off_gives_the_color),
    cmocka_unit_test(fan_scene_has_no_reference),
    cmocka_unit_test(error_figures_match_simple_loop),
    cmocka_unit_test(error_identical_and_mismatched),
    cmocka_unit_test(cli_error_refuses_the_fan),
    cmocka_unit_test(cli_error_names_the_driver_departure),
    cmocka_unit_test(departures_named_for_the_scene),
    cmocka_unit_test(cli_error_flat),
    cmocka_unit_test(cli_error_interpolate_highlight),
    cmocka_unit_test(cli_error_subdivide),
    cmocka_unit_test(heat_scale_is_monotonic),
    cmocka_unit_test(heat_map_marks_coverage_and_bar),
};

SL_TEST_MAIN(reference_tests)
