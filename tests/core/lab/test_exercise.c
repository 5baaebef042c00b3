/* test_exercise.c - exercises (exercise.h, exercise_view.h): the lecture's
 * starter set loads and ties each exercise to a slide; a start state is
 * read exactly as the tour reads a step and the target is the start with
 * the answer pressed; the keys walk the set and show the hints; `allow`
 * locks the panel's other numbers; each kind of bad file is refused with
 * one line naming the file and the line; and grading draws and compares
 * the two pictures headless and side by side.
 *
 * Over 500 lines: one feature's tests, from the file format and its bad
 * input through the keys, the locked panel and the view's layout to
 * grading.
 */
#include "sl_test.h"

#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/formats/cli.h"
#include "core/lab/exercise.h"
#include "core/ui/exercise_layout.h"
#include "gl/exercise_view.h"
#include "platform/headless.h"
#include "core/ui/hud.h"
#include "core/ui/keepout.h"
#include "core/ui/layout.h"
#include "core/lab/lab.h"
#include "core/lab/panel.h"
#include "gl/panel_draw.h"
#include "gl/render.h"
#include "core/formats/state_file.h"
#include "core/lab/tour.h"
#include "core/formats/exercise_file.h"
#include "core/formats/tour_file.h"
#include "core/lab/keys.h"

#define LECTURE_SET SL_SOURCE_DIR "/exercises/lecture10.ini"

static sl_exercises *lecture_set(void)
{
    char err[512] = "";
    sl_exercises *x = sl_exercises_load_file(LECTURE_SET, err, sizeof err);
    if (!x)
        fail_msg("%s", err);
    return x;
}

static sl_exercises *load(const char *text)
{
    char err[512] = "";
    sl_exercises *x = sl_exercises_load_text("x.ini", text, strlen(text), err, sizeof err);
    if (!x)
        fail_msg("%s", err);
    return x;
}

/* ---- the starter set ---- */

static void lecture_set_loads_each_tied_to_a_slide(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    assert_true(sl_exercises_count(x) >= 8);
    assert_true(strlen(sl_exercises_title(x)) > 0);
    /* The six the starter set was asked for (one per lesson it grades), by id. */
    static const char *const asked[] = {"w-directional", "highlight", "spot-soft", "normalize",
                                        "gouraud-depth", "fan-flat"};
    for (size_t i = 0; i < sizeof asked / sizeof asked[0]; i++)
        if (!sl_exercise_find(x, asked[i]))
            fail_msg("%s has no exercise '%s'", LECTURE_SET, asked[i]);
    for (int n = 1; n <= sl_exercises_count(x); n++) {
        const sl_exercise *e = sl_exercise_at(x, n);
        assert_true(e->first_slide >= 1 && e->first_slide <= 68);
        assert_true(strlen(e->prompt) >= 40);
        assert_true(e->hint_count >= 1 && e->hint_count <= SL_EXERCISE_MAX_HINTS);
        assert_true(e->rmse > 0.0 && e->rmse <= 1.0 && e->max >= 1 && e->max <= 16);
        assert_int_equal(sl_exercise_find(x, e->id), n);
        assert_true(strlen(e->answer) >= 1);
    }
    assert_null(sl_exercise_at(x, 0));
    assert_null(sl_exercise_at(x, sl_exercises_count(x) + 1));
    sl_exercises_free(x);
}

/* ---- what a file says ---- */

static const char *const two_exercises =
    "[exercises]\n"
    "title = T\n"
    "\n"
    "[exercise]\n"
    "id = w\n"
    "slides = 22-23\n"
    "prompt = make it directional\n"
    "scene = point\n"
    "mode = subdivide\n"
    "depth = 5\n"
    "rotate = 20,-30\n"
    "polygon = line\n"
    "answer = w\n"
    "allow = light0.position.w, light.specular, material.shininess, depth\n"
    "rmse = 0.5\n"
    "max = 8\n"
    "hint = first\n"
    "hint = second ; a comment after a hint is refused, so none here\n";

static void start_is_the_tours_step_and_target_start_plus_answer(void **state)
{
    (void)state;
    /* The hint above has a comment: refused (see the bad files); the
     * same text without it loads. */
    char text[2048];
    snprintf(text, sizeof text, "%.*s\n", (int)(strstr(two_exercises, " ; a comment") - two_exercises),
             two_exercises);
    strcat(text, "[exercise]\n"
                 "id = keys_2\n"
                 "slides = 3, 20\n"
                 "prompt = deeper\n"
                 "keys = 3++<left>\n"
                 "compare = true\n"
                 "answer = +p\n"
                 "allow = depth, polygon\n"
                 "rmse = 0\n"
                 "max = 0\n");
    sl_exercises *x = load(text);
    assert_int_equal(sl_exercises_count(x), 2);
    assert_string_equal(sl_exercises_title(x), "T");
    const sl_exercise *e = sl_exercise_at(x, 1);
    assert_string_equal(e->id, "w");
    assert_string_equal(e->slides, "22-23");
    assert_int_equal(e->first_slide, 22);
    assert_int_equal(e->line, 4);
    assert_int_equal(e->hint_count, 2);
    assert_string_equal(e->hints[1], "second");
    assert_true(e->rmse == 0.5 && e->max == 8);
    assert_int_equal(e->allow_count, 4);
    assert_int_equal(e->allow[0].kind, SL_PK_LIGHT_POSITION);
    assert_int_equal(e->allow[0].light, 0);
    assert_int_equal(e->allow[0].channel, 3);
    assert_int_equal(e->allow[1].kind, SL_PK_LIGHT_SPECULAR);
    assert_int_equal(e->allow[1].light, -1);
    assert_int_equal(e->allow[1].channel, -1);
    assert_int_equal(e->allow[2].kind, SL_PK_SHININESS);
    assert_int_equal(e->allow[3].kind, SL_PK_DEPTH);

    /* The start is exactly what the tour makes of the same keys. */
    const char *step = "[step]\nslides = 22-23\ncaption = c\nscene = point\nmode = subdivide\n"
                       "depth = 5\nrotate = 20,-30\npolygon = line\n";
    char err[512] = "";
    sl_tour *t = sl_tour_load_text("t.ini", step, strlen(step), err, sizeof err);
    if (!t)
        fail_msg("%s", err);
    sl_lab lab;
    sl_lab_init(&lab);
    sl_tour_apply(t, 1, &lab);
    lab.s.tour_step = 0;
    assert_memory_equal(&e->start, &lab.s, sizeof lab.s);
    sl_tour_free(t);
    /* The target is the start with the answer pressed. */
    sl_lab_key(&lab, 'w');
    assert_memory_equal(&e->target, &lab.s, sizeof lab.s);
    assert_true(e->target.scene.lights[0].position[3] == 0.0f);
    assert_true(e->start.scene.lights[0].position[3] == 1.0f);

    /* The second: the start's keys, the compare view, the answer after them. */
    e = sl_exercise_at(x, 2);
    assert_string_equal(e->slides, "3, 20");
    assert_true(e->compare);
    assert_int_equal(e->start.mode, SL_MODE_SUBDIVIDE);
    assert_int_equal(e->start.depth, 4);
    assert_int_equal(e->target.depth, 5);
    assert_false(e->start.line);
    assert_true(e->target.line);
    assert_true(e->rmse == 0.0 && e->max == 0 && e->allow_count == 2 && e->hint_count == 0);
    sl_exercises_free(x);
}

/* ---- the lab: apply, the keys, the hints, r, the panel's locks ---- */

static void keys_walk_the_set_and_show_hints(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    int count = sl_exercises_count(x);
    sl_lab lab;
    sl_lab_init(&lab);
    /* Without exercises the keys say so and change nothing. */
    sl_lab plain = lab;
    for (int k = 0; k < 3; k++) {
        static const int keys[] = {SL_KEY_EXERCISE_NEXT, SL_KEY_EXERCISE_PREV,
                                   SL_KEY_EXERCISE_HINT};
        sl_action a = sl_lab_key(&lab, keys[k]);
        assert_non_null(a.message);
        assert_true(strstr(a.message, "--exercise") != NULL);
        assert_memory_equal(&lab, &plain, sizeof lab);
    }
    assert_null(sl_exercise_caption(&lab));

    lab.exercises = x;
    sl_lab_set_path(&lab, SL_DRAW_IMMEDIATE);
    lab.ov.gizmo = true;
    sl_action a = sl_lab_key(&lab, SL_KEY_EXERCISE_HINT);
    assert_int_equal(lab.ov.exercise_hints, 0); /* no exercise yet */
    for (int n = 1; n <= count; n++) {
        a = sl_lab_key(&lab, SL_KEY_EXERCISE_NEXT);
        const sl_exercise *e = sl_exercise_at(x, n);
        assert_int_equal(lab.ov.exercise, n);
        assert_ptr_equal(sl_exercise_shown(&lab), e);
        assert_string_equal(a.message, sl_exercise_caption(&lab));
        assert_true(strstr(a.message, e->prompt) != NULL);
        assert_true(strstr(a.message, e->slides) != NULL);
        /* The start, the viewer's draw path and gizmo kept; r comes back to it. */
        assert_int_equal(lab.s.path, SL_DRAW_IMMEDIATE);
        assert_true(lab.ov.gizmo);
        sl_state shown = lab.s;
        assert_memory_equal(&lab.start, &shown, sizeof shown);
        sl_lab_key(&lab, '+');
        sl_lab_key(&lab, SL_KEY_RIGHT);
        sl_lab_key(&lab, 'r');
        assert_memory_equal(&lab.s, &shown, sizeof shown);
        /* Hints one at a time, then no more. */
        assert_null(sl_exercise_hint(&lab, 0));
        for (int h = 1; h <= e->hint_count; h++) {
            a = sl_lab_key(&lab, SL_KEY_EXERCISE_HINT);
            assert_int_equal(lab.ov.exercise_hints, h);
            assert_string_equal(a.message, sl_exercise_hint(&lab, h - 1));
            assert_true(strstr(a.message, e->hints[h - 1]) != NULL);
            assert_memory_equal(&lab.s, &shown, sizeof shown);
        }
        a = sl_lab_key(&lab, SL_KEY_EXERCISE_HINT);
        assert_int_equal(lab.ov.exercise_hints, e->hint_count);
        assert_true(strstr(a.message, "no more hints") != NULL);
        assert_null(sl_exercise_hint(&lab, e->hint_count));
    }
    a = sl_lab_key(&lab, SL_KEY_EXERCISE_NEXT);
    assert_int_equal(lab.ov.exercise, count);
    assert_true(strstr(a.message, "last exercise") != NULL);
    a = sl_lab_key(&lab, SL_KEY_EXERCISE_PREV);
    assert_int_equal(lab.ov.exercise, count - 1);
    assert_int_equal(lab.ov.exercise_hints, 0); /* a new exercise starts without hints */
    for (int n = count - 1; n > 1; n--)
        sl_lab_key(&lab, SL_KEY_EXERCISE_PREV);
    a = sl_lab_key(&lab, SL_KEY_EXERCISE_PREV);
    assert_int_equal(lab.ov.exercise, 1);
    assert_true(strstr(a.message, "first exercise") != NULL);
    /* The keys replay headless: --keys '..' shows the second exercise. */
    sl_lab replay;
    sl_lab_init(&replay);
    replay.exercises = x;
    sl_lab_key(&replay, '.');
    sl_lab_key(&replay, '.');
    sl_lab direct;
    sl_lab_init(&direct);
    assert_true(sl_exercise_apply(x, 2, &direct));
    assert_memory_equal(&replay.s, &direct.s, sizeof direct.s);
    assert_false(sl_exercise_apply(x, 0, &direct));
    assert_false(sl_exercise_apply(x, count + 1, &direct));
    sl_exercises_free(x);
}

static void allow_locks_the_other_panel_numbers(void **state)
{
    (void)state;
    char text[2048];
    snprintf(text, sizeof text, "%.*s\n", (int)(strstr(two_exercises, " ; a comment") - two_exercises),
             two_exercises);
    strcat(text, "[exercise]\nid = none\nslides = 1\nprompt = p\nanswer = p\nrmse = 1\nmax = 1\n"
                 "allow = polygon\n");
    sl_exercises *x = load(text);
    sl_lab lab;
    sl_lab_init(&lab);
    lab.exercises = x;
    sl_panel_sel w0 = {SL_PK_LIGHT_POSITION, 0, 3}, x0 = {SL_PK_LIGHT_POSITION, 0, 0},
                 w1 = {SL_PK_LIGHT_POSITION, 1, 3}, spec2 = {SL_PK_LIGHT_SPECULAR, 2, 1},
                 shin = {SL_PK_SHININESS, 0, 0}, depth = {SL_PK_DEPTH, 0, 0},
                 diffuse = {SL_PK_MAT_DIFFUSE, 0, 0};
    /* No exercise shown: everything may change. */
    assert_true(sl_exercise_allows(&lab, diffuse));
    sl_lab_key(&lab, '.');
    assert_true(sl_exercise_allows(&lab, w0));
    assert_false(sl_exercise_allows(&lab, x0));
    assert_false(sl_exercise_allows(&lab, w1));
    assert_true(sl_exercise_allows(&lab, spec2));
    assert_true(sl_exercise_allows(&lab, shin));
    assert_true(sl_exercise_allows(&lab, depth));
    assert_false(sl_exercise_allows(&lab, diffuse));
    /* The panel refuses a locked number, by key (and so by the mouse,
     * whose drag goes through the same nudge), and Tab skips it. */
    lab.ov.glcalls = true;
    lab.ov.panel = x0;
    float before = lab.s.scene.lights[0].position[0];
    sl_action a = sl_lab_key(&lab, SL_KEY_UP);
    assert_true(lab.s.scene.lights[0].position[0] == before);
    assert_non_null(a.message);
    assert_non_null(strstr(a.message, "locked"));
    assert_non_null(strstr(sl_panel_drag(&lab, x0, before, 60, false), "locked"));
    assert_true(lab.s.scene.lights[0].position[0] == before);
    memset(&lab.ov.panel, 0, sizeof lab.ov.panel);
    int picked = 0;
    for (int k = 0; k < 60; k++) {
        (void)sl_lab_key(&lab, SL_KEY_TAB);
        if (lab.ov.panel.kind) {
            assert_true(sl_exercise_allows(&lab, lab.ov.panel));
            picked++;
        }
    }
    assert_true(picked > 0);
    sl_lab_key(&lab, '.');
    assert_false(sl_exercise_allows(&lab, w0));
    assert_false(sl_exercise_allows(&lab, depth));
    sl_exercises_free(x);
}

/* A light's kind is the lesson (slide 22): a point far off (w = 0.001,
 * the same light as (-1000, 1000, 1000, 1)) draws the directional light's
 * picture within w-directional's thresholds, and does not pass; the
 * reason names the field without the target's value.  A window smaller
 * than the exercise gives figures and no verdict. */
static void a_far_point_light_is_not_a_directional_one(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    const sl_exercise *e = sl_exercise_at(x, 1);
    assert_string_equal(e->id, "w-directional");
    sl_state s = e->start;
    s.scene.lights[0].position[3] = 0.001f;
    sl_exercise_match m = {.rmse = 0.148, .max = 5, .at_size = true};
    sl_exercise_judge(e, &s, &m);
    assert_false(m.pass);
    assert_non_null(strstr(m.reason, "light0.position.w: not as in the target"));
    assert_null(strstr(m.reason, "w = 0"));
    s.scene.lights[0].position[3] = 0.0f;
    m = (sl_exercise_match){.rmse = 0.0, .max = 0, .at_size = true};
    sl_exercise_judge(e, &s, &m);
    assert_true(m.pass);
    sl_lab lab;
    sl_lab_init(&lab);
    lab.exercises = x;
    sl_exercise_apply(x, 1, &lab);
    char buf[SL_EXERCISE_LINE_MAX];
    m.at_size = false;
    m.pass = false;
    assert_non_null(strstr(sl_exercise_status(&lab, &m, buf, sizeof buf), "graded at 512x512"));
    assert_null(strstr(buf, "solved"));
    sl_exercises_free(x);
}

/* An allowed colour outside the lab's range, where its keys and panel
 * stop, is a hand-edited state: highlight's target picture made as
 * material specular 0.5 times light specular 2 does not pass. */
static void an_allowed_value_past_the_labs_range_does_not_pass(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    const sl_exercise *e = sl_exercise_at(x, 2);
    assert_string_equal(e->id, "highlight");
    sl_state s = e->target;
    for (int k = 0; k < 3; k++) {
        s.scene.material.specular[k] = 0.5f * e->target.scene.material.specular[k];
        s.scene.lights[0].specular[k] = 2.0f * e->target.scene.lights[0].specular[k];
    }
    sl_exercise_match m = {.rmse = 0.0, .max = 0, .at_size = true};
    sl_exercise_judge(e, &s, &m);
    assert_false(m.pass);
    assert_non_null(strstr(m.reason, "light0.specular.r is 2: outside the lab's range 0 to 1"));
    m = (sl_exercise_match){.rmse = 0.0, .max = 0, .at_size = true};
    sl_exercise_judge(e, &e->target, &m);
    assert_true(m.pass);
    sl_exercises_free(x);
}

static void figures_lines_and_verdict(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    sl_lab lab;
    sl_lab_init(&lab);
    lab.exercises = x;
    sl_lab_key(&lab, '.');
    const sl_exercise *e = sl_exercise_shown(&lab);
    /* The target's state at the thresholds' figures (the start's light
     * is of another kind in w-directional, which no figure passes). */
    sl_exercise_match m = {.rmse = e->rmse, .max = e->max, .at_size = true};
    sl_exercise_judge(e, &e->target, &m);
    assert_true(m.pass); /* the thresholds are inclusive */
    char buf[SL_EXERCISE_LINE_MAX];
    assert_true(strstr(sl_exercise_status(&lab, &m, buf, sizeof buf), "solved") != NULL);
    assert_true(strstr(buf, ". for the next exercise") != NULL);
    char line[256];
    sl_exercise_check_line(e, &m, line, sizeof line);
    char want[256];
    snprintf(want, sizeof want, "exercise=%s rmse=%.4f max=%d pass=yes", e->id, e->rmse, e->max);
    assert_string_equal(line, want);
    m.rmse = e->rmse + 0.01;
    sl_exercise_judge(e, &e->target, &m);
    assert_false(m.pass);
    assert_true(strstr(sl_exercise_status(&lab, &m, buf, sizeof buf), "not yet") != NULL);
    assert_true(strstr(sl_exercise_check_line(e, &m, line, sizeof line), "pass=no") != NULL);
    m.rmse = 0.0;
    m.max = e->max + 1;
    sl_exercise_judge(e, &e->target, &m);
    assert_false(m.pass);
    m.max = 0;
    m.size_mismatch = true;
    sl_exercise_judge(e, &e->target, &m);
    assert_false(m.pass);
    sl_exercises_free(x);
}

/* ---- bad files: one line, the file and the line, what was expected ---- */

static void bad_files_are_refused_with_their_line(void **state)
{
    (void)state;
    static const struct {
        const char *text, *needle;
    } cases[] = {
        {"", "x.ini: no [exercise] section"},
        {"; only a comment\n", "x.ini: no [exercise] section"},
        {"[exercise]\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\n",
         "x.ini:1: [exercise] lacks key 'id'"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nrmse = 1\nmax = 1\n",
         "x.ini:1: [exercise] lacks key 'answer'"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nmax = 1\n",
         "x.ini:1: [exercise] lacks key 'rmse'"},
        {"[exercise]\nid = A b\n", "x.ini:2: [exercise] key 'id' = 'A b': expected 1 to 32"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\nallow = depth\n"
         "[exercise]\nid = a\n",
         "x.ini:10: [exercise] key 'id' = 'a' names exercise 1 already (line 1)"},
        {"[exercise]\ncolour = red\n", "x.ini:2: [exercise] has no key 'colour': expected one of id"},
        {"[exercise]\nid = a\nid = b\n", "x.ini:3: [exercise] key 'id' is given twice (first on line 2)"},
        {"[exercise]\nrmse = -1\n", "x.ini:2: [exercise] key 'rmse' = '-1': expected a number from 0 to 255"},
        {"[exercise]\nrmse = nan\n", "x.ini:2: [exercise] key 'rmse' = 'nan'"},
        {"[exercise]\nmax = 2.5\n", "x.ini:2: [exercise] key 'max' = '2.5': expected an integer from 0 to 255"},
        {"[exercise]\nprompt = why; because\n", "x.ini:2: [exercise] key 'prompt' = 'why': the text stops at a ';'"},
        {"[exercise]\nhint = a\nhint = b\nhint = c\nhint = d\n",
         "x.ini:5: [exercise] key 'hint' is given a 4th time (first on line 2): expected at most 3"},
        {"[exercise]\nallow = light9.specular\n", "x.ini:2: [exercise] key 'allow' = 'light9.specular'"},
        {"[exercise]\nallow = depth.x\n", "'depth.x' is not a field of the state"},
        {"[exercise]\nallow = specular\n", "'specular' is not a field of the state"},
        {"[exercise]\nallow = light0.position.q\n", "'light0.position.q' is not a field of the state"},
        {"[exercise]\nallow = light0.depth\n", "'light0.depth' is not a field of the state"},
        /* The state keys are the tour's: its message, this file's section and line. */
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\nallow = depth\n\n"
         "mode = gouraud\n",
         "x.ini:10: [exercise] key 'mode' = 'gouraud': expected one of flat"},
        {"[exercise]\nid = a\nslides = 0\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\n",
         "x.ini:3: [exercise] key 'slides' = '0'"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\nallow = depth\ndepth = 9\n",
         "x.ini:9: [exercise] key 'depth' = '9'"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\nallow = depth\nkeys = z\n",
         "x.ini:9: [exercise] key 'keys': key z (light gizmo) does not change the picture"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\nallow = depth\n"
         "scene = fan\nmode = reference\n",
         "x.ini:10: [exercise] mode reference needs the sphere"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\nallow = depth\n"
         "scene = nosuch/file.ini\n",
         "x.ini:9: [exercise] key 'scene' = 'nosuch/file.ini': cannot open scene file"},
        /* The answer. */
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = <nope>\nrmse = 1\nmax = 1\n",
         "x.ini:5: [exercise] key 'answer' = '<nope>'"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = c\nrmse = 1\nmax = 1\n",
         "x.ini:5: [exercise] key 'answer': key c (compare view, next set) does not change the picture"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = .\nrmse = 1\nmax = 1\n",
         "x.ini:5: [exercise] key 'answer': key . (next exercise) does not change the picture"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = s\nrmse = 1\nmax = 1\n",
         "x.ini:5: [exercise] key 'answer': key s (save a screenshot)"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = pp\nrmse = 1\nmax = 1\n",
         "x.ini:5: [exercise] key 'answer' = 'pp' leaves the start's picture as it was"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = 4\nrmse = 1\nmax = 1\n"
         "scene = fan\n",
         "x.ini:5: [exercise] key 'answer': mode reference needs the sphere"},
        /* Lines. */
        {"id = a\n", "x.ini:1: 'id = a' comes before any section"},
        {"[exercises]\ntitle = a\n[exercises]\n", "x.ini:3: section [exercises] appears twice"},
        {"[exercise\n", "x.ini:1: section header '[exercise' is not closed"},
        {"[step]\n", "x.ini:1: unknown section '[step]': expected [exercises] or [exercise]"},
        {"[exercise]\njust words\n", "x.ini:2: 'just words' is not a key = value line"},
        {"[exercise]\nid = a\n\x01\n", "x.ini:3: byte 0x01: this is not a text file"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char err[512] = "";
        sl_exercises *x =
            sl_exercises_load_text("x.ini", cases[i].text, strlen(cases[i].text), err, sizeof err);
        if (x)
            fail_msg("case %zu loaded: %s", i, cases[i].text);
        if (!strstr(err, cases[i].needle))
            fail_msg("case %zu: '%s' does not contain '%s'", i, err, cases[i].needle);
        assert_null(strchr(err, '\n'));
        assert_true(strncmp(err, "x.ini", 5) == 0);
    }
    /* A long line and a missing file. */
    char *longline = malloc(400);
    snprintf(longline, 400, "[exercise]\nprompt = %0300d\n", 0);
    char err[512] = "";
    assert_null(sl_exercises_load_text("x.ini", longline, strlen(longline), err, sizeof err));
    assert_non_null(strstr(err, "x.ini:2: line is"));
    free(longline);
    assert_null(sl_exercises_load_file("/nonexistent/x.ini", err, sizeof err));
    assert_non_null(strstr(err, "cannot open exercise file '/nonexistent/x.ini'"));
}

/* ---- the command line ---- */

static bool parse(sl_front front, sl_cli *cli, char *err, size_t errlen, const char *a1,
                  const char *a2, const char *a3, const char *a4, const char *a5, const char *a6)
{
    char *argv[8] = {(char *)"prog", (char *)a1, (char *)a2, (char *)a3, (char *)a4, (char *)a5,
                     (char *)a6, NULL};
    int argc = 1;
    while (argc < 7 && argv[argc])
        argc++;
    return sl_cli_parse(argc, argv, front, cli, err, errlen);
}

static void cli_exercise_and_check_flags(void **state)
{
    (void)state;
    static sl_cli cli;
    char err[512];
    /* --exercise shows the first; --step N the Nth, before --keys. */
    assert_true(parse(SL_FRONT_LAB, &cli, err, sizeof err, "--exercise", LECTURE_SET, NULL, NULL,
                      NULL, NULL));
    assert_int_equal(cli.lab.ov.exercise, 1);
    assert_int_equal(cli.exercise_step, 0);
    assert_ptr_equal(cli.lab.exercises, cli.exercises);
    assert_memory_equal(&cli.lab.s, &sl_exercise_at(cli.exercises, 1)->start, sizeof cli.lab.s);
    sl_cli_free(&cli);
    assert_true(parse(SL_FRONT_RENDER, &cli, err, sizeof err, "--exercise", LECTURE_SET, "--step",
                      "2", "--keys", "xxxxxxxxxxxxxxxxxxxx"));
    assert_int_equal(cli.exercise_step, 2);
    assert_memory_equal(&cli.lab.s, &sl_exercise_at(cli.exercises, 2)->target, sizeof cli.lab.s);
    sl_cli_free(&cli);
    /* Refusals. */
    static const struct {
        const char *a[6];
        const char *needle;
    } bad[] = {
        {{"--check", "x.ini"}, "--check needs --exercise FILE"},
        {{"--exercise", LECTURE_SET, "--step", "99"}, "--step '99' is not an exercise of"},
        {{"--exercise", LECTURE_SET, "--step", "1", "--tour", SL_SOURCE_DIR "/tours/lecture10.ini"},
         "--step with both --tour and --exercise"},
        {{"--exercise", LECTURE_SET, "--check", SL_SOURCE_DIR "/exercises/lecture10.ini", "-o",
          "x.png"},
         "--check grades a saved state as it is: expected no -o with it"},
        {{"--exercise", LECTURE_SET, "--check", "/nonexistent/s.ini"}, "/nonexistent/s.ini"},
        {{"--exercise", "/nonexistent/x.ini"}, "cannot open exercise file '/nonexistent/x.ini'"},
        {{"--exercise="}, "--exercise '' is empty"},
        {{"--step", "1"}, "--step needs --tour FILE or --exercise FILE"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err[0] = '\0';
        if (parse(SL_FRONT_RENDER, &cli, err, sizeof err, bad[i].a[0], bad[i].a[1], bad[i].a[2],
                  bad[i].a[3], bad[i].a[4], bad[i].a[5])) {
            sl_cli_free(&cli);
            fail_msg("case %zu was accepted", i);
        }
        if (!strstr(err, bad[i].needle))
            fail_msg("case %zu: '%s' does not contain '%s'", i, err, bad[i].needle);
    }
    /* --check is shading-render's. */
    assert_false(parse(SL_FRONT_LAB, &cli, err, sizeof err, "--exercise", LECTURE_SET, "--check",
                       "x.ini", NULL, NULL));
    assert_non_null(strstr(err, "unknown option '--check'"));
}

/* A state saved in exercise 2 (--save-state, as `s` saves) names it;
 * --check then grades exercise 2 (check_named), --step N still wins, a
 * state naming no exercise names none, and one naming an id the file
 * lacks is refused: one line with the id and the file's ids (exit 2). */
static void check_grades_the_exercise_the_state_names(void **state)
{
    (void)state;
    static sl_cli cli;
    char err[512], dir[] = SL_BINARY_DIR "/test-exercise-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char named[sizeof dir + 16], none[sizeof dir + 16], unknown[sizeof dir + 16];
    snprintf(named, sizeof named, "%s/named.ini", dir);
    snprintf(none, sizeof none, "%s/none.ini", dir);
    snprintf(unknown, sizeof unknown, "%s/unknown.ini", dir);
    assert_true(parse(SL_FRONT_RENDER, &cli, err, sizeof err, "--exercise", LECTURE_SET, "--step",
                      "2", NULL, NULL));
    assert_true(sl_state_save(named, &cli.lab, 64, 48, NULL, err, sizeof err));
    char *text = sl_state_text(&cli.lab, 64, 48);
    sl_cli_free(&cli);
    /* The same state naming an id the lecture's file has not. */
    char *at = strstr(text, "exercise = highlight");
    assert_non_null(at);
    FILE *f = fopen(unknown, "w");
    assert_non_null(f);
    fprintf(f, "%.*sexercise = not-in-the-file%s", (int)(at - text), text,
            at + strlen("exercise = highlight"));
    fclose(f);
    free(text);
    sl_lab plain;
    sl_lab_init(&plain);
    assert_true(sl_state_save(none, &plain, 64, 48, NULL, err, sizeof err));

    assert_true(parse(SL_FRONT_RENDER, &cli, err, sizeof err, "--exercise", LECTURE_SET, "--check",
                      named, NULL, NULL));
    assert_int_equal(cli.check_named, 2);
    assert_int_equal(cli.exercise_step, 0);
    sl_cli_free(&cli);
    assert_true(parse(SL_FRONT_RENDER, &cli, err, sizeof err, "--exercise", LECTURE_SET, "--check",
                      none, NULL, NULL));
    assert_int_equal(cli.check_named, 0);
    sl_cli_free(&cli);
    err[0] = '\0';
    assert_false(parse(SL_FRONT_RENDER, &cli, err, sizeof err, "--exercise", LECTURE_SET,
                       "--check", unknown, NULL, NULL));
    printf("%s\n", err);
    assert_non_null(strstr(err, "[view] exercise = 'not-in-the-file' is not an exercise of"));
    assert_non_null(strstr(err, "expected one of w-directional, highlight, "));
    assert_non_null(strstr(err, "light-stays-in-the-world"));
    assert_null(strchr(err, '\n'));
    remove(named);
    remove(none);
    remove(unknown);
    assert_int_equal(rmdir(dir), 0);
}

/* ---- grading: drawn, read back, compared ---- */

enum { W = 160, H = 120 };

static void grading_passes_the_target_and_fails_the_start(void **state)
{
    (void)state;
    char err[512];
    sl_headless *ctx = sl_headless_create(2 * W, H, err, sizeof err);
    if (!ctx)
        fail_msg("%s", err);
    sl_renderer *r = sl_renderer_create();
    sl_exercises *x = lecture_set();
    static sl_lab lab;
    for (int n = 1; n <= sl_exercises_count(x); n++) {
        const sl_exercise *e = sl_exercise_at(x, n);
        sl_lab_init(&lab);
        lab.exercises = x;
        sl_exercise_apply(x, n, &lab);
        sl_exercise_match start, target, shown;
        if (!sl_exercise_grade(r, e, &lab, W, H, &start, err, sizeof err))
            fail_msg("%s: %s", e->id, err);
        /* The window's view of the start: the same verdict. */
        if (!sl_exercise_view_draw(r, &lab, 0, 0, 2 * W, H, 2 * W, H, &shown, err, sizeof err))
            fail_msg("%s: %s", e->id, err);
        /* The answer pressed: the target's own picture. */
        int keys[256];
        int k = sl_keys_parse(e->answer, keys, 256, err, sizeof err);
        assert_true(k > 0);
        for (int i = 0; i < k; i++)
            sl_lab_key(&lab, keys[i]);
        if (!sl_exercise_grade(r, e, &lab, W, H, &target, err, sizeof err))
            fail_msg("%s: %s", e->id, err);
        if (start.pass || !target.pass || shown.pass)
            fail_msg("%s: start rmse %.3f max %d (%s), side by side rmse %.3f max %d (%s), target "
                     "rmse %.3f max %d (%s)",
                     e->id, start.rmse, start.max, start.pass ? "pass" : "fail", shown.rmse,
                     shown.max, shown.pass ? "pass" : "fail", target.rmse, target.max,
                     target.pass ? "pass" : "fail");
        assert_true(target.rmse == 0.0 && target.max == 0);
        if (!sl_exercise_view_draw(r, &lab, 0, 0, 2 * W, H, 2 * W, H, &shown, err, sizeof err))
            fail_msg("%s: %s", e->id, err);
        /* A window smaller than the exercise's size measures its halves,
         * the target against itself here (figures within the thresholds:
         * the halves sit at other pixels), and gives no verdict: --check's
         * is at the exercise's size (exercise_contract's window verdict
         * test holds the two equal in a window that size). */
        if (shown.pass || shown.at_size || shown.rmse > e->rmse || shown.max > e->max)
            fail_msg("%s: side by side, the target against itself in a %dx%d window: rmse %.3f "
                     "max %d, %s",
                     e->id, 2 * W, H, shown.rmse, shown.max,
                     shown.pass ? "solved" : shown.at_size ? "a verdict" : "no verdict");
    }
    /* An overlay the student left on is not a wrong answer. */
    sl_lab_init(&lab);
    lab.exercises = x;
    sl_exercise_apply(x, 1, &lab);
    lab.s = sl_exercise_at(x, 1)->target;
    lab.ov.gizmo = true;
    sl_exercise_match m;
    assert_true(sl_exercise_grade(r, sl_exercise_at(x, 1), &lab, W, H, &m, err, sizeof err));
    assert_true(m.pass && m.rmse == 0.0);
    /* Without an exercise shown the view draws nothing and says why. */
    lab.ov.exercise = 0;
    assert_false(sl_exercise_view_draw(r, &lab, 0, 0, 2 * W, H, 2 * W, H, &m, err, sizeof err));
    assert_non_null(strstr(err, "--exercise"));
    sl_exercises_free(x);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* The exercise's texts follow the text scale as the HUD's do: at scale 2
 * the caption and the labels light four times the pixels (each font
 * pixel a 2x2 square), and the box the layout keeps for them grows with
 * them. */
static void view_text_follows_the_text_scale(void **state)
{
    (void)state;
    enum { VW = 640, VH = 600 };
    char err[512];
    sl_headless *ctx = sl_headless_create(VW, VH, err, sizeof err);
    if (!ctx)
        fail_msg("%s", err);
    sl_renderer *r = sl_renderer_create();
    sl_exercises *x = lecture_set();
    static sl_lab lab;
    long lit[2] = {0, 0};
    int above[2] = {0, 0};
    for (int k = 0; k < 2; k++) {
        sl_lab_init(&lab);
        lab.exercises = x;
        sl_exercise_apply(x, 1, &lab);
        lab.ov.text_scale = k + 1;
        sl_exercise_match m;
        if (!sl_exercise_view_draw(r, &lab, 0, 0, VW, VH, VW, VH, &m, err, sizeof err))
            fail_msg("%s", err);
        sl_exercise_layout L;
        sl_exercise_layout_make(&lab, &m, 0, 0, VW, VH, (float)(k + 1), &L);
        above[k] = L.above.h;
        sl_image img = {0};
        assert_true(sl_headless_read(ctx, &img, err, sizeof err));
        /* The caption's band, as tall as the layout is told to keep: the
         * caption's ink (0.95, 0.95, 0.9) times the anti-aliased glyphs'
         * coverage on the black backing, summed in levels, so a highlight
         * under the band (another hue) does not count. */
        for (int y = 0; y < above[k] && y < VH; y++)
            for (int xx = 0; xx < VW; xx++) {
                const uint8_t *p = &img.pixels[3 * ((size_t)y * VW + xx)];
                int blue = (p[0] * 230 + 121) / 242;
                if (p[0] > 32 && p[0] == p[1] && abs((int)p[2] - blue) <= 2)
                    lit[k] += p[0];
            }
        sl_image_free(&img);
    }
    printf("caption band: %ld lit pixels at scale 1, %ld at 2; the text above keeps %d / %d px\n",
           lit[0], lit[1], above[0], above[1]);
    assert_true(lit[0] > 100 * 242);
    assert_true(lit[1] >= 3 * lit[0] && lit[1] <= 5 * lit[0]);
    assert_true(above[1] >= 2 * above[0] - 4);
    sl_exercises_free(x);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* ---- the window's view laid out (exercise_layout.h) ---- */

/* The window's overlays over the view of exercise n with `hints` hints
 * shown, as lab_window.c lays them out: the view's layout, then the HUD
 * (layout.h) with the view's keep boxes and a key's message. */
static void lay_out_window(sl_lab *lab, const sl_exercises *x, int n, int hints, int w, int h,
                           const char *message, sl_exercise_layout *X, sl_layout *L)
{
    sl_lab_init(lab);
    lab->exercises = x;
    assert_true(sl_exercise_apply(x, n, lab));
    lab->ov.exercise_hints = hints;
    const sl_exercise_match m = {.rmse = 37.5, .max = 204};
    sl_exercise_layout_make(lab, &m, 0, 0, w, h, sl_text_scale(&lab->ov, w, h), X);
    sl_layout_in in;
    memset(&in, 0, sizeof in);
    in.lab = lab;
    in.w = w;
    in.h = h;
    in.fig.picture_ms = 12.5;
    in.fig.message = message;
    sl_box keep[8];
    sl_exercise_layout_hud(X, &in, keep, 8);
    sl_layout_make(&in, L);
}

/* At four window sizes, for every exercise with no hint and with all of
 * them: no two of the view's text boxes and the HUD's boxes intersect,
 * none meets either sphere's disc (keepout.h's, outline margin included)
 * or the line between the pictures, the HUD lies wholly in the student's
 * picture and (from 600 pixels wide) shows its mode line, the line stops
 * at the pictures, the newest hint shows, and from 600 pixels wide the
 * pictures stay where they were when the hints come. */
static void view_layout_keeps_every_box_apart(void **state)
{
    (void)state;
    static const int sizes[][2] = {{600, 600}, {900, 600}, {300, 300}, {1500, 400}};
    sl_exercises *x = lecture_set();
    static sl_lab lab;
    static sl_exercise_layout X;
    static sl_layout L;
    sl_box first_picture = {0, 0, 0, 0};
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        const int w = sizes[k][0], h = sizes[k][1];
        for (int n = 1; n <= sl_exercises_count(x); n++) {
            const sl_exercise *e = sl_exercise_at(x, n);
            for (int hints = 0; hints <= e->hint_count; hints += e->hint_count ? e->hint_count : 1) {
                lay_out_window(&lab, x, n, hints, w, h, NULL, &X, &L);
                char where[96];
                snprintf(where, sizeof where, "%dx%d %s, %d hints", w, h, e->id, hints);
                sl_box box[SL_EXERCISE_VIEW_LINES + SL_LAYOUT_MAX_BOXES];
                bool hud[SL_EXERCISE_VIEW_LINES + SL_LAYOUT_MAX_BOXES];
                int nb = 0;
                for (int i = 0; i < X.nlines; i++, nb++) {
                    box[nb] = X.lines[i].back;
                    hud[nb] = false;
                }
                for (int i = 0; i < L.nboxes; i++)
                    if (L.box_kind[i] == SL_BOX_HUD) {
                        box[nb] = L.boxes[i];
                        hud[nb++] = true;
                        if (!sl_box_inside(L.boxes[i], X.picture[1]))
                            fail_msg("%s: HUD box %d,%d %dx%d is not in the student's picture "
                                     "%d,%d %dx%d",
                                     where, L.boxes[i].x, L.boxes[i].y, L.boxes[i].w, L.boxes[i].h,
                                     X.picture[1].x, X.picture[1].y, X.picture[1].w,
                                     X.picture[1].h);
                    }
                bool mode_line = false;
                for (int i = 0; i < L.nlines; i++)
                    mode_line = mode_line || (L.lines[i].kind == SL_BOX_HUD &&
                                              strncmp(L.lines[i].text, "mode ", 5) == 0);
                /* At 300x300 a half is 150 pixels wide and its sphere leaves
                 * room for "more: resize" at most. */
                if (!mode_line && w >= 600)
                    fail_msg("%s: the HUD shows no mode line (%d lines left out)", where,
                             L.hud_hidden);
                for (int i = 0; i < nb; i++) {
                    if (!sl_box_inside(box[i], X.cell))
                        fail_msg("%s: box %d is outside the view", where, i);
                    if (sl_box_overlap(box[i], X.rule))
                        fail_msg("%s: %s box %d meets the line between the pictures", where,
                                 hud[i] ? "HUD" : "text", i);
                    for (int d = 0; d < 2; d++) {
                        int cx, cy, r;
                        sl_keep_disc(X.picture[d], d ? &lab.s.scene : &e->target.scene, &cx, &cy,
                                     &r);
                        if (sl_box_meets_disc(box[i], cx, cy, r))
                            fail_msg("%s: %s box %d (%d,%d %dx%d) covers the %s sphere", where,
                                     hud[i] ? "HUD" : "text", i, box[i].x, box[i].y, box[i].w,
                                     box[i].h, d ? "student's" : "target's");
                    }
                    for (int j = i + 1; j < nb; j++)
                        if (sl_box_overlap(box[i], box[j]))
                            fail_msg("%s: %s box %d and %s box %d intersect", where,
                                     hud[i] ? "HUD" : "text", i, hud[j] ? "HUD" : "text", j);
                }
                /* The line runs the pictures' height, between the bands. */
                assert_int_equal(X.rule.y, X.picture[0].y);
                assert_int_equal(X.rule.h, X.picture[0].h);
                assert_true(X.rule.y >= X.below.y + X.below.h);
                assert_true(X.rule.y + X.rule.h <= X.above.y);
                /* The newest hint always shows at these sizes. */
                if (hints > 0 && !sl_exercise_layout_shows(&X, sl_exercise_hint(&lab, hints - 1)))
                    fail_msg("%s: the newest hint is not shown", where);
                /* Where there is room the band below is kept for every
                 * hint: H does not move the pictures (nor the figures). */
                if (hints == 0)
                    first_picture = X.picture[1];
                else if (w >= 600 && memcmp(&first_picture, &X.picture[1], sizeof first_picture))
                    fail_msg("%s: the pictures moved from %d,%d %dx%d when the hints showed",
                             where, first_picture.x, first_picture.y, first_picture.w,
                             first_picture.h);
            }
        }
    }
    sl_exercises_free(x);
}

/* H's message is the hint; the view lists it below the pictures, so the
 * HUD does not say it again.  '.' shows the caption, which the view
 * shows on top: not in the HUD either.  Another key's message still is. */
static void hint_shows_once(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    static sl_lab lab;
    static sl_exercise_layout X;
    static sl_layout L;
    static const int sizes[][2] = {{600, 600}, {900, 600}};
    for (size_t k = 0; k < 2; k++) {
        const int w = sizes[k][0], h = sizes[k][1];
        /* As the window holds it: a copy (sl_note), not the key's pointer. */
        char note[2 * SL_HUD_TEXT_MAX];
        sl_lab_init(&lab);
        lab.exercises = x;
        sl_exercise_apply(x, 1, &lab);
        sl_action a = sl_lab_key(&lab, SL_KEY_EXERCISE_HINT);
        snprintf(note, sizeof note, "%s", a.message);
        assert_non_null(strstr(note, "hint 1/3"));
        lay_out_window(&lab, x, 1, 1, w, h, note, &X, &L);
        int in_view = 0;
        for (int i = 0; i < X.nlines; i++)
            in_view += strstr(X.lines[i].text, "hint 1/3") != NULL;
        assert_int_equal(in_view, 1);
        for (int i = 0; i < L.nlines; i++)
            if (L.lines[i].kind == SL_BOX_HUD && strstr(L.lines[i].text, "hint 1/3"))
                fail_msg("%dx%d: the HUD repeats the hint: '%s'", w, h, L.lines[i].text);
        /* The caption, from '.'. */
        snprintf(note, sizeof note, "%s", sl_exercise_caption(&lab));
        lay_out_window(&lab, x, 1, 0, w, h, note, &X, &L);
        for (int i = 0; i < L.nlines; i++)
            if (L.lines[i].kind == SL_BOX_HUD && strstr(L.lines[i].text, "exercise 1/"))
                fail_msg("%dx%d: the HUD repeats the caption: '%s'", w, h, L.lines[i].text);
        /* Any other message shows. */
        lay_out_window(&lab, x, 1, 0, w, h, "w = 0: a directional light", &X, &L);
        bool said = false;
        for (int i = 0; i < L.nlines; i++)
            said = said || (L.lines[i].kind == SL_BOX_HUD &&
                            strstr(L.lines[i].text, "directional") != NULL);
        assert_true(said);
    }
    sl_exercises_free(x);
}

/* Drawn headless at 600x600 with a hint shown: the grey line between the
 * pictures is in the pictures' rows only; the rows of the caption, the
 * labels, the hint and the match line have none of it in that column
 * (under their backing it would read 0.25 of its grey). */
static void view_line_stops_at_the_pictures(void **state)
{
    (void)state;
    enum { VW = 600, VH = 600 };
    char err[512];
    sl_headless *ctx = sl_headless_create(VW, VH, err, sizeof err);
    if (!ctx)
        fail_msg("%s", err);
    sl_renderer *r = sl_renderer_create();
    sl_exercises *x = lecture_set();
    static sl_lab lab;
    static sl_exercise_layout X;
    sl_lab_init(&lab);
    lab.exercises = x;
    sl_exercise_apply(x, 1, &lab);
    sl_lab_key(&lab, SL_KEY_EXERCISE_HINT);
    sl_exercise_match m;
    if (!sl_exercise_view_draw(r, &lab, 0, 0, VW, VH, VW, VH, &m, err, sizeof err))
        fail_msg("%s", err);
    sl_image img = {0};
    assert_true(sl_headless_read(ctx, &img, err, sizeof err));
    sl_exercise_layout_make(&lab, &m, 0, 0, VW, VH, 1.0f, &X);
    const int col = VW / 2 - 1;
    int in_pictures = 0, in_bands = 0;
    for (int y = 0; y < VH; y++) {
        /* Window rows are bottom-up, the image's top first. */
        const uint8_t *p = &img.pixels[3 * ((size_t)(VH - 1 - y) * VW + col)];
        bool grey = p[0] == p[1] && p[1] == p[2] && p[0] >= 24 && p[0] <= 140;
        bool picture = y >= X.picture[0].y && y < X.picture[0].y + X.picture[0].h;
        in_pictures += picture && grey;
        in_bands += !picture && grey;
    }
    printf("line column %d: %d grey rows in the pictures (%d tall), %d in the bands\n", col,
           in_pictures, X.picture[0].h, in_bands);
    assert_int_equal(in_pictures, X.picture[0].h);
    assert_int_equal(in_bands, 0);
    assert_true(X.below.h > 0 && X.above.h > 0);
    sl_image_free(&img);
    sl_exercises_free(x);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* c and C in an exercise: the pictures are the exercise's, so the keys
 * change nothing, say why, and the HUD's first line stays the mode's.
 * The exercise's own compare view stays on, and the HUD says so. */
static void compare_keys_refused_in_an_exercise(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    static sl_lab lab, before;
    sl_lab_init(&lab);
    lab.exercises = x;
    sl_exercise_apply(x, 1, &lab);
    before = lab;
    static const int keys[] = {'c', 'C'};
    for (int k = 0; k < 2; k++) {
        sl_action a = sl_lab_key(&lab, keys[k]);
        assert_non_null(a.message);
        assert_non_null(strstr(a.message, "no compare view in an exercise"));
        assert_memory_equal(&lab.ov, &before.ov, sizeof lab.ov);
        char mode[128];
        sl_hud_mode_line(&lab, mode, sizeof mode);
        assert_null(strstr(mode, "compare"));
    }
    /* An exercise that shows the compare view keeps it. */
    sl_exercises *y = load("[exercise]\nid = c\nslides = 49\nprompt = p\ncompare = shading\n"
                           "answer = p\nallow = polygon\nrmse = 0\nmax = 0\n");
    sl_lab_init(&lab);
    lab.exercises = y;
    lab.ov.compare_set = SL_COMPARE_VIEWER; /* the viewer's, before the exercise */
    sl_exercise_apply(y, 1, &lab);
    assert_true(lab.ov.compare);
    assert_int_equal(lab.ov.compare_set, SL_COMPARE_SHADING); /* the exercise's set */
    sl_lab_key(&lab, 'c');
    sl_lab_key(&lab, 'C');
    assert_true(lab.ov.compare);
    assert_int_equal(lab.ov.compare_set, SL_COMPARE_SHADING);
    static sl_lab drawn;
    lab.ov.compare_set = SL_COMPARE_MODES;
    sl_exercise_target_lab(sl_exercise_at(y, 1), &lab, &drawn);
    assert_int_equal(drawn.ov.compare_set, SL_COMPARE_SHADING);
    sl_exercise_student_lab(sl_exercise_at(y, 1), &lab, &drawn);
    assert_int_equal(drawn.ov.compare_set, SL_COMPARE_SHADING);
    char mode[128];
    sl_hud_mode_line(&lab, mode, sizeof mode);
    assert_non_null(strstr(mode, "compare"));
    /* Without an exercise, c is the compare view as ever. */
    sl_lab_init(&lab);
    sl_lab_key(&lab, 'c');
    assert_true(lab.ov.compare);
    assert_null(sl_exercise_refuses_compare(&lab));
    sl_exercises_free(y);
    sl_exercises_free(x);
}

/* The code panel in an exercise: the numbers it locks are dimmed, the one
 * it allows is drawn as ever; outside an exercise nothing is dimmed.  The
 * brightest channel of a number's cells tells: the panel's inks are white
 * and light blue (255 and 230 in a channel), a locked number's at most a
 * third of that. */
static int brightest(const sl_image *img, const sl_panel_layout *l, const sl_panel_span *sp)
{
    int row = sp->line - l->first_line, top = l->top - row * l->cell_h, most = 0;
    for (int y = top - l->cell_h; y < top; y++)
        for (int x = l->x + sp->col0 * l->cell_w; x < l->x + sp->col1 * l->cell_w; x++) {
            const uint8_t *p = &img->pixels[3 * ((size_t)(img->height - 1 - y) * img->width + x)];
            for (int c = 0; c < 3; c++)
                most = p[c] > most ? p[c] : most;
        }
    return most;
}

static void panel_dims_locked_numbers(void **state)
{
    (void)state;
    enum { PW = 1000, PH = 900 };
    char err[512];
    sl_headless *ctx = sl_headless_create(PW, PH, err, sizeof err);
    if (!ctx)
        fail_msg("%s", err);
    sl_exercises *x = lecture_set();
    static sl_lab lab;
    sl_lab_init(&lab);
    lab.exercises = x;
    sl_exercise_apply(x, 1, &lab); /* w-directional: light 0's w alone may change */
    lab.ov.glcalls = true;
    lab.ov.text_scale = 1; /* every line of the panel in the box */
    int lit[2][2]; /* [exercise shown][allowed] */
    for (int shown = 1; shown >= 0; shown--) {
        lab.ov.exercise = shown;
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        sl_panel_layout l;
        assert_true(sl_panel_draw_lab(&lab, 500, 500, PW, PH, 0, 0, PW, PH, &l));
        sl_image img = {0};
        assert_true(sl_headless_read(ctx, &img, err, sizeof err));
        sl_panel p;
        assert_true(sl_panel_build(&lab, 500, 500, &p));
        lab.ov.exercise = 1; /* which numbers the exercise allows */
        int allowed = -1, locked = -1;
        for (int i = 0; i < p.count; i++) {
            int row = p.spans[i].line - l.first_line;
            if (row < 0 || row >= l.shown)
                continue;
            if (sl_exercise_allows(&lab, p.spans[i].field))
                allowed = allowed < 0 ? i : allowed;
            else
                locked = locked < 0 ? i : locked;
        }
        lab.ov.exercise = shown;
        assert_true(allowed >= 0 && locked >= 0);
        lit[shown][1] = brightest(&img, &l, &p.spans[allowed]);
        lit[shown][0] = brightest(&img, &l, &p.spans[locked]);
        sl_panel_free(&p);
        sl_image_free(&img);
    }
    printf("brightest channel: in the exercise locked %d allowed %d; outside it %d and %d\n",
           lit[1][0], lit[1][1], lit[0][0], lit[0][1]);
    assert_true(lit[1][1] >= 220 && lit[0][1] >= 220 && lit[0][0] >= 220);
    assert_true(lit[1][0] <= lit[0][0] / 2);
    sl_exercises_free(x);
    sl_headless_destroy(ctx);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(view_text_follows_the_text_scale),
    cmocka_unit_test(lecture_set_loads_each_tied_to_a_slide),
    cmocka_unit_test(start_is_the_tours_step_and_target_start_plus_answer),
    cmocka_unit_test(keys_walk_the_set_and_show_hints),
    cmocka_unit_test(allow_locks_the_other_panel_numbers),
    cmocka_unit_test(figures_lines_and_verdict),
    cmocka_unit_test(a_far_point_light_is_not_a_directional_one),
    cmocka_unit_test(an_allowed_value_past_the_labs_range_does_not_pass),
    cmocka_unit_test(bad_files_are_refused_with_their_line),
    cmocka_unit_test(cli_exercise_and_check_flags),
    cmocka_unit_test(check_grades_the_exercise_the_state_names),
    cmocka_unit_test(grading_passes_the_target_and_fails_the_start),
    cmocka_unit_test(view_layout_keeps_every_box_apart),
    cmocka_unit_test(hint_shows_once),
    cmocka_unit_test(view_line_stops_at_the_pictures),
    cmocka_unit_test(compare_keys_refused_in_an_exercise),
    cmocka_unit_test(panel_dims_locked_numbers),
};

SL_TEST_MAIN(tests)
