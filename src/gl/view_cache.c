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

/* Columns holding a pixel that is not black (or marked in over), in runs
 * that merge across gaps of up to GAP columns, each with the rows its
 * columns span; more runs than SL_VIEW_PARTS fold into the last part.
 * Then the parts' pixels into the RGBA copy (the rest of it is never
 * read: only the parts are drawn). */
#define GAP 16

static void find_parts(sl_view_entry *e, const uint8_t *over)
{
    const sl_image *img = &e->img;
    const int w = img->width, h = img->height;
    e->n_parts = 0;
    /* Each column's lowest and highest row, found in one pass over the
     * rows in memory order (column by column the scan strides the whole
     * image: 8% of a reference frame, measured). */
    int *lo = malloc(2 * (size_t)(w > 0 ? w : 1) * sizeof *lo);
    /* Without a mask, a row of zeros marks nothing. */
    uint8_t *none = over ? NULL : calloc((size_t)(w > 0 ? w : 1), 1);
    if (!lo || (!over && !none)) {
        free(lo);
        free(none);
        /* Without the spans, one part: the whole image, as RGB. */
        e->parts[0] = (sl_view_part){0, 0, w, h};
        e->n_parts = w > 0 && h > 0;
        return;
    }
    int *hi = lo + w;
    for (int x = 0; x < w; x++)
        lo[x] = hi[x] = -1;
    for (int y = 0; y < h; y++) {
        const size_t o = (size_t)y * (size_t)w;
        scan_row(img->pixels + 3 * o, over ? over + o : none, w, y, lo, hi);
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
    e->rgba = malloc(4 * (size_t)(w > 0 ? w : 1) * (size_t)(h > 0 ? h : 1));
    for (int i = 0; e->rgba && i < e->n_parts; i++) {
        const sl_view_part *q = &e->parts[i];
        for (int y = q->y; y < q->y + q->h; y++) {
            const size_t o = (size_t)y * (size_t)w + (size_t)q->x;
            rgb_to_rgba(img->pixels + 3 * o, e->rgba + 4 * o, q->w);
        }
    }
}

const sl_view_entry *sl_view_cache_put(sl_view_cache *c, const sl_view_key *key, sl_image *img,
                                       uint8_t *cov, const sl_error_figures *fig)
{
    sl_view_entry *e = &c->e[0];
    for (int i = 0; i < SL_VIEW_CACHE_SLOTS; i++) {
        sl_view_entry *x = &c->e[i];
        if (!x->img.pixels || memcmp(&x->key, key, sizeof *key) == 0) {
            e = x;
            break;
        }
        if (x->used < e->used)
            e = x;
    }
    drop(e);
    memcpy(&e->key, key, sizeof *key);
    e->img = *img;
    memset(img, 0, sizeof *img);
    e->cov = cov;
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
            find_parts(x, over);
            x->drawable = true;
        }
    }
    return e;
}
