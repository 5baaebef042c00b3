/* exercise_view.c - an exercise's target and the student's picture drawn,
 * read back and compared (see exercise_view.h). */
#include "gl/exercise_view.h"

#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

#include "gl/compare.h"
#include "core/ui/exercise_layout.h"
#include "core/image/golden.h"
#include "core/ui/hud.h"
#include "gl/lab_frame.h"
#include "gl/readback.h"
#include "gl/text.h"

static void match_of(const sl_image *student, const sl_image *target, const sl_exercise *e,
                     const sl_state *state, sl_exercise_match *m)
{
    sl_cmp_result c = sl_image_compare(student, target);
    m->rmse = c.rmse;
    m->max = c.max_diff;
    m->size_mismatch = c.size_mismatch;
    sl_exercise_judge(e, state, m);
}

bool sl_exercise_grade(sl_renderer *r, const sl_exercise *e, const sl_lab *student, int w, int h,
                       sl_exercise_match *m, char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    sl_lab target_lab, student_lab; /* 2.3 KB each */
    sl_exercise_target_lab(e, student, &target_lab);
    sl_exercise_student_lab(e, student, &student_lab);
    sl_image target = {0}, mine = {0};
    bool ok = sl_render_lab(r, &target_lab, w, h, err, errlen) &&
              sl_read_rgb(0, 0, w, h, &target, err, errlen) &&
              sl_render_lab(r, &student_lab, w, h, err, errlen) &&
              sl_read_rgb(0, 0, w, h, &mine, err, errlen);
    if (ok) {
        m->at_size = w == e->width && h == e->height;
        match_of(&mine, &target, e, &student->s, m);
    }
    sl_image_free(&target);
    sl_image_free(&mine);
    return ok;
}

bool sl_exercise_picture(sl_renderer *r, const sl_lab *lab, int x, int y, int w, int h, char *err,
                         size_t errlen)
{
    if (w < 1 || h < 1)
        return true;
    if (!lab->ov.compare) {
        sl_frame f = sl_frame_for(lab, lab->s.mode);
        return sl_render_view(r, &f, x, y, w, h, err, errlen);
    }
    /* The compare grid inside the rectangle, no labels: the exercise's
     * own texts go over it. */
    return sl_render_compare(r, lab, x, y, w, h, false, err, errlen);
}

bool sl_exercise_view_draw(sl_renderer *r, const sl_lab *lab, int x, int y, int w, int h,
                           int win_w, int win_h, sl_exercise_match *m, char *err, size_t errlen)
{
    const sl_exercise *e = sl_exercise_shown(lab);
    if (!e) {
        snprintf(err, errlen, "no exercise shown: start the lab with --exercise FILE");
        return false;
    }
    sl_lab target_lab, student_lab;
    sl_exercise_target_lab(e, lab, &target_lab);
    sl_exercise_student_lab(e, lab, &student_lab);
    /* The window's text scale, as the HUD's (a projector reads the
     * exercise as it reads the rest). */
    const float scale = sl_text_scale(&lab->ov, win_w, win_h);
    sl_exercise_layout L;
    sl_exercise_layout_make(lab, NULL, x, y, w, h, scale, &L);
    const sl_box *P = L.picture;
    memset(m, 0, sizeof *m);
    /* The verdict is --check's: both pictures at the exercise's size,
     * drawn at the window's corner before the view draws over them, when
     * the window holds that size.  A smaller window measures its halves,
     * and m->at_size says their figures are no verdict. */
    const bool at_size = e->width <= win_w && e->height <= win_h;
    if (at_size && !sl_exercise_grade(r, e, lab, e->width, e->height, m, err, errlen))
        return false;
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, win_w, win_h);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sl_image target = {0}, mine = {0};
    bool ok = P[0].w < 1 || P[0].h < 1 ||
              (sl_exercise_picture(r, &target_lab, P[0].x, P[0].y, P[0].w, P[0].h, err, errlen) &&
               sl_exercise_picture(r, &student_lab, P[1].x, P[1].y, P[1].w, P[1].h, err,
                                   errlen) &&
               (at_size ||
                (sl_read_rgb(P[0].x, P[0].y, P[0].w, P[0].h, &target, err, errlen) &&
                 sl_read_rgb(P[1].x, P[1].y, P[1].w, P[1].h, &mine, err, errlen))));
    if (ok && !at_size && target.pixels) {
        match_of(&mine, &target, e, &lab->s, m);
        m->pass = false;
    }
    sl_image_free(&target);
    sl_image_free(&mine);
    if (!ok)
        return false;

    /* The texts with the figures just measured; the boxes are the same. */
    sl_exercise_layout_make(lab, m, x, y, w, h, scale, &L);
    static const float rule[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    static const float backing[4] = {0.0f, 0.0f, 0.0f, 0.75f};
    static const float ink[][3] = {
        [SL_EXERCISE_INK_CAPTION] = {0.95f, 0.95f, 0.9f},
        [SL_EXERCISE_INK_LABEL] = {0.75f, 0.75f, 0.75f},
        [SL_EXERCISE_INK_HINT] = {1.0f, 0.9f, 0.3f},
        [SL_EXERCISE_INK_PASS] = {0.4f, 1.0f, 0.4f},
    };
    sl_text_begin(win_w, win_h);
    if (L.rule.w > 0)
        sl_text_panel(L.rule.x, L.rule.y, L.rule.w, L.rule.h, rule);
    for (int i = 0; i < L.nlines; i++) {
        const sl_exercise_line *l = &L.lines[i];
        sl_text_panel(l->back.x, l->back.y, l->back.w, l->back.h, backing);
        sl_text_draw_scaled(l->x, l->y, l->text, ink[l->ink], L.scale);
    }
    return true;
}
