/*
 * test_hud.c - the window's overlays laid out (hud.h), headless: nothing
 * covers the sphere's disc or another overlay at any of the sizes a
 * student tried, the text is large enough on a projector, the help never
 * cuts a word, and the HUD says what the picture is.
 *
 * Over 500 lines: one layout's cases at every window size a student tried,
 * each a test of its own so that ctest names the one that broke.
 */
#include "core/light/reference.h"
#include "sl_test.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gl/compare.h"
#include "core/ui/cell_label.h"
#include "core/ui/heat_labels.h"
#include "core/ui/layout.h"
#include "core/lab/lab.h"
#include "core/lab/plate.h"
#include "core/lab/tour.h"
#include "core/formats/tour_file.h"
#include "core/scene/scene.h"

static const int sizes[][2] = {{300, 300}, {600, 600}, {1280, 960}, {1500, 300}, {300, 900},
                               {240, 200}, {1200, 420}, {2000, 1}};
#define NSIZES ((int)(sizeof sizes / sizeof sizes[0]))

/* The compare grid is the renderer's (compare.c); the layout avoids it. */
static sl_box cell_of(int w, int h, int n, int i)
{
    sl_rect r = sl_compare_cell(w, h, n, i);
    sl_box b = {r.x, r.y, r.w, r.h};
    return b;
}

/* A GL-call panel of the usual length: 34 lines, the longest 56 characters. */
static const char *code_text(void)
{
    static char buf[4096];
    if (!buf[0]) {
        strcat(buf, "glViewport(0, 0, 600, 600);\nglMatrixMode(GL_PROJECTION);\n");
        for (int i = 0; i < 16; i++)
            strcat(buf, "GLfloat light0_position[] = {0.0, 0.0, 1.0, 0.0};\n"
                        "glLightfv(GL_LIGHT0, GL_POSITION, light0_position);\n");
        strcat(buf, "/* 320 triangles, sphere normals */");
    }
    return buf;
}

static int help_page; /* the page make() lays the help out at */

/* The material plate's cells, as lab_window.c keeps them: plate.h's
 * layout for the picture's cell (drawn at the window's origin, its HUD's
 * rows kept below the grid), set by make() when lab->ov.plate and read by
 * check(). */
static sl_box plate_keep[SL_PLATE_MAX];
static int plate_nkeep;

static void keep_the_plate(const sl_lab *lab, int win_w, int win_h, int w, int h)
{
    float scale = sl_text_scale(&lab->ov, win_w, win_h);
    int char_w, line_h, descent;
    sl_plate_font(scale, &char_w, &line_h, &descent);
    sl_plate_layout p;
    sl_plate_layout_make(w, h, lab->ov.hud ? sl_plate_hud_rows(scale) : 0, char_w, line_h,
                         descent, 0, &p);
    plate_nkeep = 0;
    for (int i = 0; i < p.count && i < SL_PLATE_MAX; i++) {
        const sl_plate_cell *c = &p.cells[i];
        plate_keep[plate_nkeep++] = (sl_box){c->x, c->y, c->w, c->h};
    }
}

static sl_layout *make(const sl_lab *lab, int w, int h, const sl_hud_figures *fig)
{
    static sl_layout L;
    plate_nkeep = 0;
    if (lab->ov.plate) {
        /* The window lays out with the last frame's plate: the picture's
         * cell of a layout without it, then the layout that keeps it. */
        sl_lab bare = *lab;
        bare.ov.plate = false;
        sl_layout *first = make(&bare, w, h, fig);
        keep_the_plate(lab, w, h, first->picture.w, first->picture.h);
    }
    sl_layout_in in;
    memset(&in, 0, sizeof in);
    in.keep = plate_keep;
    in.nkeep = plate_nkeep;
    in.help_page = help_page;
    in.lab = lab;
    in.w = w;
    in.h = h;
    if (fig)
        in.fig = *fig;
    else
        in.fig.picture_ms = 2.5;
    in.code = lab->ov.glcalls ? code_text() : NULL;
    in.ncells = sl_compare_cell_count(lab);
    in.cell = cell_of;
    in.label = sl_compare_cell_label;
    sl_layout_make(&in, &L);
    return &L;
}

/* The disc of the sphere, computed here from the projection: radius 1 in
 * a view of +-1.5 on the cell's smaller side. */
static bool meets_disc(sl_box b, sl_box cell)
{
    if (b.w <= 0 || b.h <= 0 || cell.w <= 0 || cell.h <= 0)
        return false;
    double cx = cell.x + cell.w / 2.0, cy = cell.y + cell.h / 2.0;
    double r = (cell.w < cell.h ? cell.w : cell.h) / 3.0;
    double nx = fmax(b.x, fmin(cx, b.x + b.w)), ny = fmax(b.y, fmin(cy, b.y + b.h));
    return (nx - cx) * (nx - cx) + (ny - cy) * (ny - cy) < r * r;
}

static bool overlap(sl_box a, sl_box b)
{
    return a.w > 0 && a.h > 0 && b.w > 0 && b.h > 0 && a.x < b.x + b.w && b.x < a.x + a.w &&
           a.y < b.y + b.h && b.y < a.y + a.h;
}

static bool inside(sl_box in, sl_box out)
{
    return in.x >= out.x && in.y >= out.y && in.x + in.w <= out.x + out.w &&
           in.y + in.h <= out.y + out.h;
}

/* A text line's glyphs as a box. */
static sl_box glyphs_of(const sl_layout *L, const sl_text_line *t)
{
    /* The width the prose face draws it at (font.h), measured apart from
     * the layout's own sums. */
    sl_font f = sl_font_at(SL_FACE_SANS, SL_FONT_EM_PX * L->scale);
    int px = (int)ceilf(sl_font_width_n(&f, t->text, strlen(t->text)));
    sl_box b = {t->x, t->y - (int)lroundf(SL_HUD_DESCENT * L->scale), px,
                (int)lroundf(SL_HUD_GLYPH_H * L->scale)};
    return b;
}

/* The index of the HUD's first line (the mode line), or -1. */
static int first_hud_line(const sl_layout *L)
{
    for (int i = 0; i < L->nlines; i++)
        if (L->lines[i].kind == SL_BOX_HUD)
            return i;
    return -1;
}

/* Every rule of hud.h for one layout; what names the case in a failure. */
static void check(const sl_lab *lab, const sl_layout *L, const char *what)
{
    sl_box win = {0, 0, L->w, L->h};
    char where[160];
    snprintf(where, sizeof where, "%s at %dx%d", what, L->w, L->h);
    if (!inside(L->picture, win) || !inside(L->side, win) || overlap(L->picture, L->side))
        fail_msg("%s: picture cell %d,%d %dx%d and side %d,%d %dx%d", where, L->picture.x,
                 L->picture.y, L->picture.w, L->picture.h, L->side.x, L->side.y, L->side.w,
                 L->side.h);
    for (int i = 0; i < L->nboxes; i++) {
        sl_box b = L->boxes[i];
        if (!inside(b, win))
            fail_msg("%s: box %d outside the window", where, i);
        for (int j = 0; j < i; j++)
            if (overlap(b, L->boxes[j]))
                fail_msg("%s: boxes %d and %d overlap", where, i, j);
        if (L->box_kind[i] != SL_BOX_HUD) {
            if (overlap(b, L->picture))
                fail_msg("%s: the side panel covers the picture's cell", where);
            continue;
        }
        if (!inside(b, L->picture))
            fail_msg("%s: a HUD box leaves the picture's cell", where);
        if (lab->ov.compare) {
            /* The lab's compare set: its cells and their labels. */
            int nm = sl_compare_cell_count(lab);
            for (int c = 0; c < nm; c++) {
                sl_box cell = cell_of(L->picture.w, L->picture.h, nm, c);
                cell.x += L->picture.x;
                cell.y += L->picture.y;
                /* Each cell's label: compare.c draws it at the top-left,
                 * on a panel within 24 pixels of the top. */
                char text[96];
                sl_compare_cell_label(lab, c, text, sizeof text);
                const sl_mode_info *cmi = sl_mode_at(sl_compare_cell_mode(lab, c));
                sl_cell_label cl;
                /* At the state's text scale, as compare.c draws them
                 * (the HUD's may be smaller: a scale too large for it). */
                sl_cell_label_make(cell.x, cell.y, cell.w, cell.h, text,
                                   cmi && cmi->view == SL_VIEW_ERROR,
                                   sl_text_scale(&lab->ov, L->w, L->h), &cl);
                sl_box label = cl.panel;
                if (meets_disc(b, cell))
                    fail_msg("%s: HUD box %d,%d %dx%d covers cell %d's sphere", where, b.x, b.y,
                             b.w, b.h, c);
                if (overlap(b, label))
                    fail_msg("%s: HUD box covers cell %d's label", where, c);
                sl_box bar = {cell.x + cell.w - SL_HEAT_BAR_PX, cell.y, SL_HEAT_BAR_PX, cell.h};
                const sl_mode_info *mi = sl_mode_at(sl_compare_cell_mode(lab, c));
                if (mi && mi->view == SL_VIEW_ERROR && cell.w >= 4 * SL_HEAT_BAR_PX &&
                    overlap(b, bar))
                    fail_msg("%s: HUD box covers the error cell's colour bar", where);
            }
        } else if (lab->ov.plate) {
            /* The plate draws instead of the sphere: its cells are
             * what the HUD must leave alone. */
            for (int k = 0; k < plate_nkeep; k++)
                if (overlap(b, plate_keep[k]))
                    fail_msg("%s: HUD box %d,%d %dx%d covers the plate's cell %d", where,
                             b.x, b.y, b.w, b.h, k);
        } else if (meets_disc(b, L->picture)) {
            fail_msg("%s: HUD box %d,%d %dx%d covers the sphere", where, b.x, b.y, b.w, b.h);
        }

    }
    /* The HUD never wraps a line but a message (a continuation starts
     * with two spaces), and says "more" only when it left a line out. */
    for (int i = 0; i < L->nlines; i++) {
        const sl_text_line *t = &L->lines[i];
        if (t->kind != SL_BOX_HUD)
            continue;
        /* A message wraps; so may, in a tiny cell, the short mode line
         * and the short hint (dim). */
        if (strncmp(t->text, "  ", 2) == 0 && t->ink != SL_INK_MESSAGE &&
            t->ink != SL_INK_DIM && i > 0 &&
            strncmp(L->lines[i - 1].text, "  ", 2) != 0 && L->lines[i - 1].kind == SL_BOX_HUD &&
            i - 1 != first_hud_line(L))
            fail_msg("%s: the HUD wraps a line into '%s'", where, t->text);
        if (strncmp(t->text, "more", 4) == 0 && L->hud_hidden == 0)
            fail_msg("%s: the HUD says '%s' with nothing left out", where, t->text);
    }
    for (int i = 0; i < L->nlines; i++) {
        sl_box g = glyphs_of(L, &L->lines[i]);
        bool in_a_box = false;
        for (int j = 0; j < L->nboxes && !in_a_box; j++)
            in_a_box = inside(g, L->boxes[j]);
        if (!in_a_box)
            fail_msg("%s: line '%s' at %d,%d is outside every box", where, L->lines[i].text,
                     g.x, g.y);
    }
}

static void lab_with(sl_lab *lab, bool help, bool code, bool compare)
{
    sl_lab_init(lab);
    lab->s.mode = SL_MODE_SUBDIVIDE;
    lab->s.depth = 7;
    lab->ov.help = help;
    lab->ov.glcalls = code;
    lab->ov.compare = compare;
}

static void overlays_never_cover_the_sphere_or_each_other(void **state)
{
    (void)state;
    sl_error_figures e = {1.25, 12, 40.1, 0.9, 7, 1000, 420, 31000};
    sl_hud_figures busy = {3.5, "depth is at its cap", "depth 7 mesh built once in 966 ms", &e,
                           "depth 4: silhouette 0.31 px, interior rmse 0.82 (auto)", NULL, NULL, NULL};
    for (int s = 0; s < NSIZES; s++) {
        int w = sizes[s][0], h = sizes[s][1];
        for (int c = 0; c < 16; c++) {
            sl_lab lab;
            lab_with(&lab, c & 1, c & 2, c & 4);
            char what[64];
            snprintf(what, sizeof what, "help %d code %d compare %d busy %d", c & 1, !!(c & 2),
                     !!(c & 4), !!(c & 8));
            check(&lab, make(&lab, w, h, c & 8 ? &busy : NULL), what);
            lab.ov.text_scale = 4;
            check(&lab, make(&lab, w, h, c & 8 ? &busy : NULL), what);
        }
    }
}

/* The first thing the HUD says is always shown, at the sizes the student
 * tried and the window tests' 240x200: the layout does not give up on it. */
static void the_hud_shows_at_every_size(void **state)
{
    (void)state;
    for (int s = 0; s < 6; s++) {
        sl_lab lab;
        lab_with(&lab, false, false, false);
        const sl_layout *L = make(&lab, sizes[s][0], sizes[s][1], NULL);
        bool mode = false;
        for (int i = 0; i < L->nlines; i++)
            mode = mode || strstr(L->lines[i].text, "subdivide") != NULL;
        if (!mode)
            fail_msg("%dx%d: no mode line", sizes[s][0], sizes[s][1]);
        lab.ov.compare = true;
        L = make(&lab, sizes[s][0], sizes[s][1], NULL);
        mode = false;
        for (int i = 0; i < L->nlines; i++)
            mode = mode || strncmp(L->lines[i].text, "compare", 7) == 0;
        if (!mode)
            fail_msg("%dx%d compare: no mode line", sizes[s][0], sizes[s][1]);
    }
}

/* The reproduction: subdivide depth 6, + (the depth 7 build message) and
 * c at 600x600; and a wide window of one row of five cells. */
static void compare_hud_stays_in_the_empty_cell(void **state)
{
    (void)state;
    sl_hud_figures fig = {3.0, NULL, "depth 7 mesh built once in 966 ms", NULL, NULL, NULL, NULL, NULL};
    sl_lab lab;
    lab_with(&lab, false, false, true);
    const sl_layout *L = make(&lab, 600, 600, &fig);
    check(&lab, L, "compare");
    assert_true(L->nboxes >= 1);
    assert_int_equal(L->hud_hidden, 0);
    bool said = false;
    for (int i = 0; i < L->nlines; i++)
        said = said || strstr(L->lines[i].text, "966 ms") != NULL;
    assert_true(said);
    L = make(&lab, 1500, 300, &fig);
    check(&lab, L, "compare, one row");
    assert_true(L->nboxes >= 1);
    assert_int_equal(L->hud_hidden, 0);
}

/* A projector's rule: at 1280x960 with the default text scale, the HUD's
 * capital letters are at least 20 px tall. */
static void projector_capitals_are_20_px(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, false, false, false);
    const sl_layout *L = make(&lab, 1280, 960, NULL);
    assert_true(L->scale * SL_HUD_CAP_H >= 20.0f);
    assert_true(L->nlines >= 3);
    /* The face drawn at that scale: its 'H' is the height that counts. */
    sl_font f = sl_font_at(SL_FACE_SANS, SL_FONT_EM_PX * L->scale);
    assert_true(f.cap >= 20.0f);
    /* The default window keeps the font's own pixels. */
    L = make(&lab, 600, 600, NULL);
    assert_true(L->scale == 1.0f);
    lab.ov.text_scale = 3;
    L = make(&lab, 600, 600, NULL);
    assert_true(L->scale == 3.0f);
}

static bool is_word_of_a_row(const sl_help_row *rows, size_t n, const char *word)
{
    for (size_t i = 0; i < n; i++) {
        const char *texts[2] = {rows[i].keys, rows[i].what};
        for (int t = 0; t < 2; t++) {
            char copy[128];
            snprintf(copy, sizeof copy, "%s", texts[t]);
            for (char *save, *w = strtok_r(copy, " ", &save); w; w = strtok_r(NULL, " ", &save))
                if (strcmp(w, word) == 0)
                    return true;
        }
    }
    return false;
}

/* Whether word is a word of s. */
static bool has_word(const char *s, const char *word)
{
    static char copy[8192];
    snprintf(copy, sizeof copy, "%s", s);
    for (char *save, *w = strtok_r(copy, " ", &save); w; w = strtok_r(NULL, " ", &save))
        if (strcmp(w, word) == 0)
            return true;
    return false;
}

/* Every page of the help: each says "page i/n", every word it shows is a
 * whole word of a key's row or of its title, and every key of the table
 * is on some page; a help that leaves rows out says so. */
static void check_help(int w, int h, int scale, bool must_fit)
{
    sl_help_row rows[128];
    size_t n = sl_lab_help(rows, 128);
    sl_lab lab;
    lab_with(&lab, true, false, false);
    lab.ov.text_scale = scale;
    help_page = 0;
    int pages = make(&lab, w, h, NULL)->help_pages;
    assert_true(pages >= 1 && pages <= 40);
    static char seen[4096];
    seen[0] = '\0';
    bool hint = false;
    int hidden = 0;
    for (int pg = 0; pg < pages; pg++) {
        help_page = pg;
        const sl_layout *L = make(&lab, w, h, NULL);
        char where[64];
        snprintf(where, sizeof where, "help page %d/%d", pg + 1, pages);
        check(&lab, L, where);
        assert_int_equal(L->help_page, pg);
        hidden = L->help_hidden;
        char title[64], page_words[SL_HUD_TEXT_MAX * 2] = "";
        snprintf(title, sizeof title, "page %d/%d", pg + 1, pages);
        /* The title is the top lines of the side box, before the first key. */
        int i = 0;
        for (; i < L->nlines && L->lines[i].ink == SL_INK_TEXT &&
               inside(glyphs_of(L, &L->lines[i]), L->side);
             i++) {
            strncat(page_words, L->lines[i].text, SL_HUD_TEXT_MAX);
            strcat(page_words, " ");
        }
        if (!strstr(page_words, title) && L->help_hidden == 0)
            fail_msg("%dx%d: page %d does not say '%s' (title '%s')", w, h, pg + 1, title,
                     page_words);
        for (; i < L->nlines; i++) {
            const sl_text_line *t = &L->lines[i];
            if (t->ink == SL_INK_MESSAGE) {
                hint = hint || strstr(t->text, "more") != NULL;
                continue;
            }
            if ((t->ink != SL_INK_KEY && t->ink != SL_INK_TEXT) ||
                !inside(glyphs_of(L, t), L->side))
                continue; /* the HUD beside the help */
            if (t->ink == SL_INK_KEY && strlen(seen) + strlen(t->text) + 2 < sizeof seen) {
                strcat(seen, t->text);
                strcat(seen, " ");
            }
            char copy[sizeof t->text];
            snprintf(copy, sizeof copy, "%s", t->text);
            for (char *save, *word = strtok_r(copy, " ", &save); word;
                 word = strtok_r(NULL, " ", &save))
                if (!is_word_of_a_row(rows, n, word))
                    fail_msg("%dx%d: the help shows '%s', not a word of any key's row "
                             "(line '%s')",
                             w, h, word, t->text);
        }
    }
    if (hidden > 0 && !hint)
        fail_msg("%dx%d: %d rows left out without a word", w, h, hidden);
    if (must_fit && (hidden != 0 || pages != 1))
        fail_msg("%dx%d: %d rows left out, %d pages", w, h, hidden, pages);
    /* Every key name of the table is on some page. */
    for (size_t r = 0; hidden == 0 && r < n; r++) {
        static char copy[8192];
        snprintf(copy, sizeof copy, "%s", rows[r].keys);
        for (char *save, *k = strtok_r(copy, " ", &save); k; k = strtok_r(NULL, " ", &save))
            if (!has_word(seen, k))
                fail_msg("%dx%d scale %d: key '%s' is on none of %d pages", w, h, scale, k,
                         pages);
    }
    help_page = 0;
}

static void help_cuts_no_word(void **state)
{
    (void)state;
    check_help(300, 300, 0, false);
    check_help(300, 300, 4, false);
    check_help(240, 200, 0, false);
    check_help(400, 300, 0, false);
    check_help(600, 600, 0, false);
    check_help(1500, 300, 0, true);
    check_help(300, 900, 0, false);
    check_help(1280, 960, 0, false);
    check_help(1920, 1080, 0, false);
    check_help(1280, 960, 1, false);
}

/* A wide, low window takes the help in several columns beside the picture. */
static void help_reflows_into_columns(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, true, false, false);
    const sl_layout *L = make(&lab, 1500, 300, NULL);
    int xs[16], nx = 0;
    for (int i = 0; i < L->nlines; i++) {
        if (L->lines[i].ink != SL_INK_KEY)
            continue;
        bool seen = false;
        for (int k = 0; k < nx; k++)
            seen = seen || xs[k] == L->lines[i].x;
        if (!seen && nx < 16)
            xs[nx++] = L->lines[i].x;
    }
    assert_true(nx >= 2);
    assert_int_equal(L->help_hidden, 0);
    /* The picture keeps a cell of its own beside it. */
    assert_true(L->picture.w >= 200 && L->picture.h == 300);
}

/* The code panel splits the window: the picture keeps its cell. */
static void code_panel_beside_the_picture(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, false, true, false);
    const sl_layout *L = make(&lab, 600, 600, NULL);
    assert_int_equal(L->side_kind, SL_BOX_CODE);
    assert_true(L->side.w > 0 && L->picture.w > 0);
    assert_true(L->picture.w >= 300 || L->picture.h >= 300);
    assert_false(overlap(L->side, L->picture));
    /* Text wider than half the window is cut by the panel, not the
     * picture: the box stops at half. */
    assert_true(L->side.w <= 300 || L->side.h <= 300);
    /* A tall window puts it above the picture. */
    L = make(&lab, 300, 900, NULL);
    assert_int_equal(L->side.x, 0);
    assert_true(L->side.y > 0 && L->picture.y == 0 && L->picture.w == 300);
    /* On a projector the box grows with the text scale, so the panel's
     * text can grow with the HUD's, up to half the window. */
    lab.ov.text_scale = 1;
    L = make(&lab, 1280, 960, NULL);
    int at1 = L->side.w;
    lab.ov.text_scale = 2;
    L = make(&lab, 1280, 960, NULL);
    print_message("panel box at 1280x960: %d px wide at scale 1, %d at scale 2\n", at1,
                  L->side.w);
    assert_true(L->side.w > at1 && L->side.w <= 640);
}

static bool has_line(const sl_layout *L, const char *needle)
{
    for (int i = 0; i < L->nlines; i++)
        if (strstr(L->lines[i].text, needle))
            return true;
    for (int i = 0; i < L->nlines; i++)
        print_message("  line %d: '%s'\n", i, L->lines[i].text);
    return false;
}

/* A light outside the view is named; a marker inside it is not covered. */
static void gizmo_markers_stay_clear(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, false, false, false);
    lab.ov.gizmo = true;
    sl_light *l = &lab.s.scene.lights[0];
    l->position[0] = 3.0f;
    l->position[1] = 0.0f;
    l->position[2] = 1.0f;
    l->position[3] = 1.0f;
    const sl_layout *L = make(&lab, 600, 600, NULL);
    check(&lab, L, "light outside");
    assert_true(has_line(L, "light 0 at (3.0, 0.0, 1.0) world: outside the view"));
    /* Up and left of the sphere, in the HUD's usual corner. */
    for (int s = 0; s < NSIZES; s++) {
        l->position[0] = -1.3f;
        l->position[1] = 1.3f;
        L = make(&lab, sizes[s][0], sizes[s][1], NULL);
        check(&lab, L, "light up left");
        sl_box cell = L->picture;
        int m = cell.w < cell.h ? cell.w : cell.h;
        double ppu = m / 3.0;
        sl_box cross = {(int)(cell.x + cell.w / 2.0 - 1.4 * ppu),
                        (int)(cell.y + cell.h / 2.0 + 1.2 * ppu), (int)(0.2 * ppu) + 1,
                        (int)(0.2 * ppu) + 1};
        for (int i = 0; i < L->nboxes; i++)
            if (L->box_kind[i] == SL_BOX_HUD && overlap(L->boxes[i], cross))
                fail_msg("%dx%d: the HUD covers the light's cross", sizes[s][0], sizes[s][1]);
    }
}

/* The HUD's lines as one text, a wrapped line's pieces (the second and
 * later indented by two) joined again with a blank. */
static const char *hud_text(const sl_layout *L)
{
    static char buf[4096];
    buf[0] = '\0';
    for (int i = 0; i < L->nlines; i++) {
        const char *t = L->lines[i].text;
        bool more = strncmp(t, "  ", 2) == 0;
        strncat(buf, i == 0 ? "" : more ? " " : "\n", sizeof buf - strlen(buf) - 1);
        strncat(buf, more ? t + 2 : t, sizeof buf - strlen(buf) - 1);
    }
    return buf;
}

/* A positional light at x in a 600x600 cell, z towards the viewer. */
static sl_marker_fit fit_at(sl_projection proj, double x, double z)
{
    sl_camera cam = {proj, 0.0f, 0.0f};
    sl_light l;
    memset(&l, 0, sizeof l);
    l.enabled = true;
    l.position[0] = (float)x;
    l.position[2] = (float)z;
    l.position[3] = 1.0f;
    return sl_marker_fit_of(&cam, &l, sl_box_make(0, 0, 600, 600));
}

/* The two-lights scene's point light sits at x = 1.5, on the edge of the
 * ortho view: half its cross was drawn and the HUD said nothing.  A
 * cross the edge cuts is named like one outside; in perspective (the
 * glFrustum of camera.h: x scaled by 6 / (6 - z)) the same light is
 * outside, and was not named either. */
static void gizmo_marker_on_the_edge_is_named(void **state)
{
    (void)state;
    const sl_projection O = SL_PROJ_ORTHO, P = SL_PROJ_PERSPECTIVE;
    /* 200 pixels a unit: the cross's 0.1 is 20 pixels. */
    assert_int_equal(fit_at(O, 1.4, 0.0), SL_MARKER_INSIDE);      /* its end on the edge */
    assert_int_equal(fit_at(O, 1.395, 0.0), SL_MARKER_INSIDE);    /* a pixel in */
    assert_int_equal(fit_at(O, 1.405, 0.0), SL_MARKER_CUT);       /* a pixel over */
    assert_int_equal(fit_at(O, 1.5, 1.5), SL_MARKER_CUT);         /* its centre on the edge */
    assert_int_equal(fit_at(O, -1.5, 0.0), SL_MARKER_CUT);
    assert_int_equal(fit_at(O, 1.505, 0.0), SL_MARKER_OUTSIDE);   /* its centre a pixel out */
    assert_int_equal(fit_at(O, 1.6, 0.0), SL_MARKER_OUTSIDE);     /* its end on the edge */
    assert_int_equal(fit_at(O, 0.0, 5.5), SL_MARKER_OUTSIDE);     /* nearer than the near plane */
    /* Perspective at z = 0: the x line as in ortho, the z line's ends at
     * 1.4 * 6 / 5.9 = 1.42, inside. */
    assert_int_equal(fit_at(P, 1.4, 0.0), SL_MARKER_INSIDE);
    assert_int_equal(fit_at(P, 1.405, 0.0), SL_MARKER_CUT);
    assert_int_equal(fit_at(P, 1.12, 1.5), SL_MARKER_CUT);        /* 1.12 * 6 / 4.5 = 1.49 */
    assert_int_equal(fit_at(P, 1.5, 1.5), SL_MARKER_OUTSIDE);     /* at 2.0 */
    assert_int_equal(fit_at(P, 1.0, 1.5), SL_MARKER_INSIDE);      /* x line to 1.1 * 6 / 4.5 */
    assert_int_equal(fit_at(P, 0.0, 5.5), SL_MARKER_OUTSIDE);

    /* The scene itself, in the window at three sizes and both projections. */
    sl_lab lab;
    sl_lab_init(&lab);
    sl_scene two;
    assert_true(sl_scene_preset("two-lights", &two));
    sl_lab_set_scene(&lab, &two);
    lab.s.mode = SL_MODE_SUBDIVIDE;
    lab.s.depth = 3;
    lab.ov.gizmo = true;
    static const struct {
        int w, h;
        sl_projection proj;
        const char *line; /* NULL: light 1 is not named */
        bool may_hide;    /* no room for it, the HUD saying that more is hidden */
    } cases[] = {
        {600, 600, SL_PROJ_ORTHO, "light 1 at (1.5, -1.0, 1.5) world: on the edge", false},
        /* 46 characters with the frame named: no room at 300x300 either. */
        {300, 300, SL_PROJ_ORTHO, "light 1 at (1.5, -1.0, 1.5) world: on the edge", true},
        {1200, 420, SL_PROJ_ORTHO, NULL, false}, /* the edge at x = 1.5 * 1200 / 420 = 4.3 */
        {600, 600, SL_PROJ_PERSPECTIVE, "light 1 at (1.5, -1.0, 1.5) world: outside the view", false},
        /* 46 characters, two lines in the narrow free corner: no room. */
        {300, 300, SL_PROJ_PERSPECTIVE, "light 1 at (1.5, -1.0, 1.5) world: outside the view", true},
        {1200, 420, SL_PROJ_PERSPECTIVE, NULL, false}, /* at 2.0 of 4.3 */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        lab.s.camera.projection = cases[i].proj;
        const sl_layout *L = make(&lab, cases[i].w, cases[i].h, NULL);
        check(&lab, L, "two-lights gizmo");
        const char *text = hud_text(L);
        bool named = strstr(text, "light 1 at") != NULL;
        if (cases[i].line && !(cases[i].may_hide && L->hud_hidden > 0) &&
            !strstr(text, cases[i].line))
            fail_msg("%dx%d %s: light 1 is not named:\n%s", cases[i].w, cases[i].h,
                     sl_projection_name(cases[i].proj), text);
        if (!cases[i].line && named)
            fail_msg("%dx%d %s: light 1 is named, its cross inside the view:\n%s", cases[i].w,
                     cases[i].h, sl_projection_name(cases[i].proj), text);
        /* Light 0 (directional, its arrow inside) is never named. */
        if (strstr(text, "light 0 at"))
            fail_msg("%dx%d: light 0 named:\n%s", cases[i].w, cases[i].h, text);
    }
}

/* Item: + outside subdivide changes a depth the HUD did not show. */
static void mode_line_names_both_depths(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    char line[128], title[128];
    lab.s.depth = 5;
    lab.s.mode = SL_MODE_FLAT;
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode flat  icosahedron, not subdivided (depth 5 is "
                              "subdivide's)");
    sl_hud_title(&lab, title, sizeof title);
    assert_string_equal(title, "shading-lab: flat, depth 5 (drawn: 0)");
    lab.s.mode = SL_MODE_SUBDIVIDE;
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode subdivide  depth 5");
    lab.s.mode = SL_MODE_INTERPOLATE;
    lab.s.depth = 0;
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode interpolate  depth 0");
}

/* The fan (slides 33-38) is drawn as it is at any depth: --stats says
 * depth_drawn=0, and the HUD said "mode subdivide  depth 5". */
static void fan_mode_line_names_the_depth_drawn(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_scene fan;
    assert_true(sl_scene_preset("fan", &fan));
    sl_lab_set_scene(&lab, &fan);
    char line[128], title[128];
    lab.s.mode = SL_MODE_SUBDIVIDE;
    lab.s.depth = 5;
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode subdivide  depth 5 (drawn: 0, the fan)");
    sl_hud_title(&lab, title, sizeof title);
    assert_string_equal(title, "shading-lab: subdivide, depth 5 (drawn: 0)");
    lab.s.mode = SL_MODE_FACETED;
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode faceted  depth 5 (drawn: 0, the fan)");
    lab.s.mode = SL_MODE_FLAT;
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode flat  depth 5 (drawn: 0, the fan)");
    lab.s.depth = 0;
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode flat  depth 0");
}

/* Item: "1 5" showed "mode error depth 0" and the title
 * "error (subdivide depth 2)". */
static void error_mode_says_what_it_measures(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    assert_true(sl_lab_key(&lab, '3').flags);
    assert_true(sl_lab_key(&lab, '5').flags);
    char line[128], title[128];
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode error of subdivide d2");
    sl_hud_title(&lab, title, sizeof title);
    assert_string_equal(title, "shading-lab: error of subdivide d2");
    sl_lab_init(&lab);
    sl_lab_key(&lab, '1');
    sl_lab_key(&lab, '5');
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode error of flat  icosahedron, not subdivided (depth 2 is "
                              "subdivide's)");
    sl_hud_title(&lab, title, sizeof title);
    assert_string_equal(title, "shading-lab: error of flat, depth 2 (drawn: 0)");
}

/* The line of sl_hud_items that starts with prefix. */
static const char *item_line(const sl_lab *lab, const char *prefix)
{
    static sl_hud_item h[SL_HUD_ITEMS_MAX];
    int n = sl_hud_items(lab, NULL, h, SL_HUD_ITEMS_MAX);
    for (int i = 0; i < n; i++)
        if (strncmp(h[i].line.text, prefix, strlen(prefix)) == 0)
            return h[i].line.text;
    fail_msg("no HUD line starts with '%s'", prefix);
    return NULL;
}

/* In line mode the per-pixel views draw and measure the filled sphere
 * (sl_frame_for; --stats prints error_polygon=fill): "3 p 5" showed
 * "error of subdivide d3" and "polygon line" over a filled heat map. */
static void per_pixel_views_say_they_are_filled(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    char line[128], title[128];
    for (const char *k = "3p"; *k; k++)
        sl_lab_key(&lab, *k);
    lab.s.depth = 3;
    /* The geometry itself is drawn in lines: nothing to add. */
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode subdivide  depth 3");
    assert_string_equal(item_line(&lab, "polygon"), "polygon line  scene lecture");
    sl_lab_key(&lab, '5');
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode error of subdivide d3 (filled)");
    sl_hud_title(&lab, title, sizeof title);
    assert_string_equal(title, "shading-lab: error of subdivide d3 (filled)");
    assert_string_equal(item_line(&lab, "polygon"),
                        "polygon line (measured filled)  scene lecture");
    sl_lab_key(&lab, '4');
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode reference (filled)  depth 3 (drawn: the exact sphere)");
    sl_hud_title(&lab, title, sizeof title);
    assert_string_equal(title, "shading-lab: reference (filled, depth 3 unused)");
    assert_string_equal(item_line(&lab, "polygon"), "polygon line (drawn filled)  scene lecture");
    /* The error of flat, depth 2 kept for subdivide. */
    sl_lab_init(&lab);
    for (const char *k = "1p5"; *k; k++)
        sl_lab_key(&lab, *k);
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode error of flat (filled)  icosahedron, not subdivided "
                              "(depth 2 is subdivide's)");
    sl_hud_title(&lab, title, sizeof title);
    assert_string_equal(title, "shading-lab: error of flat (filled), depth 2 (drawn: 0)");
    /* Fill again: the words go. */
    sl_lab_key(&lab, 'p');
    sl_hud_mode_line(&lab, line, sizeof line);
    assert_string_equal(line, "mode error of flat  icosahedron, not subdivided (depth 2 is "
                              "subdivide's)");
    assert_string_equal(item_line(&lab, "polygon"), "polygon fill  scene lecture");
    sl_lab_key(&lab, '4');
    sl_hud_title(&lab, title, sizeof title);
    assert_string_equal(title, "shading-lab: reference (depth 2 unused)");
}

/* The reference view draws no mesh: its HUD gives no triangle counts
 * (it showed the depth's 320 triangles, as if they were drawn); the
 * error view draws the compared mode's, and counts them. */
static void reference_view_counts_no_triangles(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_lab_key(&lab, '3');
    assert_string_equal(item_line(&lab, "320 triangles"), "320 triangles  162 vertices");
    sl_lab_key(&lab, '4');
    assert_string_equal(item_line(&lab, "no triangles"),
                        "no triangles: every pixel lit by the equation");
    sl_lab_key(&lab, '5');
    assert_string_equal(item_line(&lab, "320 triangles"), "320 triangles  162 vertices");
}

/* A key's message in the HUD reads as the lab wrote it: wrapped at spaces
 * only (a continuation line's two spaces of indent are not the word's),
 * and shown whole or left out whole with "more" saying so; never cut
 * after its sixth line.  Seen at 400x300: "(directional" / "):",
 * "attenuatio" / "n changed, but the" and the rest gone. */
static void messages_wrap_at_spaces_and_show_whole(void **state)
{
    (void)state;
    static const char *const msgs[] = {
        "light 1 (directional): attenuation changed, but GL applies attenuation only to a "
        "positional light (w = 1): press w to make it one",
        "W: light 0 moved to (-1,1,1,0), in front of the cut so that its light falls on the "
        "inside: the back faces are lit by GL_LIGHT_MODEL_TWO_SIDE and their own normals",
    };
    static const int at[][2] = {{400, 300}, {300, 300}, {600, 600}, {1280, 960}, {240, 200}};
    for (size_t mi = 0; mi < sizeof msgs / sizeof msgs[0]; mi++)
        for (size_t si = 0; si < sizeof at / sizeof at[0]; si++)
            for (int scale = 0; scale <= 4; scale++) {
                sl_lab lab;
                lab_with(&lab, false, false, false);
                lab.s.mode = SL_MODE_FLAT;
                lab.s.depth = 2;
                lab.ov.text_scale = scale;
                sl_hud_figures fig = {2.5, msgs[mi], NULL, NULL, NULL, NULL, NULL, NULL};
                const sl_layout *L = make(&lab, at[si][0], at[si][1], &fig);
                char joined[1024] = "";
                for (int i = 0; i < L->nlines; i++) {
                    const sl_text_line *t = &L->lines[i];
                    if (t->kind != SL_BOX_HUD || t->ink != SL_INK_MESSAGE)
                        continue;
                    const char *w = t->text;
                    bool cont = strncmp(w, "  ", 2) == 0;
                    if (cont)
                        w += 2;
                    else if (joined[0])
                        fail_msg("%dx%d scale %d: the message starts twice", at[si][0],
                                 at[si][1], scale);
                    if (joined[0])
                        strncat(joined, " ", sizeof joined - strlen(joined) - 1);
                    strncat(joined, w, sizeof joined - strlen(joined) - 1);
                }
                /* A scale the window cannot hold says so instead
                 * (a_text_scale_too_large_says_so). */
                if (strstr(joined, "does not fit"))
                    continue;
                if (joined[0] && strcmp(joined, msgs[mi]) != 0)
                    fail_msg("%dx%d scale %d: the message reads '%s'", at[si][0], at[si][1],
                             scale, joined);
                if (!joined[0] && L->hud_hidden == 0)
                    fail_msg("%dx%d scale %d: the message is left out and nothing says so",
                             at[si][0], at[si][1], scale);
                /* At 400x300 (text scale 1) the message fits, words whole,
                 * in place of the mode line. */
                if (!joined[0] && si == 0 && scale <= 1)
                    fail_msg("400x300 scale %d: the key's message is left out", scale);
            }
}

/* A text scale chosen with > that leaves the HUD no room in the window is
 * shown at the largest that has room, and the HUD says so (seen: > at
 * 400x300 took every word away, its own message too); one that fits is
 * kept as chosen. */
static void a_text_scale_too_large_says_so(void **state)
{
    (void)state;
    for (int scale = 2; scale <= 4; scale++) {
        sl_lab lab;
        lab_with(&lab, false, false, false);
        lab.ov.text_scale = scale;
        char said[64];
        snprintf(said, sizeof said, "text scale %d (--text-scale %d)", scale, scale);
        sl_hud_figures fig = {2.5, said, NULL, NULL, NULL, NULL, NULL, NULL};
        const sl_layout *L = make(&lab, 400, 300, &fig);
        check(&lab, L, "a text scale too large");
        if (!has_line(L, "does not fit 400x300"))
            fail_msg("400x300 at text scale %d: nothing says the scale does not fit", scale);
        if (L->scale >= (float)scale)
            fail_msg("400x300 at text scale %d: laid out at %g", scale, (double)L->scale);
        L = make(&lab, 1280, 960, &fig);
        if (has_line(L, "does not fit") || L->scale != (float)scale)
            fail_msg("1280x960 at text scale %d: laid out at %g", scale, (double)L->scale);
    }
}

/* The error figures are asked for (e): at 400x300 they show before the
 * lines the HUD shows unasked (seen: e took them away, "h: keys" turned
 * into "more: resize" and nothing else changed). */
static void asked_for_error_figures_show_at_400x300(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, false, false, false);
    lab.ov.error_hud = true;
    sl_error_figures e = {1.25, 12, 40.1, 0.9, 7, 1000, 420, 31000};
    sl_hud_figures fig = {2.5, NULL, NULL, &e, NULL, NULL, NULL, NULL};
    const sl_layout *L = make(&lab, 400, 300, &fig);
    check(&lab, L, "error figures");
    if (!has_line(L, "vs reference: rmse 1.25"))
        fail_msg("400x300: the error figures are left out");
}

/* The shading set's cells are flat (faceted), Gouraud and Phong whatever
 * the lab's mode: the HUD names them and counts the subdivided mesh
 * (seen: "compare shading: flat depth 2", "20 triangles 12 vertices"). */
static void compare_shading_names_its_cells(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab); /* flat, depth 2 */
    lab.ov.compare = true;
    lab.ov.compare_set = SL_COMPARE_SHADING;
    sl_hud_item h[SL_HUD_ITEMS_MAX];
    int n = sl_hud_items(&lab, NULL, h, SL_HUD_ITEMS_MAX);
    assert_true(n >= 2);
    assert_string_equal(h[0].line.text, "compare shading: flat, Gouraud, Phong  depth 2");
    assert_string_equal(h[1].line.text, "320 triangles  162 vertices");
}

/* A compare cell's label sits above its sphere: every error cell's at the
 * sizes a student tried (seen at 400x300: "error of / subdivide / d2" cut
 * a notch out of the heat map's disc; now "error"), and every cell's from
 * 600x600 up.  Below that a one-line label of a small cell may touch the
 * top of its sphere by a pixel or two. */
static void compare_labels_leave_the_sphere_alone(void **state)
{
    (void)state;
    static const int at[][2] = {{400, 300}, {300, 300}, {240, 200}, {600, 600}, {1280, 960},
                                {900, 300}, {1050, 300}};
    int bad = 0;
    for (int set = 0; set < 4; set++)
        for (size_t si = 0; si < sizeof at / sizeof at[0]; si++) {
            sl_lab lab;
            lab_with(&lab, false, false, true);
            lab.s.depth = 2;
            for (int k = 0; k < set; k++)
                (void)sl_lab_key(&lab, 'C');
            int w = at[si][0], h = at[si][1];
            int n = sl_compare_cell_count(&lab);
            for (int c = 0; c < n; c++) {
                sl_box cell = cell_of(w, h, n, c);
                char text[96];
                sl_compare_cell_label(&lab, c, text, sizeof text);
                const sl_mode_info *mi = sl_mode_at(sl_compare_cell_mode(&lab, c));
                bool error = mi && mi->view == SL_VIEW_ERROR;
                if (!error && w < 600)
                    continue;
                sl_cell_label cl;
                sl_cell_label_make(cell.x, cell.y, cell.w, cell.h, text, error,
                                   sl_text_scale(&lab.ov, w, h), &cl);
                if (meets_disc(cl.panel, cell)) {
                    print_message("set %d at %dx%d: cell %d's label '%s' (%d lines) covers its "
                                  "sphere\n",
                                  set, w, h, c, text, cl.n);
                    bad++;
                }
            }
        }
    assert_int_equal(bad, 0);
}

/* Item: a message stayed for ever ("depth 8 mesh built once in 966 ms"
 * after r at flat depth 0). */
static void messages_expire(void **state)
{
    (void)state;
    sl_note n;
    memset(&n, 0, sizeof n);
    assert_null(sl_note_text(&n, 0, 0.0));
    sl_note_set(&n, "depth 8 mesh built once in 966 ms", 7, 1000.0);
    assert_string_equal(sl_note_text(&n, 7, 1000.0 + 100.0), "depth 8 mesh built once in 966 ms");
    assert_true(sl_note_left_ms(&n, 7, 2000.0) > 0.0);
    /* The next key takes it away. */
    assert_null(sl_note_text(&n, 8, 1100.0));
    /* So do a few seconds. */
    assert_null(sl_note_text(&n, 7, 1000.0 + SL_HUD_NOTE_MS + 1.0));
    assert_true(sl_note_left_ms(&n, 7, 1000.0 + SL_HUD_NOTE_MS + 1.0) == 0.0);
    sl_note_set(&n, NULL, 9, 0.0);
    assert_null(sl_note_text(&n, 9, 1.0));
}

/* Item: the figure is this frame's, and says so. */
static void frame_figure_is_labelled(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_hud_item items[SL_HUD_ITEMS_MAX];
    sl_hud_figures fig = {763.8, NULL, NULL, NULL, NULL, NULL, NULL, NULL};
    int n = sl_hud_items(&lab, &fig, items, SL_HUD_ITEMS_MAX);
    bool found = false;
    for (int i = 0; i < n; i++)
        found = found || strcmp(items[i].line.text, "this frame 763.8 ms (1 fps)") == 0;
    assert_true(found);
    assert_string_equal(items[n - 1].line.text, "h: keys");
    /* Not measured yet: no figure rather than a stale one. */
    fig.picture_ms = -1.0;
    n = sl_hud_items(&lab, &fig, items, SL_HUD_ITEMS_MAX);
    for (int i = 0; i < n; i++)
        assert_null(strstr(items[i].line.text, " ms"));
}

/* A scene where Mesa departs from the specification: the error view's HUD
 * names the departure as the driver's; a geometry mode without figures
 * does not. */
static void error_view_names_a_driver_departure(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_scene s;
    assert_true(sl_scene_preset("attenuation", &s));
    s.material.shininess = 0.0f;
    s.material.specular[0] = s.material.specular[1] = s.material.specular[2] = 1.0f;
    sl_lab_set_scene(&lab, &s);
    assert_non_null(sl_reference_departure(&lab.s.scene));
    sl_hud_item items[SL_HUD_ITEMS_MAX];
    sl_hud_figures fig = {-1.0, NULL, NULL, NULL, NULL, NULL, NULL, NULL};
    lab.s.mode = SL_MODE_ERROR;
    int n = sl_hud_items(&lab, &fig, items, SL_HUD_ITEMS_MAX);
    bool found = false;
    for (int i = 0; i < n; i++)
        found = found || strstr(items[i].line.text, sl_reference_departure(&lab.s.scene)) != NULL;
    assert_true(found);
    lab.s.mode = SL_MODE_SUBDIVIDE;
    n = sl_hud_items(&lab, &fig, items, SL_HUD_ITEMS_MAX);
    for (int i = 0; i < n; i++)
        assert_null(strstr(items[i].line.text, "driver, not shading"));
}

static void text_scale_follows_the_window(void **state)
{
    (void)state;
    assert_true(sl_text_scale_auto(600, 600) == 1.0f);
    assert_true(sl_text_scale_auto(300, 300) == 1.0f);
    assert_true(sl_text_scale_auto(1280, 960) == 2.5f);
    assert_true(sl_text_scale_auto(4000, 4000) == 4.0f);
    assert_true(sl_text_scale_auto(0, 0) == 1.0f);
    sl_overlays ov;
    memset(&ov, 0, sizeof ov);
    ov.text_scale = 2;
    assert_true(sl_text_scale(&ov, 300, 300) == 2.0f);
    ov.text_scale = 0;
    assert_true(sl_text_scale(&ov, 1280, 960) == 2.5f);
}

/* The material plate draws instead of the sphere: the HUD leaves its
 * spheres and labels alone, as the caller lists them. */
static void keeps_what_the_caller_lists(void **state)
{
    (void)state;
    static sl_box keep[24];
    int n = 0;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 4; c++) {
            keep[n++] = (sl_box){c * 150 + 20, r * 200 + 40, 110, 110};
            keep[n++] = (sl_box){c * 150 + 10, r * 200 + 165, 120, 13};
        }
    sl_lab lab;
    lab_with(&lab, false, false, false);
    lab.ov.plate = true;
    static sl_layout L;
    sl_layout_in in;
    memset(&in, 0, sizeof in);
    in.lab = &lab;
    in.w = 600;
    in.h = 600;
    in.fig.picture_ms = 1.0;
    in.keep = keep;
    in.nkeep = n;
    sl_layout_make(&in, &L);
    /* No disc to keep in the plate: check() would look for the sphere's,
     * so the boxes are checked here. */
    for (int i = 0; i < L.nboxes; i++)
        for (int k = 0; k < n; k++)
            if (overlap(L.boxes[i], keep[k]))
                fail_msg("HUD box %d covers plate box %d", i, k);
    assert_true(L.nboxes >= 1);
}

/* Every caption of the lecture's tour shows in full in a band of its
 * own over the picture, at 600x600 and 1280x960 with the automatic text
 * scale (and at 400x300 and 1920x1080): its lines, joined, are the
 * caption; the HUD neither repeats it nor covers it. */
static void tour_captions_show_in_full(void **state)
{
    (void)state;
    char err[512];
    sl_tour *t = sl_tour_load_file(SL_SOURCE_DIR "/tours/lecture10.ini", err, sizeof err);
    if (!t)
        fail_msg("%s", err);
    const int sz[4][2] = {{600, 600}, {1280, 960}, {400, 300}, {1920, 1080}};
    for (int k = 0; k < 4; k++)
        for (int n = 1; n <= sl_tour_count(t); n++) {
            sl_lab lab;
            sl_lab_init(&lab);
            lab.tour = t;
            assert_true(sl_tour_apply(t, n, &lab));
            const char *cap = sl_tour_caption(&lab);
            assert_non_null(cap);
            sl_hud_figures fig = {2.5, cap, NULL, NULL, NULL, cap, NULL, NULL};
            const sl_layout *L = make(&lab, sz[k][0], sz[k][1], &fig);
            char where[64];
            snprintf(where, sizeof where, "tour step %d", n);
            check(&lab, L, where);
            static char joined[4096];
            joined[0] = '\0';
            for (int i = 0; i < L->nlines; i++) {
                const sl_text_line *l = &L->lines[i];
                if (l->kind == SL_BOX_CAPTION) {
                    if (!inside(glyphs_of(L, l), L->caption))
                        fail_msg("%dx%d step %d: '%s' leaves the caption's band", sz[k][0],
                                 sz[k][1], n, l->text);
                    if (joined[0])
                        strcat(joined, " ");
                    strcat(joined, l->text);
                } else if (strstr(l->text, cap) || strstr(cap, l->text) == cap) {
                    fail_msg("%dx%d step %d: the HUD repeats the caption ('%s')", sz[k][0],
                             sz[k][1], n, l->text);
                }
            }
            if (strcmp(joined, cap) != 0)
                fail_msg("%dx%d step %d: the caption shows as '%s', not '%s'", sz[k][0],
                         sz[k][1], n, joined, cap);
            if (overlap(L->caption, L->picture))
                fail_msg("%dx%d step %d: the caption covers the picture's cell", sz[k][0],
                         sz[k][1], n);
        }
    sl_tour_free(t);
}

/* The error bar's labels: the word and the levels 0 and 128+ at least,
 * right-aligned left of the bar, inside the view and their box, none
 * touching another; a view with no bar has none. */
static void heat_bar_is_numbered(void **state)
{
    (void)state;
    const int sz[][2] = {{512, 512}, {300, 200}, {160, 100}, {1280, 960}, {128, 128}, {40, 40}};
    for (size_t k = 0; k < sizeof sz / sizeof sz[0]; k++) {
        int w = sz[k][0], h = sz[k][1];
        sl_heat_labels hl;
        float s = sl_text_scale_auto(w, h);
        sl_heat_labels_make(10, 20, w, h, s, &hl);
        if (w < 4 * SL_HEAT_BAR_PX) {
            assert_int_equal(hl.n, 0);
            continue;
        }
        bool word = false, zero = false, top = false;
        sl_font f = sl_font_at(SL_FACE_SANS, SL_FONT_EM_PX * hl.scale);
        sl_box view = {10, 20, w, h};
        for (int i = 0; i < hl.n; i++) {
            const sl_heat_label *l = &hl.label[i];
            word = word || strcmp(l->text, "error") == 0;
            zero = zero || strcmp(l->text, "0") == 0;
            top = top || strcmp(l->text, "128+") == 0;
            sl_box g = {l->x, l->y - (int)f.descent, sl_font_width(&f, l->text),
                        (int)(f.ascent + f.descent)};
            if (!inside(g, view) || !inside(g, hl.box))
                fail_msg("%dx%d: '%s' leaves the view or its box", w, h, l->text);
            if (g.x + g.w > 10 + w - SL_HEAT_BAR_PX)
                fail_msg("%dx%d: '%s' runs into the bar", w, h, l->text);
            for (int j = 0; j < i; j++)
                if (hl.label[j].y - l->y < (int)(f.ascent + f.descent))
                    fail_msg("%dx%d: '%s' touches '%s'", w, h, l->text, hl.label[j].text);
        }
        /* A small view may have no room beside the sphere: then none at
         * all (numbers without their word say nothing); from 200 rows up
         * the word, 0 and 128+. */
        if (hl.n == 0 && h < 200)
            continue;
        if (!word || !zero || (!top && h >= 200))
            fail_msg("%dx%d: the bar lacks its word, 0 or 128+ (%d labels)", w, h, hl.n);
        /* None covers the sphere. */
        int cx, cy, r;
        sl_layout_disc(view, &cx, &cy, &r);
        for (int i = 0; i < hl.n; i++)
            if (sl_box_meets_disc(hl.label[i].back, cx, cy, r))
                fail_msg("%dx%d: '%s' covers the sphere", w, h, hl.label[i].text);
    }
}

/* A view in pages (the plate at 400x300) says how to reach the rest in
 * the HUD for as long as it shows, at every size; without pages no line
 * says so. */
static void a_paged_view_says_how_to_reach_the_rest(void **state)
{
    (void)state;
    const int sz[][2] = {{400, 300}, {600, 600}, {1280, 960}};
    for (size_t k = 0; k < sizeof sz / sizeof sz[0]; k++) {
        sl_lab lab;
        sl_lab_init(&lab);
        for (int paged = 0; paged < 2; paged++) {
            sl_hud_figures fig = {2.5, NULL, NULL, NULL, NULL, NULL, NULL,
                                  paged ? "plate page 1/3: P next" : NULL};
            const sl_layout *L = make(&lab, sz[k][0], sz[k][1], &fig);
            bool said = false;
            for (int i = 0; i < L->nlines; i++)
                said = said || strstr(L->lines[i].text, "plate page 1/3: P next") != NULL;
            if (said != (paged == 1))
                fail_msg("%dx%d: pages %s, the HUD %s it", sz[k][0], sz[k][1],
                         paged ? "given" : "not given", said ? "says" : "does not say");
        }
    }
}

static const struct CMUnitTest hud_tests[] = {
    cmocka_unit_test(a_paged_view_says_how_to_reach_the_rest),
    cmocka_unit_test(reference_view_counts_no_triangles),
    cmocka_unit_test(overlays_never_cover_the_sphere_or_each_other),
    cmocka_unit_test(the_hud_shows_at_every_size),
    cmocka_unit_test(compare_hud_stays_in_the_empty_cell),
    cmocka_unit_test(projector_capitals_are_20_px),
    cmocka_unit_test(help_cuts_no_word),
    cmocka_unit_test(tour_captions_show_in_full),
    cmocka_unit_test(heat_bar_is_numbered),
    cmocka_unit_test(help_reflows_into_columns),
    cmocka_unit_test(code_panel_beside_the_picture),
    cmocka_unit_test(gizmo_markers_stay_clear),
    cmocka_unit_test(gizmo_marker_on_the_edge_is_named),
    cmocka_unit_test(keeps_what_the_caller_lists),
    cmocka_unit_test(mode_line_names_both_depths),
    cmocka_unit_test(fan_mode_line_names_the_depth_drawn),
    cmocka_unit_test(error_mode_says_what_it_measures),
    cmocka_unit_test(per_pixel_views_say_they_are_filled),
    cmocka_unit_test(messages_expire),
    cmocka_unit_test(compare_labels_leave_the_sphere_alone),
    cmocka_unit_test(compare_shading_names_its_cells),
    cmocka_unit_test(asked_for_error_figures_show_at_400x300),
    cmocka_unit_test(a_text_scale_too_large_says_so),
    cmocka_unit_test(messages_wrap_at_spaces_and_show_whole),
    cmocka_unit_test(frame_figure_is_labelled),
    cmocka_unit_test(error_view_names_a_driver_departure),
    cmocka_unit_test(text_scale_follows_the_window),
};

SL_TEST_MAIN(hud_tests)
