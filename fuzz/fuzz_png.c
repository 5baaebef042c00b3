/*
 * fuzz_png.c - libFuzzer target for the PNG reader and the golden
 * comparison (sl_png_read_mem, sl_image_compare, sl_image_diff).
 *
 * The input is a PNG file.  When it decodes, the comparison is checked
 * against what it must say: an image against itself is exact; against a
 * copy with one channel of one pixel moved by delta, the max difference
 * is delta and the pixel is bad exactly when delta exceeds the tolerance;
 * against an image of another size it fails as a size mismatch.
 * Violations abort.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/image/golden.h"
#include "core/image/image.h"
#include "core/image/png.h"

static void require(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "fuzz_png: property violated: %s\n", what);
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    sl_image a;
    char err[512];
    err[0] = '\0';
    if (!sl_png_read_mem(data, size, &a, err, sizeof err)) {
        require(err[0] != '\0' && strchr(err, '\n') == NULL, "a refusal is one line");
        require(a.pixels == NULL && a.width == 0 && a.height == 0, "a refusal leaves no image");
        return 0;
    }
    require(a.width >= 1 && a.width <= SL_IMAGE_MAX_DIM && a.height >= 1 &&
                a.height <= SL_IMAGE_MAX_DIM,
            "decoded size within the limits");
    size_t n = (size_t)a.width * (size_t)a.height * 3;
    /* Huge images are legal but slow to compare; the reader is what
     * matters for them. */
    if (n > ((size_t)1 << 22)) {
        sl_image_free(&a);
        return 0;
    }

    sl_cmp_result self = sl_image_compare(&a, &a);
    require(self.verdict == SL_CMP_EXACT && self.max_diff == 0 && self.bad_pixels == 0,
            "an image is exact against itself");

    sl_image b;
    if (sl_image_alloc(&b, a.width, a.height, err, sizeof err)) {
        memcpy(b.pixels, a.pixels, n);
        size_t at = (size) % n;
        /* At most 127, moved away from the nearer end: always in range. */
        int delta = 1 + (int)(data[size / 2] % 127);
        int v = b.pixels[at];
        b.pixels[at] = (uint8_t)(v < 128 ? v + delta : v - delta);
        sl_cmp_result r = sl_image_compare(&b, &a);
        require(!r.size_mismatch, "same size is no mismatch");
        require(r.max_diff == delta, "max_diff is the one change");
        require(r.bad_pixels == (delta > SL_CMP_CHANNEL_TOL ? 1 : 0), "one bad pixel iff beyond tol");
        require(r.verdict == SL_CMP_DRIFT, "one pixel off is drift, not exact or fail");
        require(r.hash_actual != r.hash_expected, "hashes differ for different pixels");
        sl_image d;
        require(sl_image_diff(&b, &a, 16, SL_CMP_CHANNEL_TOL, &d, err, sizeof err), "diff of equal sizes");
        require(d.width == a.width && d.height == a.height, "diff has the size");
        sl_image_free(&d);
        sl_image_free(&b);
    }

    sl_image c;
    if (sl_image_alloc(&c, a.width + 1, a.height, err, sizeof err)) {
        sl_cmp_result r = sl_image_compare(&a, &c);
        require(r.size_mismatch && r.verdict == SL_CMP_FAIL, "another size fails");
        sl_image d;
        require(!sl_image_diff(&a, &c, 16, SL_CMP_CHANNEL_TOL, &d, err, sizeof err) && d.pixels == NULL,
                "a diff of two sizes refuses");
        sl_image_free(&c);
    }
    sl_image_free(&a);
    return 0;
}
