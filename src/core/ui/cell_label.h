/*
 * cell_label.h - a compare cell's label laid out (no GL): at the cell's
 * top-left, wrapped by words to the room the cell leaves it, which in an
 * error view stops short of the colour bar and its numbers
 * (heat_labels.h), so no label is cut by the bar (seen at 400x300:
 * "error of subdivi"); an error cell's label that would then reach the
 * heat map's disc is its first word, "error".  gl/compare.c draws it;
 * the layout keeps its box.
 */
#ifndef SHADING_CELL_LABEL_H
#define SHADING_CELL_LABEL_H

#include <stdbool.h>

#include "core/ui/textbox.h"

#define SL_CELL_LABEL_LINES 4
typedef struct sl_cell_label {
    int n;                                    /* lines */
    char line[SL_CELL_LABEL_LINES][SL_HUD_TEXT_MAX];
    int x, y[SL_CELL_LABEL_LINES];            /* each line's baseline-left */
    sl_box panel;                             /* the black panel behind them */
    float scale;
} sl_cell_label;

/* The label of a cell (x, y, w, h) at a text scale (at least 1); error:
 * the cell is an error view, with its bar and numbers. */
void sl_cell_label_make(int x, int y, int w, int h, const char *label, bool error, float scale,
                        sl_cell_label *out);

#endif
