/*
 * panel_draw.h - draws the live code panel (panel.h) with GL
 * (src/gl/panel_draw.c, part of the renderer: it needs a current context).
 * The window places it (hud.h's side box); this draws its content.
 */
#ifndef SHADING_PANEL_DRAW_H
#define SHADING_PANEL_DRAW_H

#include <stdbool.h>

#include "core/lab/panel.h"

/* Draws a placed live panel (panel.h's sl_panel_place) in a win_w x
 * win_h drawable: an opaque dark box, the selected number's highlight,
 * the lines in their inks (built-in font). */
void sl_panel_draw(const sl_panel_view *v, int win_w, int win_h);
/* All of it for a lab: builds the panel of its picture (viewport pic_w x
 * pic_h), places it in the box (x, y, w, h) of the drawable with the
 * built-in font's cells and draws it; *layout (may be NULL) is then what
 * sl_panel_hit needs for a click.  In an exercise (exercise.h) the
 * numbers it locks are dimmed to about a third of their ink, the ones it
 * allows drawn as ever.  False when memory runs out. */
bool sl_panel_draw_lab(const sl_lab *lab, int pic_w, int pic_h, int win_w, int win_h, int x, int y,
                       int w, int h, sl_panel_layout *layout);

#endif
