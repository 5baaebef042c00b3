/* cell_label.c - a compare cell's label laid out (see cell_label.h). */
#include "core/ui/cell_label.h"

#include <string.h>

#include "core/light/reference.h"
#include "core/ui/heat_labels.h"
#include "core/ui/hud.h"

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
    const int lh = (int)((SL_HUD_GLYPH_H + 2) * s);
    int widest = 0;
    out->n = n;
    out->x = x + in;
    for (int i = 0; i < n; i++) {
        memcpy(out->line[i], lines[i], sizeof lines[i]);
        out->y[i] = y + h - (int)((6 + SL_HUD_GLYPH_H - SL_HUD_DESCENT) * s) - i * lh;
        int tw = sl_text_px(&m, lines[i]);
        widest = tw > widest ? tw : widest;
    }
    int bottom = out->y[n - 1] - (int)((SL_HUD_DESCENT + 2) * s);
    out->panel = sl_box_make(out->x - edge, bottom, widest + 2 * edge,
                             y + h - (int)(3 * s) - bottom);
}
