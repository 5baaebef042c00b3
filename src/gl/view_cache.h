/*
 * view_cache.h - the per-pixel views' images, kept while nothing they
 * depend on changes (no GL: pixel_views.c computes and draws them).
 *
 * The reference costs one double-precision lighting evaluation per pixel
 * of the disc, a few ms a frame at 600x600 over the cache's row pool, and
 * the error view that plus a geometry frame and a read-back; a window redrawn with nothing changed (a HUD
 * toggle, an expose) should only draw the pixels again.  Each entry is
 * keyed by an sl_view_key that the caller fills with everything its
 * pixels depend on and that is compared byte for byte, so a new
 * dependency is one more field and cannot be forgotten by a hand-written
 * comparison.  The renderer owns one cache, as it owns its
 * mesh cache (render.h: sl_renderer_views).
 */
#ifndef SHADING_VIEW_CACHE_H
#define SHADING_VIEW_CACHE_H

#include <stdbool.h>
#include <stdint.h>

#include "core/light/error_map.h"
#include "core/light/row_pool.h"
#include "core/scene/camera.h"
#include "core/image/image.h"
#include "core/scene/scene.h"

/* Everything a per-pixel view's pixels depend on.  Fill it only after
 * sl_view_key_init: padding bytes take part in the comparison. */
typedef struct sl_view_key {
    int view;             /* sl_frame_view: reference or error */
    int w, h;             /* the viewport's size */
    float rot_x, rot_y;
    sl_camera camera;     /* the projection and the orbit */
    sl_scene scene;       /* by value: every byte of it */
    /* The geometry the error view compares and where it was read back
     * (zero for the reference, which does not depend on them). */
    int x, y;
    int depth;
    bool faceted, line, culls;
    int normals, solid, subdivision; /* the mesh (frame.h) */
} sl_view_key;

/* Zeroes every byte of k, padding included. */
void sl_view_key_init(sl_view_key *k);

/* A rectangle of an entry's image, in its own rows. */
typedef struct sl_view_part {
    int x, y, w, h;
} sl_view_part;
#define SL_VIEW_PARTS 4

typedef struct sl_view_entry {
    sl_view_key key;
    sl_image img;   /* rows bottom-up, as glDrawPixels takes them */
    /* img as RGBA (alpha 255) across the parts (only they are drawn),
     * what glDrawPixels is handed: llvmpipe draws RGBA in some 25% less
     * time than RGB (600x600 and 1280x960, measured); NULL when out of
     * memory, and img is drawn. */
    uint8_t *rgba;
    uint8_t *cov;   /* NULL, or w * h coverage bytes in the same row order */
    /* An error entry: the figures of the same pass that made its heat
     * map, so the HUD's e numbers cost no second frame (zero elsewhere). */
    sl_error_figures fig;
    uint64_t used;  /* the cache's clock at the last find or put */
    /* Made by sl_view_cache_drawable, for drawing only (an entry the
     * error view compares against is never drawn): rectangles holding
     * every pixel of img that is not black (0,0,0), and every pixel its
     * mask marks; over a viewport cleared to black, or holding a picture
     * black outside that mask, drawing only these draws the same image.  The sphere's bounding square (and the heat map's
     * colour bar) is under half of a square viewport, and on llvmpipe
     * glDrawPixels costs by the pixel. */
    sl_view_part parts[SL_VIEW_PARTS];
    int n_parts;
    bool drawable; /* parts and rgba made */
} sl_view_entry;

/* Four entries: the compare view shows a reference and an error cell,
 * and the window's error figures need the full-size reference. */
#define SL_VIEW_CACHE_SLOTS 4

typedef struct sl_view_cache {
    sl_view_entry e[SL_VIEW_CACHE_SLOTS];
    uint64_t clock;
    long computed[3]; /* entries put, by sl_frame_view: the recomputations
                         the tests count */
    sl_row_pool *pool; /* the reference's threads, started at its first use */
} sl_view_cache;

void sl_view_cache_init(sl_view_cache *c);
/* Frees the entries and stops the pool's threads. */
void sl_view_cache_free(sl_view_cache *c);
/* The row pool the reference is computed on, started here at the first
 * call (sl_row_pool_create(0): the machine's cores, or SL_THREADS); NULL
 * when it could not be, and the caller's thread does the work. */
sl_row_pool *sl_view_cache_pool(sl_view_cache *c);
/* The entry stored under key, or NULL. */
const sl_view_entry *sl_view_cache_find(sl_view_cache *c, const sl_view_key *key);
/* Stores img (and cov and rgba, each may be NULL) under key, taking
 * them over (img is zeroed, cov and rgba belong to the cache), with the
 * figures fig (NULL: none), in place of the entry used longest ago;
 * returns the new entry.  cov marks (with 1) every pixel of img that is
 * not black, as the reference leaves every pixel it does not cover
 * black: the entry's part is then its bounding rectangle.  rgba, when
 * given with cov, is img as RGBA (alpha 255) across that rectangle at
 * least (sl_reference_bufs); otherwise sl_view_cache_drawable makes it
 * over the parts. */
const sl_view_entry *sl_view_cache_put(sl_view_cache *c, const sl_view_key *key, sl_image *img,
                                       uint8_t *cov, uint8_t *rgba, const sl_error_figures *fig);
/* The buffers of the entry that putting key would replace, when its
 * image is w x h: that entry is dropped and its image, coverage and RGBA
 * copy handed to the caller (any of them NULL when it had none), for a
 * picture that writes every byte of them (sl_reference_bufs).  The entry
 * is gone whether or not the caller then puts: take them only for a
 * picture that can be made (pixel_views.c checks the scene first).
 * Otherwise nothing changes and all three come back NULL. */
void sl_view_cache_recycle(sl_view_cache *c, const sl_view_key *key, int w, int h, sl_image *img,
                           uint8_t **cov, uint8_t **rgba);
/* The smallest rectangle holding every pixel that cov (w * h bytes, 1
 * where covered) marks; {0, 0, 0, 0} when it marks none. */
sl_view_part sl_view_cover_box(const uint8_t *cov, int w, int h);
/* e (an entry of c) with its parts and RGBA copy, made at the first call:
 * the parts also hold every pixel that over (NULL: none; w * h bytes in
 * img's row order) marks.  Later calls return e as it is. */
const sl_view_entry *sl_view_cache_drawable(sl_view_cache *c, const sl_view_entry *e,
                                            const uint8_t *over);

#endif
