/*
 * exercise_view.h - an exercise's pictures drawn and compared (GL).
 *
 * Grading is a comparison of two pictures drawn by the lab's own code:
 * the exercise's target and the student's state (exercise.h says which
 * overlays count).  Headless, each is drawn alone into the same w x h
 * drawable, exactly as shading-render draws a state (lab_frame.h's
 * sl_render_lab), read back and compared with golden.h's sl_image_compare.
 * In the window the two are drawn side by side, each half of the picture's
 * cell, and the halves are read back and compared every frame: the figure
 * the student sees is the one of the pictures on the screen.
 */
#ifndef SHADING_EXERCISE_VIEW_H
#define SHADING_EXERCISE_VIEW_H

#include <stdbool.h>
#include <stddef.h>

#include "shading/exercise.h"
#include "shading/render.h"
#include "shading/textbox.h"

/* shading-render --exercise FILE --check STATE.ini: exercise e's target
 * and `student` each drawn into (0, 0, w, h) of the current drawable
 * (which must be at least that large), compared, and judged by the
 * exercise's thresholds.  False with a reason when a mesh or the read-back
 * fails. */
bool sl_exercise_grade(sl_renderer *r, const sl_exercise *e, const sl_lab *student, int w, int h,
                       sl_exercise_match *m, char *err, size_t errlen);

/* The picture of a lab state in the rectangle (x, y, w, h) of the
 * drawable: one frame, or the compare view's grid within it (without its
 * labels, which are drawn for a whole drawable). */
bool sl_exercise_picture(sl_renderer *r, const sl_lab *lab, int x, int y, int w, int h, char *err,
                         size_t errlen);

/* The window's exercise view, in the cell (x, y, w, h) of a win_w x
 * win_h window: the target in the left half, the student's picture
 * (lab's state) in the right, each (w / 2) x h; both halves read back and
 * compared into m (judged).  Then, over them: "target" and "yours" above
 * the halves, the exercise's caption, the hints shown, and the status line
 * (sl_exercise_status: the figures, and "solved" with the key for the
 * next exercise).  Nothing is drawn and false is returned (with a reason)
 * when the lab shows no exercise. */
bool sl_exercise_view_draw(sl_renderer *r, const sl_lab *lab, int x, int y, int w, int h,
                           int win_w, int win_h, sl_exercise_match *m, char *err, size_t errlen);
/* What the window's HUD must leave alone in that view (layout.h's keep
 * boxes): the text above and below the pictures at the text scale the
 * view draws it (sl_text_scale of the window), the two spheres' discs
 * and the line between them.  Writes at most max boxes (5 are needed) and
 * returns how many; 0 when the lab shows no exercise. */
int sl_exercise_view_keep(const sl_lab *lab, int x, int y, int w, int h, float scale, sl_box *out,
                          int max);

#endif
