/* test_panel_draw.c - the live code panel drawn headless (panel_draw.h):
 * the selected number on its highlight, the layout it returns hits that
 * number, the line under the text says what it is, nothing is drawn
 * outside the panel's box. */
#include "sl_test.h"

#include "core/ui/textbox.h"

#include <GL/gl.h>
#include <string.h>

#include "platform/headless.h"
#include "core/image/image.h"
#include "core/lab/lab.h"
#include "core/lab/panel.h"
#include "gl/panel_draw.h"

static const unsigned char *px(const sl_image *img, int x, int y)
{
    /* Window pixels are bottom-up, the image's rows top first. */
    return img->pixels + 3 * ((size_t)(img->height - 1 - y) * img->width + x);
}

static void live_panel_highlights_the_selected_number(void **state)
{
    (void)state;
    const int w = 900, h = 700;
    char err[512];
    sl_headless *ctx = sl_headless_create(w, h, err, sizeof err);
    assert_non_null(ctx);
    sl_lab lab;
    sl_lab_init(&lab);
    sl_scene s;
    assert_true(sl_scene_preset("spot", &s));
    sl_lab_set_scene(&lab, &s);
    lab.s.mode = SL_MODE_SUBDIVIDE;
    /* The shininess: far down the text, so the panel must scroll. */
    lab.ov.glcalls = true;
    lab.ov.panel.kind = SL_PK_SHININESS;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    sl_panel_layout l;
    const int bx = 350, by = 100, bw = 540, bh = 300;
    assert_true(sl_panel_draw_lab(&lab, 600, 600, w, h, bx, by, bw, bh, &l));
    sl_image img = {0};
    assert_true(sl_headless_read(ctx, &img, err, sizeof err));
    sl_panel p;
    assert_true(sl_panel_build(&lab, 600, 600, &p));
    int sel = sl_panel_find(&p, lab.ov.panel);
    assert_true(sel >= 0);
    const sl_panel_span *sp = &p.spans[sel];
    int row = sp->line - l.first_line;
    assert_true(l.first_line > 0 && row >= 0 && row < l.shown);
    /* The highlight: the number's cells are mostly the mark's yellow,
     * its glyphs black. */
    int x0 = l.x + sp->col0 * l.cell_w, x1 = l.x + sp->col1 * l.cell_w;
    int y1 = l.top - row * l.cell_h, y0 = y1 - l.cell_h;
    long mark = 0, dark = 0, cells = 0;
    for (int y = y0; y < y1; y++) {
        for (int x = x0; x < x1; x++, cells++) {
            const unsigned char *c = px(&img, x, y);
            mark += c[0] > 230 && c[1] > 190 && c[1] < 240 && c[2] < 90;
            dark += c[0] < 30 && c[1] < 30 && c[2] < 30;
        }
    }
    assert_true(mark > cells / 2);
    assert_true(dark > 10);
    /* The layout hits it at its middle. */
    assert_int_equal(sl_panel_hit(&p, &l, (x0 + x1) / 2, (y0 + y1) / 2), sel);
    /* Outside the box nothing changed. */
    for (int y = 0; y < h; y += 7)
        for (int x = 0; x < w; x += 7)
            if (x < bx || x >= bx + bw || y < by || y >= by + bh)
                assert_int_equal(px(&img, x, y)[0] | px(&img, x, y)[1] | px(&img, x, y)[2], 0);
    /* The line under the text names the number in yellow. */
    char d[160];
    (void)sl_panel_describe(lab.ov.panel, &lab, d, sizeof d);
    assert_non_null(strstr(d, "GL_SHININESS: 0 to 128"));
    long info = 0;
    for (int y = by; y < by + 2 * l.cell_h; y++)
        for (int x = bx; x < bx + bw; x++)
            info += px(&img, x, y)[0] > 230 && px(&img, x, y)[1] > 200 && px(&img, x, y)[2] > 80 &&
                    px(&img, x, y)[2] < 130;
    assert_true(info > 100);
    sl_panel_free(&p);
    sl_image_free(&img);
    sl_headless_destroy(ctx);
}

/* The panel's cells follow the text scale like the HUD's (a projector
 * reads 2x), and the hit test still lands on the number under a cell. */
static void panel_follows_the_text_scale(void **state)
{
    (void)state;
    const int w = 1280, h = 960;
    char err[512];
    sl_headless *ctx = sl_headless_create(w, h, err, sizeof err);
    assert_non_null(ctx);
    sl_lab lab;
    sl_lab_init(&lab);
    lab.ov.glcalls = true;
    lab.ov.panel.kind = SL_PK_SHININESS;
    sl_panel p;
    assert_true(sl_panel_build(&lab, 600, 600, &p));
    int sel = sl_panel_find(&p, lab.ov.panel);
    assert_true(sel >= 0);
    int cells[2];
    for (int k = 0; k < 2; k++) {
        lab.ov.text_scale = k + 1;
        sl_panel_layout l;
        assert_true(sl_panel_draw_lab(&lab, 600, 600, w, h, 100, 20, 1150, 920, &l));
        cells[k] = l.cell_h;
        const sl_panel_span *sp = &p.spans[sel];
        int row = sp->line - l.first_line;
        assert_true(row >= 0 && row < l.shown);
        int x = l.x + sp->col0 * l.cell_w + l.cell_w / 2, y = l.top - row * l.cell_h - l.cell_h / 2;
        assert_int_equal(sl_panel_hit(&p, &l, x, y), sel);
    }
    assert_int_equal(cells[1], 2 * cells[0]);
    /* A narrow box keeps the text scale and wraps the lines wider than
     * it: every row it draws lies inside the box. */
    lab.ov.text_scale = 4;
    sl_panel_layout l;
    assert_true(sl_panel_draw_lab(&lab, 600, 600, w, h, 600, 20, 670, 920, &l));
    assert_int_equal(l.cell_w, sl_code_cell_w(4.0f));
    assert_true(p.widest * l.cell_w > 670);
    assert_true(l.rows > l.shown);
    for (int r = 0; r < l.rows; r++)
        assert_true(l.x + (l.row_indent[r] + l.row_len[r]) * l.cell_w <= 600 + 670);
    sl_panel_free(&p);
    sl_headless_destroy(ctx);
}

static const struct CMUnitTest panel_draw_tests[] = {
    cmocka_unit_test(panel_follows_the_text_scale),
    cmocka_unit_test(live_panel_highlights_the_selected_number),
};

SL_TEST_MAIN(panel_draw_tests)
