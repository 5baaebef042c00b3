/*
 * test_readback_mask.c - the coverage of a colour mask (render.h's
 * sl_render_mask, readback.h's sl_read_mask_gl_rows), which the browser
 * build reads because WebGL cannot read the depth buffer, against the
 * depth buffer's coverage that the native builds read: the same pixels,
 * byte for byte, over the frames the per-pixel views measure (scenes,
 * depths, flat and smooth, culled and not, clipped, lines, the adaptive
 * mesh, a viewport inside the drawable).  And the mask leaves the picture
 * drawn after it as it is drawn alone, and GL's state as it found it.
 */
#include "sl_test.h"

#include <GL/gl.h>
#include <stdlib.h>
#include <string.h>

#include "core/image/image.h"
#include "core/scene/scene.h"
#include "core/state/frame.h"
#include "gl/readback.h"
#include "gl/render.h"
#include "platform/headless.h"

#define SIZE 192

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

/* The picture's coverage from depth and the mask's from colour, for f
 * at (x, y, w, h): the number of pixels where they disagree. */
static long disagree(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h,
                     long *covered)
{
    char err[256];
    size_t n = (size_t)w * (size_t)h;
    uint8_t *depth = malloc(n), *mask = malloc(n);
    assert_non_null(depth);
    assert_non_null(mask);
    if (!sl_render(r, f, x, y, w, h, err, sizeof err) ||
        !sl_read_coverage_gl_rows(x, y, w, h, depth, (size_t)w, err, sizeof err) ||
        !sl_render_mask(r, f, x, y, w, h, err, sizeof err) ||
        !sl_read_mask_gl_rows(x, y, w, h, mask, err, sizeof err))
        fail_msg("%s", err);
    long off = 0;
    *covered = 0;
    for (size_t i = 0; i < n; i++) {
        off += depth[i] != mask[i];
        *covered += depth[i];
    }
    free(depth);
    free(mask);
    return off;
}

static void mask_is_the_depth_coverage(void **state)
{
    (void)state;
    static const float rot[][2] = {{0, 0}, {20, 30}, {-35, 120}, {143, -61}};
    /* The last, NULL: GL's defaults with no ambient, every light off, so
     * the lit picture is black where the sphere covers it and only the
     * mask tells it from the clear. */
    static const char *const scenes[] = {"lecture", "highlight", "two-lights", NULL};
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    assert_non_null(r);
    long frames = 0;
    for (size_t sc = 0; sc < sizeof scenes / sizeof scenes[0]; sc++) {
        sl_scene s;
        if (scenes[sc]) {
            assert_true(sl_scene_preset(scenes[sc], &s));
        } else {
            sl_scene_gl_defaults(&s);
            for (int i = 0; i < 4; i++)
                s.model_ambient[i] = 0.0f;
        }
        for (int d = 0; d <= 4; d += 2)
            for (int v = 0; v < 6; v++)
                for (size_t k = 0; k < sizeof rot / sizeof rot[0]; k++) {
                    sl_scene t = s;
                    sl_frame f = frame(&t, d, v == 1, rot[k][0], rot[k][1]);
                    f.no_cull = v == 2;
                    f.line = v == 3;
                    t.clip = v == 4;
                    f.adaptive = v == 5;
                    /* A viewport inside the drawable, as the compare
                     * view's cells are. */
                    int x = k % 2 ? 17 : 0, y = k % 2 ? 9 : 0;
                    long covered = 0;
                    long off = disagree(r, &f, x, y, SIZE - x - 5 * (int)k, SIZE - y, &covered);
                    if (off)
                        fail_msg("%s d%d variant %d rot %g,%g: %ld of %ld pixels disagree",
                                 scenes[sc] ? scenes[sc] : "dark", d, v, (double)rot[k][0], (double)rot[k][1], off,
                                 covered);
                    assert_true(covered > 0);
                    frames++;
                }
    }
    assert_true(frames == 4 * 3 * 6 * 4);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* The picture drawn after a mask is the picture drawn alone, and the
 * capabilities and colour the mask turns off are as it found them. */
static void mask_leaves_the_picture_and_state(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    assert_non_null(r);
    sl_scene s;
    assert_true(sl_scene_preset("color-material", &s));
    sl_frame f = frame(&s, 3, false, 20, 30);
    sl_image alone = {0}, after = {0};
    assert_true(sl_render(r, &f, 0, 0, SIZE, SIZE, err, sizeof err));
    assert_true(sl_read_rgb(0, 0, SIZE, SIZE, &alone, err, sizeof err));

    glEnable(GL_DITHER);
    glEnable(GL_TEXTURE_2D);
    glDisable(GL_LIGHTING);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    assert_true(sl_render_mask(r, &f, 0, 0, SIZE, SIZE, err, sizeof err));
    assert_true(glIsEnabled(GL_DITHER));
    assert_true(glIsEnabled(GL_TEXTURE_2D));
    assert_false(glIsEnabled(GL_LIGHTING));
    assert_false(glIsEnabled(GL_BLEND));
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    assert_true(c[0] == 0.25f && c[1] == 0.5f && c[2] == 0.75f && c[3] == 1.0f);
    glDisable(GL_TEXTURE_2D);

    assert_true(sl_render(r, &f, 0, 0, SIZE, SIZE, err, sizeof err));
    assert_true(sl_read_rgb(0, 0, SIZE, SIZE, &after, err, sizeof err));
    assert_memory_equal(alone.pixels, after.pixels, (size_t)SIZE * SIZE * 3);
    assert_int_equal(glGetError(), GL_NO_ERROR);
    sl_image_free(&alone);
    sl_image_free(&after);

    /* The fan colours its own vertices: it has no mask. */
    assert_true(sl_scene_preset("fan", &s));
    f = frame(&s, 0, false, 0, 0);
    assert_false(sl_render_mask(r, &f, 0, 0, SIZE, SIZE, err, sizeof err));
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(mask_is_the_depth_coverage),
        cmocka_unit_test(mask_leaves_the_picture_and_state),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
