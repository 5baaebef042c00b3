/*
 * plate_draw.h - draws the material plate (plate.h's layout) with GL
 * (src/gl/plate_draw.c, part of the renderer: it needs a current context).
 */
#ifndef SHADING_PLATE_DRAW_H
#define SHADING_PLATE_DRAW_H

#include <stdbool.h>
#include <stddef.h>

#include "core/lab/plate.h"
#include "gl/render.h"

/* Draws page `page` (from 0) of the material presets, each a labelled
 * sphere, into the w x h drawable above its bottom `bottom` rows (kept
 * for the window's HUD, plate.h), the names at text scale `scale` (1 in
 * the headless pictures), lit by the lab's lights, in its
 * mode (the compared mode's geometry for the per-pixel views), depth,
 * rotation and polygon mode; the cell of the material the lab shows has a
 * frame.  *layout (may be NULL) is the grid drawn, for sl_plate_pick and
 * its page count.  False with a reason when a mesh cannot be built. */
bool sl_plate_draw(sl_renderer *r, const sl_lab *lab, int w, int h, int bottom, float scale,
                   int page, sl_plate_layout *layout, char *err, size_t errlen);

#endif
