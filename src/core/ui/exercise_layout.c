/* exercise_layout.c - the window's exercise view laid out (see
 * exercise_layout.h). */
#include "core/ui/exercise_layout.h"

#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "core/ui/heat_labels.h"
#include "core/ui/keepout.h"
#include "core/state/mode.h"
#include "core/light/reference.h"
#include "core/lab/tour.h"

enum { MAX_WRAPPED = SL_EXERCISE_VIEW_LINES };

/* The prose face's line and the padding grown by the text scale, as the
 * HUD's (textbox.h). */
static void metrics(sl_exercise_layout *L, float scale)
{
    float s = scale < 1.0f ? 1.0f : scale;
    L->scale = s;
    L->type = sl_text_metrics_for(s);
    L->char_w = L->type.cw;
    L->line_h = (int)ceilf(SL_HUD_GLYPH_H * s);
    L->descent = (int)ceilf(SL_HUD_DESCENT * s);
    L->pad = (int)ceilf(SL_HUD_PAD * s);
}

/* The pixels a line of text has in a band w wide. */
static int room(const sl_exercise_layout *L, int w)
{
    int r = w - 2 * L->pad;
    return r > 4 * L->type.cw ? r : 4 * L->type.cw;
}

/* Lines text takes wrapped to w pixels. */
static int lines_of(const sl_exercise_layout *L, const char *text, int w)
{
    return text ? sl_wrap(&L->type, text, room(L, w), 0, NULL, 0) : 0;
}

/* Adds up to `most` lines of text wrapped to w, stacked down from the
 * pixel row top at x; returns how many were added. */
static int add_text(sl_exercise_layout *L, const char *text, int x, int top, int w, int most,
                    sl_exercise_ink ink)
{
    char (*wrapped)[SL_HUD_TEXT_MAX] = malloc(sizeof *wrapped * MAX_WRAPPED);
    if (!wrapped)
        return 0;
    int k = sl_wrap(&L->type, text, room(L, w), 0, wrapped, MAX_WRAPPED);
    int n = k < most ? k : most;
    n = n < MAX_WRAPPED ? n : MAX_WRAPPED;
    int added = 0;
    for (int i = 0; i < n && L->nlines < SL_EXERCISE_VIEW_LINES; i++, added++) {
        sl_exercise_line *l = &L->lines[L->nlines++];
        snprintf(l->text, sizeof l->text, "%s", wrapped[i]);
        int row = top - (i + 1) * L->line_h;
        int tw = sl_text_px(&L->type, l->text) + 2 * L->pad;
        l->back = sl_box_make(x, row, tw < w ? tw : w, L->line_h);
        l->x = x + L->pad;
        l->y = row + L->descent;
        l->ink = ink;
    }
    free(wrapped);
    return added;
}

void sl_exercise_layout_make(const sl_lab *lab, const sl_exercise_match *m, int x, int y, int w,
                             int h, float scale, sl_exercise_layout *L)
{
    memset(L, 0, sizeof *L);
    metrics(L, scale);
    const sl_exercise *e = sl_exercise_shown(lab);
    if (!e || w < 2 || h < 1)
        return;
    L->cell = sl_box_make(x, y, w, h);
    L->compare = e->compare;
    const sl_mode_info *mi = sl_mode_at(lab->s.mode);
    L->heat_bar = mi && mi->view == SL_VIEW_ERROR && !e->compare;
    const int hw = w / 2, lh = L->line_h;

    /* The rows of text the pictures leave (the opening comment), given
     * out in this order: the labels' row, the match line at its longest
     * (solved, or the largest figures), the caption, then the hints from
     * the newest back, each whole. */
    const int min_pic = hw < h / 2 ? hw : h / 2;
    int rows = (h - min_pic - 2) / lh;
    const int labels = rows >= 1;
    rows -= labels;
    char status[SL_EXERCISE_LINE_MAX];
    const sl_exercise_match solved = {.pass = true, .at_size = true},
                            worst = {.rmse = 255.0, .max = 255};
    int sl = lines_of(L, sl_exercise_status(lab, &solved, status, sizeof status), w);
    int sl2 = lines_of(L, sl_exercise_status(lab, &worst, status, sizeof status), w);
    sl = sl2 > sl ? sl2 : sl;
    sl = sl < rows ? sl : rows;
    rows -= sl;
    const char *caption = sl_exercise_caption(lab);
    const int cl_whole = lines_of(L, caption, w);
    int cl = cl_whole < rows ? cl_whole : rows;
    rows -= cl;
    int nh = 0, hl[SL_EXERCISE_MAX_HINTS];
    for (int i = 0; i < SL_EXERCISE_MAX_HINTS && sl_exercise_hint(lab, i); i++)
        hl[nh++] = lines_of(L, sl_exercise_hint(lab, i), w);
    /* The newest hint, the one H just asked for, may take the pictures
     * down to a third of the height; the older ones only what leaves them
     * their share. */
    const int min_newest = hw < h / 3 ? hw : h / 3;
    const int rows_newest = rows + (min_pic - min_newest) / lh;
    int first = nh, hint_lines = 0;
    if (nh > 0 && hl[nh - 1] <= rows_newest) {
        hint_lines = hl[--first];
        rows -= hint_lines;
    }
    while (first > 0 && first < nh && hl[first - 1] <= rows) {
        rows -= hl[--first];
        hint_lines += hl[first];
    }
    /* Room kept for every hint of the exercise when it leaves the pictures
     * their share: then H does not move the pictures (nor change the
     * figures, which are of the pictures as drawn). */
    sl_lab every = *lab;
    every.ov.exercise_hints = e->hint_count;
    int all_lines = 0;
    for (int i = 0; i < e->hint_count; i++)
        all_lines += lines_of(L, sl_exercise_hint(&every, i), w);
    if (first == 0 && all_lines - hint_lines <= rows)
        hint_lines = all_lines;
    const int below_h = (hint_lines + sl) * lh;
    const int above_h = labels ? (cl ? cl * lh + 2 : 0) + lh : 0;
    L->above = sl_box_make(x, y + h - above_h, w, above_h);
    L->below = sl_box_make(x, y, w, below_h);
    const int ph = h - above_h - below_h;
    L->picture[0] = sl_box_make(x, y + below_h, hw, ph);
    L->picture[1] = sl_box_make(x + hw, y + below_h, hw, ph);
    L->rule = sl_box_make(x + hw - 1, y + below_h, ph > 0 ? 1 : 0, ph);
    const sl_scene *scenes[2] = {&e->target.scene, &lab->s.scene};
    for (int i = 0; i < 2 && ph > 0 && hw > 0; i++) {
        int cx, cy, r;
        sl_keep_disc(L->picture[i], scenes[i], &cx, &cy, &r);
        L->disc[i] = sl_box_make(cx - r, cy - r, 2 * r, 2 * r);
    }

    /* The lines: the caption from the top, the labels, the hints and the
     * match line from the foot of the band below. */
    int top = y + h, n = 0;
    if (cl > 0) {
        int added = add_text(L, caption, x, top, w, cl, SL_EXERCISE_INK_CAPTION);
        if (cl < cl_whole && added > 0) {
            /* Cut: its last line says so. */
            sl_exercise_line *l = &L->lines[L->nlines - 1];
            size_t at = strlen(l->text);
            do {
                snprintf(l->text + at, sizeof l->text - at, "...");
            } while (at > 0 && sl_text_px(&L->type, l->text) > room(L, w) && at--);
            int tw = sl_text_px(&L->type, l->text) + 2 * L->pad;
            l->back.w = tw < w ? tw : w;
        } else {
            L->shows[n++] = caption;
        }
        top -= cl * lh + 2;
    }
    if (above_h > 0) {
        add_text(L, "target", x, top, hw, 1, SL_EXERCISE_INK_LABEL);
        add_text(L, "yours", x + hw, top, hw, 1, SL_EXERCISE_INK_LABEL);
    }
    top = y + below_h;
    for (int i = first; i < nh; i++) {
        const char *hint = sl_exercise_hint(lab, i);
        top -= add_text(L, hint, x, top, w, hl[i], SL_EXERCISE_INK_HINT) * lh;
        L->shows[n++] = hint;
    }
    L->hints_listed = nh - first;
    L->hints_left_out = first;
    /* The match line at the band's foot. */
    const sl_exercise_match none = {.rmse = 0.0};
    const sl_exercise_match *fig = m ? m : &none;
    add_text(L, sl_exercise_status(lab, fig, status, sizeof status), x, y + sl * lh, w, sl,
             fig->pass ? SL_EXERCISE_INK_PASS : SL_EXERCISE_INK_HINT);
}

int sl_exercise_layout_keep(const sl_exercise_layout *L, sl_box *out, int max)
{
    if (L->cell.w < 2 || max < 4)
        return 0;
    const sl_box c = L->cell, you = L->picture[1];
    const int p = L->pad;
    int n = 0;
    /* The target half, and a pad beyond the line so that no box hugs it. */
    out[n++] = sl_box_make(c.x, c.y, c.w / 2 + p, c.h);
    /* The bands, a pad into the pictures. */
    out[n++] = sl_box_make(c.x, L->above.y - p, c.w, L->above.h + p);
    out[n++] = sl_box_make(c.x, c.y, c.w, L->below.h + p);
    out[n++] = L->compare ? you : L->disc[1];
    /* The error view's colour scale up the right edge of the student's
     * picture (reference.h). */
    if (L->heat_bar && n < max)
        out[n++] = sl_box_make(you.x + you.w - SL_HEAT_BAR_PX - 2, you.y, SL_HEAT_BAR_PX + 2,
                               you.h);
    /* and its numbers (heat_labels.h, at the picture's own scale) */
    sl_heat_labels hl;
    sl_heat_labels_make(you.x, you.y, you.w, you.h, sl_text_scale_auto(you.w, you.h), &hl);
    if (L->heat_bar && n < max && hl.n > 0)
        out[n++] = hl.box;
    return n;
}

bool sl_exercise_layout_shows(const sl_exercise_layout *L, const char *text)
{
    for (int i = 0; text && i < 1 + SL_EXERCISE_MAX_HINTS && L->shows[i]; i++)
        if (strcmp(L->shows[i], text) == 0)
            return true;
    return false;
}

void sl_exercise_layout_hud(const sl_exercise_layout *L, sl_layout_in *in, sl_box *keep, int max)
{
    if (L->cell.w < 2)
        return;
    int n = in->keep ? in->nkeep : 0;
    n += sl_exercise_layout_keep(L, keep + n, max - n);
    in->keep = keep;
    in->nkeep = n;
    in->keep_only = true;
    if (sl_exercise_layout_shows(L, in->fig.message))
        in->fig.message = NULL;
}
