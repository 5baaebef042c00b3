/* test_glcalls_draw.c - the window's GL-call panel, drawn headless: it
 * covers the top-right of the picture with text and leaves the rest. */
#include "sl_test.h"

#include <stdlib.h>
#include <string.h>

#include "core/codegen/glcalls.h"
#include "platform/headless.h"
#include "core/image/image.h"
#include "gl/render.h"
#include "gl/glcalls_draw.h"

static void draw(bool panel, int w, int h, int margin, sl_image *img)
{
    char err[512];
    sl_headless *ctx = sl_headless_create(w, h, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    sl_scene s;
    assert_true(sl_scene_preset("spot", &s));
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s;
    f.depth = 2;
    f.path = SL_DRAW_DLIST;
    assert_true(sl_render(r, &f, 0, 0, w, h, err, sizeof err));
    if (panel)
        sl_glcalls_draw(&f, w, h, margin);
    assert_true(sl_headless_read(ctx, img, err, sizeof err));
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

static size_t differing(const sl_image *a, const sl_image *b, int x0, int y0, int x1, int y1)
{
    size_t n = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            n += memcmp(a->pixels + 3 * ((size_t)y * a->width + x),
                        b->pixels + 3 * ((size_t)y * b->width + x), 3) != 0;
    return n;
}

static void panel_covers_the_top_right_only(void **state)
{
    (void)state;
    sl_image plain = {0}, with = {0};
    draw(false, 640, 640, 0, &plain);
    draw(true, 640, 640, 0, &with);
    /* Rows are top first: the first text line is near the top. */
    assert_true(differing(&plain, &with, 320, 0, 640, 40) > 200);
    /* The bottom-left corner is below and left of any panel line. */
    assert_int_equal(differing(&plain, &with, 0, 600, 40, 640), 0);
    sl_image_free(&plain);
    sl_image_free(&with);
}

/* A window too short for every line still draws (the last line says so). */
static void panel_in_a_short_window(void **state)
{
    (void)state;
    sl_image plain = {0}, with = {0};
    draw(false, 700, 120, 0, &plain);
    draw(true, 700, 120, 0, &with);
    assert_true(differing(&plain, &with, 0, 0, 700, 120) > 200);
    sl_image_free(&plain);
    sl_image_free(&with);
}

/* A top margin (the window's HUD) leaves the rows above it alone. */
static void panel_below_a_top_margin(void **state)
{
    (void)state;
    sl_image plain = {0}, with = {0};
    draw(false, 640, 640, 0, &plain);
    draw(true, 640, 640, 100, &with);
    assert_int_equal(differing(&plain, &with, 0, 0, 640, 100), 0);
    assert_true(differing(&plain, &with, 320, 100, 640, 140) > 200);
    sl_image_free(&plain);
    sl_image_free(&with);
}

static const struct CMUnitTest glcalls_draw_tests[] = {
    cmocka_unit_test(panel_below_a_top_margin),
    cmocka_unit_test(panel_covers_the_top_right_only),
    cmocka_unit_test(panel_in_a_short_window),
};

SL_TEST_MAIN(glcalls_draw_tests)
