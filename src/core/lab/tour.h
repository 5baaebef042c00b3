/*
 * tour.h - the guided tour: the lecture, slide by slide, as a list of lab
 * states with a caption each (no GL).
 *
 * A tour is a file in the family of the scene files (INI read with libinih,
 * line-numbered messages; tours/lecture10.ini is the lecture's, docs/tour.md
 * the instructor's guide).  It is loaded once by a front end (--tour FILE)
 * and hung on the lab (sl_lab.tour); PgDn and PgUp (rows of lab.c's key
 * table) move sl_state.tour_step, so --keys '<pgdn><pgdn>' replays a
 * position on the tour like any other key.
 *
 * The format: an optional [tour] section, then one [step] section per step,
 * in the order PgDn walks them (the section is repeated, not numbered, so a
 * step is inserted without renumbering the rest):
 *
 *   [tour]     title = text
 *   [step]     slides = 22-23        the slides shown, "N", "N-M", comma-separated (required)
 *              caption = text        what to look at (required; printable ASCII)
 *              lesson = 7            the lesson of the lecture's list (optional)
 *              scene = PRESET|FILE   default lecture; a FILE relative to the tour's directory
 *              mode = flat           --mode's names (default flat)
 *              compared = subdivide  the mode the error view measures
 *              depth = 3             0 to SL_LAB_MAX_DEPTH (default 2)
 *              rotate = X,Y          degrees (default 0,0)
 *              polygon = fill|line
 *              keys = ...            --keys's syntax, applied after the keys above
 *              compare = true|false  the compare view (default false), or the
 *                                    name of its set: modes, viewer (the local
 *                                    viewer off and on), normalize (slides 43-45)
 *                                    or shading (slide 49)
 *              plate = true|false    the material plate (P) of every preset
 *                                    (default false)
 *
 * Every other state field is the lab's default: a step is a whole picture,
 * not a change to the one before.  ';' and '#' start comments anywhere, so
 * a caption holds neither.  Every value is checked as it is read; the
 * message reads "FILE:LINE: [step] key 'k' = v: expected ...", and the
 * keys of a step are replayed at load time, so a key that would toggle an
 * overlay, save, quit or move the tour is refused there, not at PgDn.
 *
 * Two sources, as scene.h has scene.c and scene_file.c: tour.c holds the
 * steps, applies them and answers PgDn / PgUp (the key table calls it, so
 * it includes nothing above state.h); tour_file.c reads files and replays
 * each step's keys with the key handler, above it.
 */
#ifndef SHADING_TOUR_H
#define SHADING_TOUR_H

#include <stdbool.h>
#include <stddef.h>

#include "core/state/state.h"

/* A tour is a page of text: more steps than this is a mistake. */
#define SL_TOUR_MAX_STEPS 256
/* Characters of a caption as written (the HUD and the figures wrap it). */
#define SL_TOUR_CAPTION_MAX 180
#define SL_TOUR_TITLE_MAX 120
/* The longest line sl_tour_step_caption returns, with its terminator. */
#define SL_TOUR_LINE_MAX (SL_TOUR_CAPTION_MAX + 128)

typedef struct sl_tour sl_tour;

void sl_tour_free(sl_tour *t);

/* The reader's side (tour_file.c builds a tour with these): a step as
 * read, checked and replayed. */
typedef struct sl_tour_step {
    int line;            /* of its [step] header */
    int lesson;          /* 0: none given */
    int first_slide;
    bool several_slides; /* "slides" or "slide" in the caption line */
    char slides[64];     /* as written back: "22-23", "3, 20" */
    char caption[SL_TOUR_CAPTION_MAX + 1];
    sl_state state;      /* after its keys; tour_step 0 */
    bool compare;        /* the compare view */
    sl_compare_set compare_set; /* its cells (compare = modes|viewer|normalize) */
    bool plate;          /* the material plate (plate.h) instead of the picture */
} sl_tour_step;
/* An empty tour named file (for sl_tour_file); NULL out of memory. */
sl_tour *sl_tour_new(const char *file);
void sl_tour_set_title(sl_tour *t, const char *title);
/* Appends a copy of st; false past SL_TOUR_MAX_STEPS or out of memory. */
bool sl_tour_add_step(sl_tour *t, const sl_tour_step *st);
/* Composes the caption lines ("3/24 slides ..."), once every step is in. */
void sl_tour_finish(sl_tour *t);

/* Steps are numbered from 1, as PgDn, --step and the figures count them. */
int sl_tour_count(const sl_tour *t);
const char *sl_tour_file(const sl_tour *t);
/* The [tour] title, or "" without one. */
const char *sl_tour_title(const sl_tour *t);
/* Of step n (1..count): the lesson number (0 when none is given), the
 * first slide, the slides as written back ("22-23", "3, 20"), and the
 * author's caption alone.  NULL / 0 outside 1..count. */
int sl_tour_lesson(const sl_tour *t, int n);
int sl_tour_first_slide(const sl_tour *t, int n);
const char *sl_tour_slides(const sl_tour *t, int n);
const char *sl_tour_text(const sl_tour *t, int n);
/* The line shown for step n: "3/24 slides 22-23: w = 0 against w = 1 ...";
 * NULL outside 1..count.  Lives as long as the tour. */
const char *sl_tour_step_caption(const sl_tour *t, int n);
/* The caption of the step the lab shows (for the HUD), or NULL when it
 * has no tour or is off it (tour_step 0). */
const char *sl_tour_caption(const sl_lab *lab);

/* Shows step n: the picture state becomes the step's (the lab's draw
 * path stays), the compare view is the step's, every other overlay stays
 * the viewer's, and r returns to this step.  False (lab untouched)
 * outside 1..count. */
bool sl_tour_apply(const sl_tour *t, int n, sl_lab *lab);

/* The PgDn / PgUp handler (a row of lab.c's key table): the next or
 * previous step of lab->tour; from off the tour, PgDn starts it.  At
 * either end, or without a tour, the picture stays and the message says
 * why.  The message of a step is its caption (the tour's storage). */
sl_action sl_key_tour(sl_lab *lab, int key);

/* A figure's file name for step n: "step-03-slide-22.png" (the step
 * zero-padded to the width of the count, the first slide to two digits).
 * False when n is out of range or the name does not fit. */
bool sl_tour_figure_name(const sl_tour *t, int n, char *buf, size_t size);

/* Breaks text into lines of at most cols characters at blanks (a word
 * longer than a line is cut), for the HUD and the figures.  Writes the
 * start and length of each line, at most max of them, and returns how
 * many lines the whole text needs (which may be more than max). */
size_t sl_tour_wrap(const char *text, size_t cols, size_t *start, size_t *len, size_t max);

#endif
