/* error_map.c - the error figures and the heat map from one pass over an
 * image and its reference (see error_map.h). */
#include "core/light/error_map.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/math/simd.h"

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

/* The interior (error_map.h): inner = 1 where every pixel within
 * SL_ERROR_INTERIOR_MARGIN (Chebyshev) is covered in both masks, outside
 * the image counting as uncovered.  The both-covered mask eroded along a
 * row into row_ok, then along the columns from 2r + 1 rows of row_ok, as
 * ANDs of shifted bytes (loops the compiler makes SIMD; runs along a row
 * carry a dependence from pixel to pixel). */
static SL_SIMD_CLONES void row_eroded(const uint8_t *ca, const uint8_t *cb, int w, uint8_t *ok)
{
    const int r = SL_ERROR_INTERIOR_MARGIN;
    memset(ok, 0, (size_t)w);
    for (int x = r; x < w - r; x++) {
        uint8_t v = 1;
        for (int k = -r; k <= r; k++)
            v &= (uint8_t)((ca[x + k] != 0) & (cb[x + k] != 0));
        ok[x] = v;
    }
}

/* Row y of inner from the rows of row_ok (w * h bytes) around it. */
static SL_SIMD_CLONES void column_eroded(const uint8_t *row_ok, int w, int h, int y, uint8_t *in)
{
    const int r = SL_ERROR_INTERIOR_MARGIN;
    if (y < r || y >= h - r) {
        memset(in, 0, (size_t)w);
        return;
    }
    const uint8_t *ok = row_ok + (size_t)(y - r) * (size_t)w;
    for (int x = 0; x < w; x++) {
        uint8_t v = 1;
        for (int k = 0; k <= 2 * r; k++)
            v &= ok[(size_t)k * (size_t)w + (size_t)x];
        in[x] = v;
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

/* Two RGB pixels' largest channel difference, and into *sq the sum of
 * the three differences' squares. */
SL_SIMD_STAGE int pixel_difference(const uint8_t *a, const uint8_t *b, int *sq)
{
    int d0 = abs((int)a[0] - (int)b[0]), d1 = abs((int)a[1] - (int)b[1]),
        d2 = abs((int)a[2] - (int)b[2]);
    *sq = d0 * d0 + d1 * d1 + d2 * d2;
    int dmax = d0 > d1 ? d0 : d1;
    return dmax > d2 ? dmax : d2;
}

/* One row's part of the figures. */
typedef struct row_figures {
    int64_t sum, isum, sil, cov, inn;
    int max, imax;
} row_figures;

static SL_SIMD_CLONES row_figures row_figures_of(const uint8_t *pa, const uint8_t *pb,
                                                 const uint8_t *ia, const uint8_t *rb,
                                                 const uint8_t *in, int w)
{
    int64_t rs = 0, ris = 0, sil = 0, cov = 0, inn = 0;
    int mx = 0, imx = 0;
    for (int x = 0; x < w; x++) {
        int sq, dmax = pixel_difference(pa + 3 * x, pb + 3 * x, &sq), inside = in[x] != 0;
        rs += sq;
        ris += inside ? sq : 0;
        mx = dmax > mx ? dmax : mx;
        int id = inside ? dmax : 0;
        imx = id > imx ? id : imx;
        sil += (ia[x] != 0) != (rb[x] != 0);
        cov += rb[x] != 0;
        inn += inside;
    }
    return (row_figures){rs, ris, sil, cov, inn, mx, imx};
}

/* [*x0, *x1): a row from its first to its last pixel covered in either
 * mask (empty when none is), eight mask bytes at a time through the
 * black on either side. */
static void covered_span(const uint8_t *ia, const uint8_t *rb, int w, int *x0, int *x1)
{
    int a = 0, b = w;
    for (uint64_t u, v; a + 8 <= w; a += 8) {
        memcpy(&u, ia + a, 8);
        memcpy(&v, rb + a, 8);
        if (u | v)
            break;
    }
    while (a < w && !ia[a] && !rb[a])
        a++;
    for (uint64_t u, v; b - 8 >= a; b -= 8) {
        memcpy(&u, ia + b - 8, 8);
        memcpy(&v, rb + b - 8, 8);
        if (u | v)
            break;
    }
    while (b > a && !ia[b - 1] && !rb[b - 1])
        b--;
    *x0 = a;
    *x1 = b;
}

/* The sum of the squared differences of n bytes, and into *max the
 * largest difference. */
static SL_SIMD_CLONES uint64_t bytes_sq(const uint8_t *a, const uint8_t *b, size_t n, int *max)
{
    uint64_t s = 0;
    int m = 0;
    for (size_t i = 0; i < n; i++) {
        int d = abs((int)a[i] - (int)b[i]);
        s += (uint64_t)(d * d);
        m = d > m ? d : m;
    }
    *max = m;
    return s;
}

/* bytes_sq where the bytes differ; equal bytes (both black, as the
 * images around the disc are) add nothing, and memcmp says so at the
 * speed of memory. */
static uint64_t outside_sq(const uint8_t *a, const uint8_t *b, size_t n, int *max)
{
    *max = 0;
    return memcmp(a, b, n) == 0 ? 0 : bytes_sq(a, b, n, max);
}

/* A heat map pixel's colour as an index: the largest channel difference
 * where the reference covers it, HEAT_COVERAGE where the coverage
 * differs, HEAT_NONE (black) elsewhere. */
enum { HEAT_COVERAGE = 256, HEAT_NONE = 257, HEAT_CODES = 258 };

static SL_SIMD_CLONES void heat_codes(const uint8_t *pa, const uint8_t *pb, const uint8_t *ia,
                                      const uint8_t *rb, uint16_t *codes, int n)
{
    for (int x = 0; x < n; x++) {
        int sq, dmax = pixel_difference(pa + 3 * x, pb + 3 * x, &sq);
        (void)sq;
        int differs = (ia[x] != 0) != (rb[x] != 0);
        int code = rb[x] ? dmax : HEAT_NONE;
        codes[x] = (uint16_t)(differs ? HEAT_COVERAGE : code);
    }
}

/* The pass, a row at a time over a row pool: first each row's covered
 * span and its row of the eroded mask; then its interior row, its part
 * of the figures and its row of the heat map.  Every row's figures are
 * kept apart and summed after, in row order, in 64-bit integers: squares
 * of 8-bit differences sum exactly in any order, so the figures do not
 * depend on the threads, and the rmse is the one summed pixel by pixel in
 * double (exact below 2^53) gave. */
typedef struct pass_job {
    const sl_image *img, *ref;
    const uint8_t *img_cov, *ref_cov;
    int *span;            /* [x0, x1) of row y at 2y, 2y + 1 */
    uint8_t *row_ok;      /* w * h: rows eroded along x; NULL without figures */
    uint8_t *inner;       /* w * h: the interior */
    row_figures *rows;    /* row y's figures, NULL without figures */
    sl_image *heat;       /* NULL without a heat map */
    uint8_t (*hot)[3];
    bool failed;          /* out of memory for a row's codes */
} pass_job;

static void pass_spans(void *ctx, int row0, int row1)
{
    pass_job *j = ctx;
    const int w = j->img->width;
    for (int y = row0; y < row1; y++) {
        const size_t o = (size_t)y * (size_t)w;
        covered_span(j->img_cov + o, j->ref_cov + o, w, &j->span[2 * y], &j->span[2 * y + 1]);
        if (j->row_ok)
            row_eroded(j->img_cov + o, j->ref_cov + o, w, j->row_ok + o);
    }
}

static void pass_rows(void *ctx, int row0, int row1)
{
    pass_job *j = ctx;
    const int w = j->img->width, h = j->img->height;
    const uint8_t *pa = j->img->pixels, *pb = j->ref->pixels;
    uint16_t *codes = j->heat ? malloc((size_t)(w > 0 ? w : 1) * sizeof *codes) : NULL;
    if (j->heat && !codes) {
        j->failed = true;
        return;
    }
    for (int y = row0; y < row1; y++) {
        const size_t o = (size_t)y * (size_t)w;
        const int x0 = j->span[2 * y], x1 = j->span[2 * y + 1];
        const uint8_t *ia = j->img_cov + o, *rb = j->ref_cov + o;
        if (j->rows) {
            uint8_t *in = j->inner + o;
            column_eroded(j->row_ok, w, h, y, in);
            /* Outside the span no pixel is covered in either image, so
             * none is interior or counted: only the differences' squares
             * and largest, as a stream of bytes. */
            row_figures r = row_figures_of(pa + 3 * (o + (size_t)x0), pb + 3 * (o + (size_t)x0),
                                           ia + x0, rb + x0, in + x0, x1 - x0);
            int m0 = 0, m1 = 0;
            r.sum += (int64_t)outside_sq(pa + 3 * o, pb + 3 * o, 3 * (size_t)x0, &m0);
            r.sum += (int64_t)outside_sq(pa + 3 * (o + (size_t)x1), pb + 3 * (o + (size_t)x1),
                                         3 * (size_t)(w - x1), &m1);
            r.max = m0 > r.max ? m0 : r.max;
            r.max = m1 > r.max ? m1 : r.max;
            j->rows[y] = r;
        }
        if (codes) {
            /* Only a pixel covered in either image has a colour that is
             * not black (the map is black already), so the row from its
             * first to its last such pixel, in two loops: the codes with
             * no branch (SIMD), then the colours looked up. */
            heat_codes(pa + 3 * (o + (size_t)x0), pb + 3 * (o + (size_t)x0), ia + x0, rb + x0,
                       codes, x1 - x0);
            uint8_t *px = j->heat->pixels + 3 * (o + (size_t)x0);
            for (int x = 0; x < x1 - x0; x++)
                memcpy(px + 3 * x, j->hot[codes[x]], 3);
        }
    }
    free(codes);
}

bool sl_error_pass(const sl_image *img, const uint8_t *img_cov, const sl_image *ref,
                   const uint8_t *ref_cov, bool bottom_up, sl_row_pool *pool,
                   sl_error_figures *fig, sl_image *heat, char *err, size_t errlen)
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
    /* The heat colour of every 8-bit difference, the coverage colour and
     * black, once per pass. */
    uint8_t hot[HEAT_CODES][3];
    for (int d = 0; d < 256; d++)
        sl_heat_color(d, hot[d]);
    memcpy(hot[HEAT_COVERAGE], sl_heat_coverage_rgb, 3);
    memset(hot[HEAT_NONE], 0, 3);
    pass_job j = {img, ref, img_cov, ref_cov, NULL, NULL, NULL, NULL, heat, hot, false};
    j.span = malloc(2 * (size_t)(h > 0 ? h : 1) * sizeof *j.span);
    if (fig) {
        j.row_ok = malloc(2 * (n ? n : 1));
        j.inner = j.row_ok ? j.row_ok + n : NULL;
        j.rows = malloc((size_t)(h > 0 ? h : 1) * sizeof *j.rows);
    }
    bool ok = j.span && (!fig || (j.row_ok && j.rows));
    if (!ok)
        snprintf(err, errlen, "out of memory for the error of a %dx%d image", w, h);
    ok = ok && (!heat || sl_image_alloc(heat, w, h, err, errlen));
    if (ok) {
        sl_row_pool_run(pool, h, pass_spans, &j);
        sl_row_pool_run(pool, h, pass_rows, &j);
    }
    if (ok && j.failed) {
        snprintf(err, errlen, "out of memory for the heat map of a %dx%d image", w, h);
        ok = false;
    }
    if (ok && fig) {
        sl_error_figures f = {0};
        uint64_t sum = 0, isum = 0;
        for (int y = 0; y < h; y++) {
            const row_figures *r = &j.rows[y];
            sum += (uint64_t)r->sum;
            isum += (uint64_t)r->isum;
            f.silhouette_px += (long)r->sil;
            f.covered_px += (long)r->cov;
            f.interior_px += (long)r->inn;
            f.max = r->max > f.max ? r->max : f.max;
            f.interior_max = r->imax > f.interior_max ? r->imax : f.interior_max;
        }
        double cells = 3.0 * (double)w * (double)h;
        f.rmse = cells > 0 ? sqrt((double)sum / cells) : 0.0;
        f.interior_rmse =
            f.interior_px ? sqrt((double)isum / (3.0 * (double)f.interior_px)) : 0.0;
        f.psnr = f.rmse > 0.0 ? 20.0 * log10(255.0 / f.rmse) : INFINITY;
        *fig = f;
    }
    if (ok && heat)
        heat_bar(heat, bottom_up);
    if (!ok && heat)
        sl_image_free(heat);
    free(j.span);
    free(j.row_ok);
    free(j.rows);
    return ok;
}

bool sl_error_measure(const sl_image *img, const uint8_t *img_cov, const sl_image *ref,
                      const uint8_t *ref_cov, sl_error_figures *out, char *err, size_t errlen)
{
    return sl_error_pass(img, img_cov, ref, ref_cov, false, NULL, out, NULL, err, errlen);
}

bool sl_heat_map(const sl_image *img, const uint8_t *img_cov, const sl_image *ref,
                 const uint8_t *ref_cov, sl_image *out, char *err, size_t errlen)
{
    return sl_error_pass(img, img_cov, ref, ref_cov, false, NULL, NULL, out, err, errlen);
}
