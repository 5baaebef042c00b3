/*
 * test_compare - the compare view's layout and its pixels.
 *
 * The layout must tile any drawable, however degenerate (0 high, 1 x 2000),
 * without gaps, overlap or a division by zero; and each cell of the sheet
 * must be the picture shading-render draws for that mode at the cell's size.
 */
#include <stdlib.h>
#include <string.h>

#include "gl/compare.h"
#include "core/image/golden.h"
#include "platform/headless.h"
#include "core/image/image.h"
#include "core/lab/lab.h"
#include "gl/lab_frame.h"
#include "gl/render.h"
#include "core/ui/cell_label.h"
#include "gl/text.h"
#include "sl_test.h"

static void modes_are_every_mode_in_order(void **state)
{
    (void)state;
    sl_mode m[SL_MODE_COUNT + 4];
    int n = sl_compare_modes(m, SL_MODE_COUNT + 4);
    /* Every mode the table does not mark not_compared, in its order. */
    int want = 0;
    for (int i = 0; i < SL_MODE_COUNT; i++)
        if (!sl_mode_at((sl_mode)i)->not_compared)
            assert_int_equal(m[want++], i);
    assert_int_equal(n, want);
    assert_int_equal(sl_compare_modes(m, 2), 2);
}

/* Every pixel of w x h is covered by exactly one cell. */
static void check_tiling(int w, int h, int n)
{
    int total = 0;
    for (int i = 0; i < n; i++) {
        sl_rect c = sl_compare_cell(w, h, n, i);
        assert_true(c.w >= 0 && c.h >= 0);
        assert_true(c.x >= 0 && c.y >= 0 && c.x + c.w <= w && c.y + c.h <= h);
        total += c.w * c.h;
        for (int j = 0; j < i; j++) {
            sl_rect d = sl_compare_cell(w, h, n, j);
            bool apart = c.x + c.w <= d.x || d.x + d.w <= c.x || c.y + c.h <= d.y ||
                         d.y + d.h <= c.y;
            if (!apart)
                fail_msg("%dx%d n=%d: cells %d and %d overlap", w, h, n, i, j);
        }
    }
    int cols, rows;
    sl_compare_grid(w, h, n, &cols, &rows);
    assert_true(cols * rows >= n);
    assert_true(cols * (rows - 1) < n);
    /* A full grid covers everything; a grid with empty cells covers the rest. */
    if (cols * rows == n)
        assert_int_equal(total, w * h);
    else
        assert_true(total <= w * h);
}

static void cells_tile_any_size(void **state)
{
    (void)state;
    static const int sizes[][2] = {{600, 600}, {1500, 500}, {500, 1500}, {601, 599}, {1, 2000},
                                   {2000, 1}, {1, 1},      {7, 0},      {0, 7},     {0, 0}};
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++)
        for (int n = 1; n <= 6; n++)
            check_tiling(sizes[s][0], sizes[s][1], n);
}

static void wide_sheet_is_one_row(void **state)
{
    (void)state;
    int cols, rows;
    sl_compare_grid(1500, 500, 3, &cols, &rows);
    assert_int_equal(cols, 3);
    assert_int_equal(rows, 1);
    sl_compare_grid(600, 600, 4, &cols, &rows);
    assert_int_equal(cols, 2);
    assert_int_equal(rows, 2);
    sl_rect first = sl_compare_cell(1500, 500, 3, 0);
    assert_int_equal(first.x, 0);
    assert_int_equal(first.w, 500);
    assert_int_equal(first.h, 500);
}

static void labels_name_mode_and_depth(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    lab.s.depth = 5;
    char buf[64];
    sl_compare_label(&lab, SL_MODE_SUBDIVIDE, buf, sizeof buf);
    assert_string_equal(buf, "subdivide d5");
    sl_compare_label(&lab, SL_MODE_FLAT, buf, sizeof buf);
    assert_string_equal(buf, "flat");
    lab.s.compared = SL_MODE_INTERPOLATE;
    sl_compare_label(&lab, SL_MODE_ERROR, buf, sizeof buf);
    assert_string_equal(buf, "error of interpolate");
    lab.s.compared = SL_MODE_SUBDIVIDE;
    sl_compare_label(&lab, SL_MODE_ERROR, buf, sizeof buf);
    assert_string_equal(buf, "error of subdivide d5");
    /* Line mode: the heat map and the reference are the filled sphere's
     * (sl_frame_for), the geometry cells draw lines. */
    lab.s.line = true;
    sl_compare_label(&lab, SL_MODE_ERROR, buf, sizeof buf);
    assert_string_equal(buf, "error of subdivide d5 (fill)");
    sl_compare_label(&lab, SL_MODE_REFERENCE, buf, sizeof buf);
    assert_string_equal(buf, "reference (fill)");
    sl_compare_label(&lab, SL_MODE_SUBDIVIDE, buf, sizeof buf);
    assert_string_equal(buf, "subdivide d5");
    /* The longest of them fits the 240-pixel cells of a 1200x420 sheet:
     * 6 pixels in, 8 a character. */
    lab.s.depth = 8;
    sl_compare_label(&lab, SL_MODE_ERROR, buf, sizeof buf);
    assert_true(6 + 8 * (int)strlen(buf) <= sl_compare_cell(1200, 420, 5, 0).w);
    lab.s.line = false;
    lab.s.depth = 5;
    /* The fan has no reference: its per-pixel cells show it as it is and
     * say so (they were labelled "error of subdivide d2"). */
    sl_scene fan;
    assert_true(sl_scene_preset("fan", &fan));
    sl_lab_set_scene(&lab, &fan);
    sl_compare_label(&lab, SL_MODE_ERROR, buf, sizeof buf);
    assert_string_equal(buf, "error: no reference");
    sl_compare_label(&lab, SL_MODE_REFERENCE, buf, sizeof buf);
    assert_string_equal(buf, "reference: no reference");
    sl_compare_label(&lab, SL_MODE_FLAT, buf, sizeof buf);
    assert_string_equal(buf, "flat");
}

static void render_into(int w, int h, const sl_lab *lab, sl_image *out)
{
    char err[512];
    sl_headless *ctx = sl_headless_create(w, h, err, sizeof err);
    if (!ctx)
        fail_msg("%s", err);
    sl_renderer *r = sl_renderer_create();
    assert_non_null(r);
    if (!sl_render_lab(r, lab, w, h, err, sizeof err))
        fail_msg("%s", err);
    if (!sl_headless_read(ctx, out, err, sizeof err))
        fail_msg("%s", err);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* Each cell equals its own state's image at the cell's size, except the
 * label's corner and the one-pixel frame; and the label is really drawn.
 * For every compare set: the modes, the local viewer off and on, the
 * normalization cases. */
static void check_cells(sl_compare_set set, int w, int h)
{
    sl_lab lab;
    sl_lab_init(&lab);
    lab.s.rot_x = 20.0f;
    lab.s.rot_y = 30.0f;
    lab.s.depth = 3;
    lab.ov.compare = true;
    lab.ov.compare_set = set;
    if (set != SL_COMPARE_MODES) {
        /* A highlight to move and to scale: the viewer and the normals
         * matter for the specular term. */
        assert_true(sl_scene_preset("highlight", &lab.s.scene));
        lab.s.mode = SL_MODE_SUBDIVIDE;
    }
    sl_image sheet = {0};
    render_into(w, h, &lab, &sheet);
    sl_compare_item cells[SL_COMPARE_MAX_CELLS];
    int n = sl_compare_cells(&lab, cells, SL_COMPARE_MAX_CELLS);
    assert_int_equal(n, sl_compare_cell_count(&lab));
    for (int i = 0; i < n; i++) {
        sl_rect c = sl_compare_cell(w, h, n, i);
        assert_false(cells[i].lab.ov.compare);
        sl_image single = {0};
        render_into(c.w, c.h, &cells[i].lab, &single);
        const char *label = cells[i].label;
        /* The label's panel as compare.c draws it (cell_label.h), with a
         * margin; rows counted from the cell's top. */
        const sl_mode_info *mi = sl_mode_at(cells[i].mode);
        sl_cell_label cl;
        sl_cell_label_make(c.x, c.y, c.w, c.h, label, mi && mi->view == SL_VIEW_ERROR, 1.0f, &cl);
        const int label_w = cl.panel.x - c.x + cl.panel.w + 6,
                  label_h = c.y + c.h - cl.panel.y + 6;
        long differ = 0, label_lit = 0;
        int max_d = 0;
        for (int y = 0; y < c.h; y++) {
            for (int x = 0; x < c.w; x++) {
                /* Image rows are top first; the cell's top row is h - (c.y + c.h). */
                const uint8_t *a = &sheet.pixels[3 * ((size_t)(h - c.y - c.h + y) * w + c.x + x)];
                const uint8_t *b = &single.pixels[3 * ((size_t)y * c.w + x)];
                bool in_label = x < label_w && y < label_h;
                bool on_frame = (x == 0 && c.x > 0) || (y == 0 && c.y + c.h < h);
                if (in_label) {
                    /* Anti-aliased glyphs: a pixel at least half inked. */
                    label_lit += a[0] > 128 && a[1] > 128 && a[2] > 128;
                    continue;
                }
                if (on_frame)
                    continue;
                int d = 0;
                for (int k = 0; k < 3; k++) {
                    int dk = abs((int)a[k] - (int)b[k]);
                    d = dk > d ? dk : d;
                }
                differ += d > SL_CMP_CHANNEL_TOL;
                max_d = d > max_d ? d : max_d;
            }
        }
        printf("%s cell %d (%s, %dx%d at %d,%d): %ld pixels beyond %d levels, max %d\n",
               sl_compare_set_name(set), i, label, c.w, c.h, c.x, c.y, differ,
               SL_CMP_CHANNEL_TOL, max_d);
        /* Not bit identity: llvmpipe interpolates colours from positions in
         * the window, so the same frame at another window offset may differ
         * by a level (measured: at most 1, in the Gouraud cell).  The
         * goldens' rule applies instead. */
        if (differ > SL_CMP_BAD_BUDGET)
            fail_msg("%s cell %d (%s): %ld pixels differ from the %dx%d single image",
                     sl_compare_set_name(set), i, label, differ, c.w, c.h);
        if (label_lit < 20)
            fail_msg("cell %d: the label '%s' is not drawn (%ld lit pixels)", i, label, label_lit);
        sl_image_free(&single);
    }
    sl_image_free(&sheet);
}

static void each_cell_is_that_modes_image(void **state)
{
    (void)state;
    check_cells(SL_COMPARE_MODES, 480, 200);
}

static void each_cell_of_every_set_is_its_image(void **state)
{
    (void)state;
    check_cells(SL_COMPARE_VIEWER, 480, 240);
    check_cells(SL_COMPARE_NORMALIZE, 640, 360);
    check_cells(SL_COMPARE_SHADING, 600, 240);
}

/* The cells of each set are the states its lesson needs: the viewer pair
 * differs only in GL_LIGHT_MODEL_LOCAL_VIEWER, the normalization cells in
 * the scale and the normal mode (slides 43-45's seven cases), and C walks
 * the sets in order with the compare view on. */
static void sets_hold_their_cases(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_compare_item cells[SL_COMPARE_MAX_CELLS];
    lab.ov.compare_set = SL_COMPARE_VIEWER;
    assert_int_equal(sl_compare_cells(&lab, cells, SL_COMPARE_MAX_CELLS), 2);
    assert_false(cells[0].lab.s.scene.local_viewer);
    assert_true(cells[1].lab.s.scene.local_viewer);
    lab.ov.compare_set = SL_COMPARE_NORMALIZE;
    int n = sl_compare_cells(&lab, cells, SL_COMPARE_MAX_CELLS);
    assert_int_equal(n, 7);
    int off = 0, rescale = 0, on = 0, nonuniform = 0;
    for (int i = 0; i < n; i++) {
        const sl_scene *s = &cells[i].lab.s.scene;
        off += s->normalize == SL_NORMALIZE_OFF;
        rescale += s->normalize == SL_NORMALIZE_RESCALE;
        on += s->normalize == SL_NORMALIZE_ON;
        nonuniform += s->scale[0] != s->scale[1];
        assert_int_equal(cells[i].mode, lab.s.mode);
    }
    assert_true(off == 3 && rescale == 2 && on == 2 && nonuniform == 3);
    /* Slide 49: flat, Gouraud and Phong on the one sphere, at its depth. */
    lab.ov.compare_set = SL_COMPARE_SHADING;
    lab.s.depth = 3;
    assert_int_equal(sl_compare_cells(&lab, cells, SL_COMPARE_MAX_CELLS), 3);
    assert_int_equal(cells[0].mode, SL_MODE_FACETED);
    assert_int_equal(cells[1].mode, SL_MODE_SUBDIVIDE);
    assert_int_equal(cells[2].mode, SL_MODE_REFERENCE);
    assert_string_equal(cells[0].label, "flat: faceted d3");
    assert_string_equal(cells[1].label, "Gouraud: subdivide d3");
    /* Names: every set parses back, the list names each, nothing else parses. */
    for (int k = 0; k < SL_COMPARE_SET_COUNT; k++) {
        sl_compare_set back;
        assert_true(sl_compare_set_parse(sl_compare_set_name((sl_compare_set)k), &back));
        assert_int_equal(back, k);
        assert_non_null(strstr(sl_compare_set_list(), sl_compare_set_name((sl_compare_set)k)));
    }
    sl_compare_set junk;
    assert_false(sl_compare_set_parse("mode", &junk));
    /* C: compare on with every mode first, then the next set each press. */
    sl_lab_init(&lab);
    sl_action a = sl_lab_key(&lab, 'C');
    assert_true(lab.ov.compare && lab.ov.compare_set == SL_COMPARE_MODES);
    assert_non_null(a.message);
    (void)sl_lab_key(&lab, 'C');
    assert_int_equal(lab.ov.compare_set, SL_COMPARE_VIEWER);
    (void)sl_lab_key(&lab, 'C');
    assert_int_equal(lab.ov.compare_set, SL_COMPARE_NORMALIZE);
    (void)sl_lab_key(&lab, 'C');
    assert_int_equal(lab.ov.compare_set, SL_COMPARE_SHADING);
    (void)sl_lab_key(&lab, 'C');
    assert_int_equal(lab.ov.compare_set, SL_COMPARE_MODES);
}

/* The labels follow the text scale as the HUD does: at scale 2 a label
 * puts down four times the ink of scale 1 (the glyphs twice as wide and
 * tall), and its rows reach twice as far down the cell. */
static void labels_follow_the_text_scale(void **state)
{
    (void)state;
    const int w = 900, h = 400;
    long lit[2] = {0, 0};
    int rows[2] = {0, 0};
    for (int k = 0; k < 2; k++) {
        sl_lab lab;
        sl_lab_init(&lab);
        lab.ov.compare = true;
        lab.ov.text_scale = k + 1;
        sl_image sheet = {0};
        render_into(w, h, &lab, &sheet);
        /* Cell 0's top-left corner: the label on its black panel, away
         * from the sphere (which never reaches the corner). */
        for (int y = 0; y < 60; y++)
            for (int x = 0; x < 250; x++) {
                const uint8_t *p = &sheet.pixels[3 * ((size_t)y * w + x)];
                /* The glyphs are anti-aliased: their ink is the sum of
                 * the white's coverage, in levels, on the black panel. */
                if (p[0] > 32 && p[0] == p[1] && p[1] == p[2]) {
                    lit[k] += p[0];
                    if (y + 1 > rows[k])
                        rows[k] = y + 1;
                }
            }
        sl_image_free(&sheet);
    }
    printf("label: %ld lit pixels over %d rows at scale 1, %ld over %d at scale 2\n", lit[0],
           rows[0], lit[1], rows[1]);
    assert_true(lit[0] > 20 * 255);
    assert_true(lit[1] >= 3 * lit[0] && lit[1] <= 5 * lit[0]);
    assert_true(rows[1] >= 2 * rows[0] - 2);
}

static const struct CMUnitTest compare_tests[] = {
    cmocka_unit_test(labels_follow_the_text_scale),
    cmocka_unit_test(modes_are_every_mode_in_order),
    cmocka_unit_test(sets_hold_their_cases),
    cmocka_unit_test(each_cell_of_every_set_is_its_image),
    cmocka_unit_test(cells_tile_any_size),
    cmocka_unit_test(wide_sheet_is_one_row),
    cmocka_unit_test(labels_name_mode_and_depth),
    cmocka_unit_test(each_cell_is_that_modes_image),
};

SL_TEST_MAIN(compare_tests)
