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
    int last = -1; /* last column of the current part */
    for (int x = 0; x < w; x++) {
        int lo = -1, hi = -1;
        for (int y = 0; y < h; y++) {
            const uint8_t *p = img->pixels + 3 * ((size_t)y * w + x);
            if (p[0] | p[1] | p[2]) {
                if (lo < 0)
                    lo = y;
                hi = y;
            }
        }
        if (lo < 0)
            continue;
        sl_view_part *q = e->n_parts ? &e->parts[e->n_parts - 1] : NULL;
        if (!q || (x - last > GAP && e->n_parts < SL_VIEW_PARTS)) {
            q = &e->parts[e->n_parts++];
            q->x = x;
            q->y = lo;
            q->w = 1;
            q->h = hi - lo + 1;
        } else {
            int y0 = lo < q->y ? lo : q->y, y1 = hi > q->y + q->h - 1 ? hi : q->y + q->h - 1;
            q->w = x - q->x + 1;
            q->y = y0;
            q->h = y1 - y0 + 1;
        }
        last = x;
    }
}

const sl_view_entry *sl_view_cache_put(sl_view_cache *c, const sl_view_key *key, sl_image *img,
                                       uint8_t *cov)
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
    e->used = ++c->clock;
    find_parts(e);
    if (key->view >= 0 && key->view < 3)
        c->computed[key->view]++;
    return e;
}
