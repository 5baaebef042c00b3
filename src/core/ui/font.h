/*
 * font.h - the lab's two typefaces, DejaVu Sans for prose and DejaVu Sans
 * Mono for the code panel, embedded in the program at build time
 * (cmake/embed_binary.cmake), measured and rasterized by stb_truetype.
 * No GL: the layout (layout.h) decides what fits from these metrics, and
 * gl/text.c draws the glyphs this module bakes, so what is measured is
 * what is drawn.  Printable ASCII only; anything else counts as '?'.
 */
#ifndef SHADING_FONT_H
#define SHADING_FONT_H

#include <stdbool.h>
#include <stddef.h>

typedef enum sl_face {
    SL_FACE_SANS = 0, /* prose: the HUD, the help, captions, labels */
    SL_FACE_MONO,     /* the code panel */
    SL_FACE_COUNT
} sl_face;

/* The em in pixels at text scale 1: 12 px puts DejaVu's ascender and
 * descender (0.93 and 0.24 em) in the 15-pixel line the layout has kept
 * since the 8x13 font (textbox.h), with a row of air. */
#define SL_FONT_EM_PX 12.0f
#define SL_FONT_FIRST 32 /* ' ' */
#define SL_FONT_GLYPHS 95 /* ' ' to '~' */

/* A face at one size: what the layout needs to measure a string. */
typedef struct sl_font {
    sl_face face;
    float em;                        /* pixels per em */
    float ascent, descent;           /* pixels above and below the baseline */
    float cap;                       /* a capital's height ('H') */
    float ink_top, ink_bottom;       /* the highest and lowest ink of any glyph,
                                        above and below the baseline */
    float advance[SL_FONT_GLYPHS];   /* pixels each glyph moves the pen */
} sl_font;

/* The face at em pixels per em (clamped to 1..512). */
sl_font sl_font_at(sl_face face, float em);
/* Pixels the first n bytes of s take, and the whole of s (rounded up to
 * a whole pixel: a box this wide holds the ink). */
float sl_font_width_n(const sl_font *f, const char *s, size_t n);
int sl_font_width(const sl_font *f, const char *s);

/* A glyph baked into an atlas: its rectangle in the atlas and where it
 * sits relative to the pen (y down from the baseline, as stb_truetype
 * gives it), in pixels; the atlas is oversampled SL_FONT_OVERSAMPLE times
 * horizontally, so x0..x1 spans that many texels per pixel. */
#define SL_FONT_OVERSAMPLE 2
typedef struct sl_glyph {
    unsigned short x0, y0, x1, y1;
    float xoff, yoff, xoff2, yoff2;
    float advance;
} sl_glyph;
/* Rasterizes every glyph of f, anti-aliased, into a one-byte coverage
 * atlas of side x side pixels (zeroed here).  False when it does not fit:
 * sl_font_atlas_side says how large an atlas to ask for. */
bool sl_font_bake(const sl_font *f, unsigned char *pixels, int side, sl_glyph out[SL_FONT_GLYPHS]);
/* The smallest power-of-two side (64 up) that holds f's glyphs. */
int sl_font_atlas_side(const sl_font *f);

/* The embedded font file of a face. */
const unsigned char *sl_face_data(sl_face face, size_t *size);

#endif
