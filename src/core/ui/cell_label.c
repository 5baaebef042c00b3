/* cell_label.c - a compare cell's label laid out (see cell_label.h). */
#include "core/ui/cell_label.h"

#include <string.h>

#include "core/light/reference.h"
#include "core/ui/heat_labels.h"
#include "core/ui/hud.h"
#include "core/ui/keepout.h"

/* The black panel behind n lines of a label in a cell at (x, y) h tall:
 * the text 6 pixels in and down at scale 1, the panel 3 pixels wider each
 * way, every length growing with the scale s. */
static sl_box panel_of(const sl_text_metrics *m, int x, int y, int h, float s,
                       char (*lines)[SL_HUD_TEXT_MAX], int n)
{
    const int in = (int)(6 * s), edge = (int)(3 * s), lh = (int)((SL_HUD_GLYPH_H + 2) * s);
    int widest = 0;
    for (int i = 0; i < n; i++) {
        int tw = sl_text_px(m, lines[i]);
        widest = tw > widest ? tw : widest;
    }
    int last = y + h - (int)((6 + SL_HUD_GLYPH_H - SL_HUD_DESCENT) * s) - (n - 1) * lh;
    int bottom = last - (int)((SL_HUD_DESCENT + 2) * s);
    return sl_box_make(x + in - edge, bottom, widest + 2 * edge, y + h - (int)(3 * s) - bottom);
}

void sl_cell_label_make(int x, int y, int w, int h, const char *label, bool error, float scale,
                        sl_cell_label *out)
{
    memset(out, 0, sizeof *out);
    const float s = scale < 1.0f ? 1.0f : scale;
    out->scale = s;
    sl_text_metrics m = sl_text_metrics_for(s);
    /* Scale 1: the text 6 pixels in and down, on a panel 3 pixels wider
     * each way; every length grows with the scale. */
    const int in = (int)(6 * s), edge = (int)(3 * s);
    int right = x + w - in;
    if (error && w >= 4 * SL_HEAT_BAR_PX) {
        sl_heat_labels hl;
        sl_heat_labels_make(x, y, w, h, sl_text_scale_auto(w, h), &hl);
        right = (hl.n > 0 ? hl.box.x : x + w - SL_HEAT_BAR_PX) - 2 * edge;
    }
    char lines[SL_CELL_LABEL_LINES][SL_HUD_TEXT_MAX];
    int room = right - (x + in);
    int n = sl_wrap(&m, label, room, 0, lines, SL_CELL_LABEL_LINES);
    if (n > SL_CELL_LABEL_LINES) {
        /* No room to wrap in: one line, the cell's scissor clips it. */
        n = sl_wrap(&m, label, 1 << 16, 0, lines, 1);
    }
    /* An error cell's label ("error of subdivide d2") that would reach
     * down onto the heat map's disc is its first word: the colour bar
     * beside it and the HUD say the rest (seen at 400x300: three lines
     * cut a notch out of the disc). */
    int dcx, dcy, dr;
    sl_layout_disc(sl_box_make(x, y, w, h), &dcx, &dcy, &dr);
    if (error && n > 1 && sl_box_meets_disc(panel_of(&m, x, y, h, s, lines, n), dcx, dcy, dr)) {
        char first[SL_HUD_TEXT_MAX];
        sl_first_word(label, first);
        n = sl_wrap(&m, first, 1 << 16, 0, lines, 1);
    }
    const int lh = (int)((SL_HUD_GLYPH_H + 2) * s);
    out->n = n;
    out->x = x + in;
    for (int i = 0; i < n; i++) {
        memcpy(out->line[i], lines[i], sizeof lines[i]);
        out->y[i] = y + h - (int)((6 + SL_HUD_GLYPH_H - SL_HUD_DESCENT) * s) - i * lh;
    }
    out->panel = panel_of(&m, x, y, h, s, lines, n);
}
