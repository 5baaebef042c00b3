/*
 * gizmo.h - the light gizmo: where each enabled light of a scene is,
 * drawn in yellow lines over the picture.
 *
 * A cross at a positional light, an arrow pointing at the centre for a
 * directional one (with a ring about its far end, which shows it end
 * on), and for a spotlight its cone (eight edges and the rim, 2 units
 * long).  An overlay, not part of the scene's frame: the frame
 * draws the sphere, the caller draws this after it (lab_frame.h), and the
 * per-pixel views never measure it.
 */
#ifndef SHADING_GIZMO_H
#define SHADING_GIZMO_H

#include "core/state/frame.h"

/* Where GL has each of the frame's lights after its frame's matrix
 * (camera.h; a model-frame light turns with the sphere), as the gizmo
 * draws them: worked out before the frame is drawn, so drawing asks core
 * nothing. */
typedef struct sl_gizmo_lights {
    sl_light drawn[SL_MAX_LIGHTS];
} sl_gizmo_lights;

/* Draws the gizmo of those lights with the projection and viewport in
 * force (the frame's, just drawn), with lighting and the depth test off
 * so a light behind the sphere still shows, in lines line_px pixels wide
 * (the viewport's text scale).  Leaves filled polygons, lines 1 pixel
 * wide, lighting and the depth test off. */
void sl_gizmo_draw(const sl_gizmo_lights *g, float line_px);

#endif
