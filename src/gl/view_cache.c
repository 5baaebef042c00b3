/* view_cache.c - the per-pixel views' images by key (see view_cache.h). */
#include "gl/view_cache.h"

#include <stdlib.h>
#include <string.h>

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

/* Columns holding a pixel that is not black, in runs that merge across
 * gaps of up to GAP columns, each with the rows its columns span; more
 * runs than SL_VIEW_PARTS fold into the last part. */
#define GAP 16

static void find_parts(sl_view_entry *e)
{
    const sl_image *img = &e->img;
    const int w = img->width, h = img->height;
    e->n_parts = 0;
    /* Each column's lowest and highest row that is not black, found in
     * one pass over the rows in memory order (column by column the scan
     * strides the whole image: 8% of a reference frame, measured). */
    int *lo = malloc(2 * (size_t)(w > 0 ? w : 1) * sizeof *lo);
    if (!lo) {
        /* Without the spans, one part: the whole image. */
        e->parts[0] = (sl_view_part){0, 0, w, h};
        e->n_parts = w > 0 && h > 0;
        return;
    }
    int *hi = lo + w;
    for (int x = 0; x < w; x++)
        lo[x] = hi[x] = -1;
    for (int y = 0; y < h; y++) {
        const uint8_t *p = img->pixels + 3 * (size_t)y * (size_t)w;
        for (int x = 0; x < w; x++, p += 3)
            if (p[0] | p[1] | p[2]) {
                if (lo[x] < 0)
                    lo[x] = y;
                hi[x] = y;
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
    find_parts(e);
    if (key->view >= 0 && key->view < 3)
        c->computed[key->view]++;
    return e;
}
