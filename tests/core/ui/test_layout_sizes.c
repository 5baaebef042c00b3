/* test_layout_sizes.c - the help, a tour step, the code panel and the
 * exercise view laid out at 400x300, 600x600, 1280x960 and 1920x1080
 * with the automatic text scale: no box leaves the window, no two boxes
 * overlap, and no string is cut (what is drawn, joined line after line
 * and page after page, is its source text). */
#include "sl_test.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/formats/exercise_file.h"
#include "core/formats/tour_file.h"
#include "core/lab/exercise.h"
#include "core/lab/lab.h"
#include "core/lab/panel.h"
#include "core/lab/tour.h"
#include "core/ui/exercise_layout.h"
#include "core/ui/layout.h"

static const int sizes[4][2] = {{400, 300}, {600, 600}, {1280, 960}, {1920, 1080}};

static bool inside(sl_box in, sl_box out)
{
    return in.x >= out.x && in.y >= out.y && in.x + in.w <= out.x + out.w &&
           in.y + in.h <= out.y + out.h;
}

/* A line's ink as a box, measured with the face it is drawn in. */
static sl_box glyphs(const sl_layout *L, const sl_text_line *t)
{
    sl_font f = sl_font_at(SL_FACE_SANS, SL_FONT_EM_PX * L->scale);
    return sl_box_make(t->x, t->y - (int)ceilf(f.descent), sl_font_width(&f, t->text),
                       (int)ceilf(f.ascent + f.descent));
}

/* Boxes in the window, none overlapping, every line in a box. */
static void check_boxes(const sl_layout *L, const char *what)
{
    sl_box win = {0, 0, L->w, L->h};
    for (int i = 0; i < L->nboxes; i++) {
        if (!inside(L->boxes[i], win))
            fail_msg("%s at %dx%d: box %d leaves the window", what, L->w, L->h, i);
        for (int j = 0; j < i; j++)
            if (sl_box_overlap(L->boxes[i], L->boxes[j]))
                fail_msg("%s at %dx%d: boxes %d and %d overlap", what, L->w, L->h, i, j);
    }
    for (int i = 0; i < L->nlines; i++) {
        bool in = false;
        for (int j = 0; j < L->nboxes && !in; j++)
            in = inside(glyphs(L, &L->lines[i]), L->boxes[j]);
        if (!in)
            fail_msg("%s at %dx%d: '%s' is in no box", what, L->w, L->h, L->lines[i].text);
    }
}

static void layout(const sl_lab *lab, int w, int h, int page, const char *caption,
                   const char *code, sl_layout *L)
{
    sl_layout_in in;
    memset(&in, 0, sizeof in);
    in.lab = lab;
    in.w = w;
    in.h = h;
    in.fig.picture_ms = 2.5;
    in.fig.caption = caption;
    in.code = code;
    in.help_page = page;
    sl_layout_make(&in, L);
}

/* Appends s's words to a stream, one space between words. */
static void append_words(char *stream, size_t cap, const char *s)
{
    char copy[512];
    snprintf(copy, sizeof copy, "%s", s);
    for (char *save, *w = strtok_r(copy, " ", &save); w; w = strtok_r(NULL, " ", &save)) {
        if (strlen(stream) + strlen(w) + 2 >= cap)
            fail_msg("stream too long");
        if (stream[0])
            strcat(stream, " ");
        strcat(stream, w);
    }
}

/* The help: page after page, the key names drawn (cyan) are the table's
 * keys in order and the descriptions drawn (white, below the title) are
 * its descriptions in order, word for word. */
static void help_at_four_sizes(void **state)
{
    (void)state;
    sl_help_row rows[128];
    size_t n = sl_lab_help(rows, 128);
    static char want_k[8192], want_w[16384], got_k[8192], got_w[16384];
    want_k[0] = want_w[0] = '\0';
    for (size_t r = 0; r < n; r++) {
        append_words(want_k, sizeof want_k, rows[r].keys);
        append_words(want_w, sizeof want_w, rows[r].what);
    }
    static sl_layout L;
    for (int k = 0; k < 4; k++) {
        sl_lab lab;
        sl_lab_init(&lab);
        lab.ov.help = true;
        got_k[0] = got_w[0] = '\0';
        layout(&lab, sizes[k][0], sizes[k][1], 0, NULL, NULL, &L);
        int pages = L.help_pages;
        for (int pg = 0; pg < pages; pg++) {
            layout(&lab, sizes[k][0], sizes[k][1], pg, NULL, NULL, &L);
            check_boxes(&L, "help");
            assert_int_equal(L.help_hidden, 0);
            bool rows_began = false;
            for (int i = 0; i < L.nlines; i++) {
                const sl_text_line *t = &L.lines[i];
                if (t->kind != SL_BOX_HELP)
                    continue;
                if (t->ink == SL_INK_KEY) {
                    rows_began = true;
                    append_words(got_k, sizeof got_k, t->text);
                } else if (t->ink == SL_INK_TEXT && rows_began) {
                    append_words(got_w, sizeof got_w, t->text);
                }
            }
        }
        printf("%dx%d: the help in %d page(s)\n", sizes[k][0], sizes[k][1], pages);
        if (strcmp(got_k, want_k) != 0)
            fail_msg("%dx%d: the keys drawn differ from the table's", sizes[k][0], sizes[k][1]);
        if (strcmp(got_w, want_w) != 0)
            fail_msg("%dx%d: the descriptions drawn differ from the table's:\n%s\n%s",
                     sizes[k][0], sizes[k][1], got_w, want_w);
    }
}

/* The tour's longest caption and its first: the band's lines joined are
 * the caption. */
static void tour_step_at_four_sizes(void **state)
{
    (void)state;
    char err[512];
    sl_tour *t = sl_tour_load_file(SL_SOURCE_DIR "/tours/lecture10.ini", err, sizeof err);
    if (!t)
        fail_msg("%s", err);
    int longest = 1;
    for (int s = 1; s <= sl_tour_count(t); s++)
        if (strlen(sl_tour_step_caption(t, s)) > strlen(sl_tour_step_caption(t, longest)))
            longest = s;
    static sl_layout L;
    const int steps[2] = {1, longest};
    for (int k = 0; k < 4; k++)
        for (int j = 0; j < 2; j++) {
            sl_lab lab;
            sl_lab_init(&lab);
            lab.tour = t;
            assert_true(sl_tour_apply(t, steps[j], &lab));
            const char *cap = sl_tour_caption(&lab);
            layout(&lab, sizes[k][0], sizes[k][1], 0, cap, NULL, &L);
            check_boxes(&L, "tour step");
            static char got[4096];
            got[0] = '\0';
            for (int i = 0; i < L.nlines; i++)
                if (L.lines[i].kind == SL_BOX_CAPTION)
                    append_words(got, sizeof got, L.lines[i].text);
            static char want[4096];
            want[0] = '\0';
            append_words(want, sizeof want, cap);
            if (strcmp(got, want) != 0)
                fail_msg("%dx%d step %d: the caption shows as '%s'", sizes[k][0], sizes[k][1],
                         steps[j], got);
        }
    sl_tour_free(t);
}

/* The code panel: beside the picture, its box in the window; every line
 * it places inside the box, and the hint under the code whole. */
static void panel_at_four_sizes(void **state)
{
    (void)state;
    static sl_layout L;
    static sl_panel_view v;
    for (int k = 0; k < 4; k++) {
        sl_lab lab;
        sl_lab_init(&lab);
        lab.ov.glcalls = true;
        sl_panel p;
        assert_true(sl_panel_build(&lab, 600, 600, &p));
        layout(&lab, sizes[k][0], sizes[k][1], 0, NULL, p.text, &L);
        check_boxes(&L, "panel");
        assert_int_equal(L.side_kind, SL_BOX_CODE);
        sl_box b = L.side;
        float s = L.scale;
        int cell = sl_code_cell_w(s), lh = (int)(SL_HUD_GLYPH_H * s + 0.5f), pad = (int)(6 * s);
        sl_panel_place(&p, &lab, b.x, b.y, b.w, b.h, cell, lh, pad, &v);
        for (int i = 0; i < v.nlines; i++) {
            const sl_panel_line *l = &v.lines[i];
            sl_box g = sl_box_make(l->x, l->y - lh / 4, l->len * cell, lh);
            if (!inside(g, b))
                fail_msg("%dx%d: a panel line leaves its box", sizes[k][0], sizes[k][1]);
        }
        assert_false(v.info_cut);
        /* No code cut: the rows drawn, joined per line, are the lines. */
        const sl_panel_layout *pl = &v.layout;
        assert_true(pl->rows > 0);
        for (int r = 0; r < pl->rows; r++) {
            bool starts_line = r == 0 || pl->row_line[r - 1] != pl->row_line[r];
            int expect = starts_line ? 0 : pl->row_col[r - 1] + pl->row_len[r - 1];
            if (pl->row_col[r] != expect)
                fail_msg("%dx%d: line %d's row %d starts at column %d, not %d", sizes[k][0],
                         sizes[k][1], pl->row_line[r], r, pl->row_col[r], expect);
            bool ends_line = r + 1 == pl->rows || pl->row_line[r + 1] != pl->row_line[r];
            const char *src = p.text;
            for (int i = 0; i < pl->row_line[r]; i++)
                src = strchr(src, '\n') + 1;
            int len = (int)(strchr(src, '\n') ? strchr(src, '\n') - src : (long)strlen(src));
            if (ends_line && pl->row_col[r] + pl->row_len[r] != len)
                fail_msg("%dx%d: line %d is cut at column %d of %d", sizes[k][0], sizes[k][1],
                         pl->row_line[r], pl->row_col[r] + pl->row_len[r], len);
        }
        static char got[1024], want[1024];
        got[0] = want[0] = '\0';
        for (int i = 0; i < SL_PANEL_INFO_LINES; i++)
            append_words(got, sizeof got, v.info[i]);
        append_words(want, sizeof want, "Tab picks a number, Up/Down change it (Shift: finely); "
                                        "or drag it up and down");
        if (strcmp(got, want) != 0)
            fail_msg("%dx%d: the panel's hint is '%s'", sizes[k][0], sizes[k][1], got);
        sl_panel_free(&p);
    }
}

/* The exercise view: its bands and pictures in the window and apart, each
 * line in the view, and the caption whole where the view says it shows. */
static void exercise_view_at_four_sizes(void **state)
{
    (void)state;
    char err[512] = "";
    sl_exercises *x = sl_exercises_load_file(SL_SOURCE_DIR "/exercises/lecture10.ini", err,
                                             sizeof err);
    if (!x)
        fail_msg("%s", err);
    static sl_exercise_layout E;
    for (int k = 0; k < 4; k++)
        for (int e = 1; e <= sl_exercises_count(x); e++) {
            int w = sizes[k][0], h = sizes[k][1];
            sl_lab lab;
            sl_lab_init(&lab);
            lab.exercises = x;
            assert_true(sl_exercise_apply(x, e, &lab));
            sl_exercise_layout_make(&lab, NULL, 0, 0, w, h, sl_text_scale_auto(w, h), &E);
            sl_box win = {0, 0, w, h};
            sl_box parts[4] = {E.above, E.below, E.picture[0], E.picture[1]};
            for (int i = 0; i < 4; i++) {
                if (!inside(parts[i], win))
                    fail_msg("%dx%d exercise %d: part %d leaves the window", w, h, e, i);
                for (int j = 0; j < i; j++)
                    if (sl_box_overlap(parts[i], parts[j]))
                        fail_msg("%dx%d exercise %d: parts %d and %d overlap", w, h, e, i, j);
            }
            sl_font f = sl_font_at(SL_FACE_SANS, SL_FONT_EM_PX * E.scale);
            for (int i = 0; i < E.nlines; i++) {
                const sl_exercise_line *l = &E.lines[i];
                /* The ink's rows: the tallest and deepest glyphs'. */
                sl_box g = sl_box_make(l->x, l->y - (int)ceilf(f.ink_bottom),
                                       sl_font_width(&f, l->text),
                                       (int)ceilf(f.ink_bottom + f.ink_top));
                if (!inside(g, win) || !inside(l->back, win))
                    fail_msg("%dx%d exercise %d: '%s' leaves the window", w, h, e, l->text);
            }
            const char *cap = sl_exercise_caption(&lab);
            if (cap && sl_exercise_layout_shows(&E, cap)) {
                static char got[4096], want[4096];
                got[0] = want[0] = '\0';
                for (int i = 0; i < E.nlines; i++)
                    if (E.lines[i].ink == SL_EXERCISE_INK_CAPTION)
                        append_words(got, sizeof got, E.lines[i].text);
                append_words(want, sizeof want, cap);
                if (strcmp(got, want) != 0)
                    fail_msg("%dx%d exercise %d: the caption shows as '%s'", w, h, e, got);
            } else if (cap && (k == 1 || k == 2)) {
                fail_msg("%dx%d exercise %d: the caption is not shown whole", w, h, e);
            }
        }
    sl_exercises_free(x);
}

static const struct CMUnitTest layout_sizes_tests[] = {
    cmocka_unit_test(help_at_four_sizes),
    cmocka_unit_test(tour_step_at_four_sizes),
    cmocka_unit_test(panel_at_four_sizes),
    cmocka_unit_test(exercise_view_at_four_sizes),
};

SL_TEST_MAIN(layout_sizes_tests)
