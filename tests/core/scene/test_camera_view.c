/*
 * test_camera_view - the renderer and the per-pixel reference agree under
 * every camera of docs/design.md's contract: both projections, orbits, the
 * three light frames, the local viewer 6 units from the centre and the
 * cut-open sphere.  Each pair is measured as the error view measures it
 * (sl_error_measure): the interior RMSE of a fine Gouraud sphere (depth 8,
 * where the shading error alone is a fraction of a level) and the pixels
 * one image covers and the other does not.  A camera the two disagree on
 * (a wrong ray, a light in the wrong frame, the eye in the wrong place)
 * shows as tens of levels; the reference left at home against an orbited
 * image shows that the comparison bites.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_util.h"
#include "platform/headless.h"
#include "core/light/reference.h"
#include "gl/render.h"
#include "sl_test.h"

#define SIZE 200
#define DEPTH 8

static sl_scene preset(const char *name)
{
    sl_scene s;
    assert_true(sl_scene_preset(name, &s));
    return s;
}

typedef struct figures {
    double interior_rmse;
    long silhouette_px, covered_px;
} figures;

static sl_headless *ctx;
static sl_renderer *r;

static int setup(void **state)
{
    (void)state;
    char err[256];
    ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    if (!ctx) {
        fprintf(stderr, "context: %s\n", err);
        return -1;
    }
    r = sl_renderer_create();
    return r ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    return 0;
}

/* The image of scene s under camera cam against the reference of scene
 * ref (s itself, or a changed one for the negative controls) under
 * ref_cam. */
static figures measure_against(const sl_scene *s, const sl_scene *ref, sl_camera cam,
                               sl_camera ref_cam, float rx, float ry)
{
    char err[256];
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = s;
    f.camera = cam;
    f.rot_x = rx;
    f.rot_y = ry;
    f.depth = DEPTH;
    f.path = SL_DRAW_DEFAULT;
    if (!sl_render(r, &f, 0, 0, SIZE, SIZE, err, sizeof err))
        fail_msg("render: %s", err);
    uint8_t *cov = malloc(SIZE * SIZE), *rcov = malloc(SIZE * SIZE);
    assert_non_null(cov);
    assert_non_null(rcov);
    sl_image img = {0}, ref_img = {0};
    assert_true(sl_bench_capture(ctx, SIZE, SIZE, &img, cov, err, sizeof err));
    if (!sl_reference_image_camera(ref, &ref_cam, rx, ry, SIZE, SIZE, &ref_img, rcov, err,
                                   sizeof err))
        fail_msg("reference: %s", err);
    sl_error_figures fig;
    assert_true(sl_error_measure(&img, cov, &ref_img, rcov, &fig, err, sizeof err));
    sl_image_free(&img);
    sl_image_free(&ref_img);
    free(cov);
    free(rcov);
    return (figures){fig.interior_rmse, fig.silhouette_px, fig.covered_px};
}

static figures measure(const sl_scene *s, sl_camera cam, sl_camera ref_cam, float rx, float ry)
{
    return measure_against(s, s, cam, ref_cam, rx, ry);
}

static const sl_camera cameras[] = {
    {SL_PROJ_ORTHO, 0.0f, 0.0f},        {SL_PROJ_PERSPECTIVE, 0.0f, 0.0f},
    {SL_PROJ_ORTHO, 40.0f, 25.0f},      {SL_PROJ_PERSPECTIVE, 330.0f, 60.0f},
    {SL_PROJ_PERSPECTIVE, 200.0f, 290.0f},
};
enum { N_CAMERAS = sizeof cameras / sizeof cameras[0] };

typedef struct view_case {
    const char *name;
    sl_scene scene;
    float rx, ry;
} view_case;

static int cases_of(view_case *out)
{
    int n = 0;
    out[n++] = (view_case){"highlight", preset("highlight"), 20.0f, 30.0f};
    out[n++] = (view_case){"point", preset("point"), 10.0f, -40.0f};
    out[n++] = (view_case){"spot", preset("spot"), 0.0f, 0.0f};
    /* The local viewer: the highlight moves with the eye 6 units away. */
    view_case lv = {"highlight, local viewer", preset("highlight"), 20.0f, 30.0f};
    lv.scene.local_viewer = true;
    out[n++] = lv;
    view_case eye = {"point, eye frame", preset("point"), 10.0f, -40.0f};
    view_case model = {"two lights, model frame", preset("two-lights"), 30.0f, 60.0f};
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        eye.scene.lights[i].frame = SL_LIGHT_FRAME_EYE;
        /* An eye light 6 units nearer the viewer than the world's: in
         * front of the sphere, as the preset has it at home. */
        if (eye.scene.lights[i].position[3] != 0.0f)
            eye.scene.lights[i].position[2] -= (float)SL_CAMERA_DISTANCE;
        model.scene.lights[i].frame = SL_LIGHT_FRAME_MODEL;
    }
    out[n++] = eye;
    out[n++] = model;
    view_case cut = {"cut open, two-sided", preset("lecture"), 20.0f, 30.0f};
    cut.scene.clip = true;
    cut.scene.two_side = true;
    out[n++] = cut;
    return n;
}

/* Every case under every camera: within 1 level inside the outlines and
 * under 1.5% of the covered pixels on the outline.  Measured: 0.01-0.11
 * levels for the distant lights, 0.19-0.83 for the point light one unit
 * from the surface (its falloff is the steepest thing Gouraud
 * interpolates), no outline pixel at all (the facets of depth 8 lie 4e-6
 * inside the sphere).  At depth 6 the point light measured 1.07-1.82: the
 * shading's own error, which is why the test draws depth 8. */
static void renderer_and_reference_agree_under_every_camera(void **state)
{
    (void)state;
    view_case cases[16];
    int n = cases_of(cases);
    for (int i = 0; i < n; i++)
        for (int c = 0; c < N_CAMERAS; c++) {
            const sl_camera *cam = &cameras[c];
            figures f = measure(&cases[i].scene, *cam, *cam, cases[i].rx, cases[i].ry);
            printf("%-26s %-11s orbit %5.0f,%4.0f: interior rmse %.3f, outline %ld of %ld px\n",
                   cases[i].name, sl_projection_name(cam->projection), (double)cam->yaw,
                   (double)cam->pitch, f.interior_rmse, f.silhouette_px, f.covered_px);
            assert_true(f.covered_px > 5000);
            if (!(f.interior_rmse <= 1.0) || f.silhouette_px * 1000 > 15 * f.covered_px)
                fail_msg("%s under %s %g,%g: rmse %.3f, outline %ld px", cases[i].name,
                         sl_projection_name(cam->projection), (double)cam->yaw,
                         (double)cam->pitch, f.interior_rmse, f.silhouette_px);
        }
}

/* The comparison can fail: the reference left at home, orthographic,
 * against an orbited or perspective image is far off. */
static void a_reference_at_home_misses_other_cameras(void **state)
{
    (void)state;
    const sl_camera home = cameras[0];
    sl_scene s = preset("highlight");
    for (int c = 1; c < N_CAMERAS; c++) {
        figures f = measure(&s, cameras[c], home, 20.0f, 30.0f);
        printf("camera %d against the reference at home: rmse %.3f, outline %ld px\n", c,
               f.interior_rmse, f.silhouette_px);
        assert_true(f.interior_rmse > 3.0 || f.silhouette_px * 100 > 2 * f.covered_px);
    }
    /* The local viewer's eye 6 units away moves the highlight: its image
     * against the reference of a distant viewer is well off. */
    sl_scene lv = preset("highlight");
    lv.local_viewer = true;
    sl_scene far = lv;
    far.local_viewer = false;
    figures f = measure_against(&lv, &far, home, home, 0.0f, 0.0f);
    printf("local viewer against a distant one: interior rmse %.3f\n", f.interior_rmse);
    assert_true(f.interior_rmse > 1.5);
}

static const struct CMUnitTest camera_view_tests[] = {
    cmocka_unit_test_setup_teardown(renderer_and_reference_agree_under_every_camera, setup,
                                    teardown),
    cmocka_unit_test_setup_teardown(a_reference_at_home_misses_other_cameras, setup, teardown),
};

SL_TEST_MAIN(camera_view_tests)
