/*
 * keepout.h - what the overlays must leave alone in a picture's cell (no
 * GL): the sphere's disc and the light gizmo's markers (gizmo.c draws
 * them in eye coordinates under the contract's projection), in window
 * pixels with the origin at the bottom-left.
 */
#ifndef SHADING_KEEPOUT_H
#define SHADING_KEEPOUT_H

#include <stdbool.h>
#include <stddef.h>

#include "core/scene/camera.h"
#include "core/scene/scene.h"
#include "core/ui/textbox.h"

/* Room left around the sphere's disc for its outline. */
#define SL_HUD_DISC_MARGIN 6

/* The disc the unit sphere covers in a cell: radius 1 in a view of +-1.5
 * on the cell's smaller side, a third of that side. */
void sl_layout_disc(sl_box cell, int *cx, int *cy, int *r);
/* The disc kept free: the sphere's, times the scene's largest scale, 3%
 * wider for the perspective camera (whose silhouette of the unit sphere
 * seen from 6 units is 1/sqrt(35) / 0.25 = 0.676 of the half view, not
 * 2/3), and SL_HUD_DISC_MARGIN for the outline. */
void sl_keep_disc(sl_box cell, const sl_scene *s, int *cx, int *cy, int *r);
/* Where the gizmo marks light i of a scene whose lights are as drawn
 * (sl_light_as_drawn), under the camera's projection: false when the
 * light is off, has no marker, or is beyond the near or far plane.  The
 * box may reach outside the cell when the light is outside the view. */
bool sl_layout_marker(const sl_camera *c, const sl_scene *drawn, int i, sl_box cell, sl_box *out);

/* How a light's marker (as drawn) fits the cell: wholly inside (a line
 * ending on the edge counts as inside), cut by the edge with the light
 * itself on or inside it, or outside (the light beyond the edge, or
 * beyond the near or far plane). */
typedef enum sl_marker_fit {
    SL_MARKER_NONE, /* off, or a direction of (0,0,0): nothing drawn */
    SL_MARKER_INSIDE,
    SL_MARKER_CUT,
    SL_MARKER_OUTSIDE,
} sl_marker_fit;
sl_marker_fit sl_marker_fit_of(const sl_camera *c, const sl_light *drawn, sl_box cell);

/* The HUD's line for a positional light the gizmo cannot show whole:
 * "light 1 at (1.5, -1.0, 1.5) world: on the edge" (half its cross is cut
 * off) or "...: outside the view".  The fit is the drawn light's; the
 * numbers are the light as set, in the frame named, rounded as the
 * GL-call panel prints them (after an orbit the drawn position read
 * "(-1.36603, 1, 0.366025)" for a light set at (-1, 1, 1)).  False, buf
 * untouched, when the cross is wholly inside the cell or the light is
 * directional. */
bool sl_marker_note(const sl_camera *c, const sl_light *drawn, const sl_light *set, int i,
                    sl_box cell, char *buf, size_t len);

#endif
