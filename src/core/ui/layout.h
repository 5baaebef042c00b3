/*
 * layout.h - the window's overlays laid out: where the HUD, the help and
 * the GL-call panel go, and the cell the picture keeps.  No GL: the window
 * only draws the result (text.h's sl_text_draw_layout), and the tests
 * check it headless (tests/test_hud.c).  What the HUD says is hud.h's,
 * the help's columns help_layout.h's.
 *
 * The rules the layout keeps, at every window size:
 *   - nothing covers the sphere: its disc (radius 1 in a view of +-1.5 on
 *     the cell's smaller side, so a third of that side, plus a margin for
 *     the perspective camera's slightly larger silhouette and the outline)
 *     is kept out of every box, and so are the light gizmo's markers, the
 *     error view's colour bar and, in the compare view, every cell's disc
 *     and label;
 *   - no two overlays overlap: the help and the code panel take a side of
 *     the window of their own (the picture keeps the rest as its cell, the
 *     viewport docs/design.md names), the HUD goes into the largest rectangles
 *     of the picture's cell that nothing else covers;
 *   - text is wrapped at spaces to the room it has, never inside a word;
 *     the help reflows into columns; a key's message too long for one box
 *     goes on, indented, in a box below its first part, and in a window
 *     too small for it and the mode line it takes the mode line's place;
 *     what does not fit is left out whole and a last line says how to see
 *     it ("more: resize, or --text-scale 1").
 * Coordinates are window pixels with the origin at the bottom-left, as
 * glViewport's; a text line's (x, y) is its baseline's left end.
 */
#ifndef SHADING_LAYOUT_H
#define SHADING_LAYOUT_H

#include <stdbool.h>
#include <stddef.h>

#include "core/ui/hud.h"
#include "core/ui/keepout.h"
#include "core/ui/textbox.h"

/* The compare view's cell i of n in a w x h drawable (compare.h's
 * sl_compare_cell: the grid is the renderer's, the layout only avoids it). */
typedef sl_box (*sl_cell_fn)(int w, int h, int n, int i);

typedef struct sl_layout_in {
    const sl_lab *lab;
    int w, h;            /* the window */
    sl_hud_figures fig;
    const char *code;    /* the code panel's text (panel.h) when lab->ov.glcalls, else
                            NULL: the layout sizes the panel's box by it */
    int ncells;          /* the compare view's cells (lab->ov.compare) */
    sl_cell_fn cell;
    /* The label of cell i (compare_cells.h's sl_compare_cell_label),
     * drawn at the cell's top-left. */
    void (*label)(const sl_lab *lab, int cell, char *buf, size_t len);
    /* More of the picture the HUD must leave alone, in window pixels: the
     * material plate's spheres and labels (ov.plate, which draws instead
     * of the sphere, so no disc is kept then). */
    const sl_box *keep;
    int nkeep;
    /* The picture's cell holds no frame of the lab (the exercise view's
     * two pictures, exercise_layout.h): only `keep` is kept clear, not
     * the sphere's disc, the compare cells, the error bar or the gizmo's
     * markers, and no light is named as outside the view. */
    bool keep_only;
    /* The help's page shown (from 0; the window's, help_layout.h). */
    int help_page;
} sl_layout_in;

/* Lays everything out (see the opening comment). */
void sl_layout_make(const sl_layout_in *in, sl_layout *out);

#endif
