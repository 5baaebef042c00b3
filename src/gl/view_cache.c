/* view_cache.c - the per-pixel views' images by key (see view_cache.h). */
#include "gl/view_cache.h"

#include <stdlib.h>
#include <string.h>

#include "core/math/simd.h"

void sl_view_key_init(sl_view_key *k)
{
    memset(k, 0, sizeof *k);
}

void sl_view_cache_init(sl_view_cache *c)
{
    memset(c, 0, sizeof *c);
}

static void drop(sl_view_entry *e)
{
    sl_image_free(&e->img);
    free(e->rgba);
    free(e->cov);
    memset(e, 0, sizeof *e);
}

void sl_view_cache_free(sl_view_cache *c)
{
    for (int i = 0; i < SL_VIEW_CACHE_SLOTS; i++)
        drop(&c->e[i]);
    sl_row_pool_destroy(c->pool);
    c->pool = NULL;
}

sl_row_pool *sl_view_cache_pool(sl_view_cache *c)
{
    if (!c->pool)
        c->pool = sl_row_pool_create(0);
    return c->pool;
}

const sl_view_entry *sl_view_cache_find(sl_view_cache *c, const sl_view_key *key)
{
    for (int i = 0; i < SL_VIEW_CACHE_SLOTS; i++) {
        sl_view_entry *e = &c->e[i];
        if (e->img.pixels && memcmp(&e->key, key, sizeof *key) == 0) {
            e->used = ++c->clock;
            return e;
        }
    }
    return NULL;
}

/* One row y of the image: each column's lowest and highest row so far
 * holding a pixel that is not black or is marked in over, with no branch
 * (a loop the compiler makes SIMD). */
static SL_SIMD_CLONES void scan_row(const uint8_t *p, const uint8_t *over, int w, int y, int *lo,
                                    int *hi)
{
    for (int x = 0; x < w; x++) {
        int on = (p[3 * x] | p[3 * x + 1] | p[3 * x + 2] | over[x]) != 0;
        lo[x] = (on & (lo[x] < 0)) ? y : lo[x];
        hi[x] = on ? y : hi[x];
    }
}

static SL_SIMD_CLONES void rgb_to_rgba(const uint8_t *p, uint8_t *q, int n)
{
    for (int x = 0; x < n; x++) {
        q[4 * x] = p[3 * x];
        q[4 * x + 1] = p[3 * x + 1];
        q[4 * x + 2] = p[3 * x + 2];
        q[4 * x + 3] = 255;
    }
}

/* The two passes over the pixels, on the cache's row pool.  The scan
 * goes by bands of BAND rows, each with its columns' lowest and highest
 * lit rows of its own (band b's at lo + 2 b w, its hi w further), merged
 * after; then, once the parts are known, the rows' pixels inside them go
 * into the RGBA copy.  On the main thread alone, the two were 9% of a
 * 1280x960 reference frame's CPU time (perf). */
#define BAND 16

typedef struct parts_job {
    const sl_image *img;
    const uint8_t *over; /* the mask, or a row of zeros for every row */
    size_t over_stride;  /* w for the mask, 0 for the row of zeros */
    int *lo;
    const sl_view_entry *e; /* the parts, for the copy */
    uint8_t *rgba;
} parts_job;

static void band_scans(void *ctx, int b0, int b1)
{
    const parts_job *j = ctx;
    const int w = j->img->width, h = j->img->height;
    for (int b = b0; b < b1; b++) {
        int *lo = j->lo + 2 * (size_t)b * (size_t)w, *hi = lo + w;
        for (int x = 0; x < w; x++)
            lo[x] = hi[x] = -1;
        for (int y = b * BAND; y < (b + 1) * BAND && y < h; y++) {
            const size_t o = (size_t)y * (size_t)w;
            scan_row(j->img->pixels + 3 * o, j->over + (size_t)y * j->over_stride, w, y, lo, hi);
        }
    }
}

static void row_copies(void *ctx, int row0, int row1)
{
    const parts_job *j = ctx;
    const int w = j->img->width;
    for (int i = 0; i < j->e->n_parts; i++) {
        const sl_view_part *q = &j->e->parts[i];
        const int y0 = q->y > row0 ? q->y : row0;
        const int y1 = q->y + q->h < row1 ? q->y + q->h : row1;
        for (int y = y0; y < y1; y++) {
            const size_t o = (size_t)y * (size_t)w + (size_t)q->x;
            rgb_to_rgba(j->img->pixels + 3 * o, j->rgba + 4 * o, q->w);
        }
    }
}

sl_view_part sl_view_cover_box(const uint8_t *cov, int w, int h)
{
    int x0 = w, x1 = -1, y0 = -1, y1 = -1;
    for (int y = 0; y < h; y++) {
        const uint8_t *row = cov + (size_t)y * (size_t)w;
        /* The reference writes 1 where it covers. */
        const uint8_t *first = memchr(row, 1, (size_t)w);
        if (!first)
            continue;
        int a = (int)(first - row), b = w - 1;
        while (!row[b])
            b--;
        x0 = a < x0 ? a : x0;
        x1 = b > x1 ? b : x1;
        y0 = y0 < 0 ? y : y0;
        y1 = y;
    }
    if (x1 < 0)
        return (sl_view_part){0, 0, 0, 0};
    return (sl_view_part){x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

/* Columns holding a pixel that is not black (or marked in over), in runs
 * that merge across gaps of up to GAP columns, each with the rows its
 * columns span; more runs than SL_VIEW_PARTS fold into the last part.
 * False when out of memory, with one part, the whole image, to be drawn
 * as RGB. */
#define GAP 16

static bool scanned_parts(sl_view_entry *e, const uint8_t *over, sl_row_pool *pool)
{
    const sl_image *img = &e->img;
    const int w = img->width, h = img->height;
    const int bands = (h + BAND - 1) / BAND;
    /* Each band's columns' lowest and highest row, found in one pass over
     * the rows in memory order (column by column the scan strides the
     * whole image: 8% of a reference frame, measured). */
    int *lo = malloc(2 * (size_t)(w > 0 ? w : 1) * (size_t)(bands + 1) * sizeof *lo);
    /* Without a mask, a row of zeros marks nothing. */
    uint8_t *none = over ? NULL : calloc((size_t)(w > 0 ? w : 1), 1);
    if (!lo || (!over && !none)) {
        free(lo);
        free(none);
        e->parts[0] = (sl_view_part){0, 0, w, h};
        e->n_parts = w > 0 && h > 0;
        return false;
    }
    parts_job j = {img, over ? over : none, over ? (size_t)w : 0, lo + 2 * (size_t)w, e, NULL};
    sl_row_pool_run(pool, bands, band_scans, &j);
    int *hi = lo + w;
    for (int x = 0; x < w; x++)
        lo[x] = hi[x] = -1;
    /* Bands in order, so the first band to reach a column has its lowest. */
    for (int b = 0; b < bands; b++) {
        const int *blo = j.lo + 2 * (size_t)b * (size_t)w, *bhi = blo + w;
        for (int x = 0; x < w; x++) {
            lo[x] = lo[x] < 0 ? blo[x] : lo[x];
            hi[x] = bhi[x] >= 0 ? bhi[x] : hi[x];
        }
    }
    int last = -1; /* last column of the current part */
    for (int x = 0; x < w; x++) {
        if (lo[x] < 0)
            continue;
        sl_view_part *q = e->n_parts ? &e->parts[e->n_parts - 1] : NULL;
        if (!q || (x - last > GAP && e->n_parts < SL_VIEW_PARTS)) {
            q = &e->parts[e->n_parts++];
            q->x = x;
            q->y = lo[x];
            q->w = 1;
            q->h = hi[x] - lo[x] + 1;
        } else {
            int y0 = lo[x] < q->y ? lo[x] : q->y;
            int y1 = hi[x] > q->y + q->h - 1 ? hi[x] : q->y + q->h - 1;
            q->w = x - q->x + 1;
            q->y = y0;
            q->h = y1 - y0 + 1;
        }
        last = x;
    }
    free(lo);
    free(none);
    return true;
}

/* An entry with coverage, which holds every pixel of its image that is
 * not black (sl_view_cache_put), is drawn in one part, the coverage's
 * bounding rectangle: a byte per pixel read with memchr instead of the
 * scan's three and its per-column bounds (the scan and its merge were 6%
 * of a 1280x960 reference frame's CPU time, perf).  For the sphere's
 * disc the scan finds the same rectangle: a convex blob is one run of
 * columns.  Then the parts' pixels into the RGBA copy (the rest of it is
 * never read: only the parts are drawn), unless it came with the image
 * and holds that rectangle (sl_view_cache_put). */
static void find_parts(sl_view_entry *e, const uint8_t *over, sl_row_pool *pool)
{
    const int w = e->img.width, h = e->img.height;
    e->n_parts = 0;
    if (!over && e->cov) {
        e->parts[0] = sl_view_cover_box(e->cov, w, h);
        e->n_parts = e->parts[0].w > 0;
        if (e->rgba)
            return;
    } else if (!scanned_parts(e, over, pool)) {
        /* Out of memory: the whole image, drawn as RGB. */
        free(e->rgba);
        e->rgba = NULL;
        return;
    }
    /* Scanned parts may reach past the coverage's rectangle, which is all
     * a given copy holds: the copy is made again over them. */
    if (!e->rgba)
        e->rgba = malloc(4 * (size_t)(w > 0 ? w : 1) * (size_t)(h > 0 ? h : 1));
    parts_job j = {&e->img, NULL, 0, NULL, e, e->rgba};
    if (e->rgba)
        sl_row_pool_run(pool, h, row_copies, &j);
}

/* The slot a put of key fills: a free one, key's own, or the one used
 * longest ago. */
static sl_view_entry *victim(sl_view_cache *c, const sl_view_key *key)
{
    sl_view_entry *e = &c->e[0];
    for (int i = 0; i < SL_VIEW_CACHE_SLOTS; i++) {
        sl_view_entry *x = &c->e[i];
        if (!x->img.pixels || memcmp(&x->key, key, sizeof *key) == 0)
            return x;
        if (x->used < e->used)
            e = x;
    }
    return e;
}

void sl_view_cache_recycle(sl_view_cache *c, const sl_view_key *key, int w, int h, sl_image *img,
                           uint8_t **cov, uint8_t **rgba)
{
    sl_view_entry *e = victim(c, key);
    memset(img, 0, sizeof *img);
    *cov = *rgba = NULL;
    if (!e->img.pixels || e->img.width != w || e->img.height != h)
        return;
    *img = e->img;
    *cov = e->cov;
    *rgba = e->rgba;
    memset(e, 0, sizeof *e);
}

const sl_view_entry *sl_view_cache_put(sl_view_cache *c, const sl_view_key *key, sl_image *img,
                                       uint8_t *cov, uint8_t *rgba, const sl_error_figures *fig)
{
    sl_view_entry *e = victim(c, key);
    drop(e);
    memcpy(&e->key, key, sizeof *key);
    e->img = *img;
    memset(img, 0, sizeof *img);
    e->cov = cov;
    e->rgba = rgba;
    if (fig)
        e->fig = *fig;
    e->used = ++c->clock;
    if (key->view >= 0 && key->view < 3)
        c->computed[key->view]++;
    return e;
}

const sl_view_entry *sl_view_cache_drawable(sl_view_cache *c, const sl_view_entry *e,
                                            const uint8_t *over)
{
    for (int i = 0; i < SL_VIEW_CACHE_SLOTS; i++) {
        sl_view_entry *x = &c->e[i];
        if (x == e && !x->drawable) {
            find_parts(x, over, sl_view_cache_pool(c));
            x->drawable = true;
        }
    }
    return e;
}
