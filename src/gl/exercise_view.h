/*
 * exercise_view.h - an exercise's pictures drawn and compared (GL).
 *
 * Grading is a comparison of two pictures drawn by the lab's own code:
 * the exercise's target and the student's state (exercise.h says which
 * overlays count).  Headless, each is drawn alone into the same w x h
 * drawable, exactly as shading-render draws a state (lab_frame.h's
 * sl_render_lab), read back and compared with golden.h's sl_image_compare.
 * In the window the two are drawn side by side, each in half of the
 * picture's cell between the bands of text (exercise_layout.h), and both
 * are read back and compared every frame: the figure the student sees is
 * the one of the pictures on the screen.
 */
#ifndef SHADING_EXERCISE_VIEW_H
#define SHADING_EXERCISE_VIEW_H

#include <stdbool.h>
#include <stddef.h>

#include "core/lab/exercise.h"
#include "gl/render.h"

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

/* The window's exercise view in the cell (x, y, w, h) of a win_w x win_h
 * window, laid out by exercise_layout.h at the window's text scale: the
 * target in the left picture, the student's picture (lab's state) in the
 * right, both read back and compared into m (judged); then the line
 * between them, and the caption, "target" and "yours", the hints shown
 * and the match line (sl_exercise_status) in the bands above and below.
 * Nothing is drawn and false is returned (with a reason) when the lab
 * shows no exercise. */
bool sl_exercise_view_draw(sl_renderer *r, const sl_lab *lab, int x, int y, int w, int h,
                           int win_w, int win_h, sl_exercise_match *m, char *err, size_t errlen);

#endif
