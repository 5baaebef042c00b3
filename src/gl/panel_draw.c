/* panel_draw.c - draws the live code panel (see panel_draw.h): an opaque
 * box, the selected number's highlight and the lines placed by
 * sl_panel_place, in the mono face; in an exercise, its locked
 * numbers dimmed. */
#include "gl/panel_draw.h"

#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/lab/exercise.h"
#include "core/ui/hud.h"
#include "gl/text.h"

void sl_panel_draw(const sl_panel_view *v, int win_w, int win_h)
{
    static const float back[4] = {0.0f, 0.0f, 0.0f, 0.85f};
    static const float mark[4] = {1.0f, 0.85f, 0.2f, 1.0f};
    static const float ink[][3] = {
        [SL_PANEL_INK_CALL] = {1.0f, 1.0f, 1.0f},     [SL_PANEL_INK_DATA] = {0.6f, 0.9f, 1.0f},
        [SL_PANEL_INK_NOTE] = {0.6f, 0.6f, 0.6f},     [SL_PANEL_INK_SELECTED] = {0.0f, 0.0f, 0.0f},
        [SL_PANEL_INK_INFO] = {1.0f, 0.9f, 0.4f},
    };
    if (v->w <= 0 || v->h <= 0)
        return;
    /* The cells were placed at the text scale (sl_panel_draw_lab): the
     * mono face at the em whose advance is the cell fills them. */
    int cell_w = v->cell_w > 0 ? v->cell_w : sl_code_cell_w(1.0f);
    sl_text_begin(win_w, win_h);
    sl_text_panel(v->x, v->y, v->w, v->h, back);
    if (v->highlight)
        sl_text_panel(v->hx, v->hy, v->hw, v->hh, mark);
    sl_text_run runs[SL_PANEL_VIEW_LINES];
    int n = 0;
    for (int i = 0; i < v->nlines && n < SL_PANEL_VIEW_LINES; i++) {
        const sl_panel_line *l = &v->lines[i];
        runs[n++] = (sl_text_run){l->x, l->y, l->text, l->len, ink[l->ink]};
    }
    sl_text_draw_runs(SL_FACE_MONO, sl_code_em(cell_w), cell_w, runs, n);
}

bool sl_panel_draw_lab(const sl_lab *lab, int pic_w, int pic_h, int win_w, int win_h, int x, int y,
                       int w, int h, sl_panel_layout *layout)
{
    sl_panel p;
    if (!sl_panel_build(lab, pic_w, pic_h, &p))
        return false;
    sl_panel_view *v = malloc(sizeof *v);
    if (!v) {
        sl_panel_free(&p);
        return false;
    }
    /* The panel follows the text scale like the HUD and the help (a
     * projector at 1280x960 reads 2.5x); a line wider than the box wraps
     * onto indented rows (panel.h), so nothing is cut and nothing needs
     * the type smaller.  Cells are whole pixels so the hit test and the
     * drawing agree. */
    float scale = sl_text_scale(&lab->ov, win_w, win_h);
    if (scale < 1.0f)
        scale = 1.0f;
    int cell_w = sl_code_cell_w(scale), line_h = (int)(SL_CODE_LINE_H * scale + 0.5f);
    int pad = (int)(6 * scale + 0.5f);
    sl_panel_place(&p, lab, x, y, w, h, cell_w, line_h, pad, v);
    sl_panel_draw(v, win_w, win_h);
    /* In an exercise the numbers it does not let the student change are
     * dimmed: Tab skips them and Up / Down and a drag refuse them, so
     * they must not look like the ones that can change.  A veil over
     * their cells leaves 35% of their ink (glyphs only add pixels, so
     * dimming after drawing needs no second ink per line). */
    static const float veil[4] = {0.0f, 0.0f, 0.0f, 0.65f};
    const sl_panel_layout *l = &v->layout;
    for (int i = 0; sl_exercise_shown(lab) && i < p.count; i++) {
        const sl_panel_span *s = &p.spans[i];
        int vx, vtop, room;
        if (sl_exercise_allows(lab, s->field) ||
            !sl_panel_cell_at(l, s->line, s->col0, &vx, &vtop, &room))
            continue;
        int cells = s->col1 - s->col0 < room ? s->col1 - s->col0 : room;
        sl_text_panel(vx, vtop - line_h, cells * cell_w, line_h, veil);
    }
    if (layout)
        *layout = v->layout;
    free(v);
    sl_panel_free(&p);
    return true;
}
