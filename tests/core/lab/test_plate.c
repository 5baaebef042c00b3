/* test_plate.c - the material plate's grid (plate.h): every preset has a
 * cell, cells do not overlap and stay in the drawable, each label is
 * inside its cell, a click picks the preset under it, and a pick is the
 * t key pressed until that material. */
#include "sl_test.h"

#include <math.h>
#include <string.h>

#include "core/lab/lab.h"
#include "core/scene/materials.h"
#include "core/lab/plate.h"

static bool inside(int x, int y, int w, int h, const sl_plate_cell *c)
{
    return x >= c->x && y >= c->y && x + w <= c->x + c->w && y + h <= c->y + c->h;
}

/* The built-in font: 8x13 cells, 3 rows below the baseline.  Every
 * page's cells; every preset on exactly one page, in order. */
static void check_layout(int w, int h)
{
    sl_plate_layout l;
    sl_plate_layout_make(w, h, 0, 8, 13, 3, 0, &l);
    const int pages = l.pages;
    assert_true(pages >= 1);
    int next = 0; /* the preset the next cell must show */
    for (int p = 0; p < pages; p++) {
        sl_plate_layout_make(w, h, 0, 8, 13, 3, p, &l);
        assert_int_equal(l.page, p);
        assert_int_equal(l.pages, pages);
        assert_true(l.count >= 1 && l.cols * l.rows >= l.count);
        for (int i = 0; i < l.count; i++) {
            const sl_plate_cell *c = &l.cells[i];
            assert_int_equal(c->material, next++);
            assert_true(c->x >= 0 && c->y >= 0 && c->x + c->w <= w && c->y + c->h <= h);
            for (int j = 0; j < i; j++) {
                const sl_plate_cell *d = &l.cells[j];
                bool apart = c->x >= d->x + d->w || d->x >= c->x + c->w ||
                             c->y >= d->y + d->h || d->y >= c->y + c->h;
                if (!apart)
                    fail_msg("%dx%d page %d: cells %d and %d overlap", w, h, p, i, j);
            }
            /* The sphere's square and the label (its glyph cells from the
             * descent below the baseline to the top) are inside the cell,
             * the sphere above the label. */
            assert_true(inside(c->sx, c->sy, c->ss, c->ss, c));
            int lw = (int)strlen(c->label) * 8;
            if (lw > 0 && !inside(c->lx, c->ly - 3, lw, 13, c))
                fail_msg("%dx%d: label '%s' leaves its cell", w, h, c->label);
            assert_true(lw == 0 || c->sy >= c->ly - 3 + 13 || c->ss == 0);
            /* A cell with room for a line of text has its label. */
            if (c->h >= 13 + 4 + 1 && c->w >= 8 + 4)
                assert_true(lw > 0);
            /* The label is the preset's name, whole when the cell is wide
             * enough for it, and whole on every page of a plate of pages. */
            const char *name = sl_material_at(c->material)->name;
            assert_int_equal(strncmp(c->label, name, strlen(c->label)), 0);
            if ((int)strlen(name) * 8 + 4 <= c->w || pages > 1)
                assert_string_equal(c->label, name);
        }
    }
    assert_int_equal(next, sl_material_count());
    /* Past the last page: the last page. */
    sl_plate_layout_make(w, h, 0, 8, 13, 3, pages + 5, &l);
    assert_int_equal(l.page, pages - 1);
}

/* At 400x300 whole names in one grid would leave spheres a few pixels
 * across: the plate takes pages, each sphere at least two label bands
 * (2 x 17 pixels) across and every name whole; at 1280x960 one page. */
static void a_small_plate_takes_pages_of_whole_names(void **state)
{
    (void)state;
    sl_plate_layout l;
    sl_plate_layout_make(400, 262, 0, 8, 13, 3, 0, &l);
    assert_true(l.pages > 1);
    for (int i = 0; i < l.count; i++) {
        assert_true(l.cells[i].ss >= 2 * 17);
        assert_string_equal(l.cells[i].label, sl_material_at(l.cells[i].material)->name);
    }
    /* The window keeps its HUD's rows below the grid: no cell there. */
    for (int p = 0; p < l.pages; p++) {
        sl_plate_layout k;
        sl_plate_layout_make(400, 262, 53, 8, 13, 3, p, &k);
        assert_true(k.pages >= l.pages);
        for (int i = 0; i < k.count; i++) {
            assert_true(k.cells[i].y >= 53);
            assert_true(k.cells[i].ss >= 2 * 17);
        }
    }
    sl_plate_layout_make(1280, 830, 70, 8, 13, 3, 0, &l);
    assert_int_equal(l.pages, 1);
    assert_int_equal(l.count, sl_material_count());
}

static void every_preset_has_a_cell_with_its_label_inside(void **state)
{
    (void)state;
    static const int sizes[][2] = {{768, 640}, {512, 512}, {1280, 960}, {640, 480},
                                   {300, 300}, {200, 900}, {2000, 150}, {64, 64}, {1, 1}};
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++)
        check_layout(sizes[i][0], sizes[i][1]);
}

/* Wide enough, every label is whole: the grid gives up sphere size
 * before it cuts a name. */
/* The names grow with the text scale, as the HUD does: the built-in
 * 8 x 13 cell (3 below the baseline) times the scale, rounded up; a scale
 * that is no number or not positive is 1. */
static void label_font_follows_the_text_scale(void **state)
{
    (void)state;
    int cw, lh, d;
    sl_plate_font(1.0f, &cw, &lh, &d);
    assert_true(cw == 8 && lh == 13 && d == 3);
    sl_plate_font(2.0f, &cw, &lh, &d);
    assert_true(cw == 16 && lh == 26 && d == 6);
    sl_plate_font(1.5f, &cw, &lh, &d);
    assert_true(cw == 12 && lh == 20 && d == 5);
    sl_plate_font(0.0f, &cw, &lh, &d);
    assert_true(cw == 8 && lh == 13 && d == 3);
    sl_plate_font(-3.0f, &cw, &lh, &d);
    assert_true(cw == 8 && lh == 13 && d == 3);
    sl_plate_font(NAN, &cw, &lh, &d);
    assert_true(cw == 8 && lh == 13 && d == 3);
}

/* What the window says of a plate in pages, the key's message and the
 * HUD's line alike: the next page, and on the last one that P closes. */
static void page_text_names_the_page_and_the_key(void **state)
{
    (void)state;
    char buf[64];
    sl_plate_page_text(0, 3, buf, sizeof buf);
    assert_string_equal(buf, "plate page 1/3: P next");
    sl_plate_page_text(2, 3, buf, sizeof buf);
    assert_string_equal(buf, "plate page 3/3: P closes");
    /* The HUD keeps its lines below the grid: more rows at scale 2. */
    assert_true(sl_plate_hud_rows(2.0f) > sl_plate_hud_rows(1.0f));
    assert_true(sl_plate_hud_rows(1.0f) >= SL_PLATE_HUD_LINES * 13);
}

static void labels_are_whole_when_they_can_be(void **state)
{
    (void)state;
    sl_plate_layout l;
    sl_plate_layout_make(768, 640, 0, 8, 13, 3, 0, &l);
    for (int i = 0; i < l.count; i++)
        assert_string_equal(l.cells[i].label, sl_material_at(i)->name);
    /* 768 wide, the longest name 15 characters: 6 columns of 128. */
    assert_int_equal(l.cols, 6);
    assert_true(l.cells[0].ss > 80);
    /* In reading order: the first preset at the top left. */
    assert_true(l.cells[0].y > l.cells[l.count - 1].y);
    assert_true(l.cells[0].x < l.cells[1].x);
}

static void a_click_picks_the_preset_under_it(void **state)
{
    (void)state;
    sl_plate_layout l;
    sl_plate_layout_make(640, 480, 0, 8, 13, 3, 0, &l);
    for (int i = 0; i < l.count; i++) {
        const sl_plate_cell *c = &l.cells[i];
        int m = -1;
        assert_true(sl_plate_pick(&l, c->sx + c->ss / 2, c->sy + c->ss / 2, &m));
        assert_int_equal(m, i);
        assert_true(sl_plate_pick(&l, c->x, c->y, &m));
        assert_int_equal(m, i);
        assert_true(sl_plate_pick(&l, c->x + c->w - 1, c->y + c->h - 1, &m));
        assert_int_equal(m, i);
    }
    int m = 99;
    assert_false(sl_plate_pick(&l, -1, 10, &m));
    assert_false(sl_plate_pick(&l, 10, 480, &m));
    /* The last row's empty cells pick nothing. */
    if (l.cols * l.rows > l.count) {
        const sl_plate_cell *last = &l.cells[l.count - 1];
        assert_false(sl_plate_pick(&l, last->x + last->w + 1, last->y + 1, &m));
    }
    assert_int_equal(m, 99);
}

/* A pick is t pressed until the material is the one picked: the same
 * state, name included, as --keys with that many t. */
static void a_pick_is_the_t_key(void **state)
{
    (void)state;
    for (int i = 0; i < sl_material_count(); i += 3) {
        sl_lab a, b;
        sl_lab_init(&a);
        (void)sl_lab_key(&a, 't');
        b = a;
        int n = sl_plate_choose_keys(&a, i);
        assert_true(n >= 1 && n <= sl_material_count());
        sl_action act = sl_plate_choose(&a, i);
        assert_int_equal(a.s.material, i);
        assert_string_equal(act.message, sl_material_at(i)->name);
        for (int k = 0; k < n; k++)
            (void)sl_lab_key(&b, 't');
        assert_memory_equal(&a.s, &b.s, sizeof a.s);
    }
    sl_lab lab;
    sl_lab_init(&lab);
    assert_int_equal(sl_plate_choose_keys(&lab, sl_material_count()), 0);
}

static void p_shows_and_hides_the_plate(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    assert_false(lab.ov.plate);
    sl_action a = sl_lab_key(&lab, 'P');
    assert_true(lab.ov.plate);
    assert_non_null(a.message);
    (void)sl_lab_key(&lab, 'P');
    assert_false(lab.ov.plate);
    /* An overlay: r keeps it, like the compare view. */
    (void)sl_lab_key(&lab, 'P');
    (void)sl_lab_key(&lab, 'r');
    assert_true(lab.ov.plate);
}

static const struct CMUnitTest plate_tests[] = {
    cmocka_unit_test(every_preset_has_a_cell_with_its_label_inside),
    cmocka_unit_test(a_small_plate_takes_pages_of_whole_names),
    cmocka_unit_test(label_font_follows_the_text_scale),
    cmocka_unit_test(page_text_names_the_page_and_the_key),
    cmocka_unit_test(labels_are_whole_when_they_can_be),
    cmocka_unit_test(a_click_picks_the_preset_under_it),
    cmocka_unit_test(a_pick_is_the_t_key),
    cmocka_unit_test(p_shows_and_hides_the_plate),
};

SL_TEST_MAIN(plate_tests)
