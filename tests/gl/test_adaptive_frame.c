/*
 * test_adaptive_frame.c - the lab's adaptive subdivision (M, --subdivision
 * adaptive): in subdivide mode the sphere is mesh_adaptive.h's mesh for
 * the view, its tolerance the largest of the renderer's ladder whose
 * image meets --depth auto's bound as measured (interior RMSE at most one
 * level against the per-pixel reference, SL_AUTO_RMSE_LEVELS).  Rendered
 * headless through the lab's own frame (sl_render_lab), at the 512² of
 * shading-bench's targets, for the lecture's diffuse scene and the
 * specular highlight one.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/state/depth_auto.h"
#include "core/image/golden.h"
#include "platform/headless.h"
#include "core/ui/hud.h"
#include "core/lab/lab.h"
#include "gl/lab_frame.h"
#include "gl/pixel_views.h"
#include "gl/render.h"
#include "sl_test.h"

#define SIZE 512

typedef struct gl {
    sl_headless *ctx;
    sl_renderer *r;
} gl;

static gl gl_open(void)
{
    char err[256];
    gl g = {sl_headless_create(SIZE, SIZE, err, sizeof err), NULL};
    if (!g.ctx)
        fail_msg("context: %s", err);
    g.r = sl_renderer_create();
    assert_non_null(g.r);
    return g;
}

static void gl_close(gl *g)
{
    sl_renderer_destroy(g->r, true);
    sl_headless_destroy(g->ctx);
}

static sl_lab lab_of(const char *preset, float rx, float ry)
{
    sl_lab lab;
    sl_lab_init(&lab);
    sl_scene s;
    assert_true(sl_scene_preset(preset, &s));
    sl_lab_set_scene(&lab, &s);
    lab.s.mode = SL_MODE_SUBDIVIDE;
    lab.s.depth = 4; /* what --depth auto picks at 512² for both scenes */
    lab.s.subdivision = SL_SUBDIV_ADAPTIVE;
    lab.s.rot_x = rx;
    lab.s.rot_y = ry;
    return lab;
}

static sl_image draw(gl *g, const sl_lab *lab)
{
    char err[256];
    if (!sl_render_lab(g->r, lab, SIZE, SIZE, err, sizeof err))
        fail_msg("render: %s", err);
    sl_image img;
    if (!sl_headless_read(g->ctx, &img, err, sizeof err))
        fail_msg("read: %s", err);
    return img;
}

static sl_error_figures figures(gl *g, const sl_lab *lab)
{
    char err[256];
    sl_frame f = sl_frame_for(lab, SL_MODE_SUBDIVIDE);
    sl_error_figures e;
    if (!sl_render_error_figures(g->r, &f, SIZE, SIZE, &e, err, sizeof err))
        fail_msg("figures: %s", err);
    return e;
}

/* The frame meets the bound with fewer triangles than the uniform depth
 * 4 (5120), the depth --depth auto draws there, and the HUD's figure is
 * the one measured. */
static void meets_the_bound_with_fewer_triangles(void **state)
{
    (void)state;
    static const char *const scenes[] = {"lecture", "highlight"};
    static const float rots[][2] = {{20.0f, 30.0f}, {0.0f, 0.0f}, {-35.0f, 120.0f}};
    gl g = gl_open();
    for (size_t s = 0; s < sizeof scenes / sizeof scenes[0]; s++)
        for (size_t k = 0; k < sizeof rots / sizeof rots[0]; k++) {
            sl_lab lab = lab_of(scenes[s], rots[k][0], rots[k][1]);
            sl_image img = draw(&g, &lab);
            sl_adaptive_info ai = sl_render_adaptive_info(g.r);
            sl_error_figures e = figures(&g, &lab);
            printf("%s %g,%g: tolerance %g, %u triangles, levels 0-%d, interior rmse %.3f "
                   "(picked %.3f), silhouette px %ld\n",
                   scenes[s], (double)rots[k][0], (double)rots[k][1], ai.tolerance,
                   ai.triangles, ai.deepest, e.interior_rmse, ai.interior_rmse,
                   e.silhouette_px);
            assert_true(ai.drawn);
            assert_true(e.interior_rmse <= SL_AUTO_RMSE_LEVELS);
            assert_true(ai.interior_rmse >= 0.0);
            assert_true(ai.interior_rmse == e.interior_rmse);
            assert_true(ai.triangles < 5120u);
            sl_image_free(&img);
        }
    gl_close(&g);
}

/* The pick is the largest tolerance that meets the bound: the one above
 * it in the ladder, tried by hand, misses it.  (The bisection assumes the
 * error falls with the tolerance; this is where that would show.) */
static void the_pick_is_the_largest_that_meets(void **state)
{
    (void)state;
    static const char *const scenes[] = {"lecture", "highlight"};
    gl g = gl_open();
    for (size_t s = 0; s < sizeof scenes / sizeof scenes[0]; s++) {
        sl_lab lab = lab_of(scenes[s], 20.0f, 30.0f);
        sl_image img = draw(&g, &lab);
        sl_image_free(&img);
        sl_frame f = sl_frame_for(&lab, SL_MODE_SUBDIVIDE);
        double tol = -1.0;
        assert_true(sl_render_adaptive_picked(g.r, &f, SIZE, SIZE, &tol, NULL));
        int i = 0;
        while (i < SL_RENDER_ADAPTIVE_N_TOLS && sl_render_adaptive_tols[i] != tol)
            i++;
        assert_true(i < SL_RENDER_ADAPTIVE_N_TOLS);
        assert_true(i > 0); /* 64 levels never meets a one-level bound here */
        char err[256];
        sl_error_figures e;
        sl_render_adaptive_force(g.r, sl_render_adaptive_tols[i - 1]);
        bool ok = sl_render_error_figures(g.r, &f, SIZE, SIZE, &e, err, sizeof err);
        sl_render_adaptive_force(g.r, 0.0);
        if (!ok)
            fail_msg("%s", err);
        printf("%s: picked %g, the next larger %g gives interior rmse %.3f\n", scenes[s], tol,
               sl_render_adaptive_tols[i - 1], e.interior_rmse);
        assert_true(e.interior_rmse > SL_AUTO_RMSE_LEVELS);
    }
    gl_close(&g);
}

/* The mesh is the view's: turning the sphere changes it, and a frame
 * drawn after another view is the same, byte for byte, as one drawn by a
 * fresh renderer (no mesh or pick of the old view left in use). */
static void the_mesh_follows_the_view(void **state)
{
    (void)state;
    gl g = gl_open();
    sl_lab a = lab_of("highlight", 0.0f, 0.0f), b = lab_of("highlight", 20.0f, 30.0f);
    sl_image ia = draw(&g, &a);
    sl_adaptive_info first = sl_render_adaptive_info(g.r);
    sl_image ib = draw(&g, &b);
    sl_adaptive_info second = sl_render_adaptive_info(g.r);
    gl_close(&g);
    gl h = gl_open();
    sl_image fresh = draw(&h, &b);
    gl_close(&h);
    printf("0,0: %u triangles; 20,30: %u\n", first.triangles, second.triangles);
    assert_true(sl_image_hash(&ib) == sl_image_hash(&fresh));
    /* Refined towards the view: the same scene turned is another mesh. */
    assert_true(first.triangles != second.triangles || sl_image_hash(&ia) != sl_image_hash(&ib));
    sl_image_free(&ia);
    sl_image_free(&ib);
    sl_image_free(&fresh);
}

/* Where the adaptive mesh does not apply, the frame is the pushed
 * icosphere's at the state's depth, pixel for pixel. */
static void elsewhere_the_uniform_mesh(void **state)
{
    (void)state;
    gl g = gl_open();
    for (int c = 0; c < 4; c++) {
        sl_lab lab = lab_of("highlight", 20.0f, 30.0f);
        lab.s.depth = 3;
        const char *what = "";
        switch (c) {
        case 0: lab.s.mode = SL_MODE_FACETED; what = "faceted"; break;
        case 1: lab.s.solid = SL_SOLID_OCTAHEDRON; what = "octahedron"; break;
        case 2: lab.s.scene.clip = true; what = "cut open"; break;
        default: lab.s.scene.scale[1] = 0.5f; what = "scaled"; break;
        }
        const char *why = NULL;
        assert_false(sl_frame_adaptive(&lab, lab.s.mode, &why));
        assert_non_null(why);
        sl_image ad = draw(&g, &lab);
        lab.s.subdivision = SL_SUBDIV_PUSH;
        sl_image push = draw(&g, &lab);
        printf("%s: %s\n", what, why);
        assert_true(sl_image_hash(&ad) == sl_image_hash(&push));
        sl_image_free(&ad);
        sl_image_free(&push);
    }
    gl_close(&g);
}

/* What the student reads: the HUD counts the mesh drawn (the renderer's,
 * not the depth's), names the tolerance and the measured figure, and the
 * mode line and + say that the depth waits for the uniform mesh. */
static void the_hud_says_what_was_drawn(void **state)
{
    (void)state;
    gl g = gl_open();
    sl_lab lab = lab_of("highlight", 20.0f, 30.0f);
    sl_image img = draw(&g, &lab);
    sl_image_free(&img);
    sl_adaptive_info ai = sl_render_adaptive_info(g.r);
    gl_close(&g);
    sl_hud_figures fig = {-1.0, NULL, NULL, NULL, NULL, NULL, &ai, NULL};
    sl_hud_item items[SL_HUD_ITEMS_MAX];
    int n = sl_hud_items(&lab, &fig, items, SL_HUD_ITEMS_MAX);
    char counts[64], tol[64];
    snprintf(counts, sizeof counts, "%u triangles  %u vertices", ai.triangles, ai.vertices);
    snprintf(tol, sizeof tol, "adaptive: tolerance %g, interior rmse %.2f", ai.tolerance,
             ai.interior_rmse);
    bool saw_counts = false, saw_tol = false;
    for (int i = 0; i < n; i++) {
        printf("hud: %s\n", items[i].line.text);
        saw_counts |= strcmp(items[i].line.text, counts) == 0;
        saw_tol |= strncmp(items[i].line.text, tol, strlen(tol)) == 0;
    }
    assert_true(saw_counts);
    assert_true(saw_tol);
    /* Without the renderer's figures the HUD cannot know the counts: it
     * says nothing of a tolerance rather than a wrong one. */
    n = sl_hud_items(&lab, NULL, items, SL_HUD_ITEMS_MAX);
    for (int i = 0; i < n; i++)
        assert_null(strstr(items[i].line.text, "tolerance"));
    char mode[128];
    sl_hud_mode_line(&lab, mode, sizeof mode);
    assert_string_equal(mode, "mode subdivide  depth 4 (drawn: adaptive)");
    sl_action a = sl_lab_key(&lab, '+');
    assert_int_equal(lab.s.depth, 5);
    assert_non_null(a.message);
    assert_non_null(strstr(a.message, "adaptive one refines itself"));
}

static const struct CMUnitTest adaptive_frame_tests[] = {
    cmocka_unit_test(the_hud_says_what_was_drawn),
    cmocka_unit_test(meets_the_bound_with_fewer_triangles),
    cmocka_unit_test(the_pick_is_the_largest_that_meets),
    cmocka_unit_test(the_mesh_follows_the_view),
    cmocka_unit_test(elsewhere_the_uniform_mesh),
};

SL_TEST_MAIN(adaptive_frame_tests)
