/*
 * textbox.h - boxes, lines and words of the window's text (no GL): the
 * pieces the layout (layout.h) is made of and the window draws
 * (text.h's sl_text_draw_layout).
 *
 * Coordinates are window pixels with the origin at the bottom-left, as
 * glViewport's; a text line's (x, y) is its baseline's left end.
 */
#ifndef SHADING_TEXTBOX_H
#define SHADING_TEXTBOX_H

#include <stdbool.h>
#include <stddef.h>

#include "core/ui/font.h"

/* The line's rows at text scale 1 (font.h's 12-pixel em: 0.93 em above
 * the baseline, 0.24 below): a 13-row glyph box, 3 of them under the
 * baseline, capitals 9 rows tall. */
#define SL_HUD_GLYPH_H 13
#define SL_HUD_DESCENT 3
/* A row of the GL-call panel at text scale 1: the glyph and 2 pixels of
 * air, so an underscore (light0_ambient) does not touch the row below. */
#define SL_CODE_LINE_H (SL_HUD_GLYPH_H + 2)
#define SL_HUD_CAP_H 9
/* The cell the material plate (plate.h) sizes its grid by at scale 1:
 * wider than DejaVu Sans's average letter, so its names fit. */
#define SL_HUD_CHAR_W 8
/* A line is the glyph and two rows of air. */
#define SL_HUD_LINE_H 15
/* Space between a box's edge and its text. */
#define SL_HUD_PAD 4

/* A rectangle in window pixels, origin bottom-left. */
typedef struct sl_box {
    int x, y, w, h;
} sl_box;

/* A box; a negative width or height is taken as 0. */
sl_box sl_box_make(int x, int y, int w, int h);
bool sl_box_overlap(sl_box a, sl_box b);
bool sl_box_inside(sl_box inner, sl_box outer);
/* True when a pixel of b lies within r of (cx, cy). */
bool sl_box_meets_disc(sl_box b, int cx, int cy, int r);

/* What colour a line is drawn in (text.c maps these to RGB). */
typedef enum sl_ink {
    SL_INK_TEXT = 0, /* white */
    SL_INK_DIM,      /* grey: hints */
    SL_INK_MESSAGE,  /* yellow: what the last key said */
    SL_INK_KEY,      /* cyan: key names in the help */
    SL_INK_COUNT
} sl_ink;

/* What a backing box holds: the HUD's is translucent over the picture,
 * the help's and the panel's are opaque, beside it. */
typedef enum sl_box_kind {
    SL_BOX_HUD = 0,
    SL_BOX_HELP,
    SL_BOX_CODE,
    SL_BOX_CAPTION, /* the tour step's caption, in a band of its own */
} sl_box_kind;

#define SL_HUD_TEXT_MAX 160
typedef struct sl_text_line {
    int x, y; /* baseline-left */
    sl_ink ink;
    sl_box_kind kind; /* the overlay it belongs to */
    /* A placed line is at most SL_HUD_TEXT_MAX - 1 bytes (sl_wrap); an
     * unplaced HUD item holds a key's whole message (hud.h's sl_note),
     * which the layout wraps or leaves out whole, never cuts. */
    char text[2 * SL_HUD_TEXT_MAX];
} sl_text_line;

#define SL_LAYOUT_MAX_LINES 320
#define SL_LAYOUT_MAX_BOXES 8

/* The window's overlays, laid out (layout.h's sl_layout_make). */
typedef struct sl_layout {
    int w, h;         /* the window */
    float scale;      /* the text scale in force */
    int char_w;       /* pixels per character at that scale */
    int line_h;       /* pixels per line */
    sl_box picture;   /* the picture's cell: the frame's viewport (or the
                         compare grid's); at the origin, 0x0 when the help
                         needs the whole window */
    sl_box side;      /* the help or the code panel beside it, else 0x0 */
    sl_box caption;   /* the tour caption's band over the picture, else 0x0 */
    sl_box_kind side_kind;
    int nboxes;
    sl_box boxes[SL_LAYOUT_MAX_BOXES];
    sl_box_kind box_kind[SL_LAYOUT_MAX_BOXES];
    int nlines;
    sl_text_line lines[SL_LAYOUT_MAX_LINES];
    int hud_hidden;   /* HUD lines left out for want of room */
    int help_hidden;  /* help rows on no page (too small a window) */
    int help_pages;   /* the help's pages, and the one shown (from 0) */
    int help_page;
    int code_hidden;  /* panel lines the box is too low for (panel.h scrolls) */
} sl_layout;

/* A text scale's type and cells: the prose face at that size, a unit of
 * width cw (the face's mean advance, rounded up: what the layout counts
 * widths in), the line and the padding, in pixels.  Every test of what
 * fits measures the string itself (sl_wrap, sl_text_cells). */
typedef struct sl_text_metrics {
    float scale;
    int cw, lh, pad;
    sl_font font;
} sl_text_metrics;
sl_text_metrics sl_text_metrics_for(float scale);
/* The code panel's cell at a text scale: the mono face's advance in whole
 * pixels, so a column is where a click finds it (panel.h). */
int sl_code_cell_w(float scale);
/* The em of the code panel's face in a cell of cell_w pixels. */
float sl_code_em(int cell_w);

/* Pixels s takes in m's face, and in units of m->cw (rounded up). */
int sl_text_px(const sl_text_metrics *m, const char *s);
int sl_text_cells(const sl_text_metrics *m, const char *s);

/* Splits text into lines at most width pixels wide in m's face, at
 * spaces; a word longer than a line breaks after its last '/' that fits
 * (a path), else where the line ends.  Continuation lines start with
 * indent spaces.  No line is longer than SL_HUD_TEXT_MAX - 1 bytes.
 * Writes at most max lines into out (out may be NULL to count) and
 * returns how many the text needs; a width of no use returns a count no
 * room holds (1 << 20). */
int sl_wrap(const sl_text_metrics *m, const char *text, int width, int indent,
            char (*out)[SL_HUD_TEXT_MAX], int max);
/* The text up to its first space, cut to fit out. */
void sl_first_word(const char *text, char out[SL_HUD_TEXT_MAX]);
/* The longest word (between spaces), in units of m->cw. */
int sl_longest_word(const sl_text_metrics *m, const char *s);
/* The longest run sl_wrap cannot break, in units of m->cw: a word, or in
 * a path the part between two slashes. */
int sl_longest_run(const sl_text_metrics *m, const char *s);

/* Adds a line whose slot (line_h tall) has its top at slot_top, and a
 * backing box; both stop quietly when the layout is full. */
void sl_layout_add_line(sl_layout *L, const sl_text_metrics *m, int x, int slot_top,
                        const char *text, sl_ink ink, sl_box_kind kind);
void sl_layout_add_box(sl_layout *L, sl_box b, sl_box_kind kind);

#endif
