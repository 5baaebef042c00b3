/*
 * text.h - a small built-in bitmap font for labels in the rendered image.
 *
 * shading-render links no GLUT, so the compare view's labels cannot use
 * GLUT's fonts; both front ends draw them with this module instead, which
 * keeps a window capture equal to the headless sheet.  The glyphs are the
 * X11 misc-fixed 8x13 font (public domain), the same pixels freeglut
 * draws for GLUT_BITMAP_8_BY_13, printable ASCII only.  The window's
 * overlays (hud.h's layout) use it too, zoomed for a projector, so one
 * font serves every label of the lab.  Drawing needs a current GL
 * context; coordinates are window pixels, origin bottom-left as in
 * glViewport.
 */
#ifndef SHADING_TEXT_H
#define SHADING_TEXT_H

#include "core/ui/textbox.h"

#define SL_TEXT_CHAR_W 8
#define SL_TEXT_LINE_H 13
/* Rows of each glyph below the baseline. */
#define SL_TEXT_DESCENT 3

/* Pixels the string spans horizontally. */
int sl_text_width(const char *s);
/* Draws s with its baseline-left corner at window pixel (x, y) in the
 * colour rgb.  Characters outside printable ASCII draw as '?'. */
void sl_text_draw(int x, int y, const char *s, const float rgb[3]);
/* Fills the window-pixel rectangle (x, y, w, h) with rgba, blended when
 * rgba[3] < 1: the backing that keeps text legible on any picture. */
void sl_text_panel(int x, int y, int w, int h, const float rgba[4]);
/* Sets the 2D state the two calls above rely on, for a drawable of
 * w x h pixels: no lighting, depth test or texture, a pixel projection,
 * filled polygons, unpack alignment 1.  sl_render sets all of it again
 * for the next frame. */
void sl_text_begin(int w, int h);

/* sl_text_draw at a text scale (hud.h): 1 draws the same pixels with
 * glBitmap; above 1 the glyphs are zoomed with glDrawPixels and
 * glPixelZoom, each font pixel a scale x scale square (quarter steps keep
 * a glyph's width whole), the unset ones left out by the alpha test. */
void sl_text_draw_scaled(int x, int y, const char *s, const float rgb[3], float scale);
/* The RGB an ink of hud.h stands for. */
const float *sl_text_ink(sl_ink ink);
/* Draws a layout's HUD and help (the code panel draws itself: glcalls.h's
 * sl_panel_draw_lab into the layout's side box): the backing boxes, then
 * the lines, for a w x h window; sets sl_text_begin's state first. */
void sl_text_draw_layout(const sl_layout *L);

#endif
