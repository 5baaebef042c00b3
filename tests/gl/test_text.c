/* test_text.c - TrueType text drawn headless (gl/text.h): anti-aliased,
 * as wide as the layout measures it, and leaving GL as it found it. */
#include "sl_test.h"

#include <GL/gl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/image/image.h"
#include "core/scene/scene.h"
#include "gl/render.h"
#include "gl/text.h"
#include "platform/headless.h"

static const float white[3] = {1.0f, 1.0f, 1.0f};

/* A w x h context cleared to black, in text's pixel projection. */
static sl_headless *black_text_context(int w, int h)
{
    char err[512];
    sl_headless *ctx = sl_headless_create(w, h, err, sizeof err);
    if (!ctx)
        fail_msg("no %dx%d context: %s", w, h, err);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    sl_text_begin(w, h);
    return ctx;
}

/* The columns with ink in a w x h image (rows top first), and how many
 * pixels are partly inked (anti-aliased edges) and fully inked. */
static void ink_of(const sl_image *img, int *x0, int *x1, long *partial, long *full)
{
    *x0 = img->width;
    *x1 = -1;
    *partial = *full = 0;
    for (int y = 0; y < img->height; y++)
        for (int x = 0; x < img->width; x++) {
            int v = img->pixels[3 * ((size_t)y * img->width + x)];
            if (v > 0) {
                *x0 = x < *x0 ? x : *x0;
                *x1 = x > *x1 ? x : *x1;
            }
            *partial += v > 0 && v < 250;
            *full += v >= 250;
        }
}

/* At any real scale the glyphs have soft edges (no pixel replication)
 * and their ink spans what font.h measures, within a pixel each side. */
static void text_is_anti_aliased_and_as_wide_as_measured(void **state)
{
    (void)state;
    const float scales[] = {1.0f, 1.3f, 2.5f, 4.0f};
    const char *s = "Hello, shading-lab: error of subdivide d3";
    for (size_t k = 0; k < 4; k++) {
        const int w = 1400, h = 80;
        char err[512];
        sl_headless *ctx = black_text_context(w, h);
        sl_text_draw_scaled(10, 30, s, white, scales[k]);
        sl_image img = {0};
        assert_true(sl_headless_read(ctx, &img, err, sizeof err));
        int x0, x1;
        long partial, full;
        ink_of(&img, &x0, &x1, &partial, &full);
        sl_text_metrics m = sl_text_metrics_for(scales[k]);
        int measured = sl_text_px(&m, s);
        printf("scale %.1f: ink %d..%d (measured 10..%d), %ld partial, %ld full pixels\n",
               scales[k], x0, x1, 10 + measured, partial, full);
        assert_true(full > 0);
        assert_true(partial > full / 3);
        assert_true(x0 >= 9 && x0 <= 10 + (int)(2 * scales[k]));
        assert_true(x1 <= 10 + measured + 1 && x1 >= 10 + measured - (int)(4 * scales[k]));
        sl_image_free(&img);
        sl_headless_destroy(ctx);
    }
}

/* Every state text changes is restored: the enables, the blend function,
 * the texture binding, the current colour and the unpack alignment. */
static void text_restores_the_state_it_touches(void **state)
{
    (void)state;
    char err[512];
    sl_headless *ctx = sl_headless_create(200, 60, err, sizeof err);
    assert_non_null(ctx);
    sl_text_begin(200, 60);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glBlendFunc(GL_ONE, GL_ZERO);
    GLint before[4], after[4];
    GLfloat cb[4], ca[4];
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &before[0]);
    glGetIntegerv(GL_BLEND_SRC, &before[1]);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &before[2]);
    before[3] = glIsEnabled(GL_TEXTURE_2D) * 2 + glIsEnabled(GL_BLEND);
    glGetFloatv(GL_CURRENT_COLOR, cb);
    sl_text_draw_scaled(4, 20, "state", white, 2.0f);
    sl_text_draw_cells(sl_code_em(9), 9, 4, 40, "glEnable", white);
    static const float half[4] = {1, 0, 0, 0.5f};
    sl_text_panel(0, 0, 10, 10, half);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &after[0]);
    glGetIntegerv(GL_BLEND_SRC, &after[1]);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &after[2]);
    after[3] = glIsEnabled(GL_TEXTURE_2D) * 2 + glIsEnabled(GL_BLEND);
    glGetFloatv(GL_CURRENT_COLOR, ca);
    assert_memory_equal(before, after, sizeof before);
    assert_memory_equal(cb, ca, sizeof cb);
    assert_int_equal(glGetError(), GL_NO_ERROR);
    sl_headless_destroy(ctx);
}

/* A frame drawn after text is byte-identical to the frame drawn alone:
 * the goldens without text cannot change by text drawn before them. */
static void frame_after_text_is_the_frame_alone(void **state)
{
    (void)state;
    const int w = 240, h = 240;
    sl_image img[2] = {{0}, {0}};
    for (int k = 0; k < 2; k++) {
        char err[512];
        sl_headless *ctx = sl_headless_create(w, h, err, sizeof err);
        assert_non_null(ctx);
        sl_renderer *r = sl_renderer_create();
        sl_scene s;
        assert_true(sl_scene_preset("highlight", &s));
        sl_frame f;
        memset(&f, 0, sizeof f);
        f.scene = &s;
        f.depth = 3;
        f.path = SL_DRAW_DLIST;
        if (k == 1) {
            assert_true(sl_render(r, &f, 0, 0, w, h, err, sizeof err));
            sl_text_begin(w, h);
            sl_text_draw_scaled(5, 100, "text before the frame", white, 1.7f);
        }
        assert_true(sl_render(r, &f, 0, 0, w, h, err, sizeof err));
        assert_true(sl_headless_read(ctx, &img[k], err, sizeof err));
        sl_renderer_destroy(r, true);
        sl_headless_destroy(ctx);
    }
    assert_memory_equal(img[0].pixels, img[1].pixels, (size_t)w * h * 3);
    sl_image_free(&img[0]);
    sl_image_free(&img[1]);
}

/* Every pixel of a string is a texel of its atlas: the glyphs are placed at
 * half-pixel pens (text.c), where each pixel centre is a texel centre, so
 * the picture does not hang on how a GL implementation weighs a linear
 * filter.  The expected picture is composed here on the CPU: for each
 * glyph, in the order drawn, the texel under each pixel centre blended
 * over what is there (white on black, so ink = 1 - (1 - ink)(1 - a)).
 * Within a level: the blend's own rounding.  At the pens' own places
 * (the sum of the advances, unrounded) the filter weighs two texels and
 * pixels land tens of levels off. */
static void each_pixel_is_a_texel_of_the_atlas(void **state)
{
    (void)state;
    const char *s = "Wavy glyphs: 0.125 ms, polished-silver";
    const float em = 17.25f; /* a quarter pixel: the atlas's own em (text.c) */
    const int w = 420, h = 40, bx = 7, by = 15;
    sl_font f = sl_font_at(SL_FACE_SANS, em);
    int side = sl_font_atlas_side(&f);
    unsigned char *atlas = NULL;
    sl_glyph g[SL_FONT_GLYPHS];
    for (; side <= 4096; side *= 2) {
        free(atlas);
        atlas = malloc((size_t)side * (size_t)side);
        assert_non_null(atlas);
        if (sl_font_bake(&f, atlas, side, g))
            break;
    }
    assert_true(side <= 4096);
    float *want = calloc((size_t)w * h, sizeof *want);
    assert_non_null(want);
    float pen = (float)bx;
    for (const char *c = s; *c; c++) {
        const sl_glyph *q = &g[(unsigned char)*c - SL_FONT_FIRST];
        float at = roundf(pen * 2.0f) * 0.5f;
        pen += q->advance;
        float x0 = at + q->xoff, x1 = at + q->xoff2;
        for (int px = 0; px < w; px++) {
            float cx = (float)px + 0.5f;
            if (q->x1 <= q->x0 || cx < x0 || cx >= x1)
                continue;
            int tx = q->x0 + (int)floorf((cx - x0) * (float)SL_FONT_OVERSAMPLE);
            /* GL's rows go up from the baseline, the atlas's go down. */
            for (int gy = 0; gy < h; gy++) {
                float cy = (float)gy + 0.5f, y_top = (float)by - q->yoff;
                float y_bottom = (float)by - q->yoff2;
                if (cy < y_bottom || cy >= y_top)
                    continue;
                int ty = q->y0 + (int)floorf(y_top - cy);
                float a = atlas[(size_t)ty * (size_t)side + (size_t)tx] / 255.0f;
                float *v = &want[(size_t)gy * (size_t)w + (size_t)px];
                *v = 1.0f - (1.0f - *v) * (1.0f - a);
            }
        }
    }
    char err[512];
    sl_headless *ctx = black_text_context(w, h);
    sl_text_draw_face(SL_FACE_SANS, em, bx, by, s, white);
    sl_image img = {0};
    assert_true(sl_headless_read(ctx, &img, err, sizeof err));
    int worst = 0;
    long inked = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            int got = img.pixels[3 * ((size_t)(h - 1 - y) * (size_t)w + (size_t)x)];
            int expect = (int)lroundf(want[(size_t)y * (size_t)w + (size_t)x] * 255.0f);
            int d = abs(got - expect);
            worst = d > worst ? d : worst;
            inked += expect > 0;
        }
    printf("%ld inked pixels, largest difference from the atlas's texels %d levels\n", inked,
           worst);
    assert_true(inked > 500);
    assert_true(worst <= 1);
    sl_image_free(&img);
    sl_headless_destroy(ctx);
    free(want);
    free(atlas);
}

static const struct CMUnitTest text_tests[] = {
    cmocka_unit_test(text_is_anti_aliased_and_as_wide_as_measured),
    cmocka_unit_test(text_restores_the_state_it_touches),
    cmocka_unit_test(frame_after_text_is_the_frame_alone),
    cmocka_unit_test(each_pixel_is_a_texel_of_the_atlas),
};

SL_TEST_MAIN(text_tests)
