/*
 * test_lab_lessons - the camera and light frames (camera.c) and the keys
 * for the lecture's switches (lab_lessons.c): the matrices against the
 * contract's GL calls worked by hand in double, and every key within GL's
 * range with a message.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/scene/camera.h"
#include "core/lab/lab.h"
#include "core/lab/keys/lab_lessons.h"
#include "sl_test.h"
#include "core/formats/state_file.h"

static const double pi = 3.14159265358979323846;

static void press(sl_lab *lab, int key, int times)
{
    for (int i = 0; i < times; i++)
        (void)sl_lab_key(lab, key);
}

/* Rx(a) and Ry(a) applied to a point, in double, as glRotatef does. */
static void rot_x(double a, double p[3])
{
    double c = cos(a * pi / 180), s = sin(a * pi / 180), y = p[1], z = p[2];
    p[1] = c * y - s * z;
    p[2] = s * y + c * z;
}

static void rot_y(double a, double p[3])
{
    double c = cos(a * pi / 180), s = sin(a * pi / 180), x = p[0], z = p[2];
    p[0] = c * x + s * z;
    p[2] = -s * x + c * z;
}

/* The view is glTranslatef(0,0,-6) glRotatef(pitch,1,0,0) glRotatef(-yaw,0,1,0):
 * a world point goes through Ry(-yaw), then Rx(pitch), then the push. */
static void camera_view_matches_the_gl_calls(void **state)
{
    (void)state;
    const float yaws[] = {0, 30, 135, 290}, pitches[] = {0, 20, 75, 340};
    for (int i = 0; i < 4; i++) {
        sl_camera c = {SL_PROJ_ORTHO, yaws[i], pitches[i]};
        mat4 v;
        sl_camera_view(&c, v);
        double p[3] = {0.3, -0.7, 1.1};
        vec4 pf = {0.3f, -0.7f, 1.1f, 1.0f}, e;
        glm_mat4_mulv(v, pf, e);
        rot_y(-yaws[i], p);
        rot_x(pitches[i], p);
        p[2] -= 6.0;
        for (int k = 0; k < 3; k++)
            assert_true(fabs(e[k] - p[k]) < 1e-5); /* float matrices, |p| < 8 */
    }
}

/* The camera's world position is where the view takes to the eye origin. */
static void eye_position_is_the_inverse(void **state)
{
    (void)state;
    sl_camera c = {SL_PROJ_PERSPECTIVE, 40.0f, 25.0f};
    vec3 eye;
    sl_camera_eye_world(&c, eye);
    mat4 v;
    sl_camera_view(&c, v);
    vec4 p = {eye[0], eye[1], eye[2], 1.0f}, e;
    glm_mat4_mulv(v, p, e);
    assert_true(fabsf(e[0]) < 1e-5f && fabsf(e[1]) < 1e-5f && fabsf(e[2]) < 1e-5f);
    assert_true(fabsf(glm_vec3_norm(eye) - 6.0f) < 1e-5f);
    assert_true(eye[0] > 0.0f && eye[1] > 0.0f); /* yaw swings towards +x, pitch lifts */
    sl_camera home = {SL_PROJ_ORTHO, 0.0f, 0.0f};
    sl_camera_eye_world(&home, eye);
    assert_true(eye[0] == 0.0f && eye[1] == 0.0f && eye[2] == 6.0f);
}

/* At home in the world frame a light keeps its place relative to the
 * sphere (the lecture's code set it at the identity, with no camera). */
static void world_frame_at_home_is_the_lecture(void **state)
{
    (void)state;
    sl_camera c = {SL_PROJ_ORTHO, 0.0f, 0.0f};
    sl_light l;
    sl_light_gl_defaults(&l, 0);
    const float pos[4] = {1.0f, 2.0f, 3.0f, 1.0f};
    memcpy(l.position, pos, sizeof pos);
    float p[4], d[3];
    sl_camera_light_eye(&c, 40.0f, 30.0f, &l, p, d);
    assert_true(p[0] == 1.0f && p[1] == 2.0f && p[2] == -3.0f && p[3] == 1.0f);
    assert_true(d[0] == 0.0f && d[1] == 0.0f && d[2] == -1.0f); /* GL's default direction */
    l.frame = SL_LIGHT_FRAME_EYE;
    sl_camera_light_eye(&c, 40.0f, 30.0f, &l, p, d);
    assert_true(p[0] == 1.0f && p[1] == 2.0f && p[2] == 3.0f);
    /* The model frame turns with the sphere: Rx(40) Ry(30), then the push. */
    l.frame = SL_LIGHT_FRAME_MODEL;
    sl_camera_light_eye(&c, 40.0f, 30.0f, &l, p, d);
    double q[3] = {1, 2, 3};
    rot_y(30, q);
    rot_x(40, q);
    q[2] -= 6.0;
    for (int k = 0; k < 3; k++)
        assert_true(fabs(p[k] - q[k]) < 1e-5);
}

/* Both projections show +-1.5 on the shorter side in the plane through
 * the origin (docs/design.md), also for tall and degenerate viewports. */
static void projections_show_the_same_plane(void **state)
{
    (void)state;
    const int sizes[][2] = {{512, 512}, {640, 320}, {200, 400}, {0, 0}, {1, 2000}};
    for (int i = 0; i < 5; i++) {
        double o[6], f[6];
        sl_camera ortho = {SL_PROJ_ORTHO, 0, 0}, persp = {SL_PROJ_PERSPECTIVE, 0, 0};
        sl_camera_projection(&ortho, sizes[i][0], sizes[i][1], o);
        sl_camera_projection(&persp, sizes[i][0], sizes[i][1], f);
        double shorter_o = fmin(o[1], o[3]), shorter_f = fmin(f[1], f[3]);
        assert_true(fabs(shorter_o - 1.5) < 1e-12);
        /* The frustum at distance 6 is 6 / near times its near plane. */
        assert_true(fabs(shorter_f * 6.0 / f[4] - 1.5) < 1e-12);
        assert_true(o[4] == 1.0 && o[5] == 20.0 && f[4] == 1.0 && f[5] == 20.0);
        assert_true(isfinite(o[0]) && isfinite(f[0]));
    }
    /* fovy = 2 atan(1.5 / 6): tan(fovy/2) is top / near. */
    double f[6];
    sl_camera persp = {SL_PROJ_PERSPECTIVE, 0, 0};
    sl_camera_projection(&persp, 300, 300, f);
    assert_true(fabs(2.0 * atan(f[3] / f[4]) * 180.0 / pi - 28.0725) < 1e-3);
}

static void camera_keys_orbit_and_switch(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    press(&lab, ']', 3);
    press(&lab, '{', 2);
    assert_true(lab.s.camera.yaw == 15.0f && lab.s.camera.pitch == 350.0f);
    sl_action a = sl_lab_key(&lab, 'v');
    assert_int_equal(lab.s.camera.projection, SL_PROJ_PERSPECTIVE);
    assert_non_null(a.message);
    press(&lab, 'r', 1);
    assert_true(sl_camera_at_home(&lab.s.camera));
    assert_int_equal(lab.s.camera.projection, SL_PROJ_ORTHO);
}

static void frame_key_cycles_every_light(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    const sl_light_frame want[] = {SL_LIGHT_FRAME_EYE, SL_LIGHT_FRAME_MODEL, SL_LIGHT_FRAME_WORLD};
    for (int i = 0; i < 3; i++) {
        sl_action a = sl_lab_key(&lab, 'f');
        assert_non_null(a.message);
        for (int l = 0; l < SL_MAX_LIGHTS; l++)
            assert_int_equal(lab.s.scene.lights[l].frame, want[i]);
    }
    /* Where a frame changes nothing in the picture, the message says what
     * will show it: the lecture's directional light at home in the eye
     * frame, any light in the model frame at rotation 0,0. */
    sl_lab_init(&lab);
    sl_action a = sl_lab_key(&lab, 'f');
    assert_non_null(strstr(a.message, "orbit with [ ]"));
    a = sl_lab_key(&lab, 'f');
    assert_non_null(strstr(a.message, "the same picture at rotation 0,0"));
    sl_lab_init(&lab);
    sl_scene pt;
    assert_true(sl_scene_preset("point", &pt));
    sl_lab_set_scene(&lab, &pt);
    lab.s.rot_x = 40.0f;
    a = sl_lab_key(&lab, 'f');
    assert_non_null(strstr(a.message, "they move with the viewer"));
    a = sl_lab_key(&lab, 'f');
    assert_non_null(strstr(a.message, "they turn with it"));
}

/* Cutoff: [0, 90] in steps, 90 <-> 180 (GL rejects anything between),
 * never below 0; the exponent within [0, 128]. */
static void spot_keys_stay_in_gl_range(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab); /* the lecture's light: cutoff 180 */
    sl_light *l = &lab.s.scene.lights[0];
    (void)sl_lab_key(&lab, 'Y');
    assert_true(l->spot_cutoff == 90.0f);
    press(&lab, 'Y', 30);
    assert_true(l->spot_cutoff == 0.0f);
    sl_action a = sl_lab_key(&lab, 'Y');
    assert_non_null(a.message);
    press(&lab, 'y', 18);
    assert_true(l->spot_cutoff == 90.0f);
    (void)sl_lab_key(&lab, 'y');
    assert_true(l->spot_cutoff == 180.0f);
    press(&lab, 'u', 40);
    assert_true(l->spot_exponent == 128.0f);
    press(&lab, 'U', 40);
    assert_true(l->spot_exponent == 0.0f);
    press(&lab, 'b', 24); /* a whole turn in 15 degree steps */
    assert_true(fabsf(l->spot_direction[2] + 1.0f) < 1e-5f && fabsf(l->spot_direction[0]) < 1e-5f);
    char err[256];
    assert_true(sl_scene_validate(&lab.s.scene, err, sizeof err));
}

/* w flips point <-> directional keeping the direction; attenuation cycles
 * through valid coefficients and says when a directional light ignores it. */
static void w_and_attenuation_keys(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab); /* directional (0,0,1,0) */
    sl_light *l = &lab.s.scene.lights[0];
    sl_action a = sl_lab_key(&lab, 'k');
    assert_non_null(strstr(a.message, "directional"));
    (void)sl_lab_key(&lab, 'w');
    assert_true(l->position[3] == 1.0f);
    a = sl_lab_key(&lab, 'k');
    assert_null(strstr(a.message, "directional"));
    l->position[0] = 2.0f;
    l->position[3] = 2.0f;
    (void)sl_lab_key(&lab, 'w');
    assert_true(l->position[0] == 1.0f && l->position[3] == 0.0f);
    char err[256];
    for (int i = 0; i < 12; i++) {
        (void)sl_lab_key(&lab, 'k');
        assert_true(sl_scene_validate(&lab.s.scene, err, sizeof err));
    }
}

/* Lighting, each light, emission and the cut-open sphere: state changes
 * with a message, r undoes them. */
static void switches_toggle_and_reset(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_lab_key(&lab, 'i');
    assert_false(lab.s.scene.lighting);
    sl_lab_key(&lab, 'i');
    assert_true(lab.s.scene.lighting);
    sl_lab_key(&lab, 'J');
    assert_false(lab.s.scene.lights[0].enabled);
    sl_lab_key(&lab, 'j');
    assert_int_equal(lab.s.light_sel, 1);
    sl_action a = sl_lab_key(&lab, 'J');
    assert_true(lab.s.scene.lights[1].enabled);
    assert_non_null(strstr(a.message, "black")); /* GL's light 1 starts black */
    sl_lab_key(&lab, 'E');
    assert_true(lab.s.scene.material.emission[0] > 0.0f);
    sl_lab_key(&lab, 'W');
    assert_true(lab.s.scene.clip && !lab.s.scene.two_side);
    sl_lab_key(&lab, 'W');
    assert_true(lab.s.scene.clip && lab.s.scene.two_side);
    sl_lab_key(&lab, 'W');
    assert_true(!lab.s.scene.clip && !lab.s.scene.two_side);
    sl_lab_key(&lab, 'r');
    sl_lab fresh;
    sl_lab_init(&fresh);
    assert_memory_equal(&lab.s, &fresh.s, sizeof fresh.s);
}

/* Scene files name a light's frame and the cut-open sphere; a bad frame
 * gets the format's line-numbered message. */
static void scene_files_take_frames_and_clip(void **state)
{
    (void)state;
    static const char good[] = "[model]\nclip = true\n[light0]\nposition = 1 1 1 1\n"
                               "light_frame = model\n[light1]\nlight_frame = eye\n";
    sl_scene s;
    char err[256];
    assert_true(sl_scene_load_text("good.ini", good, sizeof good - 1, &s, err, sizeof err));
    assert_true(s.clip);
    assert_int_equal(s.lights[0].frame, SL_LIGHT_FRAME_MODEL);
    assert_int_equal(s.lights[1].frame, SL_LIGHT_FRAME_EYE);
    assert_int_equal(s.lights[2].frame, SL_LIGHT_FRAME_WORLD);
    static const char bad[] = "[light0]\nposition = 0 0 1 0\nlight_frame = camera\n";
    assert_false(sl_scene_load_text("bad.ini", bad, sizeof bad - 1, &s, err, sizeof err));
    assert_non_null(strstr(err, "bad.ini:3"));
    assert_non_null(strstr(err, "camera"));
    assert_non_null(strstr(err, "world"));
}

/* The gizmo and the overlays' keep-out read where the renderer puts a
 * light: a model-frame light turns with the sphere, a world one does not;
 * the orbit turns both, and an eye light sits 6 units further back. */
static void lights_as_drawn_follow_their_frame(void **state)
{
    static const sl_camera home = {SL_PROJ_ORTHO, 0.0f, 0.0f};
    (void)state;
    sl_light l, d;
    sl_light_gl_defaults(&l, 0);
    const float p[4] = {1.0f, 0.0f, 0.0f, 1.0f};
    memcpy(l.position, p, sizeof p);
    sl_light_as_drawn(&home, 0.0f, 90.0f, &l, &d);
    assert_true(d.position[0] == 1.0f && d.position[1] == 0.0f && d.position[2] == 0.0f);
    l.frame = SL_LIGHT_FRAME_MODEL;
    sl_light_as_drawn(&home, 0.0f, 90.0f, &l, &d); /* Ry(90) takes +x to -z */
    assert_true(fabsf(d.position[0]) < 1e-6f && fabsf(d.position[2] + 1.0f) < 1e-6f);
    assert_true(fabsf(d.spot_direction[0] + 1.0f) < 1e-6f); /* (0,0,-1) to (-1,0,0) */
    assert_int_equal(d.frame, SL_LIGHT_FRAME_EYE);
    /* The camera swung to +x (yaw 90) sees the world's +x light in front
     * of the sphere, towards the viewer. */
    const sl_camera east = {SL_PROJ_ORTHO, 90.0f, 0.0f};
    l.frame = SL_LIGHT_FRAME_WORLD;
    sl_light_as_drawn(&east, 0.0f, 0.0f, &l, &d);
    assert_true(fabsf(d.position[0]) < 1e-6f && fabsf(d.position[2] - 1.0f) < 1e-6f);
    /* An eye light is placed before the camera's push back to z = -6. */
    l.frame = SL_LIGHT_FRAME_EYE;
    sl_light_as_drawn(&east, 0.0f, 0.0f, &l, &d);
    assert_true(d.position[0] == 1.0f && fabsf(d.position[2] - 6.0f) < 1e-6f);
}

/* Light 0 in motion: turned about y as glRotatef turns it, w kept; ten
 * steps of a tenth of the time land where one step of the whole does (the
 * speed is the time's, not the frame count's), and O toggles the motion. */
static void light_in_motion_turns_light_0(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_light *l = &lab.s.scene.lights[0];
    const float p[4] = {1.0f, 0.5f, 0.0f, 1.0f};
    memcpy(l->position, p, sizeof p);
    sl_lab_turn_light(&lab, 90.0);
    assert_true(fabsf(l->position[0]) < 1e-6f && fabsf(l->position[2] + 1.0f) < 1e-6f);
    assert_true(l->position[1] == 0.5f && l->position[3] == 1.0f);
    sl_lab one = lab, ten = lab;
    sl_lab_turn_light(&one, SL_LAB_ORBIT_DEG_PER_S * 1.0);
    for (int i = 0; i < 10; i++)
        sl_lab_turn_light(&ten, SL_LAB_ORBIT_DEG_PER_S * 0.1);
    for (int k = 0; k < 3; k++)
        assert_true(fabsf(one.s.scene.lights[0].position[k] - ten.s.scene.lights[0].position[k]) <
                    1e-5f);
    sl_lab_turn_light(&lab, 270.0 + 720.0);
    assert_true(fabsf(l->position[0] - 1.0f) < 1e-5f && fabsf(l->position[2]) < 1e-5f);
    sl_lab_turn_light(&lab, NAN); /* ignored, never a NaN position */
    assert_true(isfinite(l->position[0]));
    sl_action a = sl_lab_key(&lab, 'O');
    assert_true(lab.ov.light_orbit);
    assert_non_null(a.message);
    (void)sl_lab_key(&lab, 'r'); /* an overlay: r keeps it */
    assert_true(lab.ov.light_orbit);
    (void)sl_lab_key(&lab, 'O');
    assert_false(lab.ov.light_orbit);
}

/* K: the back faces' own material and back; its message says where it
 * shows; a saved state keeps it ([back_material]) and r returns to none. */
static void back_material_key(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_action a = sl_lab_key(&lab, 'K');
    assert_true(lab.s.scene.back_own);
    assert_non_null(strstr(a.message, "W, W"));
    assert_memory_not_equal(&lab.s.scene.back, &lab.s.scene.material, sizeof(sl_material));
    press(&lab, 'W', 2);
    a = sl_lab_key(&lab, 'K');
    assert_false(lab.s.scene.back_own);
    assert_non_null(strstr(a.message, "GL_FRONT_AND_BACK"));
    a = sl_lab_key(&lab, 'K');
    assert_true(lab.s.scene.back_own);
    assert_non_null(strstr(a.message, "the inside is"));
    char *text = sl_state_text(&lab, 100, 100);
    assert_non_null(text);
    assert_non_null(strstr(text, "\n[back_material]\n"));
    free(text);
    (void)sl_lab_key(&lab, 'r');
    assert_false(lab.s.scene.back_own);
}

static const struct CMUnitTest lab_lessons_tests[] = {
    cmocka_unit_test(light_in_motion_turns_light_0),
    cmocka_unit_test(lights_as_drawn_follow_their_frame),
    cmocka_unit_test(scene_files_take_frames_and_clip),
    cmocka_unit_test(camera_view_matches_the_gl_calls),
    cmocka_unit_test(eye_position_is_the_inverse),
    cmocka_unit_test(world_frame_at_home_is_the_lecture),
    cmocka_unit_test(projections_show_the_same_plane),
    cmocka_unit_test(camera_keys_orbit_and_switch),
    cmocka_unit_test(frame_key_cycles_every_light),
    cmocka_unit_test(spot_keys_stay_in_gl_range),
    cmocka_unit_test(w_and_attenuation_keys),
    cmocka_unit_test(switches_toggle_and_reset),
    cmocka_unit_test(back_material_key),
};

SL_TEST_MAIN(lab_lessons_tests)
