/* heat_labels_draw.c - the error bar's numbers and word drawn (placed by
 * core/ui/heat_labels.h) on a dark backing, in the prose face. */
#include "gl/heat_labels_draw.h"

#include "gl/text.h"

void sl_heat_labels_draw(const sl_heat_labels *hl, int x, int y, int w, int h)
{
    static const float back[4] = {0.0f, 0.0f, 0.0f, 0.6f};
    static const float ink[3] = {1.0f, 1.0f, 1.0f};
    if (hl->n == 0)
        return;
    sl_text_begin_in(x, y, w, h);
    for (int i = 0; i < hl->n; i++)
        sl_text_panel(hl->label[i].back.x, hl->label[i].back.y, hl->label[i].back.w,
                      hl->label[i].back.h, back);
    sl_text_run runs[SL_HEAT_LABELS_MAX];
    for (int i = 0; i < hl->n; i++)
        runs[i] = (sl_text_run){hl->label[i].x, hl->label[i].y, hl->label[i].text, -1, ink};
    sl_text_draw_runs(SL_FACE_SANS, SL_FONT_EM_PX * hl->scale, 0, runs, hl->n);
}
