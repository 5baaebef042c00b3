/*
 * glcalls_draw.h - the GL-call text (codegen/glcalls.h) drawn over a frame.
 */
#ifndef SHADING_GLCALLS_DRAW_H
#define SHADING_GLCALLS_DRAW_H

#include "core/state/frame.h"

/* Draws the panel for a frame drawn at w x h over the top-right of that
 * drawable, starting top_margin pixels below its top edge (room for a
 * HUD), in text.h's font (glcalls_draw.c, part of the renderer: it needs
 * a GL context).  Lines that do not fit end in a note saying so. */
void sl_glcalls_draw(const sl_frame *f, int w, int h, int top_margin);

#endif
