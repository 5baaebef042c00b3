/* help_layout.c - the help in columns beside the picture (see help_layout.h). */
#include "core/ui/help_layout.h"

#include <stdio.h>
#include <string.h>

#include "core/lab/lab.h"

static int side_of(int w, int h)
{
    return w < h ? w : h;
}

/* --- the help ------------------------------------------------------------ */

#define HELP_MAX_ROWS 96
#define HELP_KEYS_MAX 8 /* key names wrap beyond this */
#define HELP_GAP 3       /* characters between columns */

typedef struct help_rows {
    sl_help_row rows[HELP_MAX_ROWS];
    const sl_text_metrics *m; /* the face the widths are measured in */
    int n;
    int kw, ww_max, ww_min;
} help_rows;

static void help_collect(help_rows *h, const sl_text_metrics *m)
{
    h->m = m;
    h->n = (int)sl_lab_help(h->rows, HELP_MAX_ROWS);
    int kmax = 0, kword = 0, wmax = 0, wword = 0;
    for (int i = 0; i < h->n; i++) {
        int kl = sl_text_cells(m, h->rows[i].keys), wl = sl_text_cells(m, h->rows[i].what);
        kmax = kl > kmax ? kl : kmax;
        wmax = wl > wmax ? wl : wmax;
        int a = sl_longest_word(m, h->rows[i].keys), b = sl_longest_word(m, h->rows[i].what);
        kword = a > kword ? a : kword;
        wword = b > wword ? b : wword;
    }
    /* Most keys are a character or two: a narrow key column leaves the
     * room to the descriptions, and the few long lists ("S-Left S-Right
     * S-Up S-Down") take a line per name. */
    h->kw = kmax < HELP_KEYS_MAX ? kmax : HELP_KEYS_MAX;
    if (h->kw > kword)
        h->kw = kword;
    h->ww_max = wmax;
    h->ww_min = wword > 10 ? wword : 10;
    if (h->ww_min > h->ww_max)
        h->ww_min = h->ww_max;
}

static int help_row_height(const help_rows *h, int i, int ww)
{
    int a = sl_wrap(h->m, h->rows[i].keys, h->kw * h->m->cw, 0, NULL, 0);
    int b = sl_wrap(h->m, h->rows[i].what, ww * h->m->cw, 1, NULL, 0);
    return a > b ? a : b;
}

/* Rows placed greedily into ncols columns of at most max_rows lines each:
 * how many rows fit (all of them when they do), and the tallest column. */
static int help_fill_from(const help_rows *h, int first, int ww, int ncols, int max_rows,
                          int *tallest, int *col_of)
{
    int col = 0, used = 0, placed = 0;
    *tallest = 0;
    for (int i = first; i < h->n; i++) {
        int rh = help_row_height(h, i, ww);
        if (used + rh > max_rows) {
            col++;
            used = 0;
        }
        if (col >= ncols || rh > max_rows)
            break;
        if (col_of)
            col_of[i] = col;
        used += rh;
        placed++;
        *tallest = used > *tallest ? used : *tallest;
    }
    return placed;
}

static int help_fill(const help_rows *h, int ww, int ncols, int max_rows, int *tallest, int *col_of)
{
    return help_fill_from(h, 0, ww, ncols, max_rows, tallest, col_of);
}

static int help_width_px(const help_rows *h, const sl_text_metrics *m, int ncols, int ww)
{
    return 2 * m->pad + (ncols * (h->kw + 1 + ww) + (ncols - 1) * HELP_GAP) * m->cw;
}

typedef struct help_plan {
    int ncols, ww, rows; /* lines per column below the title */
    int first;           /* the first help row shown (a page's) */
    int placed;          /* help rows shown */
    int bw, bh;          /* the box */
    int title;           /* lines of the title */
    const char *hint;    /* the last line when rows are left out, else NULL */
} help_plan;

/* The one-page title, for the arrangements that show every row. */
static const char help_title[] = "keys, page 1/1: h closes";

static int chars_in(int bw, const sl_text_metrics *m)
{
    return (bw - 2 * m->pad) / m->cw;
}

/* The narrowest arrangement that shows every row within bw_max x bh_max. */
static bool help_narrowest(const help_rows *h, const sl_text_metrics *m, int bw_max, int bh_max,
                           help_plan *best)
{
    int lines = (bh_max - 2 * m->pad) / m->lh;
    bool found = false;
    for (int nc = 1; nc <= 8; nc++) {
        for (int ww = h->ww_min; ww <= h->ww_max; ww++) {
            int bw = help_width_px(h, m, nc, ww);
            if (bw > bw_max || (found && bw >= best->bw))
                break;
            int t = sl_wrap(m, help_title, chars_in(bw, m) * m->cw, 2, NULL, 0), tallest;
            if (lines - t > 0 && help_fill(h, ww, nc, lines - t, &tallest, NULL) == h->n) {
                help_plan p = {nc, ww, tallest, 0, h->n, bw, (tallest + t) * m->lh + 2 * m->pad,
                               t, NULL};
                *best = p;
                found = true;
                break; /* a wider ww is only wider */
            }
        }
    }
    return found;
}

/* The lowest arrangement that shows every row within bw_max x bh_max. */
static bool help_lowest(const help_rows *h, const sl_text_metrics *m, int bw_max, int bh_max,
                        help_plan *best)
{
    int lines = (bh_max - 2 * m->pad) / m->lh;
    bool found = false;
    for (int nc = 1; nc <= 8; nc++) {
        for (int ww = h->ww_max; ww >= h->ww_min; ww--) {
            int bw = help_width_px(h, m, nc, ww);
            if (bw > bw_max)
                continue;
            int t = sl_wrap(m, help_title, chars_in(bw, m) * m->cw, 2, NULL, 0), tallest;
            if (lines - t <= 0 || help_fill(h, ww, nc, lines - t, &tallest, NULL) != h->n)
                break; /* a narrower ww only adds lines */
            /* The fewest lines per column that still hold every row. */
            int lo = 1, hi = tallest;
            while (lo < hi) {
                int mid = (lo + hi) / 2, tt;
                if (help_fill(h, ww, nc, mid, &tt, NULL) == h->n)
                    hi = mid;
                else
                    lo = mid + 1;
            }
            help_fill(h, ww, nc, lo, &tallest, NULL);
            int bh = (tallest + t) * m->lh + 2 * m->pad;
            if (!found || bh < best->bh || (bh == best->bh && bw < best->bw)) {
                help_plan p = {nc, ww, tallest, 0, h->n, bw, bh, t, NULL};
                *best = p;
                found = true;
            }
            break;
        }
    }
    return found;
}

/* The hint that says how to see the rest: the longest whose words fit a
 * line of width characters in at most two lines. */
static const char *help_hint(const sl_text_metrics *m, int width)
{
    float scale = m->scale;
    const char *hints[3] = {scale > 1.0f ? "more keys: resize, or --text-scale 1 (the > key)"
                                         : "more keys: a larger window shows them",
                            "more: resize", "more"};
    for (int i = 0; i < 3; i++)
        if (sl_longest_word(m, hints[i]) <= width &&
            sl_wrap(m, hints[i], width * m->cw, 2, NULL, 0) <= 2)
            return hints[i];
    return NULL;
}

/* Whatever shows the most rows in bw_max x bh_max, with the hint. */
static void help_most(const help_rows *h, const sl_text_metrics *m, int bw_max, int bh_max,
                      help_plan *best)
{
    int width = chars_in(bw_max, m), lines = (bh_max - 2 * m->pad) / m->lh;
    const char *hint = help_hint(m, width);
    int t = sl_longest_word(m, help_title) <= width
                ? sl_wrap(m, help_title, width * m->cw, 2, NULL, 0)
                : 0;
    int k = hint ? sl_wrap(m, hint, width * m->cw, 2, NULL, 0) : 0;
    int rows = lines - t - k;
    help_plan none = {1, h->ww_min, 0, 0, 0, bw_max, bh_max, t, hint};
    *best = none;
    for (int nc = 1; nc <= 8 && rows > 0; nc++) {
        for (int ww = h->ww_max; ww >= h->ww_min; ww--) {
            if (help_width_px(h, m, nc, ww) > bw_max)
                continue;
            int tallest, placed = help_fill(h, ww, nc, rows, &tallest, NULL);
            if (placed > best->placed) {
                help_plan p = {nc, ww, rows, 0, placed, bw_max, bh_max, t, hint};
                *best = p;
            }
        }
    }
    if (t + k > lines) {
        /* No room for a row: the hint alone says how to see them. */
        best->title = 0;
        if (k > lines)
            best->hint = NULL;
    }
}

/* The title of page i of n (from 0): the keys that page on. */
static void page_title(int i, int n, char *buf, size_t len)
{
    if (n <= 1)
        snprintf(buf, len, "keys, page 1/1: h closes");
    else if (i + 1 < n)
        snprintf(buf, len, "keys, page %d/%d: h or PgDn next, PgUp back", i + 1, n);
    else
        snprintf(buf, len, "keys, page %d/%d: h closes, PgUp back", i + 1, n);
}

static void help_place(sl_layout *L, const help_rows *h, const sl_text_metrics *m,
                       const help_plan *p, sl_box area, const char *title)
{
    int col_of[HELP_MAX_ROWS];
    int tallest, width = chars_in(area.w, m);
    help_fill_from(h, p->first, p->ww, p->ncols, p->rows, &tallest, col_of);
    int x0 = area.x + m->pad, top = area.y + area.h - m->pad;
    char tl[4][SL_HUD_TEXT_MAX];
    int nt = p->title ? sl_wrap(m, title, width * m->cw, 2, tl, 4) : 0;
    nt = nt < p->title ? nt : p->title;
    for (int r = 0; r < nt && r < 4; r++)
        sl_layout_add_line(L, m, x0, top - r * m->lh, tl[r], SL_INK_TEXT, SL_BOX_HELP);
    int col = -1, slot = 0;
    for (int i = p->first; i < p->first + p->placed; i++) {
        if (col_of[i] != col) {
            col = col_of[i];
            slot = p->title;
        }
        int cx = x0 + col * (h->kw + 1 + p->ww + HELP_GAP) * m->cw;
        char kl[8][SL_HUD_TEXT_MAX], wl[8][SL_HUD_TEXT_MAX];
        int nk = sl_wrap(m, h->rows[i].keys, h->kw * m->cw, 0, kl, 8);
        int nw = sl_wrap(m, h->rows[i].what, p->ww * m->cw, 1, wl, 8);
        int rows = nk > nw ? nk : nw;
        for (int r = 0; r < rows && r < 8; r++) {
            int st = top - (slot + r) * m->lh;
            if (r < nk)
                sl_layout_add_line(L, m, cx, st, kl[r], SL_INK_KEY, SL_BOX_HELP);
            if (r < nw)
                sl_layout_add_line(L, m, cx + (h->kw + 1) * m->cw, st, wl[r], SL_INK_TEXT,
                                   SL_BOX_HELP);
        }
        slot += rows;
    }
    if (p->hint && p->placed < h->n) {
        char lines[2][SL_HUD_TEXT_MAX];
        int n = sl_wrap(m, p->hint, width * m->cw, 2, lines, 2);
        for (int r = 0; r < n && r < 2; r++)
            sl_layout_add_line(L, m, x0, top - (p->title + p->rows + r) * m->lh, lines[r],
                               SL_INK_MESSAGE, SL_BOX_HELP);
    }
}

/* The rows split into pages of the area, in the fewest pages: for each
 * number of columns, the widest descriptions that fit.  starts[i] is the
 * first row of page i.  False when a row is taller than a page. */
static bool help_paged(const help_rows *h, const sl_text_metrics *m, sl_box area, int *starts,
                       int *npages, help_plan *plan)
{
    char longest[SL_HUD_TEXT_MAX];
    page_title(98, 99, longest, sizeof longest);
    int width = chars_in(area.w, m), lines = (area.h - 2 * m->pad) / m->lh;
    if (sl_longest_word(m, longest) > width)
        return false;
    int t = sl_wrap(m, longest, width * m->cw, 2, NULL, 0), rows = lines - t;
    if (rows < 1)
        return false;
    int best = HELP_MAX_ROWS + 1;
    for (int nc = 1; nc <= 8; nc++) {
        for (int ww = h->ww_max; ww >= h->ww_min; ww--) {
            if (help_width_px(h, m, nc, ww) > area.w)
                continue;
            int st[HELP_MAX_ROWS + 1], np = 0, first = 0, tallest;
            bool ok = true;
            while (first < h->n && ok) {
                int placed = help_fill_from(h, first, ww, nc, rows, &tallest, NULL);
                ok = placed > 0;
                st[np++] = first;
                first += placed;
            }
            if (ok && np < best) {
                best = np;
                memcpy(starts, st, sizeof st[0] * (size_t)np);
                help_plan p = {nc, ww, rows, 0, 0, area.w, area.h, t, NULL};
                *plan = p;
            }
            break; /* narrower descriptions only take more lines */
        }
    }
    if (best > HELP_MAX_ROWS)
        return false;
    *npages = best;
    starts[best] = h->n;
    return true;
}

bool sl_help_lay_out(sl_layout *L, const sl_text_metrics *m, int min_pic, int page)
{
    int W = L->w, H = L->h;
    help_rows rows;
    help_rows *hr = &rows;
    help_collect(hr, m);
    char title[SL_HUD_TEXT_MAX];
    page_title(0, 1, title, sizeof title);
    L->help_pages = 1;
    L->help_page = 0;
    L->help_hidden = 0;
    /* Every row at once beside the picture when the picture keeps two
     * fifths of the window's smaller side; else pages beside a picture
     * two fifths of the window wide (or high), so the picture stays in
     * view at every size (seen: at 600x600 the help hid the sphere). */
    int keep = 2 * side_of(W, H) / 5 > min_pic ? 2 * side_of(W, H) / 5 : min_pic;
    help_plan right, top;
    bool ok_r = help_narrowest(hr, m, W, H, &right);
    bool ok_t = help_lowest(hr, m, W, H, &top);
    int side_r = ok_r ? side_of(W - right.bw, H) : -1;
    int side_t = ok_t ? side_of(W, H - top.bh) : -1;
    if (side_r >= keep && side_r >= side_t) {
        L->side = sl_box_make(W - right.bw, 0, right.bw, H);
        L->picture = sl_box_make(0, 0, W - right.bw, H);
        help_place(L, hr, m, &right, L->side, title);
    } else if (side_t >= keep) {
        L->side = sl_box_make(0, H - top.bh, W, top.bh);
        L->picture = sl_box_make(0, 0, W, H - top.bh);
        help_place(L, hr, m, &top, L->side, title);
    } else {
        int starts[HELP_MAX_ROWS + 1], np = 0;
        help_plan pp;
        int pic_w = W >= H ? (2 * W / 5 > keep ? 2 * W / 5 : keep) : W;
        int pic_h = W >= H ? H : (2 * H / 5 > keep ? 2 * H / 5 : keep);
        sl_box beside = W >= H ? sl_box_make(pic_w, 0, W - pic_w, H)
                               : sl_box_make(0, pic_h, W, H - pic_h);
        if (help_paged(hr, m, beside, starts, &np, &pp)) {
            L->side = beside;
            L->picture = sl_box_make(0, 0, pic_w, pic_h);
        } else if (help_paged(hr, m, sl_box_make(0, 0, W, H), starts, &np, &pp)) {
            /* Too small for pages beside the picture: they take the
             * window until h closes them. */
            L->side = sl_box_make(0, 0, W, H);
            L->picture = sl_box_make(0, 0, 0, 0);
        } else {
            /* Not even one row a page: what fits, and how to see more. */
            help_plan most;
            help_most(hr, m, W, H, &most);
            L->side = sl_box_make(0, 0, W, H);
            L->picture = sl_box_make(0, 0, 0, 0);
            help_place(L, hr, m, &most, L->side, title);
            L->help_hidden = hr->n - most.placed;
            np = 0;
        }
        if (np > 0) {
            int pg = page < 0 ? 0 : page >= np ? np - 1 : page;
            pp.first = starts[pg];
            pp.placed = starts[pg + 1] - starts[pg];
            page_title(pg, np, title, sizeof title);
            help_place(L, hr, m, &pp, L->side, title);
            L->help_pages = np;
            L->help_page = pg;
        }
    }
    L->side_kind = SL_BOX_HELP;
    sl_layout_add_box(L, L->side, SL_BOX_HELP);
    return L->help_hidden == 0;
}
