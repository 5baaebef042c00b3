/*
 * exercise_layout.h - the window's exercise view laid out (no GL): where
 * the two pictures, their texts and the line between them go, and what
 * the HUD must leave alone.  exercise_view.c draws the result; the tests
 * check it headless at any size (tests/test_exercise.c).
 *
 * The view's cell is cut into three bands, top to bottom:
 *   - above: the caption ("exercise 3/11, slides 22-23: <prompt>"),
 *     wrapped to the cell's width, then "target" and "yours" over their
 *     halves;
 *   - the pictures: the target in the left half, the student's picture
 *     in the right, each half the cell's width and the band's height,
 *     with a one-pixel line between them as tall as the pictures;
 *   - below: the hints H has shown (oldest first), then the match line
 *     (sl_exercise_status) at the foot.
 * The texts are bands of their own, so no text covers a sphere.  The
 * pictures keep at least half the cell's height, or the half's width when
 * that is less (the sphere's disc is a third of the picture's smaller
 * side, so more height would not grow it).  The rows left go, in this
 * order, to the labels, the match line at its longest (solved, or the
 * largest figures, so the figures changing moves nothing), the caption
 * (cut, ending in "...", only when even it does not fit) and the hints
 * from the newest back, each whole; the newest, the one H just asked for,
 * may take the pictures down to a third of the height.  Where every hint
 * of the exercise fits, the band keeps room for all of them from the
 * start, so H moves neither picture nor changes the figures measured on
 * them.  A hint left out is the oldest (each says "hint 2/3", so a gap
 * is seen), and its key message then shows in the HUD instead.
 *
 * The HUD describes the student's picture: it goes wholly into the
 * "yours" picture, around that sphere's disc.  sl_exercise_layout_keep
 * gives layout.h the boxes to avoid: the whole target half, both text
 * bands and the student's disc (in the exercise's compare view, the whole
 * student picture: its grid of spheres leaves no room to trust).
 * Coordinates are window pixels, origin bottom-left (glViewport's).
 */
#ifndef SHADING_EXERCISE_LAYOUT_H
#define SHADING_EXERCISE_LAYOUT_H

#include <stdbool.h>

#include "core/lab/exercise.h"
#include "core/ui/layout.h"
#include "core/ui/textbox.h"

/* Lines of text the view holds at most (a caption wrapped in a narrow
 * window, three hints, the match line, the two labels). */
#define SL_EXERCISE_VIEW_LINES 48

typedef enum sl_exercise_ink {
    SL_EXERCISE_INK_CAPTION = 0, /* white */
    SL_EXERCISE_INK_LABEL,       /* grey: "target", "yours" */
    SL_EXERCISE_INK_HINT,        /* yellow: a hint, the match line not yet passed */
    SL_EXERCISE_INK_PASS,        /* green: the match line when it passes */
} sl_exercise_ink;

typedef struct sl_exercise_line {
    sl_box back;         /* its backing, the text's width plus padding */
    int x, y;            /* the text's baseline-left end */
    sl_exercise_ink ink;
    char text[SL_EXERCISE_LINE_MAX];
} sl_exercise_line;

typedef struct sl_exercise_layout {
    float scale;            /* the text scale, at least 1 */
    int char_w, line_h, descent, pad;
    sl_text_metrics type;   /* the face the lines are measured in */
    sl_box cell;            /* the view */
    sl_box above, below;    /* the text bands (full width; 0 high when empty) */
    sl_box picture[2];      /* 0 the target, 1 yours: where each is drawn */
    sl_box disc[2];         /* the square around each sphere's disc (keepout.h's
                               sl_keep_disc: the outline's margin included) */
    sl_box rule;            /* the line between the halves, the pictures' height */
    bool compare;           /* the pictures are the compare view's grids */
    bool heat_bar;          /* the student's picture is the error view: its colour
                               scale runs up the picture's right edge */
    int hints_listed;       /* hints in the list below */
    int hints_left_out;     /* hints H has shown that the room left out (the oldest) */
    const char *shows[1 + SL_EXERCISE_MAX_HINTS]; /* the caption and the hints listed,
                                                     whole; NULL past them */
    int nlines;
    sl_exercise_line lines[SL_EXERCISE_VIEW_LINES];
} sl_exercise_layout;

/* Lays out the exercise the lab shows in the cell (x, y, w, h) at a text
 * scale (hud.h's sl_text_scale of the window; below 1 counts as 1).  m:
 * the figures the match line says (NULL: the band alone, the line left
 * "not yet").  Without an exercise, or in a cell under 2 x 1 pixels,
 * everything is 0 x 0 and there are no lines. */
void sl_exercise_layout_make(const sl_lab *lab, const sl_exercise_match *m, int x, int y, int w,
                             int h, float scale, sl_exercise_layout *out);

/* The boxes the window's HUD must leave alone (layout.h's keep boxes):
 * the target half, the two text bands, the student's disc, and the error
 * view's colour scale when the student shows it.  Writes at most max (5
 * are needed, fewer than 4 is no room) and returns how many; 0 without an
 * exercise. */
int sl_exercise_layout_keep(const sl_exercise_layout *L, sl_box *out, int max);

/* The window's HUD over the view (layout.h): appends the keep boxes to
 * keep (max in all; in->keep must be keep or NULL, its in->nkeep boxes
 * stay), sets in->keep, in->nkeep and in->keep_only, and drops a key's
 * message (in->fig.message) the view already shows.  Nothing changes
 * without an exercise. */
void sl_exercise_layout_hud(const sl_exercise_layout *L, sl_layout_in *in, sl_box *keep, int max);

/* True when the view already shows text whole: the caption or a hint in
 * its list.  The window leaves such a key message (. , H) out of the HUD,
 * so a hint is not shown twice. */
bool sl_exercise_layout_shows(const sl_exercise_layout *L, const char *text);

#endif
