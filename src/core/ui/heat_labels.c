/* heat_labels.c - the error bar's numbers and word placed (see
 * heat_labels.h). */
#include "core/ui/heat_labels.h"

#include <stdio.h>
#include <string.h>

#include "core/light/reference.h"
#include "core/ui/keepout.h"

void sl_heat_labels_make(int x, int y, int w, int h, float scale, sl_heat_labels *out)
{
    memset(out, 0, sizeof *out);
    out->scale = scale < 1.0f ? 1.0f : scale;
    if (w < 4 * SL_HEAT_BAR_PX || h < 1)
        return;
    sl_text_metrics m = sl_text_metrics_for(out->scale);
    const int asc = (int)(m.font.ascent + 0.5f), desc = (int)(m.font.descent + 0.5f);
    const int right = x + w - SL_HEAT_BAR_PX - m.pad; /* the labels' right edge */
    /* The word first, at the top: what the colours are. */
    int top = y + h - m.pad;
    int lo = y + m.pad + desc;
    int widest = 0;
    sl_heat_label *L = out->label;
    snprintf(L[0].text, sizeof L[0].text, "error");
    L[0].y = top - asc;
    out->n = 1;
    /* The levels from the top tick down, each centred on its tick, one
     * that would touch the label above left out; 0, the bar's foot,
     * takes the place of the one above it if it must. */
    for (int level = SL_HEAT_SCALE_LEVELS; level >= 0; level -= 32) {
        int tick = y + (int)((long)level * (h - 1) / SL_HEAT_SCALE_LEVELS);
        int want = tick - (asc - desc) / 2, base = want;
        /* Pushed down under the one above by at most two lines (the top
         * number goes under the word), else left out. */
        if (base > L[out->n - 1].y - m.lh && want - (L[out->n - 1].y - m.lh) <= 2 * m.lh)
            base = L[out->n - 1].y - m.lh;
        base = base < lo ? lo : base;
        if (level == 0)
            while (out->n > 2 && base > L[out->n - 1].y - m.lh)
                out->n--;
        if (base > L[out->n - 1].y - m.lh || out->n >= SL_HEAT_LABELS_MAX)
            continue;
        sl_heat_label *l = &L[out->n++];
        snprintf(l->text, sizeof l->text, "%d%s", level,
                 level == SL_HEAT_SCALE_LEVELS ? "+" : "");
        l->y = base;
    }
    /* Each on a backing of its own; one that would cover the sphere's
     * disc is left out (the picture comes first). */
    int cx, cy, r;
    sl_layout_disc(sl_box_make(x, y, w, h), &cx, &cy, &r);
    r += SL_HUD_DISC_MARGIN;
    int kept = 0;
    for (int i = 0; i < out->n; i++) {
        int tw = sl_text_px(&m, L[i].text);
        L[i].x = right - tw;
        L[i].back = sl_box_make(L[i].x - m.pad / 2, L[i].y - desc - m.pad / 2, tw + m.pad,
                                asc + desc + m.pad);
        if (sl_box_meets_disc(L[i].back, cx, cy, r))
            continue;
        widest = tw > widest ? tw : widest;
        L[kept++] = L[i];
    }
    out->n = kept;
    /* Numbers without the word say nothing: both or none. */
    if (kept < 2 || strcmp(L[0].text, "error") != 0) {
        out->n = 0;
        return;
    }
    /* Too narrow a view for numbers beside the bar: none. */
    if (right - widest - m.pad < x + w / 2) {
        out->n = 0;
        return;
    }
    int bottom = L[out->n - 1].back.y;
    out->box = sl_box_make(right - widest - m.pad / 2, bottom, widest + m.pad,
                           L[0].back.y + L[0].back.h - bottom);
}
