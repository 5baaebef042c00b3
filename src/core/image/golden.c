/*
 * golden.c - the golden-image comparison (docs/design.md, "Golden images"):
 * exact hash, tolerance, bad-pixel budget, 3x3 blocks, the amplified diff
 * and the page a failed comparison leaves for a person to look at.
 */
#include "core/image/golden.h"
#include "core/math/parse.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
        sl_fail(err, errlen, "diff: no image to write into");
        return false;
    }
    out->width = out->height = 0;
    out->pixels = NULL;
    if (!a || !b || !a->pixels || !b->pixels) {
        sl_fail(err, errlen, "diff: missing input image");
        return false;
    }
    if (a->width != b->width || a->height != b->height) {
        sl_fail(err, errlen, "diff: images differ in size (%dx%d vs %dx%d)", a->width, a->height,
                b->width, b->height);
        return false;
    }
    if (gain < 0) {
        sl_fail(err, errlen, "diff: negative gain %d", gain);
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

/* ------------------------------------------------------------------ */
/* The failure page                                                    */

static void put_html(FILE *f, const char *s)
{
    for (; s && *s; s++) {
        switch (*s) {
        case '&':
            fputs("&amp;", f);
            break;
        case '<':
            fputs("&lt;", f);
            break;
        case '>':
            fputs("&gt;", f);
            break;
        case '"':
            fputs("&quot;", f);
            break;
        default:
            fputc(*s, f);
        }
    }
}

/* A relative link: every byte outside RFC 3986's unreserved set (and '/')
 * percent-encoded, so '#', '?', '%', spaces and quotes in a file name
 * still name the file and cannot end the attribute. */
static void put_href(FILE *f, const char *s)
{
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
            c == '-' || c == '.' || c == '_' || c == '~' || c == '/')
            fputc(c, f);
        else
            fprintf(f, "%%%02X", c);
    }
}

static void put_figure(FILE *f, const char *png, const char *caption)
{
    if (!png)
        return;
    fputs("<figure><a href=\"", f);
    put_href(f, png);
    fputs("\"><img src=\"", f);
    put_href(f, png);
    fputs("\" alt=\"", f);
    put_html(f, caption);
    fputs("\"></a><figcaption>", f);
    put_html(f, caption);
    fputs("</figcaption></figure>\n", f);
}

bool sl_golden_page_emit(FILE *f, const sl_golden_page *page)
{
    const sl_cmp_result *r;
    char caption[96];

    if (!f || !page)
        return false;
    r = &page->result;
    fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>golden ",
          f);
    put_html(f, page->name);
    fprintf(f, ": %s</title>\n", sl_cmp_verdict_name(r->verdict));
    /* Pixelated, so that a one-pixel difference stays one sharp pixel when
     * the browser scales the picture. */
    fputs("<style>body{font-family:sans-serif;background:#202020;color:#e0e0e0}"
          "figure{display:inline-block;margin:0 1em 1em 0;vertical-align:top}"
          "img{image-rendering:pixelated;border:1px solid #606060;max-width:100%}"
          "th,td{text-align:left;padding:0 1.5em 0 0}</style>\n</head>\n<body>\n<h1>golden ",
          f);
    put_html(f, page->name);
    fprintf(f, ": %s</h1>\n<table>\n", sl_cmp_verdict_name(r->verdict));
    fprintf(f, "<tr><th>verdict</th><td>%s</td></tr>\n", sl_cmp_verdict_name(r->verdict));
    if (r->size_mismatch) {
        fputs("<tr><th>size</th><td>the images differ in size</td></tr>\n", f);
    } else {
        fprintf(f, "<tr><th>max</th><td>%d (largest channel difference, tolerance %d)</td></tr>\n",
                r->max_diff, SL_CMP_CHANNEL_TOL);
        fprintf(f, "<tr><th>RMSE</th><td>%.4f (8-bit levels, all channels)</td></tr>\n", r->rmse);
        fprintf(f, "<tr><th>bad pixels</th><td>%ld (budget %d)</td></tr>\n", r->bad_pixels,
                SL_CMP_BAD_BUDGET);
        fprintf(f, "<tr><th>3x3 block all bad</th><td>%s</td></tr>\n",
                r->bad_block ? "yes" : "no");
    }
    fprintf(f, "<tr><th>hash</th><td>actual %016llx, expected %016llx</td></tr>\n</table>\n",
            (unsigned long long)r->hash_actual, (unsigned long long)r->hash_expected);
    /* A div, not a p: a figure may not sit inside a paragraph. */
    fputs("<div>\n", f);
    put_figure(f, page->expected_png, "expected (golden)");
    put_figure(f, page->actual_png, "actual");
    snprintf(caption, sizeof caption, "diff x%d, red = beyond tolerance", page->diff_gain);
    put_figure(f, page->diff_png, caption);
    fputs("</div>\n</body>\n</html>\n", f);
    return !ferror(f);
}

static bool emit_page(FILE *f, void *ctx, char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    return sl_golden_page_emit(f, ctx);
}

bool sl_golden_page_write(const char *path, const sl_golden_page *page, sl_write_fail *fail,
                          char *err, size_t errlen)
{
    if (!page) {
        sl_fail(err, errlen, "cannot write '%.240s': no page to write", path ? path : "");
        if (fail)
            *fail = SL_WRITE_RUNTIME;
        return false;
    }
    return sl_write_file(path, emit_page, (void *)page, fail, err, errlen);
}
