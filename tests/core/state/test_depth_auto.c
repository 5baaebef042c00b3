/* test_depth_auto.c - the error model behind --depth auto, checked against
 * the mesh's own error and against rendered images measured against the
 * per-pixel reference. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sl_test.h"

#include "bench_util.h"
#include "core/formats/cli.h"
#include "core/state/depth_auto.h"
#include "platform/headless.h"
#include "core/geom/mesh.h"
#include "gl/render.h"
#include "core/scene/scene.h"
#include "core/light/reference.h"

static sl_scene preset(const char *name)
{
    sl_scene s;
    assert_true(sl_scene_preset(name, &s));
    return s;
}

/* eps(d) bounds the built mesh's radial error from above at every depth,
 * and tightly (within 5%) from depth 2 on. */
static void sagitta_bounds_mesh(void **state)
{
    (void)state;
    char err[256];
    for (int d = 0; d <= 8; d++) {
        sl_mesh m;
        assert_true(sl_mesh_icosphere(d, &m, err, sizeof err));
        double radial = sl_mesh_sphere_error(&m).radial;
        sl_mesh_free(&m);
        double model = sl_auto_sagitta(d);
        assert_true(radial <= model);
        /* d0 0.205 against 0.292, d1 0.066 against 0.073. */
        assert_true(radial >= (d >= 2 ? 0.95 : d == 1 ? 0.88 : 0.6) * model);
    }
}

static void radius_of_viewport(void **state)
{
    (void)state;
    sl_scene s = preset("lecture");
    assert_true(fabs(sl_auto_radius_px(512, 512, &s) - 512.0 / 3.0) < 1e-9);
    assert_true(fabs(sl_auto_radius_px(600, 400, &s) - 400.0 / 3.0) < 1e-9);
    assert_true(fabs(sl_auto_radius_px(300, 900, &s) - 100.0) < 1e-9);
    s.scale[1] = 2.0f;
    assert_true(fabs(sl_auto_radius_px(300, 300, &s) - 200.0) < 1e-9);
}

/* K1 and K2 from the scene's numbers: the lecture's red channel is
 * kd 0.8 x Ld 1; the highlight's blue channel adds shininess 40 of white
 * specular. */
static void gradient_and_curvature_of_presets(void **state)
{
    (void)state;
    sl_scene lec = preset("lecture"), hi = preset("highlight");
    assert_true(fabs(sl_auto_gradient(&lec) - 255.0 * 0.8) < 1e-3);
    assert_true(fabs(sl_auto_curvature(&lec) - 255.0 * 0.7 * 0.8) < 1e-3);
    assert_true(fabs(sl_auto_gradient(&hi) - 255.0 * 0.8) < 1e-3);
    assert_true(fabs(sl_auto_curvature(&hi) - 255.0 * (0.7 * 0.8 + sqrt(0.7 * 40.0))) < 1e-2);
    /* A disabled light adds nothing; no lighting, no shading error. */
    sl_scene two = lec;
    two.lights[3] = two.lights[0];
    two.lights[3].enabled = false;
    assert_true(sl_auto_curvature(&two) == sl_auto_curvature(&lec));
    two.lights[3].enabled = true;
    assert_true(sl_auto_curvature(&two) > 1.9 * sl_auto_curvature(&lec));
    lec.lighting = false;
    assert_true(sl_auto_curvature(&lec) == 0.0 && sl_auto_gradient(&lec) == 0.0);
}

/* The choice is the smallest depth whose estimate meets the bound. */
static void auto_picks_smallest_meeting(void **state)
{
    (void)state;
    const char *scenes[] = {"lecture", "highlight"};
    const int sizes[] = {64, 256, 512, 1024, 4096};
    for (int i = 0; i < 2; i++) {
        sl_scene s = preset(scenes[i]);
        int last = 0;
        for (int k = 0; k < 5; k++) {
            sl_depth_choice c;
            sl_depth_auto(sizes[k], sizes[k], &s, SL_MESH_MAX_DEPTH, &c);
            assert_true(c.est.meets);
            assert_true(c.est.silhouette_px < SL_AUTO_SILHOUETTE_PX);
            assert_true(c.est.shading_rmse <= SL_AUTO_RMSE_LEVELS);
            if (c.depth > 0)
                assert_false(sl_auto_estimate(c.depth - 1, sizes[k], sizes[k], &s).meets);
            assert_true(c.depth >= last); /* a bigger sphere never needs less */
            last = c.depth;
            assert_non_null(strstr(c.reason, "silhouette"));
        }
    }
    /* No depth meets it: the deepest allowed, and the reason says so. */
    sl_scene s = preset("lecture");
    sl_depth_choice c;
    sl_depth_auto(4096, 4096, &s, 3, &c);
    assert_int_equal(c.depth, 3);
    assert_false(c.est.meets);
    assert_non_null(strstr(c.reason, "no depth"));
}

/* The highlight's sharper lobe needs more depth than the lecture's
 * diffuse light at the same size: the shading bound decides there. */
static void specular_needs_more_depth(void **state)
{
    (void)state;
    sl_scene lec = preset("lecture"), hi = preset("highlight");
    sl_depth_choice a, b;
    sl_depth_auto(256, 256, &lec, SL_MESH_MAX_DEPTH, &a);
    sl_depth_auto(256, 256, &hi, SL_MESH_MAX_DEPTH, &b);
    assert_true(b.depth > a.depth);
    assert_non_null(strstr(b.reason, "rmse"));
}

static bool parse(sl_cli *c, char *err, size_t errlen, int argc, const char **argv)
{
    return sl_cli_parse(argc, (char **)argv, SL_FRONT_RENDER, c, err, errlen);
}

/* --depth auto in the shared command line: the model's depth for the size
 * and scene given (whatever their order), a reason, keys after it, and a
 * later --depth N wins. */
static void cli_depth_auto(void **state)
{
    (void)state;
    char err[256];
    sl_cli c;
    const char *a1[] = {"x", "--depth", "auto", "--size", "1024x1024", "--scene", "highlight"};
    assert_true(parse(&c, err, sizeof err, 7, a1));
    sl_scene hi = preset("highlight");
    sl_depth_choice dc;
    sl_depth_auto(1024, 1024, &hi, SL_MESH_MAX_DEPTH, &dc);
    assert_true(c.depth_auto);
    assert_int_equal(c.lab.s.depth, dc.depth);
    assert_string_equal(c.depth_reason, dc.reason);
    sl_scene lec = preset("lecture");
    sl_depth_auto(64, 64, &lec, SL_MESH_MAX_DEPTH, &dc);
    const char *a2[] = {"x", "--size", "64x64", "--depth=auto", "--keys", "+"};
    assert_true(parse(&c, err, sizeof err, 6, a2));
    assert_int_equal(c.lab.s.depth, dc.depth + 1);
    assert_non_null(strstr(c.depth_reason, "keys"));
    const char *a3[] = {"x", "--depth", "auto", "--depth", "3"};
    assert_true(parse(&c, err, sizeof err, 5, a3));
    assert_false(c.depth_auto);
    assert_int_equal(c.lab.s.depth, 3);
    const char *a4[] = {"x", "--depth", "Auto"};
    assert_false(parse(&c, err, sizeof err, 3, a4));
    assert_non_null(strstr(err, "--depth 'Auto'"));
    assert_non_null(strstr(err, "auto"));
}

static void margin_matches_reference(void **state)
{
    (void)state;
    assert_int_equal(SL_AUTO_INTERIOR_MARGIN, SL_ERROR_INTERIOR_MARGIN);
}

/* Measured errors of the icosphere (Gouraud) at depth d: the largest
 * silhouette distance and the mean interior RMSE over rotations. */
typedef struct measured {
    double silhouette, interior_rmse;
} measured;

enum { ROTATIONS = 4 };

static measured measure(sl_headless *ctx, sl_renderer *r, const sl_scene *s, int size, int d)
{
    measured m = {0.0, NAN};
    char err[256];
    uint8_t *cov = malloc((size_t)size * size);
    assert_non_null(cov);
    double sum = 0.0;
    for (int k = 0; k < ROTATIONS; k++) {
        sl_frame f;
        memset(&f, 0, sizeof f);
        f.scene = s;
        f.rot_x = (float)(11 + 37 * k);
        f.rot_y = (float)(23 + 53 * k);
        f.depth = d;
        f.path = SL_DRAW_DEFAULT;
        assert_true(sl_render(r, &f, 0, 0, size, size, err, sizeof err));
        sl_image img = {0};
        assert_true(sl_bench_capture(ctx, size, size, &img, cov, err, sizeof err));
        double dist = sl_bench_silhouette_dist(cov, size, size);
        if (dist > m.silhouette)
            m.silhouette = dist;
        sl_image ref = {0};
        uint8_t *rcov = malloc((size_t)size * size);
        assert_non_null(rcov);
        assert_true(sl_reference_image(s, f.rot_x, f.rot_y, size, size, &ref, rcov, err,
                                       sizeof err));
        sl_error_figures fig;
        assert_true(sl_error_measure(&img, cov, &ref, rcov, &fig, err, sizeof err));
        sum += fig.interior_rmse;
        sl_image_free(&ref);
        free(rcov);
        sl_image_free(&img);
    }
    free(cov);
    m.interior_rmse = sum / ROTATIONS;
    return m;
}

static bool meets(measured m)
{
    return m.silhouette < SL_AUTO_SILHOUETTE_PX &&
           (isnan(m.interior_rmse) || m.interior_rmse <= SL_AUTO_RMSE_LEVELS);
}

/* The model against rendered images: the chosen depth meets the bound as
 * measured, the depth below misses it (so the choice is the cheapest),
 * the silhouette estimate bounds the measured outline gap, and the RMSE
 * estimate is within 40% of the measured RMSE at both depths. */
static void model_matches_measured_images(void **state)
{
    (void)state;
    const char *scenes[] = {"lecture", "highlight"};
    const int sizes[] = {256, 512};
    char err[256];
    for (int k = 0; k < 2; k++) {
        int size = sizes[k];
        sl_headless *ctx = sl_headless_create(size, size, err, sizeof err);
        assert_non_null(ctx);
        sl_renderer *r = sl_renderer_create();
        assert_non_null(r);
        for (int i = 0; i < 2; i++) {
            sl_scene s = preset(scenes[i]);
            sl_depth_choice c;
            sl_depth_auto(size, size, &s, SL_MESH_MAX_DEPTH, &c);
            assert_true(c.depth >= 1);
            measured at = measure(ctx, r, &s, size, c.depth);
            measured below = measure(ctx, r, &s, size, c.depth - 1);
            print_message("%s %d: auto d%d (%s); measured silhouette %.3f/%.3f px, interior "
                          "rmse %.3f/%.3f (d%d/d%d), model %.3f/%.3f\n",
                          scenes[i], size, c.depth, c.reason, at.silhouette, below.silhouette,
                          at.interior_rmse, below.interior_rmse, c.depth, c.depth - 1,
                          c.est.shading_rmse, c.below.shading_rmse);
            assert_true(meets(at));
            assert_false(meets(below));
            assert_true(at.silhouette <= c.est.silhouette_px + 1e-3);
            assert_true(below.silhouette <= c.below.silhouette_px + 1e-3);
            assert_true(fabs(c.est.shading_rmse / at.interior_rmse - 1.0) < 0.4);
            assert_true(fabs(c.below.shading_rmse / below.interior_rmse - 1.0) < 0.4);
        }
        sl_renderer_destroy(r, true);
        sl_headless_destroy(ctx);
    }
}

/* The bound is the README's: interior RMSE within 1 level.  At 300x300 the
 * lecture scene's depth 3 is estimated at 1.03 levels, so the bound alone
 * decides between 3 and 4: a bound raised to 1.25 picked 3 and no test saw
 * it. */
static void lecture_at_300_picks_depth_4(void **state)
{
    (void)state;
    assert_true(SL_AUTO_RMSE_LEVELS == 1.0);
    sl_scene lec = preset("lecture");
    sl_depth_choice c;
    sl_depth_auto(300, 300, &lec, SL_MESH_MAX_DEPTH, &c);
    assert_int_equal(c.depth, 4);
    assert_true(c.below.shading_rmse > SL_AUTO_RMSE_LEVELS);
    assert_true(c.below.shading_rmse < 1.25);
}

static const struct CMUnitTest depth_auto_tests[] = {
    cmocka_unit_test(lecture_at_300_picks_depth_4),
    cmocka_unit_test(sagitta_bounds_mesh),
    cmocka_unit_test(radius_of_viewport),
    cmocka_unit_test(gradient_and_curvature_of_presets),
    cmocka_unit_test(auto_picks_smallest_meeting),
    cmocka_unit_test(specular_needs_more_depth),
    cmocka_unit_test(cli_depth_auto),
    cmocka_unit_test(margin_matches_reference),
    cmocka_unit_test(model_matches_measured_images),
};

SL_TEST_MAIN(depth_auto_tests)
