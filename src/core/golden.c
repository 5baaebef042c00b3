/*
 * golden.c - the golden-image comparison (DESIGN.md, "Golden images"):
 * exact hash, tolerance, bad-pixel budget, 3x3 blocks, the amplified diff
 * and the page a failed comparison leaves for a person to look at.
 */
#include "shading/golden.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void set_err(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    if (!err || errlen == 0)
        return;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

/* ------------------------------------------------------------------ */
/* Comparison                                                          */

/* The size goes into the hash as fixed little-endian 32-bit values so that
 * a hash printed on one machine means the same on another, and so that a
 * 2x3 and a 3x2 image with the same bytes differ. */
static uint64_t fnv1a(uint64_t h, const uint8_t *p, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        h ^= p[i];
        h *= UINT64_C(1099511628211);
    }
    return h;
}

uint64_t sl_image_hash(const sl_image *img)
{
    uint64_t h = UINT64_C(14695981039346656037);
    uint8_t size[8];
    uint32_t w = 0, hgt = 0;
    int i;

    if (img) {
        w = (uint32_t)img->width;
        hgt = (uint32_t)img->height;
    }
    for (i = 0; i < 4; i++) {
        size[i] = (uint8_t)(w >> (8 * i));
        size[4 + i] = (uint8_t)(hgt >> (8 * i));
    }
    h = fnv1a(h, size, sizeof size);
    if (img && img->pixels && img->width > 0 && img->height > 0)
        h = fnv1a(h, img->pixels, (size_t)img->width * (size_t)img->height * 3);
    return h;
}

static int channel_diff(uint8_t a, uint8_t b)
{
    return a > b ? a - b : b - a;
}

static bool pixel_bad(const sl_image *a, const sl_image *b, size_t idx, int tol)
{
    const uint8_t *p = a->pixels + idx * 3, *q = b->pixels + idx * 3;
    return channel_diff(p[0], q[0]) > tol || channel_diff(p[1], q[1]) > tol ||
           channel_diff(p[2], q[2]) > tol;
}

/* Recomputes badness on demand instead of keeping a per-pixel mask, so the
 * comparison needs no allocation and so cannot fail.  Called only when at
 * least 9 pixels are bad; the first miss in a block usually ends it. */
static bool find_bad_block(const sl_image *a, const sl_image *b, int tol)
{
    int x, y, dx, dy;
    size_t w = (size_t)a->width;

    for (y = 0; y + 2 < a->height; y++)
        for (x = 0; x + 2 < a->width; x++) {
            bool all = true;
            for (dy = 0; dy < 3 && all; dy++)
                for (dx = 2; dx >= 0 && all; dx--)
                    all = pixel_bad(a, b, (size_t)(y + dy) * w + (size_t)(x + dx), tol);
            if (all)
                return true;
        }
    return false;
}

sl_cmp_result sl_image_compare_tol(const sl_image *actual, const sl_image *expected,
                                   int channel_tol, long bad_budget)
{
    sl_cmp_result r;
    size_t npix, i;
    uint64_t sum_sq = 0;

    memset(&r, 0, sizeof r);
    r.hash_actual = sl_image_hash(actual);
    r.hash_expected = sl_image_hash(expected);
    if (!actual || !expected || actual->width != expected->width ||
        actual->height != expected->height || actual->width < 0 || actual->height < 0) {
        r.size_mismatch = true;
        r.verdict = SL_CMP_FAIL;
        return r;
    }
    npix = (size_t)actual->width * (size_t)actual->height;
    if (npix > 0 && (!actual->pixels || !expected->pixels)) {
        /* Not an image at all; never report it as a match. */
        r.verdict = SL_CMP_FAIL;
        return r;
    }

    for (i = 0; i < npix; i++) {
        const uint8_t *p = actual->pixels + i * 3, *q = expected->pixels + i * 3;
        bool bad = false;
        int c;
        for (c = 0; c < 3; c++) {
            int d = channel_diff(p[c], q[c]);
            sum_sq += (uint64_t)(d * d);
            if (d > r.max_diff)
                r.max_diff = d;
            if (d > channel_tol)
                bad = true;
        }
        if (bad)
            r.bad_pixels++;
    }
    /* Summed exactly in integers, divided in double: no rounding drift
     * however large the image. */
    r.rmse = npix ? sqrt((double)sum_sq / ((double)npix * 3.0)) : 0.0;
    if (r.bad_pixels >= 9)
        r.bad_block = find_bad_block(actual, expected, channel_tol);

    if (r.max_diff == 0)
        r.verdict = SL_CMP_EXACT;
    else if (r.bad_pixels > bad_budget || r.bad_block)
        r.verdict = SL_CMP_FAIL;
    else
        r.verdict = SL_CMP_DRIFT;
    return r;
}

sl_cmp_result sl_image_compare(const sl_image *actual, const sl_image *expected)
{
    return sl_image_compare_tol(actual, expected, SL_CMP_CHANNEL_TOL, SL_CMP_BAD_BUDGET);
}

const char *sl_cmp_verdict_name(sl_cmp_verdict v)
{
    switch (v) {
    case SL_CMP_EXACT:
        return "exact";
    case SL_CMP_DRIFT:
        return "drift";
    case SL_CMP_FAIL:
        return "fail";
    }
    return "unknown";
}

bool sl_image_diff(const sl_image *a, const sl_image *b, int gain, int tol, sl_image *out,
                   char *err, size_t errlen)
{
    size_t npix, i;

    if (!out) {
        set_err(err, errlen, "diff: no image to write into");
        return false;
    }
    out->width = out->height = 0;
    out->pixels = NULL;
    if (!a || !b || !a->pixels || !b->pixels) {
        set_err(err, errlen, "diff: missing input image");
        return false;
    }
    if (a->width != b->width || a->height != b->height) {
        set_err(err, errlen, "diff: images differ in size (%dx%d vs %dx%d)", a->width, a->height,
                b->width, b->height);
        return false;
    }
    if (gain < 0) {
        set_err(err, errlen, "diff: negative gain %d", gain);
        return false;
    }
    if (!sl_image_alloc(out, a->width, a->height, err, errlen))
        return false;
    /* Any non-zero difference times 255 already saturates; capping the
     * gain there keeps d * gain from overflowing. */
    if (gain > 255)
        gain = 255;
    npix = (size_t)a->width * (size_t)a->height;
    for (i = 0; i < npix; i++) {
        uint8_t *o = out->pixels + i * 3;
        int c;
        if (pixel_bad(a, b, i, tol)) {
            o[0] = 255;
            o[1] = 0;
            o[2] = 0;
            continue;
        }
        for (c = 0; c < 3; c++) {
            int v = channel_diff(a->pixels[i * 3 + c], b->pixels[i * 3 + c]) * gain;
            o[c] = (uint8_t)(v > 255 ? 255 : v);
        }
    }
    return true;
}

