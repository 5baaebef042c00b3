/* compare.c - the compare view's grid and labels (see compare.h). */
#include "gl/compare.h"

#include <GL/gl.h>
#include <stdio.h>

#include "core/state/mode.h"
#include "core/ui/cell_label.h"
#include "gl/text.h"

void sl_compare_grid(int w, int h, int n, int *cols, int *rows)
{
    if (n < 1)
        n = 1;
    if (w < 1)
        w = 1;
    if (h < 1)
        h = 1;
    int best_c = 1;
    long best_side = -1;
    for (int c = 1; c <= n; c++) {
        int r = (n + c - 1) / c;
        /* A grid with an empty row is never better than a narrower one. */
        if ((long)(c * (r - 1)) >= n)
            continue;
        long cw = w / c, ch = h / r;
        long side = cw < ch ? cw : ch;
        if (side > best_side) {
            best_side = side;
            best_c = c;
        }
    }
    *cols = best_c;
    *rows = (n + best_c - 1) / best_c;
}

sl_rect sl_compare_cell(int w, int h, int n, int i)
{
    int cols, rows;
    if (w < 0)
        w = 0;
    if (h < 0)
        h = 0;
    sl_compare_grid(w, h, n, &cols, &rows);
    int col = i % cols, row = i / cols;
    /* Edges at i*w/cols so the cells tile w exactly whatever the rounding;
     * rows count from the top, GL's y from the bottom. */
    int x0 = (int)((long)col * w / cols), x1 = (int)((long)(col + 1) * w / cols);
    int top0 = (int)((long)row * h / rows), top1 = (int)((long)(row + 1) * h / rows);
    sl_rect r = {x0, h - top1, x1 - x0, top1 - top0};
    return r;
}

void sl_compare_draw_labels(const sl_compare_item *cells, int n, int w, int h, float scale)
{
    static const float panel[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    static const float white[3] = {1.0f, 1.0f, 1.0f};
    static const float line[4] = {0.35f, 0.35f, 0.35f, 1.0f};
    sl_text_begin(w, h);
    glEnable(GL_SCISSOR_TEST);
    for (int i = 0; i < n; i++) {
        sl_rect c = sl_compare_cell(w, h, n, i);
        if (c.w < 1 || c.h < 1)
            continue;
        /* The scissor keeps a label inside its own cell when the cell is
         * narrower than the text. */
        glScissor(c.x, c.y, c.w, c.h);
        const sl_mode_info *mi = sl_mode_at(cells[i].mode);
        sl_cell_label cl;
        sl_cell_label_make(c.x, c.y, c.w, c.h, cells[i].label, mi && mi->view == SL_VIEW_ERROR,
                           scale, &cl);
        sl_text_panel(cl.panel.x, cl.panel.y, cl.panel.w, cl.panel.h, panel);
        for (int k = 0; k < cl.n; k++)
            sl_text_draw_scaled(cl.x, cl.y[k], cl.line[k], white, cl.scale);
        /* A one-pixel frame on the cell's left and top edges separates it
         * from its neighbours; the sphere never reaches the edges. */
        if (c.x > 0)
            sl_text_panel(c.x, c.y, 1, c.h, line);
        if (c.y + c.h < h)
            sl_text_panel(c.x, c.y + c.h - 1, c.w, 1, line);
    }
    glDisable(GL_SCISSOR_TEST);
}
