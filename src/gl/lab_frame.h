/*
 * lab_frame.h - the picture of a whole lab state, and the one function
 * that draws any view of a frame.
 *
 * sl_render_view is where a frame's view is dispatched: geometry goes to
 * the scene frame (render.h), the reference and error views to
 * pixel_views.h, and the gizmo, an overlay, is drawn over the geometry
 * afterwards.  sl_render_lab lays the lab state out, one frame or the
 * compare view's grid (compare.h), so shading-lab's window and
 * shading-render's PNG are drawn by the same code.
 */
#ifndef SHADING_LAB_FRAME_H
#define SHADING_LAB_FRAME_H

#include <stdbool.h>
#include <stddef.h>

#include "core/state/frame.h"
#include "core/lab/lab.h"
#include "gl/render.h"

/* Draws f into the viewport (x, y, w, h), whatever its view, and the
 * light gizmo over its geometry when f->gizmo is set.  False with a
 * reason when a mesh or a reference cannot be made. */
bool sl_render_view(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h, char *err,
                    size_t errlen);

/* The cells of the lab's compare set (compare_cells.h) in the rectangle
 * (x, y, w, h), which is cleared first (a grid may have an empty cell);
 * labels: each cell's label over it (the drawable must then be the whole
 * w x h window: the labels are laid out in window pixels).  False with a
 * reason as sl_render_view. */
bool sl_render_compare(sl_renderer *r, const sl_lab *lab, int x, int y, int w, int h, bool labels,
                       char *err, size_t errlen);

/* Draws the lab's picture into the whole w x h drawable: the compare view
 * when the compare overlay is on, else the one frame of the state's mode.  No HUD: what
 * this draws is the image (screenshots, captures, shading-render).  False
 * with a reason when a mesh cannot be built. */
bool sl_render_lab(sl_renderer *r, const sl_lab *lab, int w, int h, char *err, size_t errlen);

#endif
