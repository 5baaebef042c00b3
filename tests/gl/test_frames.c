/*
 * test_frames - where a light is set changes the picture (slides 3 and 20:
 * "light positions will be transformed by the modelview matrix"), and the
 * cut-open sphere shows its inside, lit only with two-sided lighting.
 * Rendered headless through the lab's own frame (sl_render_lab).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/image/golden.h"
#include "platform/headless.h"
#include "core/lab/lab.h"
#include "gl/lab_frame.h"
#include "gl/render.h"
#include "sl_test.h"
#include "core/formats/state_file.h"

#define SIZE 160

static sl_image draw(const sl_lab *lab)
{
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    if (!ctx)
        fail_msg("context: %s", err);
    sl_renderer *r = sl_renderer_create();
    assert_non_null(r);
    if (!sl_render_lab(r, lab, SIZE, SIZE, err, sizeof err))
        fail_msg("render: %s", err);
    sl_image img;
    if (!sl_headless_read(ctx, &img, err, sizeof err))
        fail_msg("read: %s", err);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    return img;
}

static void lab_with(sl_lab *lab, const char *preset, float rx, float ry)
{
    sl_lab_init(lab);
    sl_scene s;
    assert_true(sl_scene_preset(preset, &s));
    sl_lab_set_scene(lab, &s);
    lab->s.rot_x = rx;
    lab->s.rot_y = ry;
}

static void set_frame(sl_lab *lab, sl_light_frame f)
{
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        lab->s.scene.lights[i].frame = f;
}

static long differing(const sl_image *a, const sl_image *b)
{
    return sl_image_compare(a, b).bad_pixels;
}

/* Turned to 40,30 in flat mode, a light set after glRotatef turns with the
 * sphere: another picture.  At 0,0 the rotation is the identity and the two
 * frames draw the same, byte for byte. */
static void model_frame_turns_with_the_sphere(void **state)
{
    (void)state;
    const char *presets[] = {"point", "directional", "spot"};
    for (int p = 0; p < 3; p++) {
        sl_lab lab;
        lab_with(&lab, presets[p], 40.0f, 30.0f);
        sl_image world = draw(&lab);
        set_frame(&lab, SL_LIGHT_FRAME_MODEL);
        sl_image model = draw(&lab);
        if (differing(&world, &model) < 100)
            fail_msg("%s at 40,30: world and model frames differ in %ld pixels", presets[p],
                     differing(&world, &model));
        sl_image_free(&world);
        sl_image_free(&model);

        lab_with(&lab, presets[p], 0.0f, 0.0f);
        world = draw(&lab);
        set_frame(&lab, SL_LIGHT_FRAME_MODEL);
        model = draw(&lab);
        assert_true(sl_image_compare(&world, &model).hash_actual ==
                    sl_image_compare(&world, &model).hash_expected);
        sl_image_free(&world);
        sl_image_free(&model);
    }
}

/* The eye frame is set before the camera's glTranslatef(0,0,-6), the
 * world frame after it (camera.h).  A direction is not moved by a
 * translation, so with the camera at home a directional light draws the
 * same in both; a positional light's numbers in the eye frame are 6 units
 * nearer the viewer, and the eye light at the world light's place minus
 * (0,0,6) draws the world light's picture byte for byte. */
static void eye_frame_is_world_pushed_back_6(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, "directional", 40.0f, 30.0f);
    sl_image world = draw(&lab);
    set_frame(&lab, SL_LIGHT_FRAME_EYE);
    sl_image eye = draw(&lab);
    assert_int_equal(differing(&world, &eye), 0);
    sl_image_free(&world);
    sl_image_free(&eye);

    lab_with(&lab, "point", 40.0f, 30.0f);
    world = draw(&lab);
    set_frame(&lab, SL_LIGHT_FRAME_EYE);
    eye = draw(&lab);
    if (differing(&world, &eye) < 100)
        fail_msg("point light, same numbers: eye and world differ in only %ld pixels",
                 differing(&world, &eye));
    sl_image_free(&eye);
    sl_light *l = &lab.s.scene.lights[0];
    assert_true(l->position[3] == 1.0f);
    l->position[2] -= (float)SL_CAMERA_DISTANCE;
    eye = draw(&lab);
    assert_int_equal(differing(&world, &eye), 0);
    sl_image_free(&world);
    sl_image_free(&eye);
}

/* The orbit moves the viewer: a world light stays in the scene (the lit
 * side turns away with the camera), an eye light goes with the viewer, so
 * the sphere, the same from every side, looks nearly the same. */
static void orbit_moves_world_lights_not_eye_lights(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, "directional", 0.0f, 0.0f);
    lab.s.mode = SL_MODE_SUBDIVIDE;
    lab.s.depth = 5;
    sl_image home = draw(&lab);
    lab.s.camera.yaw = 90.0f;
    sl_image world = draw(&lab);
    set_frame(&lab, SL_LIGHT_FRAME_EYE);
    sl_image eye = draw(&lab);
    long moved = differing(&home, &world), kept = differing(&home, &eye);
    printf("orbit 90: world light %ld pixels differ, eye light %ld\n", moved, kept);
    assert_true(moved > 2000);
    /* Only the mesh's own asymmetry at depth 5, seen from another side:
     * a few outline pixels. */
    assert_true(kept * 50 < moved);
    sl_image_free(&home);
    sl_image_free(&world);
    sl_image_free(&eye);
}

/* The highlight of an image: its brightest RGB sum and the centroid of
 * the pixels within 5% of it. */
typedef struct highlight {
    int peak;
    double x, y;
} highlight;

static highlight highlight_of(const sl_image *img)
{
    highlight h = {0, 0.0, 0.0};
    for (int i = 0; i < img->width * img->height; i++) {
        const uint8_t *p = img->pixels + 3 * i;
        int sum = p[0] + p[1] + p[2];
        if (sum > h.peak)
            h.peak = sum;
    }
    double n = 0.0;
    for (int i = 0; i < img->width * img->height; i++) {
        const uint8_t *p = img->pixels + 3 * i;
        if (p[0] + p[1] + p[2] >= 0.95 * h.peak) {
            h.x += i % img->width;
            h.y += i / img->width;
            n += 1.0;
        }
    }
    h.x /= n;
    h.y /= n;
    return h;
}

/* Slide 7: with GL_LIGHT_MODEL_LOCAL_VIEWER the specular term uses the
 * true direction to the eye, 6 units from the centre (docs/design.md's camera).
 * brass-local-viewer.ini shows its highlight as bright as the distant
 * viewer's, moved towards the eye's side, in both projections.  (With the
 * eye at the sphere's centre, as before the camera, n.h <= 0 everywhere
 * and the highlight vanished: peak RGB sum 402 against 743.) */
static void local_viewer_moves_the_highlight(void **state)
{
    (void)state;
    char path[512], err[256];
    snprintf(path, sizeof path, "%s/scenes/brass-local-viewer.ini", SL_SOURCE_DIR);
    sl_scene local;
    if (!sl_scene_load_file(path, &local, err, sizeof err))
        fail_msg("%s", err);
    assert_true(local.local_viewer);
    sl_scene distant = local;
    distant.local_viewer = false;
    for (int proj = 0; proj < 2; proj++) {
        sl_lab lab;
        sl_lab_init(&lab);
        sl_lab_set_scene(&lab, &distant);
        lab.s.mode = SL_MODE_SUBDIVIDE;
        lab.s.depth = 5;
        lab.s.camera.projection = proj ? SL_PROJ_PERSPECTIVE : SL_PROJ_ORTHO;
        sl_image far_img = draw(&lab);
        lab.s.scene.local_viewer = true;
        sl_image near_img = draw(&lab);
        highlight f = highlight_of(&far_img), n = highlight_of(&near_img);
        double moved = hypot(n.x - f.x, n.y - f.y);
        printf("%s: peak %d / %d (distant / local), highlight at %.1f,%.1f / %.1f,%.1f: moved "
               "%.2f px\n",
               proj ? "perspective" : "ortho", f.peak, n.peak, f.x, f.y, n.x, n.y, moved);
        assert_true(n.peak >= 0.9 * f.peak);
        assert_true(moved >= 1.0);
        /* Towards the image's centre: the eye is in front of it. */
        assert_true(hypot(n.x - SIZE / 2.0, n.y - SIZE / 2.0) <
                    hypot(f.x - SIZE / 2.0, f.y - SIZE / 2.0));
        sl_image_free(&far_img);
        sl_image_free(&near_img);
    }
}

/* F, the local viewer's key: through sl_lab_key it moves the highlight as
 * the scene file does, F twice is the start again, and where nothing can
 * move (no specular, the unlit fan) the message says why. */
static void local_viewer_key_moves_the_highlight(void **state)
{
    (void)state;
    char path[512], err[256];
    snprintf(path, sizeof path, "%s/scenes/brass-local-viewer.ini", SL_SOURCE_DIR);
    sl_scene brass;
    if (!sl_scene_load_file(path, &brass, err, sizeof err))
        fail_msg("%s", err);
    brass.local_viewer = false;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_lab_set_scene(&lab, &brass);
    lab.s.mode = SL_MODE_SUBDIVIDE;
    lab.s.depth = 5;
    sl_image far_img = draw(&lab);
    sl_action act = sl_lab_key(&lab, 'F');
    assert_true(lab.s.scene.local_viewer);
    assert_non_null(act.message);
    assert_non_null(strstr(act.message, "LOCAL_VIEWER true"));
    sl_image near_img = draw(&lab);
    highlight f = highlight_of(&far_img), n = highlight_of(&near_img);
    printf("F: highlight at %.1f,%.1f -> %.1f,%.1f, %ld pixels differ\n", f.x, f.y, n.x, n.y,
           differing(&far_img, &near_img));
    assert_true(hypot(n.x - f.x, n.y - f.y) >= 1.0);
    act = sl_lab_key(&lab, 'F');
    assert_false(lab.s.scene.local_viewer);
    assert_non_null(strstr(act.message, "LOCAL_VIEWER false"));
    sl_image back = draw(&lab);
    assert_int_equal(differing(&far_img, &back), 0);
    sl_image_free(&far_img);
    sl_image_free(&near_img);
    sl_image_free(&back);

    /* The lecture's material has no specular: v enters nothing drawn. */
    lab_with(&lab, "lecture", 0.0f, 0.0f);
    act = sl_lab_key(&lab, 'F');
    assert_true(lab.s.scene.local_viewer);
    assert_non_null(act.message);
    assert_non_null(strstr(act.message, "no highlight"));
    lab_with(&lab, "fan", 0.0f, 0.0f);
    act = sl_lab_key(&lab, 'F');
    assert_false(lab.s.scene.local_viewer);
    assert_non_null(strstr(act.message, "unlit"));
}

/* W: cut open, the half facing the viewer is gone and the inside shows:
 * dark with one-sided lighting (back faces lit as if facing away), lit
 * with GL_LIGHT_MODEL_TWO_SIDE. */
static void cut_open_shows_the_inside(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, "lecture", 20.0f, 30.0f);
    lab.s.mode = SL_MODE_SUBDIVIDE;
    lab.s.depth = 3;
    sl_image closed = draw(&lab);
    (void)sl_lab_key(&lab, 'W');
    assert_true(lab.s.scene.clip && !lab.s.scene.two_side);
    sl_image one = draw(&lab);
    (void)sl_lab_key(&lab, 'W');
    assert_true(lab.s.scene.clip && lab.s.scene.two_side);
    sl_image two = draw(&lab);
    assert_true(differing(&closed, &one) > 1000);
    assert_true(differing(&one, &two) > 1000);
    /* The inside is brighter lit two-sided than one-sided, summed over the
     * picture. */
    long sum_one = 0, sum_two = 0;
    for (size_t i = 0; i < (size_t)SIZE * SIZE * 3; i++) {
        sum_one += one.pixels[i];
        sum_two += two.pixels[i];
    }
    assert_true(sum_two > sum_one);
    /* Closed again: the sphere as before, but under the lecture's
     * (0, 0, 1, 0) the two-sided step moved light 0 to (-1, 1, 1, 0) and it
     * stays there (r restores it), so the picture is the closed sphere lit
     * from there. */
    const float off_axis[4] = {-1.0f, 1.0f, 1.0f, 0.0f};
    assert_memory_equal(lab.s.scene.lights[0].position, off_axis, sizeof off_axis);
    (void)sl_lab_key(&lab, 'W');
    assert_true(!lab.s.scene.clip && !lab.s.scene.two_side);
    sl_image back = draw(&lab);
    sl_lab moved;
    lab_with(&moved, "lecture", 20.0f, 30.0f);
    moved.s.mode = SL_MODE_SUBDIVIDE;
    moved.s.depth = 3;
    memcpy(moved.s.scene.lights[0].position, off_axis, sizeof off_axis);
    sl_image closed_moved = draw(&moved);
    assert_true(differing(&closed, &back) > 1000);
    assert_int_equal(differing(&closed_moved, &back), 0);
    sl_image_free(&closed_moved);
    sl_image_free(&closed);
    sl_image_free(&one);
    sl_image_free(&two);
    sl_image_free(&back);
}

static const struct CMUnitTest frames_tests[] = {
    cmocka_unit_test(model_frame_turns_with_the_sphere),
    cmocka_unit_test(eye_frame_is_world_pushed_back_6),
    cmocka_unit_test(orbit_moves_world_lights_not_eye_lights),
    cmocka_unit_test(local_viewer_moves_the_highlight),
    cmocka_unit_test(local_viewer_key_moves_the_highlight),
    cmocka_unit_test(cut_open_shows_the_inside),
};

SL_TEST_MAIN(frames_tests)
