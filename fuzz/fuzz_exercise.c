/*
 * fuzz_exercise.c - libFuzzer target for the exercise-file parser
 * (sl_exercises_load_text, src/core/formats/exercise_file.c).
 *
 * The input is the file's text.  A set that loads must have 1 to
 * SL_EXERCISE_MAX exercises, each with a unique id, a printable prompt, at
 * most three printable hints and thresholds in range, and its start and
 * target must be states the renderer accepts (a scene that validates, the
 * mode, depth and rotation in range); '.' and ',' walk the set and H
 * shows every hint and no more.  A refusal must give one non-empty line
 * that starts with the file's name.  Violations abort.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/lab/exercise.h"
#include "core/lab/lab.h"
#include "core/light/reference.h"
#include "core/formats/exercise_file.h"

static void require(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "fuzz_exercise: property violated: %s\n", what);
        abort();
    }
}

static void printable(const char *s, size_t max, const char *what)
{
    require(s != NULL && strlen(s) <= max, what);
    for (const char *p = s; *p; p++)
        require(*p >= 0x20 && *p <= 0x7e, what);
}

static void check_state(const sl_state *s, int max_depth)
{
    char err[512];
    require(sl_scene_validate(&s->scene, err, sizeof err), "a state's scene validates");
    require(s->mode >= 0 && s->mode < SL_MODE_COUNT, "mode in range");
    require(sl_mode_is_geometry(s->mode) || sl_reference_supports(&s->scene),
            "a per-pixel mode has the sphere");
    require(s->depth >= 0 && s->depth <= max_depth, "depth in [0, max_depth]");
    require(s->rot_x >= 0.0f && s->rot_x < 360.0f && s->rot_y >= 0.0f && s->rot_y < 360.0f,
            "rotation in [0, 360)");
    require(s->tour_step == 0, "no tour step");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* An exact-size copy, not NUL-terminated: the parser takes a length
     * and must not read past it.  Scene paths resolve against ".". */
    char *text = malloc(size ? size : 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    char err[512];
    err[0] = '\0';
    sl_exercises *x = sl_exercises_load_text("fuzz.ini", text, size, err, sizeof err);
    free(text); /* the set keeps nothing of the text */
    if (!x) {
        require(err[0] != '\0', "a refusal has a reason");
        require(strchr(err, '\n') == NULL, "the reason is one line");
        require(strncmp(err, "fuzz.ini", 8) == 0, "the reason names the file");
        return 0;
    }
    int count = sl_exercises_count(x);
    require(count >= 1 && count <= SL_EXERCISE_MAX, "1 to SL_EXERCISE_MAX exercises");
    static sl_lab lab, direct;
    sl_lab_init(&lab);
    lab.exercises = x;
    for (int n = 1; n <= count; n++) {
        const sl_exercise *e = sl_exercise_at(x, n);
        require(e != NULL && e->id[0] != '\0', "an id");
        require(sl_exercise_find(x, e->id) == n, "ids are unique");
        printable(e->prompt, SL_EXERCISE_TEXT_MAX, "a printable prompt");
        require(e->prompt[0] != '\0', "a prompt");
        require(e->hint_count >= 0 && e->hint_count <= SL_EXERCISE_MAX_HINTS, "at most 3 hints");
        require(e->rmse >= 0.0 && e->rmse <= 255.0 && e->max >= 0 && e->max <= 255,
                "thresholds in 0-255");
        require(e->allow_count >= 0 && e->allow_count <= SL_EXERCISE_MAX_ALLOW, "allow fits");
        require(e->first_slide >= 1, "a slide");
        check_state(&e->start, SL_LAB_MAX_DEPTH);
        check_state(&e->target, SL_LAB_MAX_DEPTH);
        /* '.' reaches exercise n and shows what applying it shows. */
        sl_lab_key(&lab, SL_KEY_EXERCISE_NEXT);
        require(lab.ov.exercise == n && lab.ov.exercise_hints == 0, "'.' goes one exercise on");
        require(sl_exercise_caption(&lab) != NULL, "a caption");
        printable(sl_exercise_caption(&lab), SL_EXERCISE_LINE_MAX, "a printable caption");
        sl_lab_init(&direct);
        require(sl_exercise_apply(x, n, &direct), "every exercise applies");
        require(memcmp(&direct.s, &lab.s, sizeof lab.s) == 0, "'.' equals applying it");
        for (int h = 0; h <= e->hint_count; h++)
            sl_lab_key(&lab, SL_KEY_EXERCISE_HINT);
        require(lab.ov.exercise_hints == e->hint_count, "H shows every hint and no more");
        for (int h = 0; h < e->hint_count; h++)
            printable(sl_exercise_hint(&lab, h), SL_EXERCISE_LINE_MAX, "a printable hint");
        require(sl_exercise_hint(&lab, e->hint_count) == NULL, "no hint past the last");
    }
    sl_lab_key(&lab, SL_KEY_EXERCISE_NEXT);
    require(lab.ov.exercise == count, "'.' stops at the last exercise");
    sl_lab_key(&lab, SL_KEY_EXERCISE_PREV);
    require(lab.ov.exercise == (count > 1 ? count - 1 : 1), "',' goes one exercise back");
    require(!sl_exercise_apply(x, count + 1, &lab), "no exercise past the end");
    sl_exercises_free(x);
    return 0;
}
