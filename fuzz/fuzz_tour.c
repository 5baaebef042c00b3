/*
 * fuzz_tour.c - libFuzzer target for the tour-file parser
 * (sl_tour_load_text, src/core/lab/tour.c).
 *
 * The input is the file's text.  A tour that loads must have 1 to
 * SL_TOUR_MAX_STEPS steps, each with a one-line printable caption, and
 * every step applied to a lab (directly and by PgDn / PgUp) must give a
 * state the renderer accepts: a scene that validates, the mode, depth and
 * rotation in range.  A refusal must give one non-empty line that starts
 * with the file's name.  Violations abort.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/lab/lab.h"
#include "core/lab/tour.h"
#include "core/formats/tour_file.h"

static void require(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "fuzz_tour: property violated: %s\n", what);
        abort();
    }
}

static void check_state(const sl_lab *lab)
{
    char err[512];
    const sl_state *s = &lab->s;
    require(sl_scene_validate(&s->scene, err, sizeof err), "a step's scene validates");
    require(s->mode >= 0 && s->mode < SL_MODE_COUNT, "mode in range");
    require(s->depth >= 0 && s->depth <= lab->max_depth, "depth in [0, max_depth]");
    require(s->rot_x >= 0.0f && s->rot_x < 360.0f && s->rot_y >= 0.0f && s->rot_y < 360.0f,
            "rotation in [0, 360)");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* An exact-size copy, not NUL-terminated: the parser takes a length
     * and must not read past it (ASan sees it if it does).  Scene paths
     * resolve against "." (the file has no directory). */
    char *text = malloc(size ? size : 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    char err[512];
    err[0] = '\0';
    sl_tour *t = sl_tour_load_text("fuzz.ini", text, size, err, sizeof err);
    free(text); /* the tour keeps nothing of the text */
    if (!t) {
        require(err[0] != '\0', "a refusal has a reason");
        require(strchr(err, '\n') == NULL, "the reason is one line");
        require(strncmp(err, "fuzz.ini", 8) == 0, "the reason names the file");
        return 0;
    }
    int count = sl_tour_count(t);
    require(count >= 1 && count <= SL_TOUR_MAX_STEPS, "1 to SL_TOUR_MAX_STEPS steps");
    sl_lab lab;
    sl_lab_init(&lab);
    lab.tour = t;
    for (int n = 1; n <= count; n++) {
        const char *c = sl_tour_step_caption(t, n);
        require(c != NULL && strlen(c) < SL_TOUR_LINE_MAX, "a caption that fits");
        for (const char *p = c; *p; p++)
            require(*p >= 0x20 && *p <= 0x7e, "a caption of printable ASCII");
        char name[64];
        require(sl_tour_figure_name(t, n, name, sizeof name), "a figure name");
        /* PgDn reaches step n and shows what applying it shows. */
        sl_lab_key(&lab, SL_KEY_PAGE_DOWN);
        require(lab.s.tour_step == n, "PgDn goes one step on");
        check_state(&lab);
        sl_lab direct;
        sl_lab_init(&direct);
        require(sl_tour_apply(t, n, &direct), "every step applies");
        require(memcmp(&direct.s, &lab.s, sizeof lab.s) == 0, "PgDn equals applying the step");
    }
    sl_lab_key(&lab, SL_KEY_PAGE_DOWN);
    require(lab.s.tour_step == count, "PgDn stops at the last step");
    sl_lab_key(&lab, SL_KEY_PAGE_UP);
    require(lab.s.tour_step == (count > 1 ? count - 1 : 1), "PgUp goes one step back");
    require(!sl_tour_apply(t, count + 1, &lab), "no step past the end");
    sl_tour_free(t);
    return 0;
}
