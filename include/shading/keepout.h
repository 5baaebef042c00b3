/*
 * keepout.h - what the overlays must leave alone in a picture's cell (no
 * GL): the sphere's disc and the light gizmo's markers (gizmo.c draws
 * them in eye coordinates under the contract's projection), in window
 * pixels with the origin at the bottom-left.
 */
#ifndef SHADING_KEEPOUT_H
#define SHADING_KEEPOUT_H

#include <stdbool.h>

#include "shading/scene.h"
#include "shading/textbox.h"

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
/* Where the gizmo marks light i (false when the light is off or has no
 * marker); the box may reach outside the cell when the light is outside
 * the view. */
bool sl_layout_marker(const sl_scene *s, int i, sl_box cell, sl_box *out);
/* A positional light whose cross is outside the cell: the gizmo cannot
 * show it, so the HUD says where it is. */
bool sl_light_outside(const sl_light *l, sl_box cell);

#endif
