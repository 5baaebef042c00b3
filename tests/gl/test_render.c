/*
 * test_render.c - the renderer through OSMesa, in-process: every draw path
 * (the per-depth default among them) draws the same image, the image equals the lecture's own code (slides
 * 54, 58, 62-67), no GL state leaks between modes, and the negative
 * controls that need a changed scene or mesh fail the golden comparison.
 */
#include "sl_test.h"

#include <GL/gl.h>
#include <stdlib.h>

#include "lecture_code.h"
#include "core/image/golden.h"
#include "platform/headless.h"
#include "core/image/image.h"
#include "core/image/png.h"
#include "gl/readback.h"
#include "gl/render.h"

#define W 256
#define H 256

typedef struct view {
    sl_mode mode;
    int depth;
    float rx, ry;
    bool line;
} view;

/* Renders one frame with a fresh renderer in the current context. */
static sl_image draw(sl_headless *ctx, sl_renderer *r, const sl_lab *lab, sl_draw_path path)
{
    char err[256];
    sl_lab with_path = *lab;
    with_path.s.path = path;
    sl_frame f = sl_frame_for(&with_path, lab->s.mode);
    if (!sl_render(r, &f, 0, 0, W, H, err, sizeof err))
        fail_msg("render: %s", err);
    sl_image img;
    if (!sl_headless_read(ctx, &img, err, sizeof err))
        fail_msg("read: %s", err);
    return img;
}

static sl_lab lab_for(view v)
{
    sl_lab lab;
    sl_lab_init(&lab);
    lab.s.mode = v.mode;
    lab.s.depth = v.depth;
    lab.s.rot_x = v.rx;
    lab.s.rot_y = v.ry;
    lab.s.line = v.line;
    return lab;
}

static sl_headless *context(void)
{
    char err[256];
    sl_headless *ctx = sl_headless_create(W, H, err, sizeof err);
    if (!ctx)
        fail_msg("context: %s", err);
    return ctx;
}

static void draw_paths_draw_the_same_image(void **state)
{
    (void)state;
    const view views[] = {
        {SL_MODE_FLAT, 0, 20, 30, false},       {SL_MODE_FLAT, 0, 20, 30, true},
        {SL_MODE_INTERPOLATE, 0, 20, 30, false}, {SL_MODE_SUBDIVIDE, 0, 0, 0, false},
        {SL_MODE_SUBDIVIDE, 2, 75, 10, true},    {SL_MODE_SUBDIVIDE, 4, 20, 30, false},
    };
    sl_headless *ctx = context();
    sl_renderer *r = sl_renderer_create();
    for (size_t v = 0; v < sizeof views / sizeof views[0]; v++) {
        sl_lab lab = lab_for(views[v]);
        sl_image base = draw(ctx, r, &lab, SL_DRAW_IMMEDIATE);
        for (int p = 1; p < SL_DRAW_COUNT; p++) {
            /* Twice: the second call uses the cached list or buffers. */
            for (int rep = 0; rep < 2; rep++) {
                sl_image img = draw(ctx, r, &lab, (sl_draw_path)p);
                sl_cmp_result c = sl_image_compare(&img, &base);
                if (c.verdict != SL_CMP_EXACT)
                    fail_msg("view %zu: %s differs from immediate (max %d, bad %ld)", v,
                             sl_draw_name((sl_draw_path)p), c.max_diff, c.bad_pixels);
                sl_image_free(&img);
            }
        }
        sl_image_free(&base);
    }
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

static sl_image lecture_image(int mode, int depth, float rx, float ry, int printed)
{
    char err[256];
    sl_headless *ctx = context();
    lecture_display(mode, depth, rx, ry, W, H, printed);
    sl_image img;
    if (!sl_headless_read(ctx, &img, err, sizeof err))
        fail_msg("read: %s", err);
    sl_headless_destroy(ctx);
    return img;
}

static sl_image lab_image(view v)
{
    sl_headless *ctx = context();
    sl_renderer *r = sl_renderer_create();
    sl_lab lab = lab_for(v);
    sl_image img = draw(ctx, r, &lab, SL_DRAW_DEFAULT);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    return img;
}

/* Pixels whose 3x3 neighbourhood (clipped to the image) in cov holds
 * both covered and uncovered pixels: within one pixel of the outline. */
static bool outline_at(const uint8_t *cov, int w, int h, int x, int y)
{
    bool in = false, out = false;
    for (int v = y - 1; v <= y + 1; v++)
        for (int u = x - 1; u <= x + 1; u++)
            if (u >= 0 && v >= 0 && u < w && v < h) {
                in |= cov[v * w + u] != 0;
                out |= cov[v * w + u] == 0;
            }
    return in && out;
}

/* Flat, interpolate and subdivide at depths 0-5, at any rotation, within
 * 2 levels per channel everywhere but on the outline, the mis-wound face
 * aside (the lecture side has it turned round here; see the next test).
 * The lecture's code culls nothing and the lab culls back faces: where a
 * front and a back face tie at the silhouette, GL may give the pixel to
 * either, so the outline pixels (of the lecture's image, whose coverage
 * is the unculled sphere's) may differ by any amount, and no others. */
static void same_image_as_the_lecture_code(void **state)
{
    (void)state;
    srand(12345);
    int checked = 0;
    long on_outline = 0;
    uint8_t *cov = malloc((size_t)W * H);
    assert_non_null(cov);
    for (int mode = LECTURE_FLAT; mode <= LECTURE_SUBDIVIDE; mode++) {
        int max_depth = mode == LECTURE_SUBDIVIDE ? 5 : 0;
        for (int d = 0; d <= max_depth; d++) {
            for (int k = 0; k < 3; k++) {
                char err[256];
                float rx = k == 0 ? 0.0f : (float)(rand() % 3600) / 10.0f;
                float ry = k == 0 ? 0.0f : (float)(rand() % 3600) / 10.0f;
                view v = {(sl_mode)mode, d, rx, ry, false};
                sl_image ours = lab_image(v);
                sl_headless *ctx = context();
                lecture_display(mode, d, rx, ry, W, H, 0);
                sl_image theirs;
                if (!sl_headless_read(ctx, &theirs, err, sizeof err) ||
                    !sl_read_coverage(0, 0, W, H, cov, err, sizeof err))
                    fail_msg("read: %s", err);
                sl_headless_destroy(ctx);
                long off = 0;
                int worst = 0;
                for (int y = 0; y < H; y++)
                    for (int x = 0; x < W; x++) {
                        const uint8_t *a = &ours.pixels[3 * ((size_t)y * W + x)];
                        const uint8_t *b = &theirs.pixels[3 * ((size_t)y * W + x)];
                        int m = 0;
                        for (int c = 0; c < 3; c++)
                            m = abs(a[c] - b[c]) > m ? abs(a[c] - b[c]) : m;
                        if (m == 0)
                            continue;
                        if (outline_at(cov, W, H, x, y))
                            on_outline++;
                        else if (m > 2) {
                            off++;
                            worst = m > worst ? m : worst;
                        }
                    }
                if (off)
                    fail_msg("mode %d depth %d rot %g,%g: %ld pixels off the outline differ by "
                             "more than 2 levels (max %d)",
                             mode, d, (double)rx, (double)ry, off, worst);
                sl_image_free(&ours);
                sl_image_free(&theirs);
                checked++;
            }
        }
    }
    free(cov);
    print_message("%ld outline pixels differ in all\n", on_outline);
    assert_int_equal(checked, 3 * (1 + 1 + 6));
}

/* Slide 53's table as printed: with face 2 wound inward, flat shading
 * lights it from inside and the picture visibly differs.  Rotating 60
 * degrees about x turns that face (around (-0.28, 0.74, 0)) to the viewer. */
static void printed_face_table_shows_the_slip(void **state)
{
    (void)state;
    view v = {SL_MODE_FLAT, 0, 60, 0, false};
    sl_image ours = lab_image(v);
    sl_image printed = lecture_image(LECTURE_FLAT, 0, 60, 0, 1);
    sl_cmp_result c = sl_image_compare(&ours, &printed);
    assert_int_equal(c.verdict, SL_CMP_FAIL);
    assert_true(c.bad_pixels > 1000);
    /* With sphere normals the winding plays no part: same image. */
    view s = {SL_MODE_INTERPOLATE, 0, 60, 0, false};
    sl_image ours_s = lab_image(s);
    sl_image printed_s = lecture_image(LECTURE_INTERPOLATE, 0, 60, 0, 1);
    assert_int_not_equal(sl_image_compare(&ours_s, &printed_s).verdict, SL_CMP_FAIL);
    sl_image_free(&ours);
    sl_image_free(&printed);
    sl_image_free(&ours_s);
    sl_image_free(&printed_s);
}

/* flat -> subdivide (line, another scene) -> flat draws the first image
 * again in the same context: every state the frame needs is set each time. */
static void no_state_leaks_between_modes(void **state)
{
    (void)state;
    sl_headless *ctx = context();
    sl_renderer *r = sl_renderer_create();
    sl_lab lab = lab_for((view){SL_MODE_FLAT, 0, 20, 30, false});
    sl_image first = draw(ctx, r, &lab, SL_DRAW_DEFAULT);
    sl_lab other = lab_for((view){SL_MODE_SUBDIVIDE, 3, 50, 10, true});
    sl_scene hl;
    assert_true(sl_scene_preset("highlight", &hl));
    sl_lab_set_scene(&other, &hl);
    other.s.scene.lights[3] = other.s.scene.lights[0];
    other.s.scene.lights[3].diffuse[1] = 0.0f;
    other.s.scene.color_material = SL_CM_DIFFUSE;
    other.s.scene.color[0] = 0.0f;
    other.s.scene.normalize = SL_NORMALIZE_ON;
    sl_image mid = draw(ctx, r, &other, SL_DRAW_VBO);
    assert_int_equal(sl_image_compare(&mid, &first).verdict, SL_CMP_FAIL);
    sl_image again = draw(ctx, r, &lab, SL_DRAW_DEFAULT);
    assert_int_equal(sl_image_compare(&again, &first).verdict, SL_CMP_EXACT);
    sl_image_free(&first);
    sl_image_free(&mid);
    sl_image_free(&again);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* Colour material must hold on every frame, not just the first (Mesa
 * skips re-applying an unchanged colour: see apply_scene in render.c). */
static void color_material_survives_redraw(void **state)
{
    (void)state;
    sl_headless *ctx = context();
    sl_renderer *r = sl_renderer_create();
    sl_lab lab = lab_for((view){SL_MODE_SUBDIVIDE, 3, 20, 30, false});
    lab.s.scene.color_material = SL_CM_AMBIENT_AND_DIFFUSE;
    const float blue[4] = {0.1f, 0.2f, 0.9f, 1.0f};
    memcpy(lab.s.scene.color, blue, sizeof blue);
    sl_image first = draw(ctx, r, &lab, SL_DRAW_DEFAULT);
    sl_image second = draw(ctx, r, &lab, SL_DRAW_DEFAULT);
    assert_int_equal(sl_image_compare(&second, &first).verdict, SL_CMP_EXACT);
    /* And it is the colour, not the material: the centre is blue. */
    const uint8_t *c = &first.pixels[((H / 2) * W + W / 2) * 3];
    assert_true(c[2] > 2 * c[0]);
    sl_image_free(&first);
    sl_image_free(&second);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

static sl_image golden(const char *name)
{
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/golden_images/%s.png", SL_SOURCE_DIR, name);
    sl_image img;
    if (!sl_png_read(path, &img, err, sizeof err))
        fail_msg("%s", err);
    return img;
}

static sl_image draw_512(sl_lab *lab, sl_draw_path path, bool drop_triangle)
{
    char err[256];
    sl_headless *ctx = sl_headless_create(512, 512, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    lab->s.path = path;
    sl_frame f = sl_frame_for(lab, lab->s.mode);
    if (drop_triangle) {
        /* The arrays path draws the cached mesh itself: take one triangle
         * (the one nearest the viewer at this rotation is not needed: any
         * front triangle of 1280 covers ~40 pixels) off its end. */
        sl_mesh_cache *mc = sl_renderer_meshes(r);
        assert_non_null(sl_mesh_cache_get(mc, SL_MESH_SMOOTH, f.depth, NULL, err, sizeof err));
        sl_mesh *m = &mc->meshes[SL_MESH_SMOOTH][f.depth];
        /* Move a visible triangle (found by its centroid facing +z after
         * the rotation) to the end, then drop it. */
        for (uint32_t t = 0; t < m->triangle_count; t++) {
            const float *p = &m->positions[3 * m->indices[3 * t]];
            if (p[2] > 0.95f) {
                uint32_t tmp[3];
                memcpy(tmp, &m->indices[3 * t], sizeof tmp);
                memmove(&m->indices[3 * t], &m->indices[3 * t + 3],
                        (size_t)(m->triangle_count - t - 1) * 3 * sizeof(uint32_t));
                memcpy(&m->indices[3 * (m->triangle_count - 1)], tmp, sizeof tmp);
                break;
            }
        }
        m->triangle_count--;
    }
    if (!sl_render(r, &f, 0, 0, 512, 512, err, sizeof err))
        fail_msg("%s", err);
    sl_image img;
    assert_true(sl_headless_read(ctx, &img, err, sizeof err));
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    return img;
}

/* The golden as it is, through this path, must pass: the controls below
 * differ from it by one change each. */
static void negative_controls_baseline_passes(void **state)
{
    (void)state;
    sl_lab lab = lab_for((view){SL_MODE_SUBDIVIDE, 2, 0, 0, false});
    sl_image g = golden("subdivide-d2-fill-r0_0");
    sl_image a = draw_512(&lab, SL_DRAW_ARRAYS, false);
    assert_int_equal(sl_image_compare(&a, &g).verdict, SL_CMP_EXACT);
    sl_image_free(&a);
    sl_image_free(&g);
}

static void negative_control_diffuse_off_fails(void **state)
{
    (void)state;
    sl_lab lab = lab_for((view){SL_MODE_SUBDIVIDE, 2, 0, 0, false});
    for (int i = 0; i < 3; i++)
        lab.s.scene.lights[0].diffuse[i] = 0.0f;
    sl_image g = golden("subdivide-d2-fill-r0_0");
    sl_image a = draw_512(&lab, SL_DRAW_ARRAYS, false);
    sl_cmp_result c = sl_image_compare(&a, &g);
    assert_int_equal(c.verdict, SL_CMP_FAIL);
    assert_true(c.bad_pixels > 10000);
    sl_image_free(&a);
    sl_image_free(&g);
}

static void negative_control_missing_triangle_fails(void **state)
{
    (void)state;
    sl_lab lab = lab_for((view){SL_MODE_SUBDIVIDE, 2, 0, 0, false});
    sl_image g = golden("subdivide-d2-fill-r0_0");
    sl_image a = draw_512(&lab, SL_DRAW_ARRAYS, true);
    sl_cmp_result c = sl_image_compare(&a, &g);
    assert_int_equal(c.verdict, SL_CMP_FAIL);
    sl_image_free(&a);
    sl_image_free(&g);
}

/* The viewport may be part of the drawable (the compare view): the clear
 * stays inside it and the projection follows its own aspect. */
static void viewport_draws_only_inside(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(300, 100, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    sl_lab lab = lab_for((view){SL_MODE_SUBDIVIDE, 3, 0, 0, false});
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    sl_frame f = sl_frame_for(&lab, lab.s.mode);
    assert_true(sl_render(r, &f, 100, 0, 100, 100, err, sizeof err));
    sl_image img;
    assert_true(sl_headless_read(ctx, &img, err, sizeof err));
    const uint8_t *left = &img.pixels[(50 * 300 + 50) * 3], *mid = &img.pixels[(50 * 300 + 150) * 3],
                  *corner = &img.pixels[(2 * 300 + 102) * 3];
    assert_true(left[0] == 0 && left[2] == 255);      /* untouched blue */
    assert_true(mid[0] > 100);                         /* the lit sphere */
    assert_true(corner[0] == 0 && corner[2] == 0);     /* cleared to black */
    sl_image_free(&img);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

static void view_ortho_follows_the_contract(void **state)
{
    (void)state;
    const sl_camera ortho = {SL_PROJ_ORTHO, 0.0f, 0.0f};
    double o[6];
    sl_camera_projection(&ortho, 400, 200, o);
    assert_true(o[0] == -3.0 && o[1] == 3.0 && o[2] == -1.5 && o[3] == 1.5);
    assert_true(o[4] == 1.0 && o[5] == 20.0);
    sl_camera_projection(&ortho, 200, 400, o);
    assert_true(o[0] == -1.5 && o[1] == 1.5 && o[2] == -3.0 && o[3] == 3.0);
    sl_camera_projection(&ortho, 100, 0, o); /* a minimized window: no division by zero */
    assert_true(o[1] == 150.0 && o[3] == 1.5);
}

/* The default path is picked per depth (render.c has the measurements):
 * the display list to depth 2, buffer objects from depth 3, flat or not;
 * a path asked for is kept at every depth. */
static void auto_path_by_depth(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("lecture", &s));
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s;
    f.path = SL_DRAW_DEFAULT;
    assert_int_equal(f.path, SL_DRAW_AUTO);
    for (int d = 0; d <= 8; d++)
        for (int fa = 0; fa < 2; fa++) {
            f.depth = d;
            f.faceted = fa == 1;
            assert_int_equal(sl_render_path(&f), d <= 2 ? SL_DRAW_DLIST : SL_DRAW_VBO);
        }
    for (int p = 0; p < SL_DRAW_AUTO; p++) {
        f.path = (sl_draw_path)p;
        f.depth = 8;
        assert_int_equal(sl_render_path(&f), p);
        f.depth = 0;
        assert_int_equal(sl_render_path(&f), p);
    }
    assert_int_equal(sl_render_path_for(SL_DRAW_AUTO, 320), SL_DRAW_DLIST);
    assert_int_equal(sl_render_path_for(SL_DRAW_AUTO, 321), SL_DRAW_VBO);
}

static const struct CMUnitTest render_tests[] = {
    cmocka_unit_test(draw_paths_draw_the_same_image),
    cmocka_unit_test(same_image_as_the_lecture_code),
    cmocka_unit_test(printed_face_table_shows_the_slip),
    cmocka_unit_test(no_state_leaks_between_modes),
    cmocka_unit_test(color_material_survives_redraw),
    cmocka_unit_test(negative_controls_baseline_passes),
    cmocka_unit_test(negative_control_diffuse_off_fails),
    cmocka_unit_test(negative_control_missing_triangle_fails),
    cmocka_unit_test(viewport_draws_only_inside),
    cmocka_unit_test(view_ortho_follows_the_contract),
    cmocka_unit_test(auto_path_by_depth),
};

SL_TEST_MAIN(render_tests)
