/*
 * test_error_map.c - the one pass of error_map.h: its figures and heat
 * map are those of the separate definitions (a brute-force interior test
 * here, the Chebyshev margin pixel by pixel), in either row order.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sl_test.h"
#include "core/light/error_map.h"

/* Two discs of random colours, a few levels apart, their outlines one
 * pixel apart somewhere (w, h up to 200 x 150); a few pixels outside
 * both discs are not black in the first image (a figure counts every
 * pixel, covered or not). */
static void make_pair(sl_image *a, sl_image *b, uint8_t *ca, uint8_t *cb, int w, int h,
                      unsigned seed)
{
    char err[128];
    assert_true(sl_image_alloc(a, w, h, err, sizeof err));
    assert_true(sl_image_alloc(b, w, h, err, sizeof err));
    srand(seed);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t at = (size_t)y * w + x;
            double dx = x - w / 2.0, dy = y - h / 3.0;
            ca[at] = dx * dx + dy * dy < 0.16 * w * w;
            cb[at] = dx * dx + 1.1 * dy * dy < 0.15 * w * w;
            for (int k = 0; k < 3; k++) {
                int v = ca[at] ? rand() % 256 : rand() % 16 == 0 ? rand() % 256 : 0;
                int e = cb[at] ? v + rand() % 9 - 4 : 0;
                a->pixels[3 * at + k] = (uint8_t)v;
                b->pixels[3 * at + k] = (uint8_t)(e < 0 ? 0 : e > 255 ? 255 : e);
            }
        }
}

static bool brute_interior(const uint8_t *ca, const uint8_t *cb, int w, int h, int x, int y)
{
    const int r = SL_ERROR_INTERIOR_MARGIN;
    for (int dy = -r; dy <= r; dy++)
        for (int dx = -r; dx <= r; dx++) {
            int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= w || yy >= h)
                return false;
            if (!ca[(size_t)yy * w + xx] || !cb[(size_t)yy * w + xx])
                return false;
        }
    return true;
}

static void flip_mask(uint8_t *m, int w, int h)
{
    for (int top = 0, bottom = h - 1; top < bottom; top++, bottom--)
        for (int x = 0; x < w; x++) {
            uint8_t t = m[(size_t)top * w + x];
            m[(size_t)top * w + x] = m[(size_t)bottom * w + x];
            m[(size_t)bottom * w + x] = t;
        }
}

static void one_pass_is_the_definitions(void **state)
{
    (void)state;
    static const int sizes[][2] = {{200, 150}, {5, 5}, {4, 9}, {61, 3}, {48, 48}};
    static uint8_t ca[200 * 150], cb[200 * 150];
    for (size_t si = 0; si < sizeof sizes / sizeof sizes[0]; si++) {
        const int w = sizes[si][0], h = sizes[si][1];
        sl_image a, b, heat, heat_bu, alone;
        char err[128];
        make_pair(&a, &b, ca, cb, w, h, 11u + (unsigned)si);
        /* The definitions, pixel by pixel. */
        long inner = 0, sil = 0, covered = 0;
        double sum = 0.0, isum = 0.0;
        int max = 0, imax = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                size_t at = (size_t)y * w + x;
                bool in = brute_interior(ca, cb, w, h, x, y);
                inner += in;
                sil += !ca[at] != !cb[at];
                covered += cb[at] != 0;
                for (int k = 0; k < 3; k++) {
                    int d = abs(a.pixels[3 * at + k] - b.pixels[3 * at + k]);
                    sum += (double)d * d;
                    max = d > max ? d : max;
                    if (in) {
                        isum += (double)d * d;
                        imax = d > imax ? d : imax;
                    }
                }
            }
        sl_error_figures f, fb;
        assert_true(sl_error_pass(&a, ca, &b, cb, false, NULL, &f, &heat, err, sizeof err));
        assert_int_equal(f.interior_px, inner);
        assert_int_equal(f.silhouette_px, sil);
        assert_int_equal(f.covered_px, covered);
        assert_int_equal(f.max, max);
        assert_int_equal(f.interior_max, imax);
        assert_true(f.rmse == sqrt(sum / (3.0 * w * h)));
        assert_true(f.interior_rmse == (inner ? sqrt(isum / (3.0 * inner)) : 0.0));
        if (w == 200)
            assert_true(inner > 1000 && sil > 50 && imax > 0);
        /* The heat map by its definition (error_map.h). */
        for (size_t at = 0; at < (size_t)w * h; at++) {
            uint8_t want[3] = {0, 0, 0};
            if (!ca[at] != !cb[at]) {
                memcpy(want, sl_heat_coverage_rgb, 3);
            } else if (cb[at]) {
                int d = 0;
                for (int k = 0; k < 3; k++) {
                    int dk = abs(a.pixels[3 * at + k] - b.pixels[3 * at + k]);
                    d = dk > d ? dk : d;
                }
                sl_heat_color(d, want);
            }
            int x = (int)(at % (size_t)w);
            if (x >= w - SL_HEAT_BAR_PX && w >= 4 * SL_HEAT_BAR_PX)
                continue; /* the colour bar */
            if (memcmp(heat.pixels + 3 * at, want, 3) != 0)
                fail_msg("%dx%d: heat map pixel %zu is %d,%d,%d, expected %d,%d,%d", w, h, at,
                         heat.pixels[3 * at], heat.pixels[3 * at + 1], heat.pixels[3 * at + 2],
                         want[0], want[1], want[2]);
        }
        /* The heat map alone is the same image. */
        assert_true(sl_heat_map(&a, ca, &b, cb, &alone, err, sizeof err));
        assert_memory_equal(alone.pixels, heat.pixels, (size_t)w * h * 3);
        sl_image_free(&alone);
        /* Rows shared out over three threads: the same figures and map. */
        sl_row_pool *pool = sl_row_pool_create(3);
        assert_non_null(pool);
        sl_error_figures fp;
        assert_true(sl_error_pass(&a, ca, &b, cb, false, pool, &fp, &alone, err, sizeof err));
        assert_int_equal(sl_row_pool_threads(pool), 3);
        assert_memory_equal(&f, &fp, sizeof f);
        assert_memory_equal(alone.pixels, heat.pixels, (size_t)w * h * 3);
        sl_row_pool_destroy(pool);
        /* GL's row order: the same figures, the heat map upside down. */
        sl_image_flip_rows(&a);
        sl_image_flip_rows(&b);
        flip_mask(ca, w, h);
        flip_mask(cb, w, h);
        assert_true(sl_error_pass(&a, ca, &b, cb, true, NULL, &fb, &heat_bu, err, sizeof err));
        assert_memory_equal(&f, &fb, sizeof f);
        sl_image_flip_rows(&heat_bu);
        assert_memory_equal(heat.pixels, heat_bu.pixels, (size_t)w * h * 3);
        sl_image_free(&a);
        sl_image_free(&b);
        sl_image_free(&heat);
        sl_image_free(&heat_bu);
        sl_image_free(&alone);
    }
}

static void sizes_must_match(void **state)
{
    (void)state;
    sl_image a, b, heat;
    char err[128];
    uint8_t c[64] = {0};
    sl_error_figures f;
    assert_true(sl_image_alloc(&a, 8, 8, err, sizeof err));
    assert_true(sl_image_alloc(&b, 8, 7, err, sizeof err));
    assert_false(sl_error_pass(&a, c, &b, c, false, NULL, &f, &heat, err, sizeof err));
    assert_non_null(strstr(err, "8x8"));
    assert_null(heat.pixels);
    sl_image_free(&a);
    sl_image_free(&b);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(one_pass_is_the_definitions),
    cmocka_unit_test(sizes_must_match),
};

SL_TEST_MAIN(tests)
