/*
 * compare.h - the compare view's layout and labels (slide 49 as a live
 * demo), shared by both front ends.
 *
 * The compare view tiles the drawable with one viewport per cell of the
 * lab's compare set (compare_cells.h: every mode, the local viewer off
 * and on, the normalization cases), all at the lab's rotation, depth and
 * polygon mode, each labelled.  The modes set walks the sl_mode enum, so
 * a mode added to mode.c appears here without more work.  shading-lab draws it
 * in the window and shading-render --compare into a PNG through the same
 * sl_render_lab (lab_frame.h), so a capture of the window equals the
 * headless sheet.
 */
#ifndef SHADING_COMPARE_H
#define SHADING_COMPARE_H

#include <stdbool.h>
#include <stddef.h>

#include "core/state/compare_cells.h"
#include "core/lab/lab.h"

/* A rectangle in window pixels, origin bottom-left as glViewport's. */
typedef struct sl_rect {
    int x, y, w, h;
} sl_rect;

/* The grid for n cells in a w x h drawable: the column count that makes
 * the smaller side of a cell largest (ties: fewer rows), rows to fit. */
void sl_compare_grid(int w, int h, int n, int *cols, int *rows);
/* Cell i (0-based, left to right, top row first) of n.  The cells tile
 * the drawable exactly (no gaps, no overlap); a cell may be 0 pixels wide
 * or high when the drawable is smaller than the grid. */
sl_rect sl_compare_cell(int w, int h, int n, int i);

/* Draws every cell's label and the one-pixel lines between cells over a
 * w x h drawable whose cells (cells[0..n-1]) are drawn already, the
 * labels at the text scale (hud.h's sl_text_scale: a projector's window
 * reads them as it reads the HUD). */
void sl_compare_draw_labels(const sl_compare_item *cells, int n, int w, int h, float scale);

#endif
