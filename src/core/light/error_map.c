/* error_map.c - the error figures and the heat map from one pass over an
 * image and its reference (see error_map.h). */
#include "core/light/error_map.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const uint8_t sl_heat_coverage_rgb[3] = {0, 255, 255};

/* t in [0,1] to 8 bits as GL's unorm conversion rounds it, clamped (the
 * scale's channels run past both ends). */
static uint8_t unorm8(double t)
{
    t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
    return (uint8_t)floor(t * 255.0 + 0.5);
}

void sl_heat_color(int levels, uint8_t rgb[3])
{
    double t = (double)levels / SL_HEAT_SCALE_LEVELS;
    if (t > 1.0)
        t = 1.0;
    if (t < 0.0)
        t = 0.0;
    /* "hot": red rises over the first third, green the second, blue the
     * last, so brightness grows with the error in print and on screen. */
    double c[3] = {3.0 * t, 3.0 * t - 1.0, 3.0 * t - 2.0};
    for (int k = 0; k < 3; k++)
        rgb[k] = unorm8(c[k]);
}

/* inner[at] = 1 where every pixel within SL_ERROR_INTERIOR_MARGIN
 * (Chebyshev) is covered in both masks, outside the image counting as
 * uncovered: the rows' runs, then the columns' runs of those. */
static void interior_mask(const uint8_t *ca, const uint8_t *cb, int w, int h, uint8_t *inner,
                          uint8_t *row_ok, int *col_run)
{
    const int r = SL_ERROR_INTERIOR_MARGIN, span = 2 * r + 1;
    for (int y = 0; y < h; y++) {
        const size_t o = (size_t)y * (size_t)w;
        int run = 0; /* both covered, ending at x */
        for (int x = 0; x < w; x++) {
            run = ca[o + x] && cb[o + x] ? run + 1 : 0;
            /* x - r is the centre of the window [x - 2r, x]. */
            if (x >= 2 * r)
                row_ok[o + x - r] = run >= span;
        }
        for (int x = 0; x < w && x < r; x++)
            row_ok[o + x] = 0;
        for (int x = w - r > 0 ? w - r : 0; x < w; x++)
            row_ok[o + x] = 0;
    }
    /* The columns' runs, kept per column while the rows go by in memory
     * order (a column at a time strides the whole mask: measured slower
     * than the rest of the pass). */
    memset(inner, 0, (size_t)w * (size_t)h);
    for (int x = 0; x < w; x++)
        col_run[x] = 0;
    for (int y = 0; y < h; y++) {
        const uint8_t *ok = row_ok + (size_t)y * (size_t)w;
        uint8_t *in = y >= 2 * r ? inner + (size_t)(y - r) * (size_t)w : NULL;
        for (int x = 0; x < w; x++) {
            col_run[x] = ok[x] ? col_run[x] + 1 : 0;
            if (in && col_run[x] >= span)
                in[x] = 1;
        }
    }
}

/* The colour bar on the right edge of a heat map, 0 at the bottom of the
 * picture. */
static void heat_bar(sl_image *out, bool bottom_up)
{
    const int w = out->width, h = out->height;
    int bar = w >= 4 * SL_HEAT_BAR_PX ? SL_HEAT_BAR_PX : 0;
    for (int y = 0; y < h && bar; y++) {
        double level = (double)(h - 1 - y) / (h > 1 ? h - 1 : 1) * SL_HEAT_SCALE_LEVELS;
        int li = (int)floor(level + 0.5);
        int prev = (int)floor((double)(h - y) / (h > 1 ? h - 1 : 1) * SL_HEAT_SCALE_LEVELS + 0.5);
        bool tick = y > 0 && li / 32 != prev / 32;
        int row = bottom_up ? h - 1 - y : y;
        for (int x = w - bar; x < w; x++) {
            uint8_t *px = out->pixels + 3 * ((size_t)row * (size_t)w + (size_t)x);
            if (tick && x < w - bar / 2) {
                px[0] = px[1] = px[2] = 255;
                continue;
            }
            sl_heat_color(li, px);
        }
    }
}

bool sl_error_pass(const sl_image *img, const uint8_t *img_cov, const sl_image *ref,
                   const uint8_t *ref_cov, bool bottom_up, sl_error_figures *fig, sl_image *heat,
                   char *err, size_t errlen)
{
    if (fig)
        memset(fig, 0, sizeof *fig);
    if (heat)
        memset(heat, 0, sizeof *heat);
    if (img->width != ref->width || img->height != ref->height) {
        snprintf(err, errlen, "image is %dx%d and the reference %dx%d: expected the same size",
                 img->width, img->height, ref->width, ref->height);
        return false;
    }
    const int w = img->width, h = img->height;
    const size_t n = (size_t)w * (size_t)h;
    uint8_t *inner = fig ? malloc(2 * (n ? n : 1)) : NULL;
    int *col_run = fig ? malloc((size_t)(w > 0 ? w : 1) * sizeof *col_run) : NULL;
    if (fig && (!inner || !col_run)) {
        free(inner);
        free(col_run);
        snprintf(err, errlen, "out of memory for the error of a %dx%d image", w, h);
        return false;
    }
    if (heat && !sl_image_alloc(heat, w, h, err, errlen)) {
        free(inner);
        free(col_run);
        return false;
    }
    if (inner)
        interior_mask(img_cov, ref_cov, w, h, inner, inner + n, col_run);
    /* The heat colour of every 8-bit difference, once per pass. */
    uint8_t hot[256][3];
    for (int d = 0; heat && d < 256; d++)
        sl_heat_color(d, hot[d]);
    /* Squares of 8-bit differences are integers: their double sum is
     * exact in any order (under 2^53 for any image the lab makes). */
    double sum = 0.0, isum = 0.0;
    sl_error_figures f = {0};
    for (size_t at = 0; at < n; at++) {
        const uint8_t *a = img->pixels + 3 * at, *b = ref->pixels + 3 * at;
        bool covered_differs = !img_cov[at] != !ref_cov[at];
        int d0 = abs((int)a[0] - (int)b[0]), d1 = abs((int)a[1] - (int)b[1]),
            d2 = abs((int)a[2] - (int)b[2]);
        int dmax = d0 > d1 ? d0 : d1;
        dmax = dmax > d2 ? dmax : d2;
        if (heat) {
            uint8_t *px = heat->pixels + 3 * at;
            if (covered_differs)
                memcpy(px, sl_heat_coverage_rgb, 3);
            else if (ref_cov[at])
                memcpy(px, hot[dmax], 3);
        }
        if (!fig)
            continue;
        if (covered_differs)
            f.silhouette_px++;
        if (ref_cov[at])
            f.covered_px++;
        double sq = (double)(d0 * d0 + d1 * d1 + d2 * d2);
        sum += sq;
        if (dmax > f.max)
            f.max = dmax;
        if (inner[at]) {
            f.interior_px++;
            isum += sq;
            if (dmax > f.interior_max)
                f.interior_max = dmax;
        }
    }
    if (heat)
        heat_bar(heat, bottom_up);
    if (fig) {
        double cells = 3.0 * (double)w * (double)h;
        f.rmse = cells > 0 ? sqrt(sum / cells) : 0.0;
        f.interior_rmse = f.interior_px ? sqrt(isum / (3.0 * (double)f.interior_px)) : 0.0;
        f.psnr = f.rmse > 0.0 ? 20.0 * log10(255.0 / f.rmse) : INFINITY;
        *fig = f;
    }
    free(inner);
    free(col_run);
    return true;
}

bool sl_error_measure(const sl_image *img, const uint8_t *img_cov, const sl_image *ref,
                      const uint8_t *ref_cov, sl_error_figures *out, char *err, size_t errlen)
{
    return sl_error_pass(img, img_cov, ref, ref_cov, false, out, NULL, err, errlen);
}

bool sl_heat_map(const sl_image *img, const uint8_t *img_cov, const sl_image *ref,
                 const uint8_t *ref_cov, sl_image *out, char *err, size_t errlen)
{
    return sl_error_pass(img, img_cov, ref, ref_cov, false, NULL, out, err, errlen);
}
