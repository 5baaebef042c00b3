/* pixel_views.c - the reference and error views and the error figures (see
 * pixel_views.h).  A teaching view, not a hot path: the reference costs one
 * lighting evaluation per pixel on the CPU. */
#define GL_GLEXT_PROTOTYPES 1
#include "shading/pixel_views.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>

#include "shading/readback.h"

/* The geometry a per-pixel view compares, as a frame of its own.  Without
 * the gizmo: its lines would enter the measured image as error. */
static sl_frame geometry_of(const sl_frame *f)
{
    sl_frame g = *f;
    g.view = SL_VIEW_GEOMETRY;
    g.gizmo = false;
    return g;
}

static size_t pixels_of(int w, int h)
{
    return (size_t)(w > 0 ? w : 1) * (size_t)(h > 0 ? h : 1);
}

/* The geometry frame of f drawn at (x, y, w, h) and read back. */
static bool draw_and_read(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h,
                          sl_image *img, uint8_t *cov, char *err, size_t errlen)
{
    sl_frame g = geometry_of(f);
    if (!sl_render(r, &g, x, y, w, h, err, errlen) || !sl_read_rgb(x, y, w, h, img, err, errlen))
        return false;
    if (!sl_read_coverage(x, y, w, h, cov, err, errlen)) {
        sl_image_free(img);
        return false;
    }
    return true;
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
    sl_image ref = {0}, got = {0}, heat = {0};
    size_t n = pixels_of(w, h);
    uint8_t *cov = malloc(2 * n);
    bool ok = cov != NULL;
    if (!ok)
        snprintf(err, errlen, "out of memory for a %dx%d reference", w, h);
    if (ok && f->view == SL_VIEW_ERROR)
        ok = draw_and_read(r, f, x, y, w, h, &got, cov + n, err, errlen);
    ok = ok && sl_reference_image(f->scene, f->rot_x, f->rot_y, w, h, &ref, cov, err, errlen);
    if (ok && f->view == SL_VIEW_ERROR)
        ok = sl_heat_map(&got, cov + n, &ref, cov, &heat, err, errlen);
    if (ok) {
        sl_image *img = f->view == SL_VIEW_ERROR ? &heat : &ref;
        sl_image_flip_rows(img); /* GL's rows run bottom-up */
        /* The frame's own clear and state, then the pixels over its
         * viewport: no lighting, texture or depth test touches them. */
        sl_render_begin(f, x, y, w, h);
        glDisable(GL_LIGHTING);
        glDisable(GL_DEPTH_TEST);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glPixelZoom(1.0f, 1.0f);
        glWindowPos2i(x, y);
        glDrawPixels(img->width, img->height, GL_RGB, GL_UNSIGNED_BYTE, img->pixels);
        sl_render_end();
    }
    sl_image_free(&ref);
    sl_image_free(&got);
    sl_image_free(&heat);
    free(cov);
    return ok;
}

bool sl_render_error_figures(sl_renderer *r, const sl_frame *f, int w, int h,
                             sl_error_figures *out, char *err, size_t errlen)
{
    sl_image ref = {0}, got = {0};
    size_t n = pixels_of(w, h);
    uint8_t *cov = malloc(2 * n);
    if (!cov) {
        snprintf(err, errlen, "out of memory for a %dx%d reference", w, h);
        return false;
    }
    bool ok = sl_reference_image(f->scene, f->rot_x, f->rot_y, w, h, &ref, cov, err, errlen);
    if (ok && f->view == SL_VIEW_REFERENCE)
        ok = sl_error_measure(&ref, cov, &ref, cov, out, err, errlen);
    else if (ok)
        ok = draw_and_read(r, f, 0, 0, w, h, &got, cov + n, err, errlen) &&
             sl_error_measure(&got, cov + n, &ref, cov, out, err, errlen);
    sl_image_free(&ref);
    sl_image_free(&got);
    free(cov);
    return ok;
}
