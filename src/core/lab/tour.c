/* tour.c - the guided tour's steps: built by the reader (tour_file.c),
 * applied to the lab, walked by PgDn / PgUp (see tour.h).  No key handler
 * and no file here: the key table's rows call sl_key_tour, so this module
 * sits below lab.c. */
#include "core/lab/tour.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct tour_step {
    sl_tour_step st;
    char shown[SL_TOUR_LINE_MAX]; /* "3/24 slides 22-23: caption" */
} tour_step;

struct sl_tour {
    char file[256];
    char title[SL_TOUR_TITLE_MAX + 1];
    int count;
    size_t cap;
    tour_step *steps;
};

sl_tour *sl_tour_new(const char *file)
{
    sl_tour *t = calloc(1, sizeof *t);
    if (t)
        snprintf(t->file, sizeof t->file, "%s", file);
    return t;
}

void sl_tour_set_title(sl_tour *t, const char *title)
{
    snprintf(t->title, sizeof t->title, "%s", title);
}

bool sl_tour_add_step(sl_tour *t, const sl_tour_step *st)
{
    if (t->count == SL_TOUR_MAX_STEPS)
        return false;
    if ((size_t)t->count == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 16;
        tour_step *grown = realloc(t->steps, cap * sizeof *grown);
        if (!grown)
            return false;
        t->steps = grown;
        t->cap = cap;
    }
    t->steps[t->count].st = *st;
    t->steps[t->count].shown[0] = '\0';
    t->count++;
    return true;
}

void sl_tour_finish(sl_tour *t)
{
    for (int i = 0; i < t->count; i++) {
        const sl_tour_step *st = &t->steps[i].st;
        snprintf(t->steps[i].shown, sizeof t->steps[i].shown, "%d/%d slide%s %s: %s", i + 1,
                 t->count, st->several_slides ? "s" : "", st->slides, st->caption);
    }
}

void sl_tour_free(sl_tour *t)
{
    if (!t)
        return;
    free(t->steps);
    free(t);
}

/* ---- steps ---- */

static const sl_tour_step *step_at(const sl_tour *t, int n)
{
    return t && n >= 1 && n <= t->count ? &t->steps[n - 1].st : NULL;
}

int sl_tour_count(const sl_tour *t)
{
    return t ? t->count : 0;
}

const char *sl_tour_file(const sl_tour *t)
{
    return t ? t->file : "";
}

const char *sl_tour_title(const sl_tour *t)
{
    return t ? t->title : "";
}

int sl_tour_lesson(const sl_tour *t, int n)
{
    const sl_tour_step *st = step_at(t, n);
    return st ? st->lesson : 0;
}

int sl_tour_first_slide(const sl_tour *t, int n)
{
    const sl_tour_step *st = step_at(t, n);
    return st ? st->first_slide : 0;
}

const char *sl_tour_slides(const sl_tour *t, int n)
{
    const sl_tour_step *st = step_at(t, n);
    return st ? st->slides : NULL;
}

const char *sl_tour_text(const sl_tour *t, int n)
{
    const sl_tour_step *st = step_at(t, n);
    return st ? st->caption : NULL;
}

const char *sl_tour_step_caption(const sl_tour *t, int n)
{
    return step_at(t, n) ? t->steps[n - 1].shown : NULL;
}

const char *sl_tour_caption(const sl_lab *lab)
{
    return lab ? sl_tour_step_caption(lab->tour, lab->s.tour_step) : NULL;
}

bool sl_tour_apply(const sl_tour *t, int n, sl_lab *lab)
{
    const sl_tour_step *st = step_at(t, n);
    if (!st)
        return false;
    sl_draw_path path = lab->start.path; /* how the mesh goes to GL is the front end's */
    lab->s = st->state;
    lab->s.path = path;
    lab->s.tour_step = n;
    lab->start = lab->s;
    lab->ov.compare = st->compare;
    lab->ov.compare_set = st->compare_set;
    lab->ov.plate = st->plate;
    if (lab->s.depth > lab->max_depth)
        lab->max_depth = lab->s.depth;
    return true;
}

sl_action sl_key_tour(sl_lab *lab, int key)
{
    sl_action a = {SL_ACT_REDRAW, NULL};
    const sl_tour *t = lab->tour;
    if (!t) {
        a.message = "no tour: start the lab with --tour FILE (tours/lecture10.ini)";
        return a;
    }
    int n = lab->s.tour_step;
    if (n < 0)
        n = 0;
    if (n > t->count)
        n = t->count;
    if (key == SL_KEY_PAGE_UP) {
        if (n <= 1) {
            a.message = n == 0 ? "PgDn starts the tour" : "the tour's first step: PgDn goes on";
            return a;
        }
        n--;
    } else {
        if (n >= t->count) {
            a.message = "the tour's last step: PgUp goes back, r shows this step again";
            return a;
        }
        n++;
    }
    sl_tour_apply(t, n, lab);
    a.message = t->steps[n - 1].shown;
    return a;
}

bool sl_tour_figure_name(const sl_tour *t, int n, char *buf, size_t size)
{
    const sl_tour_step *st = step_at(t, n);
    if (!st)
        return false;
    int width = t->count >= 100 ? 3 : 2;
    int w = snprintf(buf, size, "step-%0*d-slide-%02d.png", width, n, st->first_slide);
    return w > 0 && (size_t)w < size;
}

size_t sl_tour_wrap(const char *text, size_t cols, size_t *start, size_t *len, size_t max)
{
    size_t lines = 0, i = 0, n = strlen(text);
    if (cols == 0)
        cols = 1;
    while (i < n) {
        while (i < n && text[i] == ' ')
            i++;
        if (i == n)
            break;
        size_t end = i + cols < n ? i + cols : n;
        if (end < n && text[end] != ' ') {
            /* Back to the last blank, unless the word fills the line. */
            size_t b = end;
            while (b > i && text[b] != ' ')
                b--;
            if (b > i)
                end = b;
        }
        size_t e = end;
        while (e > i && text[e - 1] == ' ')
            e--;
        if (lines < max) {
            start[lines] = i;
            len[lines] = e - i;
        }
        lines++;
        i = end;
    }
    return lines;
}
