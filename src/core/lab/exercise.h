/*
 * exercise.h - exercises: match the picture, graded by the lab itself
 * (no GL).
 *
 * The tour shows; an exercise asks.  Each exercise is a START state (what
 * the student is given), a question, and an ANSWER: the keys that solve
 * it from the start.  The TARGET picture is the start with the answer's
 * keys pressed, so every target is reachable by keys alone.  The student
 * changes the picture (keys, mouse, the code panel's numbers) until it
 * matches the target within the exercise's thresholds: RMSE and largest
 * channel difference in 8-bit levels over the whole picture (golden.h's
 * sl_image_compare).  Headless, `shading-render --exercise FILE --check
 * STATE.ini` grades a saved state (state_file.h) the same way; in the
 * window the target and the student's picture show side by side with the
 * live figures (exercise_view.h).
 *
 * An exercise file is in the tour's family (tour.h): INI read with
 * libinih, line-numbered one-line messages, ';' and '#' start comments
 * anywhere.  An optional [exercises] section, then one [exercise] section
 * per exercise, in the order the keys walk them:
 *
 *   [exercises]  title = text
 *   [exercise]   id = w-directional    a short name: a-z 0-9 - _, unique (required)
 *                slides = 22-23        as a tour step's (required)
 *                prompt = text         the question (required; printable ASCII)
 *                scene, mode, compared, depth, rotate, polygon, keys, compare
 *                                      the START state, exactly as a tour step's keys
 *                                      (read by tour_file.c: the same defaults, checks
 *                                      and messages)
 *                answer = www          --keys syntax: the keys that solve it from the
 *                                      start (required, at least one)
 *                allow = light0.position.w, depth
 *                                      the fields the student may change (default none;
 *                                      exercise_fields.h, docs/exercises.md); the answer
 *                                      may change no other
 *                rmse = 0.5            pass when RMSE <= this, 0 to 255 (required)
 *                max = 8               and the largest channel difference <= this,
 *                                      0 to 255 (required)
 *                size = 512 512        the pixels both pictures are graded at
 *                hint = text           up to three, shown one at a time (H)
 *
 * The messages read "FILE:LINE: [exercise] key 'k' = v: expected ...".
 * The start and the target are computed once, when the file is loaded: a
 * key of `keys` or `answer` that would toggle an overlay, save, quit or
 * move the tour or the exercises is refused there.
 *
 * Two sources, as tour.h has tour.c and tour_file.c: exercise.c holds the
 * set, applies an exercise to the lab and answers the exercise keys (lab.c's
 * key table calls it, so it includes nothing above state.h); exercise_file.c
 * reads files and replays keys with the key handler, above it.
 */
#ifndef SHADING_EXERCISE_H
#define SHADING_EXERCISE_H

#include <stdbool.h>
#include <stddef.h>

#include "core/lab/exercise_fields.h"
#include "core/state/state.h"

/* The size an exercise is graded at when its file names none. */
#define SL_EXERCISE_DEFAULT_SIZE 512

/* A lecture's worth: more than this is a mistake. */
#define SL_EXERCISE_MAX 256
#define SL_EXERCISE_ID_MAX 32
/* Characters of a prompt or a hint as written (the HUD wraps them). */
#define SL_EXERCISE_TEXT_MAX 180
#define SL_EXERCISE_TITLE_MAX 120
#define SL_EXERCISE_MAX_HINTS 3
#define SL_EXERCISE_MAX_ALLOW 16
#define SL_EXERCISE_ANSWER_MAX 160
/* The longest line sl_exercise_caption or a hint's message holds. */
#define SL_EXERCISE_LINE_MAX (SL_EXERCISE_TEXT_MAX + 128)


typedef struct sl_exercise {
    int line; /* of its [exercise] header */
    char id[SL_EXERCISE_ID_MAX + 1];
    int first_slide;
    char slides[64]; /* as the tour writes them back: "22-23", "3, 20" */
    char prompt[SL_EXERCISE_TEXT_MAX + 1];
    char hints[SL_EXERCISE_MAX_HINTS][SL_EXERCISE_TEXT_MAX + 1];
    int hint_count;
    char answer[SL_EXERCISE_ANSWER_MAX + 1]; /* as written, --keys syntax */
    sl_exercise_allow allow[SL_EXERCISE_MAX_ALLOW];
    int allow_count; /* 0: no panel number may change */
    double rmse;     /* pass: RMSE <= rmse */
    int max;         /* and max channel difference <= max */
    int width, height; /* the size both pictures are graded at (`size`; 512 x 512) */
    sl_state start;  /* the picture given; tour_step 0 */
    bool compare;    /* the compare view, in the start and the target */
    sl_compare_set compare_set; /* its cells (compare = a set's name) */
    sl_state target; /* start + answer */
} sl_exercise;

typedef struct sl_exercises sl_exercises;

void sl_exercises_free(sl_exercises *x);

/* The reader's side: an empty set, an exercise appended (false past
 * SL_EXERCISE_MAX or out of memory), the lines composed once all are in. */
sl_exercises *sl_exercises_new(const char *file);
void sl_exercises_set_title(sl_exercises *x, const char *title);
bool sl_exercises_add(sl_exercises *x, const sl_exercise *e);
void sl_exercises_finish(sl_exercises *x);

/* Exercises are numbered from 1, as the keys, --step and the figures
 * count them.  NULL / 0 outside 1..count. */
int sl_exercises_count(const sl_exercises *x);
const char *sl_exercises_file(const sl_exercises *x);
const char *sl_exercises_title(const sl_exercises *x);
const sl_exercise *sl_exercise_at(const sl_exercises *x, int n);
/* The number of the exercise with this id, 0 when none has it. */
int sl_exercise_find(const sl_exercises *x, const char *id);
/* The ids in order, ", " between them, cut at size: for messages.
 * Returns buf. */
const char *sl_exercises_ids(const sl_exercises *x, char *buf, size_t size);

/* Shows exercise n: the picture becomes its start (the lab's draw path
 * stays), r returns to that start, the compare view is the exercise's,
 * no hint shows yet; the other overlays stay the viewer's.  False (lab
 * untouched) outside 1..count. */
bool sl_exercise_apply(const sl_exercises *x, int n, sl_lab *lab);

/* What is compared, as two labs drawn the same way (lab_frame.h's
 * sl_render_lab): the target, and the student's state as it is.  Both
 * take the student's draw path and the exercise's compare view, with the
 * gizmo and the plate off, so an overlay the student left on is not a
 * wrong answer.  The target's other fields are `student`'s. */
void sl_exercise_target_lab(const sl_exercise *e, const sl_lab *student, sl_lab *out);
void sl_exercise_student_lab(const sl_exercise *e, const sl_lab *student, sl_lab *out);

/* The figures of one comparison, and the verdict. */
typedef struct sl_exercise_match {
    double rmse;       /* 8-bit levels, over every channel of the picture */
    int max;           /* largest channel difference, 0-255 */
    bool size_mismatch;
    bool pass;
    bool locked;       /* a field outside `allow` differs from the start */
    bool at_size;      /* measured at the exercise's own size, as --check
                          measures: only then is pass a verdict (a window
                          smaller than that measures its two halves, and
                          says what the verdict needs) */
    char reason[SL_EXERCISE_LINE_MAX]; /* why it did not pass, "" when it did */
} sl_exercise_match;
/* The verdict (docs/design.md, "Exercises and grading"): m->pass when
 * every field outside `allow` equals the exercise's start, each light the
 * target has on is of the target's kind (w = 0 a direction, else a
 * point: slide 22), and the figures are within the thresholds.  m->reason names a locked field that differs
 * ("locked in this exercise: light0.position.x is -1000, the start has
 * -1"), else, when the picture does not match, the allowed fields that
 * differ from the target's, without the target's values ("depth: more
 * than needed"). */
void sl_exercise_judge(const sl_exercise *e, const sl_state *student, sl_exercise_match *m);
/* The first locked field in which s differs from e's start: false when
 * none, else true with the message in msg. */
bool sl_exercise_locked(const sl_exercise *e, const sl_state *s, char *msg, size_t size);
/* The window keeps the contract: after a key (or a drag or a panel edit)
 * changed the lab from `before`, one that changed a locked field of the
 * exercise shown is undone (the state, r's start and the overlays as
 * before) and its message returned, composed in lab->said; NULL when
 * the change stands.  Starting light 0's motion (O) where its position is
 * locked is refused the same way. */
const char *sl_exercise_guard(sl_lab *lab, const sl_lab *before);
/* The figures as the window shows them: "match: RMSE 0.42 (pass <= 0.5),
 * max 3 (<= 8): solved - . for the next exercise". */
const char *sl_exercise_status(const sl_lab *lab, const sl_exercise_match *m, char *buf,
                               size_t size);
/* --check's line: "exercise=ID rmse=0.4213 max=3 pass=yes" (without
 * the reason, which the caller puts last). */
const char *sl_exercise_check_line(const sl_exercise *e, const sl_exercise_match *m, char *buf,
                                   size_t size);

/* The exercise the lab shows (lab->ov.exercise), or NULL. */
const sl_exercise *sl_exercise_shown(const sl_lab *lab);
/* Its caption for the HUD: "exercise 3/10, slides 22-23: <prompt>", or
 * NULL without one.  Lives as long as the set. */
const char *sl_exercise_caption(const sl_lab *lab);
/* The hints shown so far (lab->ov.exercise_hints of them), i = 0 first:
 * "hint 1/3: ...", NULL past them. */
const char *sl_exercise_hint(const sl_lab *lab, int i);

/* True when the panel may change field: no exercise shows, or the
 * exercise's `allow` names it (exercise_fields.h).  The panel's Tab and Up / Down are to ask
 * this (a locked number is skipped, not changed). */
bool sl_exercise_allows(const sl_lab *lab, sl_panel_sel field);

/* c and C in an exercise: the two pictures are the exercise's, its
 * compare view or not (sl_exercise_target_lab), so a compare view of the
 * student's own would show in neither picture while the HUD named it.
 * The keys change nothing then and say why: this message, NULL when no
 * exercise shows. */
const char *sl_exercise_refuses_compare(const sl_lab *lab);

/* The exercise keys (rows of lab.c's key table): H the next hint, '.'
 * the next exercise, ',' the previous one.  Without exercises, or at
 * either end, the picture stays and the message says why. */
#define SL_KEY_EXERCISE_HINT 'H'
#define SL_KEY_EXERCISE_NEXT '.'
#define SL_KEY_EXERCISE_PREV ','
sl_action sl_key_exercise(sl_lab *lab, int key);

#endif
