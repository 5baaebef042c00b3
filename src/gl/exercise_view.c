/* exercise_view.c - an exercise's target and the student's picture drawn,
 * read back and compared (see exercise_view.h). */
#include "shading/exercise_view.h"

#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shading/compare.h"
#include "shading/golden.h"
#include "shading/hud.h"
#include "shading/keepout.h"
#include "shading/lab_frame.h"
#include "shading/readback.h"
#include "shading/text.h"
#include "shading/tour.h"

static void match_of(const sl_image *student, const sl_image *target, const sl_exercise *e,
                     sl_exercise_match *m)
{
    sl_cmp_result c = sl_image_compare(student, target);
    m->rmse = c.rmse;
    m->max = c.max_diff;
    m->size_mismatch = c.size_mismatch;
    sl_exercise_judge(e, m);
}

bool sl_exercise_grade(sl_renderer *r, const sl_exercise *e, const sl_lab *student, int w, int h,
                       sl_exercise_match *m, char *err, size_t errlen)
{
    sl_lab target_lab, student_lab; /* 2.3 KB each */
    sl_exercise_target_lab(e, student, &target_lab);
    sl_exercise_student_lab(e, student, &student_lab);
    sl_image target = {0}, mine = {0};
    bool ok = sl_render_lab(r, &target_lab, w, h, err, errlen) &&
              sl_read_rgb(0, 0, w, h, &target, err, errlen) &&
              sl_render_lab(r, &student_lab, w, h, err, errlen) &&
              sl_read_rgb(0, 0, w, h, &mine, err, errlen);
    if (ok)
        match_of(&mine, &target, e, m);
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

/* Text over the pictures, on a backing that keeps it legible: each text
 * wrapped to the width, the lines stacked downwards from `top` (a
 * baseline-free pixel row).  Returns the row below the last line. */
typedef struct text_item {
    const char *text;
    const float *ink;
} text_item;

enum { PAD = 4, MAX_WRAPPED = 32 };

/* The text's metrics at a text scale (hud.h): the 8x13 font and its
 * padding grown alike, as the HUD's. */
typedef struct text_size {
    float scale;
    int char_w, line_h, descent, pad;
} text_size;

static text_size size_at(float scale)
{
    float s = scale < 1.0f ? 1.0f : scale;
    return (text_size){s, (int)(SL_TEXT_CHAR_W * s), (int)ceilf(SL_TEXT_LINE_H * s),
                       (int)ceilf(SL_TEXT_DESCENT * s), (int)ceilf(PAD * s)};
}

static int wrapped_lines(const text_item *items, int n, int w, const text_size *z, size_t *start,
                         size_t *len, int *item)
{
    size_t cols = w > 2 * z->pad + z->char_w ? (size_t)((w - 2 * z->pad) / z->char_w) : 1;
    int lines = 0;
    for (int i = 0; i < n && lines < MAX_WRAPPED; i++) {
        size_t k = sl_tour_wrap(items[i].text, cols, start + lines, len + lines,
                                (size_t)(MAX_WRAPPED - lines));
        if (k > (size_t)(MAX_WRAPPED - lines))
            k = (size_t)(MAX_WRAPPED - lines);
        for (size_t j = 0; j < k; j++)
            item[lines + (int)j] = i;
        lines += (int)k;
    }
    return lines;
}

static void draw_lines(int x, int top, int w, const text_item *items, int n, const text_size *z)
{
    static const float backing[4] = {0.0f, 0.0f, 0.0f, 0.75f};
    size_t start[MAX_WRAPPED], len[MAX_WRAPPED];
    int item[MAX_WRAPPED];
    int lines = wrapped_lines(items, n, w, z, start, len, item);
    for (int i = 0; i < lines; i++) {
        char line[SL_EXERCISE_LINE_MAX];
        snprintf(line, sizeof line, "%.*s", (int)len[i], items[item[i]].text + start[i]);
        int row = top - (i + 1) * z->line_h;
        int tw = (int)strlen(line) * z->char_w + 2 * z->pad;
        sl_text_panel(x, row, tw < w ? tw : w, z->line_h, backing);
        sl_text_draw_scaled(x + z->pad, row + z->descent, line, items[item[i]].ink, z->scale);
    }
}

/* The height n texts take wrapped to w. */
static int lines_height(const text_item *items, int n, int w, const text_size *z)
{
    size_t start[MAX_WRAPPED], len[MAX_WRAPPED];
    int item[MAX_WRAPPED];
    return wrapped_lines(items, n, w, z, start, len, item) * z->line_h;
}

/* The texts over the view: the caption above, the halves' labels, the
 * hints shown and the status line below. */
typedef struct view_text {
    text_item caption, labels[2];
    text_item below[SL_EXERCISE_MAX_HINTS + 1];
    int nbelow;
    char status[SL_EXERCISE_LINE_MAX];
} view_text;

static void view_texts(const sl_lab *lab, const sl_exercise_match *m, view_text *t)
{
    static const float white[3] = {0.95f, 0.95f, 0.9f}, grey[3] = {0.75f, 0.75f, 0.75f},
                       yellow[3] = {1.0f, 0.9f, 0.3f}, green[3] = {0.4f, 1.0f, 0.4f};
    t->caption = (text_item){sl_exercise_caption(lab), white};
    t->labels[0] = (text_item){"target", grey};
    t->labels[1] = (text_item){"yours", grey};
    t->nbelow = 0;
    for (int i = 0; i < lab->ov.exercise_hints && i < SL_EXERCISE_MAX_HINTS; i++)
        if (sl_exercise_hint(lab, i))
            t->below[t->nbelow++] = (text_item){sl_exercise_hint(lab, i), yellow};
    t->below[t->nbelow++] = (text_item){sl_exercise_status(lab, m, t->status, sizeof t->status),
                                        m->pass ? green : yellow};
}

int sl_exercise_view_keep(const sl_lab *lab, int x, int y, int w, int h, float scale, sl_box *out,
                          int max)
{
    if (!sl_exercise_shown(lab) || max < 5 || w < 2 || h < 1)
        return 0;
    const text_size z = size_at(scale);
    const int hw = w / 2;
    /* The status line at its longest: solved, or the largest figures. */
    view_text t;
    sl_exercise_match solved = {0.0, 0, false, true}, worst = {255.0, 255, false, false};
    view_texts(lab, &solved, &t);
    int below = lines_height(t.below, t.nbelow, w, &z);
    view_texts(lab, &worst, &t);
    int b2 = lines_height(t.below, t.nbelow, w, &z);
    below = b2 > below ? b2 : below;
    int above = lines_height(&t.caption, 1, w, &z) + 2 + z.line_h;
    int n = 0;
    out[n++] = sl_box_make(x, y + h - above, w, above);
    out[n++] = sl_box_make(x, y, w, below);
    for (int half = 0; half < 2; half++) {
        int cx, cy, rad;
        sl_keep_disc(sl_box_make(x + half * hw, y, hw, h), &lab->s.scene, &cx, &cy, &rad);
        out[n++] = sl_box_make(cx - rad, cy - rad, 2 * rad, 2 * rad);
    }
    out[n++] = sl_box_make(x + hw - 1, y, 1, h); /* the rule */
    return n;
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
    const int hw = w / 2;
    glDisable(GL_SCISSOR_TEST);
    glViewport(x, y, w, h);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sl_image target = {0}, mine = {0};
    memset(m, 0, sizeof *m);
    bool ok = hw < 1 || h < 1 ||
              (sl_exercise_picture(r, &target_lab, x, y, hw, h, err, errlen) &&
               sl_exercise_picture(r, &student_lab, x + hw, y, hw, h, err, errlen) &&
               sl_read_rgb(x, y, hw, h, &target, err, errlen) &&
               sl_read_rgb(x + hw, y, hw, h, &mine, err, errlen));
    if (ok && target.pixels)
        match_of(&mine, &target, e, m);
    sl_image_free(&target);
    sl_image_free(&mine);
    if (!ok)
        return false;

    static const float rule[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    sl_text_begin(win_w, win_h);
    /* The line between the halves, then the text over everything. */
    sl_text_panel(x + hw - 1, y, 1, h, rule);
    view_text t;
    view_texts(lab, m, &t);
    /* The window's text scale, as the HUD's (a projector reads the
     * exercise as it reads the rest). */
    const text_size z = size_at(sl_text_scale(&lab->ov, win_w, win_h));
    /* Above: the caption, then "target" and "yours" over their halves. */
    int top = y + h;
    draw_lines(x, top, w, &t.caption, 1, &z);
    top -= lines_height(&t.caption, 1, w, &z) + 2;
    draw_lines(x, top, hw, &t.labels[0], 1, &z);
    draw_lines(x + hw, top, hw, &t.labels[1], 1, &z);
    /* Below: the hints shown, then the status line at the foot. */
    draw_lines(x, y + lines_height(t.below, t.nbelow, w, &z), w, t.below, t.nbelow, &z);
    return true;
}
