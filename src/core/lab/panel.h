/*
 * panel.h - the live code panel: the frame's GL calls as C, where every
 * number the lecture talks about can be changed (no GL).
 *
 * Nate Robins' tutors made the code on screen the control: click a number
 * and drag it, and the picture follows.  The panel is glcalls.h's text
 * with every light parameter written out (GL's defaults too, so that each
 * can be edited) and a list of its editable numbers: their place in the
 * text and the state field behind each.  The selection is a field
 * (sl_overlays.panel), not a place in the text, so it stays on its number
 * when lines come and go.
 *
 * Editable: every channel of every enabled light's ambient, diffuse,
 * specular and position (w included) and spot direction, its cutoff,
 * exponent and three attenuation factors; the global ambient; the glColor
 * (with colour material, or lighting off); every channel of the material
 * and its shininess; the two rotation angles; the depth of a subdivided
 * sphere.  Each has a step (Up / Down, a drag of SL_PANEL_DRAG_PX pixels),
 * a fine step (with Shift), and a range: GL's where GL has one (cutoff 0
 * to 90 or 180, exponent and shininess 0 to 128, attenuation >= 0 and not
 * all 0, w 0 or 1), the lab's elsewhere (colours 0 to 1 as the keys keep
 * them, positions within +-10, the depth within + and -'s cap).  A value
 * stops at its range with a message saying so, and after every change it
 * is rounded to its fine step, so it prints as "0.85", never "0.85000002".
 *
 * Keys (rows of lab.c's table, so --keys replays them): Tab and Shift+Tab
 * walk the numbers in reading order, then to no selection; Tab shows the
 * panel when it is hidden.  While the panel shows and a number is
 * selected, Up and Down change it by its step and Shift+Up / Shift+Down by
 * its fine step; otherwise those keys turn the model and move light 0 as
 * before.
 */
#ifndef SHADING_PANEL_H
#define SHADING_PANEL_H

#include <stdbool.h>
#include <stddef.h>

#include "core/codegen/glcalls.h"
#include "core/state/state.h"

/* Pixels of vertical drag per step. */
#define SL_PANEL_DRAG_PX 6

/* One editable number: text line (0 first), columns [col0, col1). */
typedef struct sl_panel_span {
    int line, col0, col1;
    sl_panel_sel field;
} sl_panel_span;

typedef struct sl_panel {
    char *text;          /* the lines, each ending in '\n' */
    int lines, widest;   /* line count, the longest line's characters */
    sl_panel_span *spans; /* in reading order */
    int count;
} sl_panel;

/* The panel of the lab's current picture drawn in a w x h viewport (its
 * glViewport and glOrtho lines).  False when memory runs out (out
 * emptied). */
bool sl_panel_build(const sl_lab *lab, int w, int h, sl_panel *out);
void sl_panel_free(sl_panel *p);
/* The span of a field, or -1 when the panel does not show it. */
int sl_panel_find(const sl_panel *p, sl_panel_sel field);

/* The field's name and range, one line: "GL_SPOT_CUTOFF of light 0: 0 to
 * 90, or 180".  Returns buf. */
const char *sl_panel_describe(sl_panel_sel field, const sl_lab *lab, char *buf, size_t size);
/* The field's value in the lab. */
double sl_panel_get(const sl_lab *lab, sl_panel_sel field);
/* Moves the field by `steps` steps (negative: down), fine steps when
 * fine, one step at a time, each stopped at the range and rounded to the
 * fine step.  Returns NULL, or a message when a value stopped or was
 * refused (static storage, valid until the next call). */
const char *sl_panel_nudge(sl_lab *lab, sl_panel_sel field, int steps, bool fine);

/* True when Up / Down edit: the panel shows, a number is selected and the
 * panel has it. */
bool sl_panel_editing(const sl_lab *lab);
/* Key handlers (lab.c's rows): Tab / Shift+Tab, and Up, Down, Shift+Up,
 * Shift+Down while sl_panel_editing. */
sl_action sl_panel_key_select(sl_lab *lab, int key);
sl_action sl_panel_key_change(sl_lab *lab, int key);

/* Where the panel's text is drawn, for the mouse: window pixels with the
 * origin at the bottom-left (as glViewport; GLUT's mouse y is from the
 * top: y = window height - 1 - mouse y).  x, top: the left and top edges
 * of the first line shown; each character a cell_w x cell_h cell; the
 * text's line first_line is shown first and `shown` lines in all
 * (glcalls_draw.c scrolls to keep the selection in view). */
#define SL_PANEL_VIEW_LINES 200
typedef struct sl_panel_layout {
    int x, top;
    int cell_w, cell_h;
    int first_line, shown;
    /* The rows drawn when lines wrap (sl_panel_place): each row's line,
     * first column, length and indent in cells; rows 0 means one row per
     * line from first_line, unwrapped. */
    int rows;
    int row_line[SL_PANEL_VIEW_LINES], row_col[SL_PANEL_VIEW_LINES];
    int row_len[SL_PANEL_VIEW_LINES], row_indent[SL_PANEL_VIEW_LINES];
} sl_panel_layout;
/* Where column col of line `line` is drawn: the cell's left x and top y,
 * and how many cells of the line its row holds from there; false when
 * the line is not shown. */
bool sl_panel_cell_at(const sl_panel_layout *l, int line, int col, int *x, int *y_top, int *room);
/* The panel placed in a box, ready to draw (glcalls.h's sl_panel_draw)
 * or to hand to another text renderer: a line wider than the box wraps
 * onto indented rows, never inside a number, and the layout's row map
 * says where each piece is; the text scrolls so that the selected number shows; the
 * selected number gets a highlight behind it; one or two lines under the
 * text say what it is and its range, or how to pick one. */
typedef enum sl_panel_ink {
    SL_PANEL_INK_CALL = 0, /* a call: white */
    SL_PANEL_INK_DATA,     /* a GLfloat array: light blue */
    SL_PANEL_INK_NOTE,     /* a comment, the scroll note: grey */
    SL_PANEL_INK_SELECTED, /* the selected number, over its highlight: black */
    SL_PANEL_INK_INFO,     /* the line under the text: yellow */
} sl_panel_ink;

#define SL_PANEL_INFO_MAX 160
#define SL_PANEL_INFO_LINES 6 /* the hint under the code wraps into at most this many */
typedef struct sl_panel_line {
    int x, y;          /* baseline-left, window pixels */
    sl_panel_ink ink;
    const char *text;  /* into the panel's text or the view's info: not terminated */
    int len;
} sl_panel_line;

typedef struct sl_panel_view {
    int x, y, w, h;          /* the box, window pixels, origin bottom-left */
    int cell_w, line_h;      /* a character's advance, a line's height */
    sl_panel_layout layout;  /* for sl_panel_hit */
    int nlines;
    sl_panel_line lines[SL_PANEL_VIEW_LINES];
    bool highlight;          /* a selected number is shown: its cell rectangle */
    int hx, hy, hw, hh;
    char info[SL_PANEL_INFO_LINES][SL_PANEL_INFO_MAX];
    bool info_cut; /* the box was too low for the whole hint */
    char note[SL_PANEL_INFO_MAX];   /* "lines 12-40 of 52 (Tab scrolls)" when some are hidden */
    int hidden_above, hidden_below; /* text lines scrolled out of the box */
} sl_panel_view;

/* Places p in the box (x, y, w, h) with cell_w x line_h character cells
 * and pad pixels inside the edges.  The view points into p's text: keep p
 * until it is drawn. */
void sl_panel_place(const sl_panel *p, const sl_lab *lab, int x, int y, int w, int h, int cell_w,
                    int line_h, int pad, sl_panel_view *out);

/* The span under window pixel (x, y), or -1. */
int sl_panel_hit(const sl_panel *p, const sl_panel_layout *l, int x, int y);
/* A drag: sets the field to `start` (its value when the button went
 * down) and moves it by one step per SL_PANEL_DRAG_PX pixels the pointer
 * went up since (dy_up; negative: down), exactly as that many Up or Down
 * presses would.  Returns sl_panel_nudge's message. */
const char *sl_panel_drag(sl_lab *lab, sl_panel_sel field, double start, int dy_up, bool fine);

#endif
