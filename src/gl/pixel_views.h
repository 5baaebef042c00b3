/*
 * pixel_views.h - the views computed per pixel: the reference (the exact
 * sphere lit per pixel, Phong shading, slide 48) and the error view (the
 * heat map of a geometry frame against it), and the error figures.
 *
 * They compose three things that know nothing of each other: the scene
 * frame (render.h) draws the compared geometry, read-back (readback.h)
 * takes its colour and coverage, and the reference (reference.h, no GL)
 * computes the exact image and the heat map; GL then only draws the
 * result with glDrawPixels, so the views stay in the legacy pipeline.
 * The computed images are kept in the renderer's view cache
 * (view_cache.h), keyed by everything they depend on, so an unchanged
 * frame costs a glDrawPixels instead of a lighting evaluation per pixel.
 */
#ifndef SHADING_PIXEL_VIEWS_H
#define SHADING_PIXEL_VIEWS_H

#include <stdbool.h>
#include <stddef.h>

#include "core/state/frame.h"
#include "core/light/reference.h"
#include "gl/render.h"
#include "gl/view_cache.h"

/* The cache key of what f shows in a w x h viewport at (x, y): the
 * scene, the rotation, the camera and the size for the reference; for the
 * error view also the geometry it compares (depth, faceting, polygon
 * mode, culling) and where it is read back.  What the pixels do not depend on (the draw
 * path, which draws the same image, the gizmo, which is never measured)
 * is left out, so changing it keeps the entry. */
sl_view_key sl_pixel_view_key(const sl_frame *f, int x, int y, int w, int h);

/* Where a geometry frame of the reference's scene and view can cover
 * pixels: the rectangle of the reference's coverage (w * h bytes, 1
 * where covered), 2 pixels wider on each side, clipped to the image
 * (zero size when nothing is covered).  The error view reads back only
 * this much of the geometry frame: the mesh lies inside the sphere. */
sl_view_part sl_pixel_view_coverable(const uint8_t *ref_cov, int w, int h);
/* Draws f's per-pixel view (reference or error) into the viewport (x, y,
 * w, h), from the cache when it holds the key, else computed and kept.
 * A scene with no reference (the fan, a flattened sphere) shows its
 * geometry instead, so a key in the window never stops the lab.  False
 * with a reason (no memory, a mesh that cannot be built). */
bool sl_pixel_view_draw(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h,
                        char *err, size_t errlen);

/* For an adaptive frame (frame.h), picks its view's tolerance unless one
 * is kept for it (render.h): the largest of the ladder whose filled image
 * has an interior RMSE of at most SL_AUTO_RMSE_LEVELS against the
 * reference, each candidate drawn into (x, y, w, h) of the current
 * drawable and read back, so call it before drawing there (sl_render_view
 * does).  The outline is held to half a pixel by the mesh itself.  True
 * at once for any other frame; false with a reason. */
bool sl_render_adaptive_prepare(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h,
                                char *err, size_t errlen);

/* The error figures (reference.h) of what the frame shows against the
 * reference, for a w x h image: the geometry frame is drawn at (0,0) of
 * the current drawable and read back (colour, and coverage from the
 * depth buffer); an error frame measures the geometry it compares, a
 * reference frame measures itself (all zero).  The reference comes from
 * the cache.  Leaves the geometry in the drawable.  False with a reason
 * (no memory, no sphere). */
bool sl_render_error_figures(sl_renderer *r, const sl_frame *f, int w, int h,
                             sl_error_figures *out, char *err, size_t errlen);

#endif
