/* layout.c - the window's overlays laid out (see layout.h). */
#include "core/ui/layout.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/state/compare_cells.h"
#include "core/ui/cell_label.h"
#include "core/ui/heat_labels.h"
#include "core/ui/help_layout.h"
#include "core/ui/keepout.h"

static const char *more_hint(float scale)
{
    return scale > 1.0f ? "more: resize, or --text-scale 1 (the > key)"
                        : "more: a larger window shows the rest";
}

/* --- the code panel ------------------------------------------------------- */

/* The live panel (panel.h) draws its own lines, never wrapped so that a
 * number stays where a click finds it, in the mono face's cells with
 * 6 pixels inside its edges, and one or two lines under the text that say
 * what the selected number is.  The layout only gives it a box. */
#define CODE_CELL_H SL_CODE_LINE_H
#define CODE_PAD 6
#define CODE_INFO_LINES 3

static void code_measure(const char *s, int *lines, int *widest)
{
    *lines = *widest = 0;
    while (s && *s) {
        const char *nl = strchr(s, '\n');
        int len = nl ? (int)(nl - s) : (int)strlen(s);
        *widest = len > *widest ? len : *widest;
        ++*lines;
        s = nl ? nl + 1 : s + len;
    }
}

/* --- the HUD in the picture's cell ------------------------------------------ */

/* The free space of the picture's cell is a grid of q x q pixel squares,
 * a square free only when no pixel of it is kept out (the discs with their
 * margin, the compare labels, the gizmo's markers).  Its largest free
 * rectangles take the HUD's lines: one box after another, the lines in
 * their order, until all are placed. */
#define GRID_MAX 320
#define HUD_BOXES 4
#define HUD_MIN_CHARS 16 /* narrower than this, text is not worth reading */
#define COL_GAP 3        /* characters between two columns of HUD lines */
#define WRAP_INDENT 2    /* spaces before a wrapped line's continuation */
#define WRAP_LINES 16    /* the lines one HUD item may wrap into; one that needs
                            more is not placed (left out whole, never cut) */

typedef struct grid {
    int q, cols, rows;
    sl_box cell;                      /* the picture's cell */
    unsigned char busy[GRID_MAX * GRID_MAX];
} grid;

static void grid_init(grid *g, sl_box cell)
{
    int big = cell.w > cell.h ? cell.w : cell.h;
    g->q = (big + GRID_MAX - 1) / GRID_MAX;
    if (g->q < 2)
        g->q = 2;
    g->cols = cell.w / g->q;
    g->rows = cell.h / g->q;
    g->cell = cell;
    memset(g->busy, 0, sizeof g->busy);
}

static sl_box grid_square(const grid *g, int c, int r)
{
    return sl_box_make(g->cell.x + c * g->q, g->cell.y + r * g->q, g->q, g->q);
}

static void grid_keep_box(grid *g, sl_box b)
{
    int c0 = (b.x - g->cell.x) / g->q - 1, c1 = (b.x + b.w - g->cell.x) / g->q + 1;
    int r0 = (b.y - g->cell.y) / g->q - 1, r1 = (b.y + b.h - g->cell.y) / g->q + 1;
    for (int r = r0 < 0 ? 0 : r0; r <= r1 && r < g->rows; r++)
        for (int c = c0 < 0 ? 0 : c0; c <= c1 && c < g->cols; c++)
            if (sl_box_overlap(grid_square(g, c, r), b))
                g->busy[r * GRID_MAX + c] = 1;
}

static void grid_sl_keep_disc(grid *g, int cx, int cy, int rad)
{
    sl_box b = sl_box_make(cx - rad, cy - rad, 2 * rad, 2 * rad);
    int c0 = (b.x - g->cell.x) / g->q - 1, c1 = (b.x + b.w - g->cell.x) / g->q + 1;
    int r0 = (b.y - g->cell.y) / g->q - 1, r1 = (b.y + b.h - g->cell.y) / g->q + 1;
    for (int r = r0 < 0 ? 0 : r0; r <= r1 && r < g->rows; r++)
        for (int c = c0 < 0 ? 0 : c0; c <= c1 && c < g->cols; c++)
            if (sl_box_meets_disc(grid_square(g, c, r), cx, cy, rad))
                g->busy[r * GRID_MAX + c] = 1;
}

typedef struct hud_items {
    sl_text_line item[SL_HUD_ITEMS_MAX + 1];
    int n, widest;
    int min_chars; /* the narrowest box worth filling */
    bool wrap_first; /* the first and last lines may wrap too (the short forms of the
                        mode line and the hint: a small window's last resort) */
    bool cont;       /* item[0] is the rest of a message another box began: each
                        of its lines is a continuation, indented */
} hud_items;

/* The cells a wrapped item needs so that sl_wrap breaks it at spaces
 * only: its first word, and every later run after a continuation line's
 * indent (seen: "attenuatio" / "n changed" at 400x300). */
static int wrap_need(const sl_text_metrics *m, const char *text)
{
    char first[SL_HUD_TEXT_MAX];
    sl_first_word(text, first);
    int need = sl_longest_run(m, first);
    const char *rest = text + strcspn(text, " ");
    if (*rest) {
        int later = sl_longest_run(m, rest) + sl_text_cells(m, "  ");
        need = later > need ? later : need;
    }
    return need;
}

/* Item i of it wrapped to width cells, as fill_rect places it: a
 * continued message has every line indented.  Returns the lines it
 * needs, writing at most max into out (NULL to count). */
static int wrap_item(const sl_text_metrics *m, const hud_items *it, int i, int width,
                     char (*out)[SL_HUD_TEXT_MAX], int max)
{
    if (!(it->cont && i == 0))
        return sl_wrap(m, it->item[i].text, width * m->cw, WRAP_INDENT, out, max);
    int indent = sl_text_cells(m, "  ");
    int n = sl_wrap(m, it->item[i].text, (width - indent) * m->cw, 0, out, max);
    for (int k = 0; out && k < n && k < max; k++) {
        size_t len = strlen(out[k]);
        if (len > SL_HUD_TEXT_MAX - 3)
            len = SL_HUD_TEXT_MAX - 3;
        memmove(out[k] + 2, out[k], len);
        out[k][0] = out[k][1] = ' ';
        out[k][len + 2] = '\0';
    }
    return n;
}

/* How much of the HUD a free rectangle of w x h pixels holds: its lines
 * times the characters of a line, counting no more width than three
 * columns of the widest line use. */
static long rect_score(int w, int h, const sl_text_metrics *m, int widest, int min_chars)
{
    int chars = (w - 2 * m->pad) / m->cw, rows = (h - 2 * m->pad) / m->lh;
    int need = widest < min_chars ? widest : min_chars;
    if (rows < 1 || chars < need)
        return 0;
    int cap = 3 * widest + 2 * COL_GAP;
    return (long)rows * (chars < cap ? chars : cap);
}

/* The best free rectangle (maximal ones, from the histogram of free
 * squares above each square, row by row from the top); ties go to the
 * one nearer the top-left corner, where a reader looks first. */
static bool grid_best(const grid *g, const sl_text_metrics *m, int widest, int min_chars,
                      int top_max, sl_box *out)
{
    int up[GRID_MAX];
    int stack[GRID_MAX + 1];
    long best = 0;
    sl_box found = {0, 0, 0, 0};
    memset(up, 0, sizeof up);
    for (int r = g->rows - 1; r >= 0; r--) {
        /* up[c]: free squares from row r toward the top. */
        for (int c = 0; c < g->cols; c++)
            up[c] = g->busy[r * GRID_MAX + c] ? 0 : up[c] + 1;
        int sp = 0;
        for (int c = 0; c <= g->cols; c++) {
            int hgt = c < g->cols ? up[c] : 0;
            while (sp > 0 && up[stack[sp - 1]] >= hgt) {
                int top = stack[--sp];
                int left = sp > 0 ? stack[sp - 1] + 1 : 0;
                int hh = up[top];
                if (hh == 0)
                    continue;
                sl_box b = sl_box_make(g->cell.x + left * g->q, g->cell.y + r * g->q,
                                       (c - left) * g->q,
                               hh * g->q);
                /* Only rectangles whose top is at most top_max (below a
                 * message's first part, which they continue). */
                long s = b.y + b.h > top_max ? 0 : rect_score(b.w, b.h, m, widest, min_chars);
                bool better = s > best ||
                              (s == best && s > 0 &&
                               (b.y + b.h > found.y + found.h ||
                                (b.y + b.h == found.y + found.h && b.x < found.x)));
                if (better) {
                    best = s;
                    found = b;
                }
            }
            stack[sp++] = c;
        }
    }
    *out = found;
    return best > 0;
}

/* Places items[first..] into the free rectangle r, in columns when it is
 * wide; returns the index of the first item left over.  The box and its
 * lines are added to L and the box is kept out of g.  A message that
 * does not fit whole in the rectangle's last rows, a reader's next lines,
 * is begun there when it is the last thing the rectangle takes: *rest
 * then holds its words not yet placed (else it is left empty), and the
 * index returned is the message's own. */
static int fill_rect(sl_layout *L, grid *g, const sl_text_metrics *m, const hud_items *it,
                     int first, sl_box r, char rest[2 * SL_HUD_TEXT_MAX])
{
    rest[0] = '\0';
    int split_item = -1, split_lines = 0;
    int chars = (r.w - 2 * m->pad) / m->cw, rows = (r.h - 2 * m->pad) / m->lh;
    int width = chars < it->widest ? chars : it->widest;
    int next = first, col_x = 0, used_w = 0, used_h = 0;
    typedef struct { int item, col_x, slot, width; } spot;
    spot spots[SL_HUD_ITEMS_MAX + 1];
    int ns = 0;
    while (next < it->n) {
        int slot = 0, col_w = 0;
        int start = next;
        /* A column after the first has what is left of the width. */
        int cwidth = width < chars - col_x ? width : chars - col_x;
        while (next < it->n) {
            int nw = wrap_item(m, it, next, cwidth, NULL, 0);
            /* Only a message wraps: any other line shows whole or not
             * here (seen: "subdivide,/ depth 4/ 5120 triangles" in a
             * column beside the caption).  A wrapped line breaks at
             * spaces only, into at most WRAP_LINES lines. */
            bool message = it->item[next].ink == SL_INK_MESSAGE;
            bool may_wrap = message || (it->wrap_first && (next == 0 || next == it->n - 1));
            if ((nw > 1 || (it->cont && next == 0)) && !may_wrap)
                break;
            /* A continued message indents its first line too. */
            int need = it->cont && next == 0
                           ? sl_longest_run(m, it->item[next].text) + sl_text_cells(m, "  ")
                           : wrap_need(m, it->item[next].text);
            if (nw > 1 && need > cwidth)
                break;
            if (slot + nw > rows || nw > WRAP_LINES) {
                /* Begun here and continued in the next box, when at
                 * least two of its lines fit. */
                if (message && rows - slot >= 2 && nw <= 2 * WRAP_LINES) {
                    split_item = next;
                    split_lines = rows - slot < WRAP_LINES ? rows - slot : WRAP_LINES;
                    char w[2 * WRAP_LINES][SL_HUD_TEXT_MAX];
                    wrap_item(m, it, next, cwidth, w, 2 * WRAP_LINES);
                    for (int k = 0; k < split_lines; k++) {
                        int len = sl_text_cells(m, w[k]);
                        col_w = len > col_w ? len : col_w;
                    }
                    spots[ns++] = (spot){next, col_x, slot, cwidth};
                    slot += split_lines;
                    /* The words left, as one line of text again. */
                    size_t at = 0;
                    for (int k = split_lines; k < nw && k < 2 * WRAP_LINES; k++) {
                        const char *t = w[k];
                        while (*t == ' ')
                            t++;
                        int wrote = snprintf(rest + at, 2 * SL_HUD_TEXT_MAX - at, "%s%s",
                                             at ? " " : "", t);
                        if (wrote < 0 || (size_t)wrote >= 2 * SL_HUD_TEXT_MAX - at)
                            break;
                        at += (size_t)wrote;
                    }
                }
                break;
            }
            char w[WRAP_LINES][SL_HUD_TEXT_MAX];
            wrap_item(m, it, next, cwidth, w, WRAP_LINES);
            for (int k = 0; k < nw; k++) {
                int len = sl_text_cells(m, w[k]);
                col_w = len > col_w ? len : col_w;
            }
            spots[ns++] = (spot){next, col_x, slot, cwidth};
            slot += nw;
            next++;
        }
        if (next == start && split_item < 0)
            break;
        used_w = col_x + col_w;
        used_h = slot > used_h ? slot : used_h;
        if (split_item >= 0)
            break;
        col_x += col_w + COL_GAP;
        /* Another column only where the next item fits whole. */
        if (next < it->n && col_x + sl_text_cells(m, it->item[next].text) > chars)
            break;
    }
    if (ns == 0)
        return next;
    sl_box b = sl_box_make(r.x, r.y + r.h - (used_h * m->lh + 2 * m->pad),
                           used_w * m->cw + 2 * m->pad,
                   used_h * m->lh + 2 * m->pad);
    sl_layout_add_box(L, b, SL_BOX_HUD);
    int top = b.y + b.h - m->pad;
    for (int s = 0; s < ns; s++) {
        char w[2 * WRAP_LINES][SL_HUD_TEXT_MAX];
        int nw = wrap_item(m, it, spots[s].item, spots[s].width, w, 2 * WRAP_LINES);
        if (spots[s].item == split_item)
            nw = split_lines;
        for (int k = 0; k < nw && k < 2 * WRAP_LINES; k++)
            sl_layout_add_line(L, m, b.x + m->pad + spots[s].col_x * m->cw,
                     top - (spots[s].slot + k) * m->lh, w[k], it->item[spots[s].item].ink,
                     SL_BOX_HUD);
    }
    /* The box and a pad around it are taken. */
    grid_keep_box(g, sl_box_make(b.x - m->pad, b.y - m->pad, b.w + 2 * m->pad, b.h + 2 * m->pad));
    return next;
}

/* Places the items in at most HUD_BOXES boxes; when they do not all fit,
 * L is left as it was and the answer is false. */
static bool hud_try(sl_layout *L, const grid *g0, const sl_text_metrics *m, const hud_items *it)
{
    /* A copy to try on (100 KB: on the stack, where the layout's two
     * grids come to 0.2 MB of the 8 MiB a thread has; no static state). */
    grid g = *g0;
    hud_items left = *it; /* what the next box takes: a begun message's rest first */
    int nlines = L->nlines, nboxes = L->nboxes, next = 0;
    int top_max = INT_MAX; /* a begun message goes on below its first part */
    for (int b = 0; b < HUD_BOXES && next < left.n; b++) {
        sl_box r;
        if (!grid_best(&g, m, left.widest, left.min_chars, top_max, &r))
            break;
        char rest[2 * SL_HUD_TEXT_MAX];
        int at_lines = L->nlines;
        int after = fill_rect(L, &g, m, &left, next, r, rest);
        if (after == next && L->nlines == at_lines)
            break;
        if (rest[0]) {
            /* The items from the begun message on, its rest in its place. */
            int k = 0;
            for (int i = after; i < left.n; i++)
                left.item[k++] = left.item[i];
            left.n = k;
            snprintf(left.item[0].text, sizeof left.item[0].text, "%s", rest);
            left.cont = true;
            next = 0;
            top_max = L->boxes[L->nboxes - 1].y - m->pad;
        } else {
            next = after;
            top_max = INT_MAX;
        }
    }
    if (next == left.n)
        return true;
    L->nlines = nlines;
    L->nboxes = nboxes;
    return false;
}

static void keep_cell(grid *g, sl_box cell, const sl_layout_in *in, int index)
{
    const sl_lab *lab = in->lab;
    int cx, cy, r;
    if (!lab->ov.plate) {
        sl_keep_disc(cell, &lab->s.scene, &cx, &cy, &r);
        grid_sl_keep_disc(g, cx, cy, r);
    }
    /* The error view's colour scale runs up its right edge (reference.h). */
    sl_mode shown = sl_compare_cell_mode(lab, index);
    const sl_mode_info *mi = sl_mode_at(shown);
    if (mi && mi->view == SL_VIEW_ERROR && !lab->ov.plate && cell.w >= 4 * SL_HEAT_BAR_PX) {
        grid_keep_box(g, sl_box_make(cell.x + cell.w - SL_HEAT_BAR_PX - 2, cell.y,
                                     SL_HEAT_BAR_PX + 2,
                             cell.h));
        /* and its numbers (lab_frame.c draws them at the cell's scale) */
        sl_heat_labels hl;
        sl_heat_labels_make(cell.x, cell.y, cell.w, cell.h, sl_text_scale_auto(cell.w, cell.h),
                            &hl);
        grid_keep_box(g, hl.box);
    }
    if (index >= 0) {
        /* compare.c's label at the cell's top-left (cell_label.h). */
        char label[96] = "error of subdivide d8";
        if (in->label)
            in->label(lab, index, label, sizeof label);
        sl_cell_label cl;
        sl_cell_label_make(cell.x, cell.y, cell.w, cell.h, label,
                           mi && mi->view == SL_VIEW_ERROR, sl_text_scale(&lab->ov, in->w, in->h),
                           &cl);
        grid_keep_box(g, sl_box_make(cl.panel.x - 3, cl.panel.y - 3, cl.panel.w + 6,
                                     cl.panel.h + 6));
    }
    /* Where the gizmo draws each light: a model-frame light turns with
     * the sphere (camera.h). */
    sl_scene drawn = lab->s.scene;
    for (int l = 0; lab->ov.gizmo && l < SL_MAX_LIGHTS; l++) {
        sl_light_as_drawn(&lab->s.camera, lab->s.rot_x, lab->s.rot_y, &lab->s.scene.lights[l],
                          &drawn.lights[l]);
        sl_box mk;
        if (sl_layout_marker(&lab->s.camera, &drawn, l, cell, &mk))
            grid_keep_box(g, mk);
    }
}

/* Tries the HUD's lines that are on, each set as it is and then with the
 * short first line and the short hint; with dropped > 0 a last line says
 * something is left out.  True when they were placed (L->hud_hidden is
 * then dropped); else L is as it was. */
static bool hud_try_lines(sl_layout *L, const grid *g, const sl_text_metrics *m,
                          const sl_hud_item *h, int n, const bool *on, int dropped,
                          const char *brief, const char *const hints[2])
{
    for (int terse = 0; terse < 2; terse++) {
        hud_items it;
        it.n = it.widest = 0;
        /* A small window's HUD may take a narrow box, words whole;
         * there the short first line may wrap, as a last resort. */
        it.min_chars = terse ? 8 : HUD_MIN_CHARS;
        it.wrap_first = terse;
        it.cont = false;
        for (int i = 0; i < n; i++)
            if (on[i]) {
                it.item[it.n] = h[i].line;
                if (terse && i == 0)
                    snprintf(it.item[it.n].text, sizeof it.item[it.n].text, "%s", brief);
                it.n++;
            }
        if (dropped > 0) {
            it.item[it.n] = h[0].line;
            snprintf(it.item[it.n].text, sizeof it.item[it.n].text, "%s", hints[terse]);
            it.item[it.n++].ink = SL_INK_DIM;
        }
        /* A box holds every line but the messages whole, and a
         * message's words. */
        for (int i = 0; i < it.n; i++) {
            bool wraps = it.item[i].ink == SL_INK_MESSAGE ||
                         (terse && (i == 0 || i == it.n - 1));
            int len = sl_text_cells(m, it.item[i].text),
                word = wraps ? wrap_need(m, it.item[i].text) : len;
            it.widest = len > it.widest ? len : it.widest;
            it.min_chars = word > it.min_chars ? word : it.min_chars;
        }
        if (it.n > 0 && hud_try(L, g, m, &it)) {
            L->hud_hidden = dropped;
            return true;
        }
    }
    return false;
}

static void hud_place(sl_layout *L, const sl_layout_in *in, const sl_text_metrics *m)
{
    const sl_lab *lab = in->lab;
    sl_box P = L->picture;
    if (P.w <= 0 || P.h <= 0)
        return;
    grid g;
    grid_init(&g, P);
    if (in->keep_only) {
        /* Not the lab's frame: the caller's boxes say what to avoid. */
    } else if (lab->ov.compare && !lab->ov.plate && in->cell && in->ncells > 0) {
        for (int i = 0; i < in->ncells; i++) {
            sl_box c = in->cell(P.w, P.h, in->ncells, i);
            c.x += P.x;
            c.y += P.y;
            keep_cell(&g, c, in, i);
        }
    } else {
        keep_cell(&g, P, in, -1);
    }
    for (int i = 0; i < in->nkeep; i++)
        grid_keep_box(&g, in->keep[i]);

    sl_hud_item h[SL_HUD_ITEMS_MAX];
    int n = sl_hud_items(lab, &in->fig, h, SL_HUD_ITEMS_MAX - SL_MAX_LIGHTS);
    /* A positional light the gizmo cannot show whole (outside the view,
     * or its cross cut by the edge) is named, before the last line's
     * hint. */
    sl_hud_item hint = h[n - 1];
    n--;
    for (int i = 0; lab->ov.gizmo && !lab->ov.compare && !in->keep_only && i < SL_MAX_LIGHTS;
         i++) {
        sl_light drawn;
        sl_light_as_drawn(&lab->s.camera, lab->s.rot_x, lab->s.rot_y, &lab->s.scene.lights[i],
                          &drawn);
        h[n].line = hint.line;
        if (!sl_marker_note(&lab->s.camera, &drawn, &lab->s.scene.lights[i], i, P,
                            h[n].line.text, sizeof h[n].line.text))
            continue;
        h[n].priority = 3;
        h[n].line.ink = SL_INK_MESSAGE;
        n++;
    }
    h[n++] = hint;
    bool on[SL_HUD_ITEMS_MAX];
    for (int i = 0; i < n; i++)
        on[i] = true;
    /* The first line's short form (the title's words) for a small window. */
    char title[SL_HUD_TEXT_MAX], *brief = title;
    sl_hud_title(lab, title, sizeof title);
    if (strncmp(title, "shading-lab: ", 13) == 0)
        brief = title + 13;
    const char *hints[2] = {more_hint(m->scale), "more: resize"};
    for (int drop = 0; drop <= n; drop++) {
        if (hud_try_lines(L, &g, m, h, n, on, drop, brief, hints))
            return;
        /* Leave out the least important line and say that something is
         * missing. */
        int worst = -1, left = 0;
        for (int i = 0; i < n; i++)
            if (on[i]) {
                left++;
                if (worst < 0 || h[i].priority >= h[worst].priority)
                    worst = i;
            }
        if (worst < 0)
            break;
        /* A window too small for both keeps the key's message over the
         * mode line when the message fits alone: the student has just
         * pressed that key, and the mode line is back in the frame after
         * the message goes (seen at 400x300: W's message left out). */
        if (left == 2 && on[0] && worst != 0 && h[worst].priority == 1 &&
            h[worst].line.ink == SL_INK_MESSAGE) {
            on[0] = false;
            if (hud_try_lines(L, &g, m, h, n, on, drop + 1, brief, hints))
                return;
            on[0] = true;
        }
        on[worst] = false;
    }
    /* Not even the hint fits: nothing is drawn over the picture. */
    L->hud_hidden = n;
}

/* --- the tour's caption ------------------------------------------------------ */

/* The caption takes a band of its own across the top of the picture's
 * cell, wrapped by words in full, and the picture keeps the rest: it is
 * never cut, said twice or squeezed beside the HUD, which goes into what
 * is left (seen: at 1280x960 the caption showed in a narrow column beside
 * the HUD and again, cut, at the foot).  The band may take up to two
 * thirds of the cell; a caption that needs more is left to the HUD. */
static bool caption_place(sl_layout *L, const sl_text_metrics *m, const char *caption)
{
    sl_box P = L->picture;
    if (!caption || !*caption || P.w <= 0 || P.h <= 0)
        return false;
    int width = P.w - 2 * m->pad;
    int n = sl_wrap(m, caption, width, 0, NULL, 0);
    int bh = n * m->lh + 2 * m->pad;
    if (n >= 1 << 20 || bh > 2 * P.h / 3 || n > SL_LAYOUT_MAX_LINES / 4)
        return false;
    char (*lines)[SL_HUD_TEXT_MAX] = malloc(sizeof *lines * (size_t)n);
    if (!lines)
        return false;
    sl_wrap(m, caption, width, 0, lines, n);
    /* At the top: the picture keeps the window's origin, where the
     * window draws it (lab_window.h's sl_window_picture). */
    L->caption = sl_box_make(P.x, P.y + P.h - bh, P.w, bh);
    L->picture = sl_box_make(P.x, P.y, P.w, P.h - bh);
    sl_layout_add_box(L, L->caption, SL_BOX_CAPTION);
    for (int i = 0; i < n; i++)
        sl_layout_add_line(L, m, P.x + m->pad, P.y + P.h - m->pad - i * m->lh, lines[i],
                           SL_INK_TEXT, SL_BOX_CAPTION);
    free(lines);
    return true;
}

/* --- the split ----------------------------------------------------------- */

/* The picture's smallest side when the side panel takes bw columns of
 * pixels on the right or bh rows at the top. */
static int pic_side(int w, int h)
{
    return w < h ? w : h;
}

/* The layout with the text at scale. */
static void layout_at(const sl_layout_in *in, float scale, sl_layout *L)
{
    memset(L, 0, sizeof *L);
    int W = in->w > 0 ? in->w : 0, H = in->h > 0 ? in->h : 0;
    L->w = W;
    L->h = H;
    const sl_lab *lab = in->lab;
    sl_text_metrics m = sl_text_metrics_for(scale);
    L->scale = m.scale;
    L->char_w = m.cw;
    L->line_h = m.lh;
    L->picture = sl_box_make(0, 0, W, H);
    /* The picture keeps at least a quarter of the window's smaller side,
     * and a useful size, or the side panel takes the whole window. */
    int min_pic = pic_side(W, H) / 4 > 80 ? pic_side(W, H) / 4 : 80;

    if (lab->ov.help) {
        sl_help_lay_out(L, &m, min_pic, in->help_page);
    } else if (lab->ov.glcalls && in->code && !lab->ov.compare) {
        int lines, widest;
        code_measure(in->code, &lines, &widest);
        /* What the text needs at the text scale: on a projector the panel
         * takes up to half the window so its text can grow too (the
         * panel draws at the largest scale its box holds, panel_draw.c). */
        const float s = m.scale < 1.0f ? 1.0f : m.scale;
        int need_w = widest * sl_code_cell_w(s) + (int)ceilf(2 * CODE_PAD * s);
        int need_h = (int)ceilf(((lines + CODE_INFO_LINES) * CODE_CELL_H + 2 * CODE_PAD) * s);
        /* The panel takes what its text needs, at most half the window
         * along the side it takes, so the picture keeps the other half;
         * of the two sides, the one that leaves the larger picture, then
         * the one that cuts less of the text. */
        int bw = need_w < W / 2 ? need_w : W / 2;
        int bh = need_h < H / 2 ? need_h : H / 2;
        int side_r = pic_side(W - bw, H), side_t = pic_side(W, H - bh);
        long cut_r = (long)(need_w - bw) * H + (long)(need_h > H ? need_h - H : 0) * bw;
        long cut_t = (long)(need_h - bh) * W + (long)(need_w > W ? need_w - W : 0) * bh;
        if (side_r > side_t || (side_r == side_t && cut_r <= cut_t)) {
            L->side = sl_box_make(W - bw, 0, bw, H);
            L->picture = sl_box_make(0, 0, W - bw, H);
        } else {
            L->side = sl_box_make(0, H - bh, W, bh);
            L->picture = sl_box_make(0, 0, W, H - bh);
        }
        L->code_hidden = need_h > L->side.h ? (need_h - L->side.h + CODE_CELL_H - 1) / CODE_CELL_H
                                            : 0;
        L->side_kind = SL_BOX_CODE;
        sl_layout_add_box(L, L->side, SL_BOX_CODE);
    }
    /* The caption before the HUD: the HUD yields.  A key's message that
     * is the caption (PgDn's) is not said twice. */
    sl_layout_in hin = *in;
    if (caption_place(L, &m, in->fig.caption)) {
        if (hin.fig.message && strcmp(hin.fig.message, in->fig.caption) == 0)
            hin.fig.message = NULL;
        hin.fig.caption = NULL;
    }
    if (lab->ov.hud)
        hud_place(L, &hin, &m);
}


/* Whether the layout shows any HUD line. */
static bool shows_hud(const sl_layout *L)
{
    for (int i = 0; i < L->nlines; i++)
        if (L->lines[i].kind == SL_BOX_HUD)
            return true;
    return false;
}

void sl_layout_make(const sl_layout_in *in, sl_layout *L)
{
    const sl_overlays *ov = &in->lab->ov;
    float asked = sl_text_scale(ov, in->w, in->h);
    layout_at(in, asked, L);
    /* A text scale the student chose (the > key, --text-scale) that
     * leaves the HUD no room at all in this window is shown at the
     * largest scale that has room, and the HUD says so: else every word
     * went at once, the key's own message too (seen: > at 400x300). */
    if (!ov->hud || ov->text_scale < 2 || shows_hud(L))
        return;
    for (int s = ov->text_scale - 1; s >= 1; s--) {
        char said[SL_HUD_TEXT_MAX];
        snprintf(said, sizeof said,
                 "text scale %d does not fit %dx%d: shown at %d (> for the next scale)",
                 ov->text_scale, in->w, in->h, s);
        sl_layout_in fit = *in;
        fit.fig.message = said;
        layout_at(&fit, (float)s, L);
        if (shows_hud(L))
            return;
    }
    layout_at(in, asked, L);
}
