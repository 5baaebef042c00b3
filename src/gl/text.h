/*
 * text.h - the lab's type on screen: DejaVu Sans for prose and DejaVu
 * Sans Mono for the code panel (core/ui/font.h measures and bakes them),
 * drawn as alpha-blended textured quads in a pixel projection.
 *
 * shading-render links no GLUT, so the headless pictures' labels (the
 * compare view's, the plate's names, the error bar's numbers) are drawn
 * by this module too, and a window capture equals the headless sheet.
 * Every call leaves the GL state it found (its own attributes pushed and
 * popped), so a frame drawn after text is the frame drawn without it.
 * Drawing needs a current GL context; coordinates are window pixels,
 * origin bottom-left as in glViewport; (x, y) is a line's baseline-left.
 */
#ifndef SHADING_TEXT_H
#define SHADING_TEXT_H

#include "core/ui/font.h"
#include "core/ui/textbox.h"

/* The line a label takes at text scale 1 and the rows of it below the
 * baseline: the layout's (textbox.h), for the few fixed labels placed
 * without it (the GL-call strip, --stats' figures). */
#define SL_TEXT_LINE_H SL_HUD_GLYPH_H
#define SL_TEXT_DESCENT SL_HUD_DESCENT

/* Pixels s spans in the prose face at text scale 1 (font.h's measure). */
int sl_text_width(const char *s);
/* Draws s at text scale 1 in the prose face, in the colour rgb. */
void sl_text_draw(int x, int y, const char *s, const float rgb[3]);
/* Draws s in the prose face at a text scale: any real scale, the em
 * SL_FONT_EM_PX times it (textbox.h's sl_text_metrics_for says the same). */
void sl_text_draw_scaled(int x, int y, const char *s, const float rgb[3], float scale);
/* Draws s in a face at em pixels per em. */
void sl_text_draw_face(sl_face face, float em, int x, int y, const char *s, const float rgb[3]);
/* Draws s in the mono face at em, each character in a cell of cell_w
 * whole pixels from x, so that a column a click finds is the column the
 * glyph is drawn in (the code panel, panel.h). */
void sl_text_draw_cells(float em, int cell_w, int x, int y, const char *s, const float rgb[3]);

/* Many strings in one face and size with one upload of its atlas: s's
 * first n bytes (n < 0: all of it) with the pen at (x, y), each glyph
 * advancing by its own width (cell_w 0) or by cell_w pixels. */
typedef struct sl_text_run {
    int x, y;
    const char *s;
    int n;
    const float *rgb;
} sl_text_run;
void sl_text_draw_runs(sl_face face, float em, int cell_w, const sl_text_run *runs, int n);

/* Fills the window-pixel rectangle (x, y, w, h) with rgba, blended when
 * rgba[3] < 1: the backing that keeps text legible on any picture. */
void sl_text_panel(int x, int y, int w, int h, const float rgba[4]);
/* Sets the 2D state the calls above draw in, for a drawable of w x h
 * pixels: no lighting, depth test or texture, a pixel projection, filled
 * polygons.  sl_render sets all of it again for the next frame. */
void sl_text_begin(int w, int h);
/* The same for the viewport (x, y, w, h) of a larger drawable: window
 * pixels within it, the rest of the drawable left alone. */
void sl_text_begin_in(int x, int y, int w, int h);

/* The RGB an ink of textbox.h stands for. */
const float *sl_text_ink(sl_ink ink);
/* Draws a layout's HUD and help (the code panel draws itself: panel_draw.h's
 * sl_panel_draw_lab into the layout's side box): the backing boxes, then
 * the lines, for a w x h window; sets sl_text_begin's state first. */
void sl_text_draw_layout(const sl_layout *L);

#endif
