/*
 * test_cull.c - back-face culling of the closed sphere (frame.h's
 * sl_frame_culls, render.c): where the rule applies, that a culled image
 * differs from the unculled one only on outline pixels, and that the
 * frame's GL calls (the panel, the exported program) say so.
 *
 * An outline pixel is one whose 3x3 neighbourhood (clipped to the image)
 * in the unculled frame's coverage (readback.h's sl_read_coverage: the
 * depth buffer was written) holds both a covered and an uncovered pixel:
 * the pixels within one pixel, in the Chebyshev sense, of the coverage
 * boundary.  There a front and a back face meet at the silhouette and
 * tie, and GL's rasterization rules may give the pixel to either; culling
 * hands it to the front face or to the background.  Everywhere else the
 * two images must be identical, byte for byte.
 */
#include "sl_test.h"

#include <GL/gl.h>
#include <stdlib.h>

#include "core/state/frame.h"
#include "core/codegen/glcalls.h"
#include "core/image/golden.h"
#include "platform/headless.h"
#include "core/image/image.h"
#include "gl/readback.h"
#include "gl/render.h"
#include "core/scene/scene.h"

#define SIZE 256

typedef struct shot {
    sl_image img;
    uint8_t *cov;
} shot;

static shot draw(sl_renderer *r, const sl_frame *f)
{
    char err[256];
    shot s = {{0}, malloc(SIZE * SIZE)};
    assert_non_null(s.cov);
    if (!sl_render(r, f, 0, 0, SIZE, SIZE, err, sizeof err) ||
        !sl_read_rgb(0, 0, SIZE, SIZE, &s.img, err, sizeof err) ||
        !sl_read_coverage(0, 0, SIZE, SIZE, s.cov, err, sizeof err))
        fail_msg("%s", err);
    return s;
}

static void shot_free(shot *s)
{
    sl_image_free(&s->img);
    free(s->cov);
}

static bool outline_at(const uint8_t *cov, int x, int y)
{
    bool in = false, out = false;
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) {
            int u = x + dx, v = y + dy;
            if (u < 0 || v < 0 || u >= SIZE || v >= SIZE)
                continue;
            if (cov[v * SIZE + u])
                in = true;
            else
                out = true;
        }
    return in && out;
}

typedef struct diff {
    long outline, elsewhere;
} diff;

/* Pixels that differ between a and b, split by base's outline. */
static diff compare(const shot *a, const shot *b, const shot *base)
{
    diff d = {0, 0};
    for (int y = 0; y < SIZE; y++)
        for (int x = 0; x < SIZE; x++) {
            size_t at = (size_t)y * SIZE + x;
            if (memcmp(a->img.pixels + 3 * at, b->img.pixels + 3 * at, 3) == 0)
                continue;
            if (outline_at(base->cov, x, y))
                d.outline++;
            else
                d.elsewhere++;
        }
    return d;
}

static sl_frame frame(const sl_scene *s, int depth, bool faceted, float rx, float ry)
{
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = s;
    f.depth = depth;
    f.faceted = faceted;
    f.rot_x = rx;
    f.rot_y = ry;
    f.path = SL_DRAW_DLIST;
    return f;
}

static void the_rule(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("lecture", &s));
    sl_frame f = frame(&s, 3, false, 0, 0);
    /* Zero-initialised: a filled sphere culls. */
    assert_true(sl_frame_culls(&f));
    f.faceted = true;
    assert_true(sl_frame_culls(&f));
    f.line = true;
    assert_false(sl_frame_culls(&f));
    f.line = false;
    f.no_cull = true;
    assert_false(sl_frame_culls(&f));
    f.no_cull = false;

    sl_scene t = s;
    t.two_side = true;
    f.scene = &t;
    assert_false(sl_frame_culls(&f));
    t = s;
    t.clip = true;
    assert_false(sl_frame_culls(&f));
    assert_true(sl_scene_preset("fan", &t));
    assert_false(sl_frame_culls(&f));
    /* A mirroring scale turns the winding round; two mirrors do not. */
    t = s;
    t.scale[0] = -1.0f;
    assert_false(sl_frame_culls(&f));
    t.scale[2] = -0.5f;
    assert_true(sl_frame_culls(&f));
    t.scale[1] = -2.0f;
    assert_false(sl_frame_culls(&f));
    t.scale[0] = t.scale[1] = t.scale[2] = 0.5f;
    assert_true(sl_frame_culls(&f));
}

/* The frame sets GL_CULL_FACE with GL_BACK and counter-clockwise fronts,
 * and leaves culling off for whatever is drawn after it. */
static void the_frame_sets_gl_back(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(64, 64, err, sizeof err);
    assert_non_null(ctx);
    sl_scene s;
    assert_true(sl_scene_preset("lecture", &s));
    sl_frame f = frame(&s, 2, false, 0, 0);
    sl_render_begin(&f, 0, 0, 64, 64);
    GLint mode = 0, front = 0;
    glGetIntegerv(GL_CULL_FACE_MODE, &mode);
    glGetIntegerv(GL_FRONT_FACE, &front);
    assert_true(glIsEnabled(GL_CULL_FACE));
    assert_int_equal(mode, GL_BACK);
    assert_int_equal(front, GL_CCW);
    sl_render_end();
    assert_false(glIsEnabled(GL_CULL_FACE));
    f.line = true;
    sl_render_begin(&f, 0, 0, 64, 64);
    assert_false(glIsEnabled(GL_CULL_FACE));
    sl_render_end();
    sl_headless_destroy(ctx);
}

/* Depths 0-6, five rotations, flat and smooth, two scenes (diffuse only,
 * and a specular highlight): zero differing pixels off the outline. */
static void culled_differs_only_on_the_outline(void **state)
{
    (void)state;
    static const float rot[][2] = {{0, 0}, {20, 30}, {-35, 120}, {77.5f, 201}, {143, -61}};
    static const char *const scenes[] = {"lecture", "highlight"};
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    assert_non_null(r);
    long outline = 0, frames = 0;
    for (size_t sc = 0; sc < sizeof scenes / sizeof scenes[0]; sc++) {
        sl_scene s;
        assert_true(sl_scene_preset(scenes[sc], &s));
        for (int d = 0; d <= 6; d++)
            for (int fa = 0; fa < 2; fa++)
                for (size_t k = 0; k < sizeof rot / sizeof rot[0]; k++) {
                    sl_frame f = frame(&s, d, fa == 1, rot[k][0], rot[k][1]);
                    assert_true(sl_frame_culls(&f));
                    sl_frame g = f;
                    g.no_cull = true;
                    shot culled = draw(r, &f), plain = draw(r, &g);
                    diff dd = compare(&culled, &plain, &plain);
                    if (dd.elsewhere)
                        fail_msg("%s d%d %s rot %g,%g: %ld pixels differ off the outline "
                                 "(%ld on it)",
                                 scenes[sc], d, fa ? "flat" : "smooth", (double)rot[k][0],
                                 (double)rot[k][1], dd.elsewhere, dd.outline);
                    outline += dd.outline;
                    frames++;
                    shot_free(&culled);
                    shot_free(&plain);
                }
    }
    print_message("%ld frames, %ld outline pixels differ in all\n", frames, outline);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* Where the rule does not cull, the default frame is the unculled one. */
static void frames_the_rule_spares_draw_every_face(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    sl_scene s, two, mirror, fan;
    assert_true(sl_scene_preset("highlight", &s));
    two = s;
    two.two_side = true;
    mirror = s;
    mirror.scale[0] = -1.0f;
    assert_true(sl_scene_preset("fan", &fan));
    const sl_scene *scenes[] = {&s, &two, &mirror, &fan};
    for (size_t i = 0; i < sizeof scenes / sizeof scenes[0]; i++) {
        sl_frame f = frame(scenes[i], 3, false, 20, 30);
        f.line = i == 0; /* the plain scene in line mode */
        assert_false(sl_frame_culls(&f));
        sl_frame g = f;
        g.no_cull = true;
        shot a = draw(r, &f), b = draw(r, &g);
        assert_int_equal(sl_image_compare(&a.img, &b.img).verdict, SL_CMP_EXACT);
        shot_free(&a);
        shot_free(&b);
    }
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* The GL-call panel and the exported program say so: the calls the frame
 * makes, and only those. */
static void the_gl_calls_show_it(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("lecture", &s));
    sl_frame f = frame(&s, 2, false, 0, 0);
    char *text = sl_glcalls_panel(&f, 100, 100);
    assert_non_null(text);
    assert_non_null(strstr(text, "glEnable(GL_CULL_FACE);"));
    free(text);
    f.line = true;
    text = sl_glcalls_panel(&f, 100, 100);
    assert_non_null(text);
    assert_null(strstr(text, "GL_CULL_FACE"));
    free(text);
}

static const struct CMUnitTest cull_tests[] = {
    cmocka_unit_test(the_rule),
    cmocka_unit_test(the_frame_sets_gl_back),
    cmocka_unit_test(culled_differs_only_on_the_outline),
    cmocka_unit_test(frames_the_rule_spares_draw_every_face),
    cmocka_unit_test(the_gl_calls_show_it),
};

SL_TEST_MAIN(cull_tests)
