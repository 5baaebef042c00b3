/*
 * test_golden_compare.c - the golden comparison (src/core/image/golden.c): the
 * image hash, the verdicts exact, drift and fail at their thresholds, the
 * RMSE by hand, the diff image and the failure page.
 */
#include <stdlib.h>

#include "sl_test.h"
#include "sl_fixture.h"

#include "core/image/golden.h"
#include "core/image/image.h"

static void hash_is_fnv1a_of_size_and_pixels(void **state)
{
    uint8_t one[3] = {1, 2, 3};
    uint8_t two[6] = {1, 2, 3, 4, 5, 6};
    sl_image a = {1, 1, one};
    sl_image b = {2, 1, two};
    sl_image c = {1, 2, two};
    (void)state;

    /* Values computed independently (Python, little-endian u32 sizes). */
    assert_true(sl_image_hash(&a) == UINT64_C(0x547c366e2f60635b));
    assert_true(sl_image_hash(&b) == UINT64_C(0x30d6f2017a7ae5e9));
    assert_true(sl_image_hash(&b) != sl_image_hash(&c));
}

/* ------------------------------------------------------------------ */
/* Comparison                                                          */

/* A 30x30 image with smooth content, and a copy to disturb. */
static void make_pair(sl_image *a, sl_image *b)
{
    char err[256] = "";
    int x, y;
    assert_true(sl_image_alloc(a, 30, 30, err, sizeof err));
    for (y = 0; y < 30; y++)
        for (x = 0; x < 30; x++) {
            uint8_t *p = px(a, x, y);
            p[0] = (uint8_t)(x * 8);
            p[1] = (uint8_t)(100 + y);
            p[2] = (uint8_t)(x + y);
        }
    assert_true(sl_image_alloc(b, 30, 30, err, sizeof err));
    memcpy(b->pixels, a->pixels, 30 * 30 * 3);
}

/* n pixels two apart in both directions, so no two are neighbours. */
static void disturb_scattered(sl_image *img, int n, int by)
{
    int i;
    for (i = 0; i < n; i++)
        px(img, (i % 10) * 3, (i / 10) * 3)[1] += (uint8_t)by;
}

static void compare_identical_is_exact(void **state)
{
    sl_image a, b;
    sl_cmp_result r;
    (void)state;

    make_pair(&a, &b);
    r = sl_image_compare(&a, &b);
    assert_int_equal(r.verdict, SL_CMP_EXACT);
    assert_false(r.size_mismatch);
    assert_int_equal(r.max_diff, 0);
    assert_int_equal(r.bad_pixels, 0);
    assert_false(r.bad_block);
    assert_float_equal(r.rmse, 0.0, 0.0);
    assert_true(r.hash_actual == r.hash_expected);
    assert_true(r.hash_actual == sl_image_hash(&a));
    sl_image_free(&a);
    sl_image_free(&b);
}

static void compare_off_by_two_is_drift(void **state)
{
    sl_image a, b;
    sl_cmp_result r;
    size_t i;
    (void)state;

    make_pair(&a, &b);
    px(&b, 4, 4)[2] += 2;
    r = sl_image_compare(&a, &b);
    assert_int_equal(r.verdict, SL_CMP_DRIFT);
    assert_int_equal(r.max_diff, 2);
    assert_int_equal(r.bad_pixels, 0);
    assert_true(r.hash_actual != r.hash_expected);

    /* Within tolerance everywhere is still drift, not failure. */
    for (i = 0; i < 30 * 30; i++)
        b.pixels[i * 3] = (uint8_t)(a.pixels[i * 3] + 2);
    r = sl_image_compare(&b, &a);
    assert_int_equal(r.verdict, SL_CMP_DRIFT);
    assert_int_equal(r.bad_pixels, 0);
    sl_image_free(&a);
    sl_image_free(&b);
}

static void compare_17_scattered_is_fail(void **state)
{
    sl_image a, b;
    sl_cmp_result r;
    (void)state;

    make_pair(&a, &b);
    disturb_scattered(&b, 17, 3);
    r = sl_image_compare(&a, &b);
    assert_int_equal(r.verdict, SL_CMP_FAIL);
    assert_int_equal(r.bad_pixels, 17);
    assert_false(r.bad_block);
    assert_false(r.size_mismatch);
    assert_int_equal(r.max_diff, 3);
    sl_image_free(&a);
    sl_image_free(&b);
}

static void compare_16_scattered_is_drift(void **state)
{
    sl_image a, b;
    sl_cmp_result r;
    (void)state;

    make_pair(&a, &b);
    disturb_scattered(&b, 16, 3);
    r = sl_image_compare(&a, &b);
    assert_int_equal(r.verdict, SL_CMP_DRIFT);
    assert_int_equal(r.bad_pixels, 16);
    assert_false(r.bad_block);
    assert_int_equal(r.max_diff, 3);
    sl_image_free(&a);
    sl_image_free(&b);
}

static void compare_bad_block_is_fail(void **state)
{
    sl_image a, b;
    sl_cmp_result r;
    int x, y;
    (void)state;

    /* Eight of a 3x3 block (centre spared) is no block: drift. */
    make_pair(&a, &b);
    for (y = 10; y < 13; y++)
        for (x = 10; x < 13; x++)
            if (x != 11 || y != 11)
                px(&b, x, y)[0] ^= 0x10;
    r = sl_image_compare(&a, &b);
    assert_int_equal(r.bad_pixels, 8);
    assert_false(r.bad_block);
    assert_int_equal(r.verdict, SL_CMP_DRIFT);

    /* All nine: fails though 9 is within the budget of 16. */
    px(&b, 11, 11)[0] ^= 0x10;
    r = sl_image_compare(&a, &b);
    assert_int_equal(r.bad_pixels, 9);
    assert_true(r.bad_block);
    assert_int_equal(r.verdict, SL_CMP_FAIL);
    sl_image_free(&b);

    /* In the bottom-right corner, where a scan can stop one short. */
    assert_true(sl_image_alloc(&b, 30, 30, NULL, 0));
    memcpy(b.pixels, a.pixels, 30 * 30 * 3);
    for (y = 27; y < 30; y++)
        for (x = 27; x < 30; x++)
            px(&b, x, y)[2] += 3;
    r = sl_image_compare(&a, &b);
    assert_int_equal(r.bad_pixels, 9);
    assert_true(r.bad_block);
    assert_int_equal(r.verdict, SL_CMP_FAIL);
    sl_image_free(&a);
    sl_image_free(&b);
}

static void compare_size_mismatch_is_fail(void **state)
{
    sl_image a, b;
    sl_cmp_result r;
    (void)state;

    make_image(&a, 4, 3, 1);
    make_image(&b, 3, 4, 1); /* same byte count, same bytes */
    r = sl_image_compare(&a, &b);
    assert_int_equal(r.verdict, SL_CMP_FAIL);
    assert_true(r.size_mismatch);
    assert_true(r.hash_actual != r.hash_expected);
    sl_image_free(&a);
    sl_image_free(&b);
}

static void compare_rmse_by_hand(void **state)
{
    uint8_t pa[12] = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120};
    uint8_t pb[12] = {13, 20, 30, 40, 46, 60, 70, 80, 90, 100, 110, 120};
    sl_image a = {2, 2, pa}, b = {2, 2, pb};
    sl_cmp_result r;
    (void)state;

    /* Channel differences 3 and 4, ten zeros: sqrt((9 + 16) / 12). */
    r = sl_image_compare(&a, &b);
    assert_float_equal(r.rmse, 1.4433756729740643, 1e-12);
    assert_int_equal(r.max_diff, 4);
    assert_int_equal(r.bad_pixels, 2);
    assert_int_equal(r.verdict, SL_CMP_DRIFT);
}

static void compare_tol_explicit(void **state)
{
    sl_image a, b;
    sl_cmp_result r;
    (void)state;

    make_pair(&a, &b);
    px(&b, 0, 0)[0] ^= 1;
    r = sl_image_compare_tol(&a, &b, 0, 0);
    assert_int_equal(r.verdict, SL_CMP_FAIL);
    assert_int_equal(r.bad_pixels, 1);
    r = sl_image_compare_tol(&a, &b, 0, 1);
    assert_int_equal(r.verdict, SL_CMP_DRIFT);
    r = sl_image_compare_tol(&a, &b, 1, 0);
    assert_int_equal(r.verdict, SL_CMP_DRIFT);
    assert_int_equal(r.bad_pixels, 0);
    sl_image_free(&a);
    sl_image_free(&b);
}

static void verdict_names(void **state)
{
    (void)state;
    assert_string_equal(sl_cmp_verdict_name(SL_CMP_EXACT), "exact");
    assert_string_equal(sl_cmp_verdict_name(SL_CMP_DRIFT), "drift");
    assert_string_equal(sl_cmp_verdict_name(SL_CMP_FAIL), "fail");
}

static void diff_amplifies_and_marks_red(void **state)
{
    uint8_t pa[12] = {10, 10, 10, 100, 100, 100, 0, 0, 0, 0, 0, 0};
    uint8_t pb[12] = {11, 12, 10, 100, 100, 90, 0, 0, 0, 2, 2, 2};
    sl_image a = {4, 1, pa}, b = {4, 1, pb}, d;
    char err[256] = "";
    (void)state;

    assert_true(sl_image_diff(&a, &b, 50, 2, &d, err, sizeof err));
    assert_int_equal(d.width, 4);
    assert_int_equal(d.height, 1);
    assert_rgb(px(&d, 0, 0), 50, 100, 0);
    assert_rgb(px(&d, 1, 0), 255, 0, 0); /* 10 > tol: red */
    assert_rgb(px(&d, 2, 0), 0, 0, 0);
    assert_rgb(px(&d, 3, 0), 100, 100, 100);
    sl_image_free(&d);

    assert_true(sl_image_diff(&a, &b, 1000, 2, &d, err, sizeof err));
    assert_rgb(px(&d, 0, 0), 255, 255, 0); /* clamped */
    assert_rgb(px(&d, 3, 0), 255, 255, 255);
    sl_image_free(&d);

    /* A huge gain must saturate, not overflow. */
    assert_true(sl_image_diff(&a, &b, INT_MAX, 2, &d, err, sizeof err));
    assert_rgb(px(&d, 0, 0), 255, 255, 0);
    assert_rgb(px(&d, 2, 0), 0, 0, 0);
    sl_image_free(&d);

    /* A large tolerance: no red, plain amplified difference. */
    assert_true(sl_image_diff(&a, &b, 10, 255, &d, err, sizeof err));
    assert_rgb(px(&d, 1, 0), 0, 0, 100);
    sl_image_free(&d);
}

static void diff_size_mismatch_fails(void **state)
{
    uint8_t pa[12] = {0}, pb[12] = {0};
    sl_image a = {4, 1, pa}, b = {2, 2, pb}, d;
    char err[256] = "";
    (void)state;

    assert_false(sl_image_diff(&a, &b, 4, 2, &d, err, sizeof err));
    assert_null(d.pixels);
    assert_contains(err, "4x1");
    assert_contains(err, "2x2");
}

/* The failure page: the three images linked relative to the page, the
 * figures, and names that would break HTML escaped. */
static void golden_page_shows_images_and_figures(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], err[512] = "", names[1024];
    sl_golden_page page = {0};
    uint8_t *html;
    size_t n;

    page.name = "spot<&>\"d3";
    page.expected_png = "spot d3.expected.png";
    page.actual_png = "spot#d3.actual.png";
    page.diff_png = "spot.diff.png";
    page.diff_gain = 16;
    page.result.verdict = SL_CMP_FAIL;
    page.result.max_diff = 87;
    page.result.rmse = 3.25;
    page.result.bad_pixels = 1234;
    page.result.bad_block = true;
    page.result.hash_actual = UINT64_C(0x0123456789abcdef);
    in_dir(state, "spot.html", path, sizeof path);
    if (!sl_golden_page_write(path, &page, NULL, err, sizeof err))
        fail_msg("%s", err);
    html = slurp(path, &n);
    html[n] = '\0';
    assert_contains((char *)html, "<title>golden spot&lt;&amp;&gt;&quot;d3: fail</title>");
    assert_contains((char *)html, "<img src=\"spot%20d3.expected.png\"");
    assert_contains((char *)html, "<img src=\"spot%23d3.actual.png\"");
    assert_contains((char *)html, "<img src=\"spot.diff.png\"");
    assert_contains((char *)html, "diff x16");
    assert_contains((char *)html, "<th>max</th><td>87 ");
    assert_contains((char *)html, "<th>RMSE</th><td>3.2500 ");
    assert_contains((char *)html, "<th>bad pixels</th><td>1234 ");
    assert_contains((char *)html, "<th>verdict</th><td>fail</td>");
    assert_contains((char *)html, "0123456789abcdef");
    /* Expected, actual, diff: left to right. */
    assert_true(strstr((char *)html, "expected.png") < strstr((char *)html, "actual.png"));
    assert_true(strstr((char *)html, "actual.png") < strstr((char *)html, "diff.png"));
    assert_null(strstr((char *)html, "<&>"));
    free(html);
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "spot.html");

    /* An image that could not be written is left out, not linked. */
    page.diff_png = NULL;
    assert_true(sl_golden_page_write(path, &page, NULL, err, sizeof err));
    html = slurp(path, &n);
    html[n] = '\0';
    assert_null(strstr((char *)html, "diff.png"));
    free(html);
}

static const struct CMUnitTest golden_tests[] = {
    cmocka_unit_test(hash_is_fnv1a_of_size_and_pixels),
    cmocka_unit_test(compare_identical_is_exact),
    cmocka_unit_test(compare_off_by_two_is_drift),
    cmocka_unit_test(compare_17_scattered_is_fail),
    cmocka_unit_test(compare_16_scattered_is_drift),
    cmocka_unit_test(compare_bad_block_is_fail),
    cmocka_unit_test(compare_size_mismatch_is_fail),
    cmocka_unit_test(compare_rmse_by_hand),
    cmocka_unit_test(compare_tol_explicit),
    cmocka_unit_test(verdict_names),
    cmocka_unit_test(diff_amplifies_and_marks_red),
    cmocka_unit_test(diff_size_mismatch_fails),
    cmocka_unit_test_setup_teardown(golden_page_shows_images_and_figures, make_tmpdir,
                                    remove_tmpdir),
};

SL_TEST_MAIN(golden_tests)
