/* test_mesh_variants_gl.c - the mesh variants drawn (mesh_variants.h,
 * render.c): every draw path gives the same image, averaged normals
 * change the picture only once subdivided, bisection alone leaves the
 * error view's silhouette figure where depth 0 has it, and the other
 * solids' image error is larger than the icosahedron's at the same
 * triangle count. */
#include "sl_test.h"

#include <math.h>
#include <stdlib.h>

#include "core/image/golden.h"
#include "platform/headless.h"
#include "gl/pixel_views.h"
#include "gl/readback.h"
#include "core/light/reference.h"
#include "gl/render.h"

#define SIZE 256

static sl_scene scene;

static int setup(void **state)
{
    (void)state;
    return sl_scene_preset("lecture", &scene) ? 0 : -1;
}

static sl_frame frame(int depth)
{
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &scene;
    f.rot_x = 20.0f;
    f.rot_y = 30.0f;
    f.depth = depth;
    f.path = SL_DRAW_AUTO;
    return f;
}

static sl_image draw(sl_renderer *r, const sl_frame *f)
{
    char err[256];
    sl_image img = {0};
    if (!sl_render(r, f, 0, 0, SIZE, SIZE, err, sizeof err) ||
        !sl_read_rgb(0, 0, SIZE, SIZE, &img, err, sizeof err))
        fail_msg("%s", err);
    return img;
}

static sl_error_figures figures(sl_renderer *r, const sl_frame *f)
{
    char err[256];
    sl_error_figures e;
    if (!sl_render_error_figures(r, f, SIZE, SIZE, &e, err, sizeof err))
        fail_msg("%s", err);
    return e;
}

/* Immediate (glBegin from the cached mesh), display list, client arrays
 * and buffer objects draw each variant to the same pixels. */
static void every_path_draws_the_same(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    sl_frame variants[4] = {frame(2), frame(2), frame(2), frame(3)};
    variants[0].normals = SL_NORMALS_AVERAGE;
    variants[1].solid = SL_SOLID_OCTAHEDRON;
    variants[2].subdivision = SL_SUBDIV_BISECT;
    variants[3].solid = SL_SOLID_TETRAHEDRON;
    variants[3].faceted = true;
    for (int v = 0; v < 4; v++) {
        sl_frame f = variants[v];
        f.path = SL_DRAW_VBO;
        sl_image want = draw(r, &f);
        static const sl_draw_path paths[] = {SL_DRAW_IMMEDIATE, SL_DRAW_DLIST, SL_DRAW_ARRAYS};
        for (int p = 0; p < 3; p++) {
            f.path = paths[p];
            sl_image got = draw(r, &f);
            sl_cmp_result c = sl_image_compare(&got, &want);
            if (c.verdict != SL_CMP_EXACT)
                fail_msg("variant %d, path %s: max %d rmse %.3f against vbo", v,
                         sl_draw_name(paths[p]), c.max_diff, c.rmse);
            sl_image_free(&got);
        }
        sl_image_free(&want);
    }
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* Averaged normals: on the icosahedron they are the sphere normals (to
 * 6e-8), so interpolate draws the same picture (measured: identical; a
 * level is allowed); at depth 2 they lean up to 0.76 degrees and the
 * picture moves (measured: max 3 levels, rmse 0.384; against the
 * reference at 512x512 rmse 7.056 against the sphere normals' 7.047). */
static void averaged_normals_show_once_subdivided(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    for (int d = 0; d <= 2; d += 2) {
        sl_frame f = frame(d);
        sl_image sphere = draw(r, &f);
        f.normals = SL_NORMALS_AVERAGE;
        sl_image avg = draw(r, &f);
        sl_cmp_result c = sl_image_compare(&avg, &sphere);
        if (d == 0 ? c.max_diff > 1 : c.max_diff == 0)
            fail_msg("depth %d: averaged against sphere normals max %d rmse %.3f", d, c.max_diff,
                     c.rmse);
        printf("depth %d: averaged against sphere normals max %d rmse %.3f\n", d, c.max_diff,
               c.rmse);
        sl_image_free(&sphere);
        sl_image_free(&avg);
    }
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* Slides 60-61: bisection alone.  The error view's silhouette figure
 * (pixels covered by the reference or the mesh, not both) stays the
 * icosahedron's at every depth, while the pushed mesh's falls some 3.5x
 * a depth.  Measured at 256x256: bisect 5734 px at depths 0-4; pushed
 * 5734, 1786, 454, 114, 24. */
static void bisection_keeps_the_silhouette(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    sl_frame f = frame(0);
    long base = figures(r, &f).silhouette_px, pushed_before = base;
    assert_true(base > 1000);
    for (int d = 1; d <= 4; d++) {
        f = frame(d);
        f.subdivision = SL_SUBDIV_BISECT;
        long bisect = figures(r, &f).silhouette_px;
        if (bisect < base - base / 100)
            fail_msg("bisect d%d: silhouette %ld px, fell from depth 0's %ld", d, bisect, base);
        f.subdivision = SL_SUBDIV_PUSH;
        long pushed = figures(r, &f).silhouette_px;
        if (pushed * 3 > pushed_before)
            fail_msg("pushed d%d: silhouette %ld px, not a third of %ld", d, pushed, pushed_before);
        pushed_before = pushed;
    }
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* The image error (rmse against the per-pixel reference) of the other
 * solids against the icosahedron's at the same triangle count, the
 * icosahedron's interpolated between its depths in log N, log rmse (the
 * counts never meet).  Measured at 256x256, rotation 20,30: octahedron
 * d3 (512 triangles) rmse 5.382, 1.015x the icosahedron's 5.305; d4
 * (2048) 1.020x; tetrahedron d3 (256) 1.255x, d4 (1024) 1.213x.  The
 * octahedron's margin in the picture is small, though its radial error
 * is 1.37x the icosahedron's (test_mesh_variants.c): Gouraud shading
 * hides most of the shape's error inside the disc. */
static void other_solids_err_more_at_the_same_count(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    double log_n[6], log_e[6];
    for (int d = 0; d <= 5; d++) {
        sl_frame f = frame(d);
        log_n[d] = log((double)sl_frame_count(&f).triangles);
        log_e[d] = log(figures(r, &f).rmse);
    }
    static const struct {
        sl_solid solid;
        int depth;
        double at_least;
    } cases[] = {{SL_SOLID_OCTAHEDRON, 3, 1.01},
                 {SL_SOLID_OCTAHEDRON, 4, 1.01},
                 {SL_SOLID_TETRAHEDRON, 3, 1.15},
                 {SL_SOLID_TETRAHEDRON, 4, 1.1}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        sl_frame f = frame(cases[i].depth);
        f.solid = cases[i].solid;
        double x = log((double)sl_frame_count(&f).triangles), ico = NAN;
        for (int d = 0; d < 5; d++)
            if (x >= log_n[d] && x <= log_n[d + 1])
                ico = exp(log_e[d] + (x - log_n[d]) / (log_n[d + 1] - log_n[d]) *
                                         (log_e[d + 1] - log_e[d]));
        double rmse = figures(r, &f).rmse, ratio = rmse / ico;
        if (!(ratio >= cases[i].at_least))
            fail_msg("%s d%d: rmse %.3f, %.3fx the icosahedron's %.3f at that count, expected "
                     "at least %.2fx",
                     sl_solid_name(cases[i].solid), cases[i].depth, rmse, ratio, ico,
                     cases[i].at_least);
        printf("%s d%d: rmse %.3f = %.3fx the icosahedron's %.3f at that count\n",
               sl_solid_name(cases[i].solid), cases[i].depth, rmse, ratio, ico);
    }
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

static const struct CMUnitTest mesh_variants_gl_tests[] = {
    cmocka_unit_test_setup(every_path_draws_the_same, setup),
    cmocka_unit_test_setup(averaged_normals_show_once_subdivided, setup),
    cmocka_unit_test_setup(bisection_keeps_the_silhouette, setup),
    cmocka_unit_test_setup(other_solids_err_more_at_the_same_count, setup),
};

SL_TEST_MAIN(mesh_variants_gl_tests)
