/* exercise.c - the exercises: the set built by the reader (exercise_file.c),
 * applied to the lab, walked by the exercise keys, and the verdict on a
 * comparison under the contract of exercise_fields.h (see exercise.h).
 * No file and no key replay here: lab.c's key table calls
 * sl_key_exercise, so this module sits below lab.c. */
#include "core/lab/exercise.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/lab/exercise_fields.h"
#include "core/lab/keys/lab_lessons.h"
#include "core/math/parse.h"

typedef struct exercise_entry {
    sl_exercise e;
    char shown[SL_EXERCISE_LINE_MAX];                      /* "exercise 3/10, slides ...: prompt" */
    char hint_lines[SL_EXERCISE_MAX_HINTS][SL_EXERCISE_LINE_MAX]; /* "hint 1/3: ..." */
} exercise_entry;

struct sl_exercises {
    char file[256];
    char title[SL_EXERCISE_TITLE_MAX + 1];
    int count;
    size_t cap;
    exercise_entry *list;
};

sl_exercises *sl_exercises_new(const char *file)
{
    sl_exercises *x = calloc(1, sizeof *x);
    if (x)
        snprintf(x->file, sizeof x->file, "%s", file);
    return x;
}

void sl_exercises_set_title(sl_exercises *x, const char *title)
{
    snprintf(x->title, sizeof x->title, "%s", title);
}

bool sl_exercises_add(sl_exercises *x, const sl_exercise *e)
{
    if (x->count == SL_EXERCISE_MAX)
        return false;
    if ((size_t)x->count == x->cap) {
        size_t cap = x->cap ? 2 * x->cap : 8;
        exercise_entry *grown = realloc(x->list, cap * sizeof *grown);
        if (!grown)
            return false;
        x->list = grown;
        x->cap = cap;
    }
    memset(&x->list[x->count], 0, sizeof x->list[x->count]);
    x->list[x->count].e = *e;
    x->count++;
    return true;
}

void sl_exercises_finish(sl_exercises *x)
{
    for (int i = 0; i < x->count; i++) {
        exercise_entry *en = &x->list[i];
        const sl_exercise *e = &en->e;
        bool several = strchr(e->slides, ',') || strchr(e->slides, '-');
        snprintf(en->shown, sizeof en->shown, "exercise %d/%d, slide%s %s: %s", i + 1, x->count,
                 several ? "s" : "", e->slides, e->prompt);
        for (int h = 0; h < e->hint_count; h++)
            snprintf(en->hint_lines[h], sizeof en->hint_lines[h], "hint %d/%d: %s", h + 1,
                     e->hint_count, e->hints[h]);
    }
}

void sl_exercises_free(sl_exercises *x)
{
    if (!x)
        return;
    free(x->list);
    free(x);
}

int sl_exercises_count(const sl_exercises *x)
{
    return x ? x->count : 0;
}

const char *sl_exercises_file(const sl_exercises *x)
{
    return x ? x->file : "";
}

const char *sl_exercises_title(const sl_exercises *x)
{
    return x ? x->title : "";
}

static const exercise_entry *entry_at(const sl_exercises *x, int n)
{
    return x && n >= 1 && n <= x->count ? &x->list[n - 1] : NULL;
}

const sl_exercise *sl_exercise_at(const sl_exercises *x, int n)
{
    const exercise_entry *en = entry_at(x, n);
    return en ? &en->e : NULL;
}

int sl_exercise_find(const sl_exercises *x, const char *id)
{
    for (int n = 1; n <= sl_exercises_count(x); n++)
        if (strcmp(x->list[n - 1].e.id, id) == 0)
            return n;
    return 0;
}

const char *sl_exercises_ids(const sl_exercises *x, char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int i = 0; i < sl_exercises_count(x); i++)
        sl_list_add(buf, size, &n, x->list[i].e.id);
    return buf;
}

bool sl_exercise_apply(const sl_exercises *x, int n, sl_lab *lab)
{
    const sl_exercise *e = sl_exercise_at(x, n);
    if (!e)
        return false;
    sl_draw_path path = lab->start.path; /* how the mesh goes to GL is the front end's */
    lab->s = e->start;
    lab->s.path = path;
    lab->start = lab->s;
    lab->ov.compare = e->compare;
    lab->ov.compare_set = e->compare_set;
    lab->ov.exercise = n;
    lab->ov.exercise_hints = 0;
    /* Light 0's motion (O) would move a locked light: it stops. */
    if (!sl_exercise_fields_allow(e->allow, e->allow_count, SL_PK_LIGHT_POSITION, 0, -1))
        lab->ov.light_orbit = false;
    if (lab->s.depth > lab->max_depth)
        lab->max_depth = lab->s.depth;
    return true;
}

/* The overlays that show in the picture are the exercise's: the gizmo and
 * the plate off, the compare view as the exercise gives it. */
static void picture_overlays(const sl_exercise *e, sl_lab *out)
{
    out->ov.compare = e->compare;
    out->ov.compare_set = e->compare_set;
    out->ov.gizmo = false;
    out->ov.plate = false;
}

void sl_exercise_target_lab(const sl_exercise *e, const sl_lab *student, sl_lab *out)
{
    *out = *student;
    sl_draw_path path = student->s.path;
    out->s = e->target;
    out->s.path = path;
    if (out->s.depth > out->max_depth)
        out->max_depth = out->s.depth;
    picture_overlays(e, out);
}

void sl_exercise_student_lab(const sl_exercise *e, const sl_lab *student, sl_lab *out)
{
    *out = *student;
    picture_overlays(e, out);
}

bool sl_exercise_locked(const sl_exercise *e, const sl_state *s, char *msg, size_t size)
{
    return sl_exercise_fields_locked(e->allow, e->allow_count, &e->start, s, msg, size);
}

/* A light the target has on whose kind the student's differs in: w = 0
 * is a direction, any other w a point (slide 22), and a point far enough
 * off draws the directional light's picture within the thresholds (w =
 * 0.001: RMSE 0.15, max 5 in w-directional), so the picture alone would
 * pass a state that did not make the light distant.  False when none,
 * else true with the reason in msg. */
static bool kind_differs(const sl_exercise *e, const sl_state *s, char *msg, size_t size)
{
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *t = &e->target.scene.lights[i], *l = &s->scene.lights[i];
        if (!t->enabled || (t->position[3] == 0.0f) == (l->position[3] == 0.0f))
            continue;
        /* Without the target's value, as all feedback (exercises.md). */
        snprintf(msg, size,
                 "light%d.position.w: not as in the target (the picture matches, but a point "
                 "light far off is not a directional one: slide 22)",
                 i);
        return true;
    }
    return false;
}

void sl_exercise_judge(const sl_exercise *e, const sl_state *student, sl_exercise_match *m)
{
    bool picture = !m->size_mismatch && m->rmse <= e->rmse && m->max <= e->max;
    m->locked = sl_exercise_locked(e, student, m->reason, sizeof m->reason);
    /* Only where the picture passes: otherwise the fields' feedback
     * below says what differs. */
    bool kind = picture && !m->locked &&
                (kind_differs(e, student, m->reason, sizeof m->reason) ||
                 sl_exercise_fields_out_of_range(e->allow, e->allow_count, student, m->reason,
                                                 sizeof m->reason));
    m->pass = picture && !m->locked && !kind;
    if (m->pass || m->locked || kind)
        return;
    if (m->size_mismatch)
        snprintf(m->reason, sizeof m->reason, "the pictures differ in size");
    else if (!sl_exercise_fields_feedback(e->allow, e->allow_count, &e->start, &e->target,
                                          student, m->reason, sizeof m->reason))
        snprintf(m->reason, sizeof m->reason, "the picture differs from the target's");
}

const char *sl_exercise_guard(sl_lab *lab, const sl_lab *before)
{
    const sl_exercise *e = sl_exercise_shown(lab);
    if (!e || lab->ov.exercise != before->ov.exercise)
        return NULL;
    char why[sizeof lab->said];
    bool refused = sl_exercise_locked(e, &lab->s, why, sizeof why);
    if (!refused && lab->ov.light_orbit && !before->ov.light_orbit) {
        /* O moves light 0 on the window's timer, after this key: a turn
         * of it tried now says whether that is locked. */
        sl_lab *turned = malloc(sizeof *turned);
        if (turned) {
            *turned = *lab;
            sl_lab_turn_light(turned, 10.0);
            refused = sl_exercise_locked(e, &turned->s, why, sizeof why);
            free(turned);
        }
    }
    if (!refused)
        return NULL;
    lab->s = before->s;
    lab->start = before->start;
    lab->ov = before->ov;
    snprintf(lab->said, sizeof lab->said, "%s", why);
    return lab->said;
}

const char *sl_exercise_status(const sl_lab *lab, const sl_exercise_match *m, char *buf,
                               size_t size)
{
    const sl_exercise *e = sl_exercise_shown(lab);
    if (!e) {
        snprintf(buf, size, "no exercise");
        return buf;
    }
    const char *then = lab->ov.exercise < sl_exercises_count(lab->exercises)
                           ? "solved - press . for the next exercise"
                           : "solved - that was the last exercise";
    if (!m->at_size) {
        /* The halves of a window smaller than the exercise: their figures
         * are not --check's, so no verdict (seen: "solved" at 480x300 for
         * a depth --check failed, the outline's difference lost at half
         * size). */
        snprintf(buf, size,
                 "here: RMSE %.2f, max %d; graded at %dx%d: a window that large shows the "
                 "verdict, or s, then --check",
                 m->rmse, m->max, e->width, e->height);
        return buf;
    }
    snprintf(buf, size, "match: RMSE %.2f (pass <= %g), max %d (<= %d): %s", m->rmse, e->rmse,
             m->max, e->max, m->pass ? then : "not yet");
    return buf;
}

const char *sl_exercise_check_line(const sl_exercise *e, const sl_exercise_match *m, char *buf,
                                   size_t size)
{
    snprintf(buf, size, "exercise=%s rmse=%.4f max=%d pass=%s", e->id, m->rmse, m->max,
             m->pass ? "yes" : "no");
    return buf;
}

const sl_exercise *sl_exercise_shown(const sl_lab *lab)
{
    return lab ? sl_exercise_at(lab->exercises, lab->ov.exercise) : NULL;
}

const char *sl_exercise_caption(const sl_lab *lab)
{
    const exercise_entry *en = lab ? entry_at(lab->exercises, lab->ov.exercise) : NULL;
    return en ? en->shown : NULL;
}

const char *sl_exercise_hint(const sl_lab *lab, int i)
{
    const exercise_entry *en = lab ? entry_at(lab->exercises, lab->ov.exercise) : NULL;
    if (!en || i < 0 || i >= lab->ov.exercise_hints || i >= en->e.hint_count)
        return NULL;
    return en->hint_lines[i];
}

bool sl_exercise_allows(const sl_lab *lab, sl_panel_sel field)
{
    const sl_exercise *e = sl_exercise_shown(lab);
    return !e || sl_exercise_fields_allow(e->allow, e->allow_count, field.kind, field.light,
                                          field.channel);
}

const char *sl_exercise_refuses_compare(const sl_lab *lab)
{
    if (!sl_exercise_shown(lab))
        return NULL;
    return "no compare view in an exercise: the halves are the target and yours, drawn as the "
           "exercise sets them";
}

sl_action sl_key_exercise(sl_lab *lab, int key)
{
    sl_action a = {SL_ACT_REDRAW, NULL};
    const sl_exercises *x = lab->exercises;
    if (!x) {
        a.message = "no exercises: start the lab with --exercise FILE (exercises/lecture10.ini)";
        return a;
    }
    int n = lab->ov.exercise;
    if (n < 0 || n > x->count)
        n = 0;
    if (key == SL_KEY_EXERCISE_HINT) {
        if (n == 0) {
            a.message = "no exercise shown: . starts the first";
            return a;
        }
        const sl_exercise *e = &x->list[n - 1].e;
        if (lab->ov.exercise_hints >= e->hint_count) {
            a.message = e->hint_count == 0 ? "this exercise has no hints"
                                           : "no more hints: every hint of this exercise shows";
            return a;
        }
        lab->ov.exercise_hints++;
        a.message = x->list[n - 1].hint_lines[lab->ov.exercise_hints - 1];
        return a;
    }
    if (key == SL_KEY_EXERCISE_PREV) {
        if (n <= 1) {
            a.message = n == 0 ? ". starts the exercises" : "the first exercise: . goes on";
            return a;
        }
        n--;
    } else {
        if (n >= x->count) {
            a.message = "the last exercise: , goes back, r starts this one again";
            return a;
        }
        n++;
    }
    sl_exercise_apply(x, n, lab);
    a.message = x->list[n - 1].shown;
    return a;
}
