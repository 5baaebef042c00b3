/*
 * test_image.c - the RGB image buffer (src/core/image/image.c): allocation and
 * its size limits, row flipping.  PNG files are test_png.c's, the hash
 * and the golden comparison test_golden_compare.c's.
 */
#include <limits.h>
#include <stdlib.h>

#include "sl_test.h"
#include "sl_fixture.h"

#include "core/image/image.h"

/* ------------------------------------------------------------------ */
/* Allocation and rows                                                 */

static void alloc_zeroed_and_free(void **state)
{
    sl_image img;
    char err[256] = "";
    size_t i;
    (void)state;

    assert_true(sl_image_alloc(&img, 3, 7, err, sizeof err));
    assert_int_equal(img.width, 3);
    assert_int_equal(img.height, 7);
    assert_non_null(img.pixels);
    for (i = 0; i < 3 * 7 * 3; i++)
        assert_int_equal(img.pixels[i], 0);
    sl_image_free(&img);
    assert_null(img.pixels);
    assert_int_equal(img.width, 0);
    sl_image_free(&img); /* twice is harmless */
    sl_image_free(NULL);

    /* The widest allowed row. */
    assert_true(sl_image_alloc(&img, SL_IMAGE_MAX_DIM, 1, err, sizeof err));
    sl_image_free(&img);
}

static void alloc_rejects_bad_sizes(void **state)
{
    static const int sizes[][2] = {
        {0, 0}, {0, 5}, {5, 0}, {-1, 4}, {4, -1}, {-3, -3},
        {20000, 20000},                  /* both dimensions too large */
        {SL_IMAGE_MAX_DIM + 1, 1},       /* one dimension */
        {SL_IMAGE_MAX_DIM, SL_IMAGE_MAX_DIM}, /* dimensions fine, 768 MiB */
        {INT_MAX, INT_MAX},              /* would overflow a naive w*h*3 */
    };
    size_t i;
    (void)state;

    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        sl_image img = {77, 77, (uint8_t *)&img}; /* garbage the call must clear */
        char err[256] = "";
        assert_false(sl_image_alloc(&img, sizes[i][0], sizes[i][1], err, sizeof err));
        assert_null(img.pixels);
        assert_int_equal(img.width, 0);
        assert_int_equal(img.height, 0);
        assert_true(strlen(err) > 0);
    }
    {
        sl_image img;
        char err[256] = "";
        assert_false(sl_image_alloc(&img, 20000, 20000, err, sizeof err));
        assert_contains(err, "20000x20000");
        assert_contains(err, "exceeds");
    }
}

static void flip_rows_reverses_order(void **state)
{
    sl_image img;
    char err[256] = "";
    int heights[] = {1, 2, 3, 4};
    size_t k;
    (void)state;

    for (k = 0; k < sizeof heights / sizeof heights[0]; k++) {
        int h = heights[k], x, y;
        /* 100 pixels = 300 bytes a row, longer than any small swap buffer. */
        assert_true(sl_image_alloc(&img, 100, h, err, sizeof err));
        for (y = 0; y < h; y++)
            for (x = 0; x < 100; x++)
                memset(px(&img, x, y), (uint8_t)(y * 50 + x % 7), 3);
        px(&img, 99, 0)[2] = 222;
        sl_image_flip_rows(&img);
        for (y = 0; y < h; y++)
            for (x = 0; x < 100; x++) {
                int src = h - 1 - y;
                uint8_t want = (uint8_t)(src * 50 + x % 7);
                if (src == 0 && x == 99)
                    assert_rgb(px(&img, x, y), want, want, 222);
                else
                    assert_rgb(px(&img, x, y), want, want, want);
            }
        sl_image_free(&img);
    }
}

/* The size check alone agrees with the allocator, and allocates nothing. */
static void size_ok_matches_alloc(void **state)
{
    (void)state;
    const int sizes[][2] = {{1, 1}, {16384, 1}, {16385, 1}, {0, 5}, {-1, 5}, {9000, 9000}, {9000, 10000}};
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        char e1[256] = "", e2[256] = "";
        sl_image img;
        bool ok = sl_image_size_ok(sizes[i][0], sizes[i][1], e1, sizeof e1);
        bool alloc = sl_image_alloc(&img, sizes[i][0], sizes[i][1], e2, sizeof e2);
        assert_int_equal(ok, alloc);
        if (!ok)
            assert_string_equal(e1, e2);
        if (alloc)
            sl_image_free(&img);
    }
    char err[256];
    assert_false(sl_image_size_ok(16384, 16384, err, sizeof err));
    assert_non_null(strstr(err, "16384x16384"));
}

static const struct CMUnitTest image_tests[] = {
    cmocka_unit_test(size_ok_matches_alloc),
    cmocka_unit_test(alloc_zeroed_and_free),
    cmocka_unit_test(alloc_rejects_bad_sizes),
    cmocka_unit_test(flip_rows_reverses_order),
};

SL_TEST_MAIN(image_tests)
