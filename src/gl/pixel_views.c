/* pixel_views.c - the reference and error views and the error figures (see
 * pixel_views.h).  Changed, the reference costs one lighting evaluation
 * per pixel of the disc on the CPU, over the view cache's row pool, and
 * the error view a geometry frame, a read-back and one pass for its heat
 * map and figures; unchanged, either costs one glDrawPixels.  Images stay
 * in GL's row order throughout: nothing is flipped. */
#define GL_GLEXT_PROTOTYPES 1
#include "gl/pixel_views.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/state/depth_auto.h"
#include "gl/readback.h"
#include "gl/gl_entry.h"

/* The geometry a per-pixel view compares, as a frame of its own.  Without
 * the gizmo: its lines would enter the measured image as error. */
static sl_frame geometry_of(const sl_frame *f)
{
    sl_frame g = *f;
    g.view = SL_VIEW_GEOMETRY;
    g.gizmo = false;
    return g;
}

sl_view_key sl_pixel_view_key(const sl_frame *f, int x, int y, int w, int h)
{
    sl_view_key k;
    sl_view_key_init(&k);
    k.view = (int)f->view;
    k.w = w;
    k.h = h;
    k.rot_x = f->rot_x;
    k.rot_y = f->rot_y;
    k.camera = f->camera;
    memcpy(&k.scene, f->scene, sizeof k.scene);
    if (f->view == SL_VIEW_ERROR) {
        k.x = x;
        k.y = y;
        k.depth = f->depth;
        k.faceted = f->faceted;
        k.normals = (int)f->normals;
        k.solid = (int)f->solid;
        k.subdivision = (int)f->subdivision;
        k.line = f->line;
        k.culls = sl_frame_culls(f);
    }
    return k;
}

static size_t pixels_of(int w, int h)
{
    return (size_t)(w > 0 ? w : 1) * (size_t)(h > 0 ? h : 1);
}

/* The reference of f's scene at its rotation for a w x h viewport, from
 * the cache or computed into it over the cache's row pool (rows
 * bottom-up, with its coverage). */
static const sl_view_entry *reference_entry(sl_renderer *r, const sl_frame *f, int w, int h,
                                            char *err, size_t errlen)
{
    sl_frame rf = *f;
    rf.view = SL_VIEW_REFERENCE;
    sl_view_key k = sl_pixel_view_key(&rf, 0, 0, w, h);
    sl_view_cache *c = sl_renderer_views(r);
    const sl_view_entry *e = sl_view_cache_find(c, &k);
    if (e)
        return e;
    /* Into the buffers of the entry this one replaces, when it has the
     * size: the rows rewrite every byte (sl_reference_bufs), and the frame
     * touches no fresh page.  The RGBA copy the view draws comes from the
     * rows too; without memory for it, the cache makes it. */
    sl_image ref = {0};
    uint8_t *cov = NULL, *rgba = NULL;
    /* Not for a scene the reference refuses (the fan, a flattened
     * sphere): the entry given up would not come back. */
    if (sl_reference_supports(f->scene))
        sl_view_cache_recycle(c, &k, w, h, &ref, &cov, &rgba);
    if ((!ref.pixels && !sl_image_alloc(&ref, w, h, err, errlen)) ||
        (!cov && !(cov = malloc(pixels_of(w, h))))) {
        if (ref.pixels)
            snprintf(err, errlen, "out of memory for a %dx%d reference", w, h);
        sl_image_free(&ref);
        free(cov);
        free(rgba);
        return NULL;
    }
    if (!rgba)
        rgba = malloc(4 * pixels_of(w, h));
    const sl_reference_bufs b = {ref.pixels, cov, rgba};
    if (!sl_reference_image_into(f->scene, &f->camera, f->rot_x, f->rot_y, w, h,
                                 sl_view_cache_pool(c), true, &b, err, errlen)) {
        sl_image_free(&ref);
        free(cov);
        free(rgba);
        return NULL;
    }
    return sl_view_cache_put(c, &k, &ref, cov, rgba, NULL);
}

/* Where the frame's coverage comes from.  GL reads the depth buffer
 * back; WebGL cannot (glReadPixels takes no GL_DEPTH_COMPONENT there), so
 * the browser build (web/CMakeLists.txt defines SL_COVERAGE_FROM_MASK)
 * draws the frame once more as a white-on-black mask and reads colour. */
#ifdef SL_COVERAGE_FROM_MASK
static const bool coverage_from_mask = true;
#else
static const bool coverage_from_mask = false;
#endif

/* The geometry frame of f drawn at (x, y, w, h), handed to GL to
 * rasterize (glFlush); with coverage_from_mask, its mask is drawn and
 * read into cov first. */
static bool draw_geometry(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h,
                          uint8_t *cov, char *err, size_t errlen)
{
    sl_frame g = geometry_of(f);
    /* The mask first: the picture's own frame then clears it away. */
    if (coverage_from_mask && !(sl_render_mask(r, &g, x, y, w, h, err, errlen) &&
                                sl_read_mask_gl_rows(x, y, w, h, cov, err, errlen)))
        return false;
    if (!sl_render(r, &g, x, y, w, h, err, errlen))
        return false;
    glFlush();
    return true;
}

/* pixel_views.h.  The mesh's vertices lie on the sphere or inside it, so each
 * facet is inside the sphere (a convex body holds the hull of its
 * points), and what the clip plane leaves of it inside the half ball it
 * leaves of the sphere; a pixel whose centre a projected facet covers has
 * a ray that passes through the half ball and so meets the sphere where
 * the reference keeps it.  A line lights pixels whose centres are up to
 * one pixel from it: the margin. */
sl_view_part sl_pixel_view_coverable(const uint8_t *ref_cov, int w, int h)
{
    const int margin = 2;
    const sl_view_part b = sl_view_cover_box(ref_cov, w, h);
    if (b.w < 1)
        return b;
    const int x0 = b.x - margin < 0 ? 0 : b.x - margin;
    const int y0 = b.y - margin < 0 ? 0 : b.y - margin;
    const int x1 = b.x + b.w - 1 + margin >= w ? w - 1 : b.x + b.w - 1 + margin;
    const int y1 = b.y + b.h - 1 + margin >= h ? h - 1 : b.y + b.h - 1 + margin;
    return (sl_view_part){x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

/* The geometry frame just drawn, read back in GL's row order (as the
 * cached reference re keeps its rows), with its coverage unless the mask
 * gave it: only the rectangle the geometry can cover
 * (sl_pixel_view_coverable), straight into its place in the w x h
 * image; the rest black and uncovered, as the frame left it. */
static bool read_geometry(int x, int y, int w, int h, const sl_view_entry *re, sl_image *img,
                          uint8_t *cov, char *err, size_t errlen)
{
    if (!sl_image_alloc(img, w, h, err, errlen))
        return false;
    if (!coverage_from_mask)
        memset(cov, 0, pixels_of(w, h));
    const sl_view_part q = sl_pixel_view_coverable(re->cov, w, h);
    const size_t at = (size_t)q.y * (size_t)w + (size_t)q.x;
    bool ok = q.w < 1 || q.h < 1 ||
              (sl_read_rgb_gl_rows(x + q.x, y + q.y, q.w, q.h, img->pixels + 3 * at, (size_t)w,
                                   err, errlen) &&
               (coverage_from_mask || sl_read_coverage_gl_rows(x + q.x, y + q.y, q.w, q.h,
                                                               cov + at, (size_t)w, err, errlen)));
    if (!ok)
        sl_image_free(img);
    return ok;
}

/* The heat map of f's geometry against the reference and its figures,
 * from one pass, computed into the cache under k. */
static const sl_view_entry *error_entry(sl_renderer *r, const sl_frame *f, int x, int y, int w,
                                        int h, const sl_view_key *k, char *err, size_t errlen)
{
    uint8_t *cov = malloc(pixels_of(w, h));
    if (!cov) {
        snprintf(err, errlen, "out of memory for a %dx%d reference", w, h);
        return NULL;
    }
    sl_image got = {0}, heat = {0};
    sl_error_figures fig;
    const sl_view_entry *e = NULL;
    /* The reference is computed while GL rasterizes the geometry, then
     * the geometry is read back. */
    bool ok = draw_geometry(r, f, x, y, w, h, cov, err, errlen);
    const sl_view_entry *re = ok ? reference_entry(r, f, w, h, err, errlen) : NULL;
    ok = re && read_geometry(x, y, w, h, re, &got, cov, err, errlen);
    ok = ok && sl_error_pass(&got, cov, &re->img, re->cov, true,
                             sl_view_cache_pool(sl_renderer_views(r)), &fig, &heat, err, errlen);
    /* The parts hold the geometry's pixels too, so the heat map can be
     * drawn over the geometry frame still in the viewport. */
    if (ok)
        e = sl_view_cache_drawable(
            sl_renderer_views(r),
            sl_view_cache_put(sl_renderer_views(r), k, &heat, NULL, NULL, &fig), cov);
    sl_image_free(&got);
    sl_image_free(&heat);
    free(cov);
    return e;
}

bool sl_pixel_view_draw(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h,
                        char *err, size_t errlen)
{
    if (!sl_reference_supports(f->scene)) {
        /* No reference for the fan (or a flattened sphere): show the scene
         * as it is rather than stop the lab. */
        sl_frame g = geometry_of(f);
        return sl_render(r, &g, x, y, w, h, err, errlen);
    }
    sl_view_key k = sl_pixel_view_key(f, x, y, w, h);
    const sl_view_entry *e = sl_view_cache_find(sl_renderer_views(r), &k);
    /* An error entry made here has just drawn its geometry frame into
     * this viewport, black outside the entry's parts: the heat map goes
     * over it with no clear (a clear is a quarter of the frame at
     * 1280x960 on llvmpipe, measured). */
    bool over_geometry = !e && f->view == SL_VIEW_ERROR;
    if (!e)
        e = f->view == SL_VIEW_ERROR ? error_entry(r, f, x, y, w, h, &k, err, errlen)
                                     : reference_entry(r, f, w, h, err, errlen);
    if (!e)
        return false;
    e = sl_view_cache_drawable(sl_renderer_views(r), e, NULL);
    /* The frame's own clear and state, then the pixels over its viewport:
     * no lighting, texture or depth test touches them.  Only the parts
     * that are not black: the clear has drawn the rest. */
    if (over_geometry)
        sl_render_begin_over(f, x, y, w, h);
    else
        sl_render_begin(f, x, y, w, h);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, e->img.width);
    glPixelZoom(1.0f, 1.0f);
    for (int i = 0; i < e->n_parts; i++) {
        const sl_view_part *p = &e->parts[i];
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, p->x);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, p->y);
        sl_gl_window_pos(x + p->x, y + p->y);
        if (e->rgba)
            glDrawPixels(p->w, p->h, GL_RGBA, GL_UNSIGNED_BYTE, e->rgba);
        else
            glDrawPixels(p->w, p->h, GL_RGB, GL_UNSIGNED_BYTE, e->img.pixels);
    }
    /* Unpack state is shared with glBitmap and glTexImage: as GL starts. */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    sl_render_end();
    return true;
}

/* The figures of f's geometry drawn at (x, y, w, h) against its reference. */
static bool figures_at(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h,
                       sl_error_figures *out, char *err, size_t errlen);

bool sl_render_adaptive_prepare(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h,
                                char *err, size_t errlen)
{
    if (!f->adaptive || w < 1 || h < 1 || sl_render_adaptive_picked(r, f, w, h, NULL, NULL))
        return true;
    sl_frame g = geometry_of(f);
    g.line = false; /* the bound is the filled picture's */
    /* The interior RMSE falls as the tolerance does (shading-bench's
     * adaptive curve, both scenes), so the largest tolerance that meets
     * the bound is found by bisection over the ladder, largest first: 3-4
     * images instead of 11. */
    int lo = 0, hi = SL_RENDER_ADAPTIVE_N_TOLS - 1, found = -1;
    double found_rmse = -1.0, last_rmse = -1.0;
    bool ok = true;
    while (ok && lo <= hi) {
        int mid = (lo + hi) / 2;
        sl_error_figures e;
        sl_render_adaptive_force(r, sl_render_adaptive_tols[mid]);
        ok = figures_at(r, &g, x, y, w, h, &e, err, errlen);
        if (!ok)
            break;
        last_rmse = e.interior_rmse;
        if (e.interior_rmse <= SL_AUTO_RMSE_LEVELS) {
            found = mid;
            found_rmse = e.interior_rmse;
            hi = mid - 1;
        } else {
            lo = mid + 1;
        }
    }
    sl_render_adaptive_force(r, 0.0);
    if (!ok)
        return false;
    /* None meets it (a huge viewport, a scene the generator's model of
     * directional lights misses): the finest tolerance, as measured. */
    if (found < 0) {
        found = SL_RENDER_ADAPTIVE_N_TOLS - 1;
        found_rmse = last_rmse;
    }
    sl_render_adaptive_keep(r, f, w, h, sl_render_adaptive_tols[found], found_rmse);
    return true;
}

bool sl_render_error_figures(sl_renderer *r, const sl_frame *f, int w, int h,
                             sl_error_figures *out, char *err, size_t errlen)
{
    /* An adaptive frame is measured with the tolerance its view picks, as
     * it is drawn. */
    if (!sl_render_adaptive_prepare(r, f, 0, 0, w, h, err, errlen))
        return false;
    return figures_at(r, f, 0, 0, w, h, out, err, errlen);
}

static bool figures_at(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h,
                       sl_error_figures *out, char *err, size_t errlen)
{
    if (f->view == SL_VIEW_ERROR && sl_reference_supports(f->scene)) {
        /* The error view's own pass: its figures come with its heat map,
         * which the picture then draws from the cache. */
        sl_view_key k = sl_pixel_view_key(f, x, y, w, h);
        const sl_view_entry *e = sl_view_cache_find(sl_renderer_views(r), &k);
        if (!e)
            e = error_entry(r, f, x, y, w, h, &k, err, errlen);
        if (!e)
            return false;
        *out = e->fig;
        return true;
    }
    const sl_view_entry *re = reference_entry(r, f, w, h, err, errlen);
    if (!re)
        return false;
    if (f->view == SL_VIEW_REFERENCE)
        return sl_error_pass(&re->img, re->cov, &re->img, re->cov, true,
                             sl_view_cache_pool(sl_renderer_views(r)), out, NULL, err, errlen);
    uint8_t *cov = malloc(pixels_of(w, h));
    if (!cov) {
        snprintf(err, errlen, "out of memory for a %dx%d reference", w, h);
        return false;
    }
    sl_image got = {0};
    bool ok = draw_geometry(r, f, x, y, w, h, cov, err, errlen) &&
              read_geometry(x, y, w, h, re, &got, cov, err, errlen) &&
              sl_error_pass(&got, cov, &re->img, re->cov, true,
                            sl_view_cache_pool(sl_renderer_views(r)), out, NULL, err, errlen);
    sl_image_free(&got);
    free(cov);
    return ok;
}
