/*
 * test_web_png.c - the browser build's PNG writer (src/platform/web_png.c,
 * stored deflate blocks, no zlib), built natively and read back by libpng:
 * the pixels are the image's, across deflate blocks and rows that straddle
 * them, and a bad call fails with a reason and leaves no file.
 */
#include <stdlib.h>
#include <string.h>

#include <png.h>

#include "sl_test.h"
#include "sl_fixture.h"

#include "core/image/image.h"
#include "core/image/png.h"

/* libpng's reading of path into out (8-bit RGB, as web_png.c writes). */
static void libpng_read(const char *path, sl_image *out)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    assert_true(png_image_begin_read_from_file(&pi, path));
    assert_int_equal(pi.format & PNG_FORMAT_FLAG_COLOR, PNG_FORMAT_FLAG_COLOR);
    pi.format = PNG_FORMAT_RGB;
    char err[128];
    assert_true(sl_image_alloc(out, (int)pi.width, (int)pi.height, err, sizeof err));
    assert_true(png_image_finish_read(&pi, NULL, out->pixels, 0, NULL));
    assert_false(PNG_IMAGE_FAILED(pi));
}

static void round_trip(void **state, int w, int h, uint32_t seed)
{
    char path[PATH_MAX], err[256];
    sl_image img = {0}, back = {0};
    make_image(&img, w, h, seed);
    in_dir(state, "out.png", path, sizeof path);
    assert_true(sl_png_write(path, &img, err, sizeof err));
    libpng_read(path, &back);
    assert_int_equal(back.width, w);
    assert_int_equal(back.height, h);
    assert_memory_equal(back.pixels, img.pixels, (size_t)w * (size_t)h * 3);
    sl_image_free(&img);
    sl_image_free(&back);
}

/* One pixel: one deflate block, one row. */
static void one_pixel(void **state)
{
    round_trip(state, 1, 1, 7);
}

/* 601 x 200: 361 KB of rows in 6 stored blocks of 65535 bytes, with rows
 * (1804 bytes) cut by every block boundary. */
static void many_blocks(void **state)
{
    round_trip(state, 601, 200, 11);
}

/* The raw stream exactly one block long: 771 rows of 28 pixels are
 * 771 x 85 = 65535 bytes, so a second, empty, final block follows. */
static void exact_block(void **state)
{
    round_trip(state, 28, 771, 3);
}

static void refused_without_file(void **state)
{
    char path[PATH_MAX], err[256], names[256];
    sl_image none = {0};
    in_dir(state, "none.png", path, sizeof path);
    assert_false(sl_png_write(path, &none, err, sizeof err));
    assert_non_null(strstr(err, "no image"));
    list_dir(((struct tmpdir *)*state)->path, names, sizeof names);
    assert_string_equal(names, "");
    assert_false(sl_png_read(path, &none, err, sizeof err));
    assert_non_null(strstr(err, "browser"));
}

static const struct CMUnitTest web_png_tests[] = {
    cmocka_unit_test_setup_teardown(one_pixel, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(many_blocks, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(exact_block, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(refused_without_file, make_tmpdir, remove_tmpdir),
};

SL_TEST_MAIN(web_png_tests)
