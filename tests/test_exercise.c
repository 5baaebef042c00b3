/* test_exercise.c - exercises (exercise.h, exercise_view.h): the lecture's
 * starter set loads and ties each exercise to a slide; a start state is
 * read exactly as the tour reads a step and the target is the start with
 * the answer pressed; the keys walk the set and show the hints; `allow`
 * locks the panel's other numbers; each kind of bad file is refused with
 * one line naming the file and the line; and grading draws and compares
 * the two pictures headless and side by side. */
#include "sl_test.h"

#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shading/cli.h"
#include "shading/exercise.h"
#include "shading/exercise_view.h"
#include "shading/headless.h"
#include "shading/lab.h"
#include "shading/panel.h"
#include "shading/render.h"
#include "shading/tour.h"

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
    assert_true(e->rmse == 0.0 && e->max == 0 && e->allow_count == 0 && e->hint_count == 0);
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
    strcat(text, "[exercise]\nid = none\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\n"
                 "allow = none\n");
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

static void figures_lines_and_verdict(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    sl_lab lab;
    sl_lab_init(&lab);
    lab.exercises = x;
    sl_lab_key(&lab, '.');
    const sl_exercise *e = sl_exercise_shown(&lab);
    sl_exercise_match m = {e->rmse, e->max, false, false};
    sl_exercise_judge(e, &m);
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
    sl_exercise_judge(e, &m);
    assert_false(m.pass);
    assert_true(strstr(sl_exercise_status(&lab, &m, buf, sizeof buf), "not yet") != NULL);
    assert_true(strstr(sl_exercise_check_line(e, &m, line, sizeof line), "pass=no") != NULL);
    m.rmse = 0.0;
    m.max = e->max + 1;
    sl_exercise_judge(e, &m);
    assert_false(m.pass);
    m.max = 0;
    m.size_mismatch = true;
    sl_exercise_judge(e, &m);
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
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\n"
         "[exercise]\nid = a\n",
         "x.ini:9: [exercise] key 'id' = 'a' names exercise 1 already (line 1)"},
        {"[exercise]\ncolour = red\n", "x.ini:2: [exercise] has no key 'colour': expected one of id"},
        {"[exercise]\nid = a\nid = b\n", "x.ini:3: [exercise] key 'id' is given twice (first on line 2)"},
        {"[exercise]\nrmse = -1\n", "x.ini:2: [exercise] key 'rmse' = '-1': expected a number from 0 to 255"},
        {"[exercise]\nrmse = nan\n", "x.ini:2: [exercise] key 'rmse' = 'nan'"},
        {"[exercise]\nmax = 2.5\n", "x.ini:2: [exercise] key 'max' = '2.5': expected an integer from 0 to 255"},
        {"[exercise]\nprompt = why; because\n", "x.ini:2: [exercise] key 'prompt' = 'why': the text stops at a ';'"},
        {"[exercise]\nhint = a\nhint = b\nhint = c\nhint = d\n",
         "x.ini:5: [exercise] key 'hint' is given a 4th time (first on line 2): expected at most 3"},
        {"[exercise]\nallow = light9.specular\n", "x.ini:2: [exercise] key 'allow' = 'light9.specular'"},
        {"[exercise]\nallow = depth.x\n", "'depth.x' is not a panel number"},
        {"[exercise]\nallow = specular\n", "'specular' is not a panel number"},
        {"[exercise]\nallow = light0.position.q\n", "'light0.position.q' is not a panel number"},
        {"[exercise]\nallow = light0.depth\n", "'light0.depth' is not a panel number"},
        /* The state keys are the tour's: its message, this file's section and line. */
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\n\n"
         "mode = gouraud\n",
         "x.ini:9: [exercise] key 'mode' = 'gouraud': expected one of flat"},
        {"[exercise]\nid = a\nslides = 0\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\n",
         "x.ini:3: [exercise] key 'slides' = '0'"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\ndepth = 9\n",
         "x.ini:8: [exercise] key 'depth' = '9'"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\nkeys = z\n",
         "x.ini:8: [exercise] key 'keys': key z (light gizmo) does not change the picture"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\n"
         "scene = fan\nmode = reference\n",
         "x.ini:9: [exercise] mode reference needs the sphere"},
        {"[exercise]\nid = a\nslides = 1\nprompt = p\nanswer = +\nrmse = 1\nmax = 1\n"
         "scene = nosuch/file.ini\n",
         "x.ini:8: [exercise] key 'scene' = 'nosuch/file.ini': cannot open scene file"},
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
         "--check grades a saved state: expected no -o"},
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
        if (!shown.pass)
            fail_msg("%s: side by side, the target against itself: rmse %.3f max %d", e->id,
                     shown.rmse, shown.max);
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
    enum { VW = 640, VH = 360 };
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
        sl_box boxes[8];
        int n = sl_exercise_view_keep(&lab, 0, 0, VW, VH, (float)(k + 1), boxes, 8);
        assert_int_equal(n, 5);
        above[k] = boxes[0].h;
        sl_image img = {0};
        assert_true(sl_headless_read(ctx, &img, err, sizeof err));
        /* The caption's band, as tall as the layout is told to keep: the
         * pixels of the caption's ink exactly (0.95, 0.95, 0.9: glyphs are
         * drawn unblended), so a highlight under the band does not count. */
        for (int y = 0; y < above[k] && y < VH; y++)
            for (int xx = 0; xx < VW; xx++) {
                const uint8_t *p = &img.pixels[3 * ((size_t)y * VW + xx)];
                lit[k] += p[0] == 242 && p[1] == 242 && p[2] == 230;
            }
        sl_image_free(&img);
    }
    printf("caption band: %ld lit pixels at scale 1, %ld at 2; the text above keeps %d / %d px\n",
           lit[0], lit[1], above[0], above[1]);
    assert_true(lit[0] > 100);
    assert_true(lit[1] >= 3 * lit[0] && lit[1] <= 5 * lit[0]);
    assert_true(above[1] >= 2 * above[0] - 4);
    sl_exercises_free(x);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(view_text_follows_the_text_scale),
    cmocka_unit_test(lecture_set_loads_each_tied_to_a_slide),
    cmocka_unit_test(start_is_the_tours_step_and_target_start_plus_answer),
    cmocka_unit_test(keys_walk_the_set_and_show_hints),
    cmocka_unit_test(allow_locks_the_other_panel_numbers),
    cmocka_unit_test(figures_lines_and_verdict),
    cmocka_unit_test(bad_files_are_refused_with_their_line),
    cmocka_unit_test(cli_exercise_and_check_flags),
    cmocka_unit_test(grading_passes_the_target_and_fails_the_start),
};

SL_TEST_MAIN(tests)
