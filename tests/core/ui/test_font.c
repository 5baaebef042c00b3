/* test_font.c - the embedded faces (core/ui/font.h) and the words the
 * layout wraps in them (textbox.h's sl_wrap), without GL. */
#include "sl_test.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/ui/font.h"
#include "core/ui/textbox.h"

static void faces_are_embedded_truetype(void **state)
{
    (void)state;
    for (int f = 0; f < SL_FACE_COUNT; f++) {
        size_t n = 0;
        const unsigned char *d = sl_face_data((sl_face)f, &n);
        /* A TrueType file starts with the version 1.0 tag. */
        assert_true(n > 100000);
        assert_memory_equal(d, "\x00\x01\x00\x00", 4);
    }
}

/* A string's width is the sum of its glyphs' advances; the mono face's
 * are all one, the prose face's are not; sizes scale the widths exactly
 * (advances are font units times one scale). */
static void widths_are_the_advances(void **state)
{
    (void)state;
    sl_font s = sl_font_at(SL_FACE_SANS, 12.0f), m = sl_font_at(SL_FACE_MONO, 12.0f);
    assert_true(sl_font_width_n(&s, "", 0) == 0.0f);
    float a = s.advance['i' - SL_FONT_FIRST], b = s.advance['W' - SL_FONT_FIRST];
    assert_true(b > 2.0f * a);
    assert_true(fabsf(sl_font_width_n(&s, "iW", 2) - (a + b)) < 1e-4f);
    assert_int_equal(sl_font_width(&s, "iW"), (int)ceilf(a + b - 1e-3f));
    for (int i = 1; i < SL_FONT_GLYPHS; i++)
        assert_true(fabsf(m.advance[i] - m.advance[0]) < 1e-4f);
    /* DejaVu Sans Mono: 1233 / 2048 of an em. */
    assert_true(fabsf(m.advance[0] - 12.0f * 1233.0f / 2048.0f) < 1e-3f);
    sl_font s25 = sl_font_at(SL_FACE_SANS, 30.0f);
    const char *t = "error of subdivide d3";
    float w1 = sl_font_width_n(&s, t, strlen(t)), w25 = sl_font_width_n(&s25, t, strlen(t));
    assert_true(fabsf(w25 - 2.5f * w1) < 1e-3f * w25);
    /* A byte outside printable ASCII counts as '?'. */
    assert_true(sl_font_width_n(&s, "\x01", 1) == s.advance['?' - SL_FONT_FIRST]);
    /* The line's rows (textbox.h): ascender and descender within 15. */
    assert_true(s.ascent + s.descent <= 15.0f && s.ascent > 10.0f && s.cap > 8.0f);
    /* The ink of printable ASCII lies within the font's line. */
    assert_true(s.ink_top > s.cap && s.ink_top <= s.ascent);
    assert_true(s.ink_bottom > 2.0f && s.ink_bottom <= s.descent + 0.5f);
}

/* The baked atlas has every glyph with ink, anti-aliased: coverage takes
 * values between none and full, not only the two. */
static void atlas_is_anti_aliased(void **state)
{
    (void)state;
    const float ems[] = {12.0f, 17.3f, 30.0f, 48.0f};
    for (size_t k = 0; k < sizeof ems / sizeof ems[0]; k++) {
        sl_font f = sl_font_at(SL_FACE_SANS, ems[k]);
        int side = sl_font_atlas_side(&f);
        assert_true(side >= 64 && side <= 4096);
        unsigned char *px = malloc((size_t)side * side);
        sl_glyph g[SL_FONT_GLYPHS];
        bool ok = sl_font_bake(&f, px, side, g);
        if (!ok) {
            free(px);
            side *= 2;
            px = malloc((size_t)side * side);
            ok = sl_font_bake(&f, px, side, g);
        }
        assert_true(ok);
        long partial = 0, full = 0;
        for (long i = 0; i < (long)side * side; i++) {
            partial += px[i] > 0 && px[i] < 255;
            full += px[i] == 255;
        }
        assert_true(partial > full / 4);
        for (int i = 1; i < SL_FONT_GLYPHS; i++) {
            assert_true(g[i].x1 > g[i].x0 && g[i].y1 > g[i].y0);
            assert_true(fabsf(g[i].advance - f.advance[i]) < 1e-3f);
        }
        /* 'H' stands on the baseline, its top the capital's height. */
        const sl_glyph *h = &g['H' - SL_FONT_FIRST];
        assert_true(fabsf(-h->yoff - f.cap) < 1.5f && fabsf(h->yoff2) < 1.5f);
        free(px);
    }
}

/* Every wrapped line fits its width in pixels, no word is cut, and the
 * words come out in their order. */
static void wrap_fits_and_keeps_every_word(void **state)
{
    (void)state;
    const char *text = "Gouraud on the 20 faces loses the highlight entirely, flat shading "
                       "puts it on one facet: WWWW mmmm iiii llll and the error view shows it";
    const float scales[] = {1.0f, 1.37f, 2.5f};
    for (size_t k = 0; k < 3; k++) {
        sl_text_metrics m = sl_text_metrics_for(scales[k]);
        for (int width = 12 * m.cw; width <= 90 * m.cw; width += 7) {
            char out[40][SL_HUD_TEXT_MAX];
            int n = sl_wrap(&m, text, width, 2, out, 40);
            assert_true(n >= 1 && n <= 40);
            char joined[1024] = "";
            for (int i = 0; i < n; i++) {
                if (sl_font_width(&m.font, out[i]) > width)
                    fail_msg("scale %.2f width %d: '%s' is %d px", scales[k], width, out[i],
                             sl_font_width(&m.font, out[i]));
                const char *p = out[i];
                while (*p == ' ')
                    p++;
                if (i)
                    strcat(joined, " ");
                strcat(joined, p);
            }
            assert_string_equal(joined, text);
        }
    }
}

/* A path longer than the line breaks after a slash; a run with none
 * where the line ends, and still nothing is lost. */
static void wrap_breaks_paths_at_slashes(void **state)
{
    (void)state;
    sl_text_metrics m = sl_text_metrics_for(1.0f);
    const char *path = "saved to /tmp/shading-lab/screenshots/lecture-subdivide.png";
    int width = sl_font_width(&m.font, "saved to /tmp/shading-lab/");
    char out[8][SL_HUD_TEXT_MAX];
    int n = sl_wrap(&m, path, width, 0, out, 8);
    assert_true(n >= 2);
    assert_string_equal(out[0], "saved to");
    assert_true(out[1][strlen(out[1]) - 1] == '/');
    /* A word of 400 'm's: no line is longer than the buffer. */
    char word[401];
    memset(word, 'm', 400);
    word[400] = '\0';
    n = sl_wrap(&m, word, 2000 * m.cw, 0, out, 8);
    size_t total = 0;
    for (int i = 0; i < n && i < 8; i++) {
        assert_true(strlen(out[i]) < SL_HUD_TEXT_MAX);
        total += strlen(out[i]);
    }
    assert_int_equal(total, 400);
    /* A width that holds nothing says so. */
    assert_int_equal(sl_wrap(&m, path, 2, 0, NULL, 0), 1 << 20);
}

static const struct CMUnitTest font_tests[] = {
    cmocka_unit_test(faces_are_embedded_truetype),
    cmocka_unit_test(widths_are_the_advances),
    cmocka_unit_test(atlas_is_anti_aliased),
    cmocka_unit_test(wrap_fits_and_keeps_every_word),
    cmocka_unit_test(wrap_breaks_paths_at_slashes),
};

SL_TEST_MAIN(font_tests)
