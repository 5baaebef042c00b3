/* test_tour.c - the guided tour (tour.h): tours/lecture10.ini loads, covers
 * every lesson of the lecture in order, and every step applies and renders
 * headless; PgDn / PgUp and --keys walk it; --step and --all on the command
 * line; and each kind of bad tour file is refused with one line naming the
 * file, the line and what was expected.
 *
 * Over 500 lines: one format's keys and checks, and the steps walked.
 */
#include "sl_test.h"

#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/formats/cli.h"
#include "platform/headless.h"
#include "core/image/image.h"
#include "core/lab/lab.h"
#include "gl/lab_frame.h"
#include "core/image/png.h"
#include "gl/render.h"
#include "core/lab/tour.h"
#include "core/formats/tour_file.h"

#define LECTURE_TOUR SL_SOURCE_DIR "/tours/lecture10.ini"
/* The lecture's list of lessons (LESSONS.md beside the lecture): 22 rows,
 * from the light types to the lab itself. */
#define LESSONS 22

static sl_tour *lecture_tour(void)
{
    char err[512] = "";
    sl_tour *t = sl_tour_load_file(LECTURE_TOUR, err, sizeof err);
    if (!t)
        fail_msg("%s", err);
    return t;
}

/* ---- the lecture's tour ---- */

static void lecture_tour_loads(void **state)
{
    (void)state;
    sl_tour *t = lecture_tour();
    assert_true(sl_tour_count(t) >= LESSONS);
    assert_true(strlen(sl_tour_title(t)) > 0);
    for (int n = 1; n <= sl_tour_count(t); n++) {
        const char *c = sl_tour_step_caption(t, n);
        assert_non_null(c);
        /* Every caption names its slide(s) and says what to look at. */
        assert_true(strstr(c, "slide") != NULL);
        assert_true(sl_tour_first_slide(t, n) >= 1);
        assert_true(strlen(sl_tour_text(t, n)) >= 40);
    }
    assert_null(sl_tour_step_caption(t, 0));
    assert_null(sl_tour_step_caption(t, sl_tour_count(t) + 1));
    sl_tour_free(t);
}

/* Every lesson 1..22 has a step (read from each step's `lesson` key), and
 * the steps follow the lecture: the lesson numbers never go back. */
static void every_lesson_has_a_step_in_order(void **state)
{
    (void)state;
    sl_tour *t = lecture_tour();
    int steps_of[LESSONS + 1] = {0};
    int last = 0;
    for (int n = 1; n <= sl_tour_count(t); n++) {
        int l = sl_tour_lesson(t, n);
        if (l < 1 || l > LESSONS)
            fail_msg("step %d: lesson %d is not one of the lecture's 1-%d", n, l, LESSONS);
        if (l < last)
            fail_msg("step %d (lesson %d) comes after lesson %d: expected lecture order", n, l,
                     last);
        last = l;
        steps_of[l]++;
    }
    for (int l = 1; l <= LESSONS; l++)
        if (steps_of[l] == 0)
            fail_msg("lesson %d has no step in %s", l, LECTURE_TOUR);
    sl_tour_free(t);
}

/* A step sets the picture and the compare layout; the viewer's other
 * overlays and the draw path stay; r returns to the step. */
static void apply_sets_the_state_and_keeps_overlays(void **state)
{
    (void)state;
    sl_tour *t = lecture_tour();
    sl_lab lab;
    sl_lab_init(&lab);
    sl_lab_set_path(&lab, SL_DRAW_IMMEDIATE);
    lab.ov.hud = false;
    lab.ov.gizmo = true;
    lab.ov.compare = true;
    int compared_steps = 0, normalize_steps = 0, shading_steps = 0;
    for (int n = 1; n <= sl_tour_count(t); n++) {
        assert_true(sl_tour_apply(t, n, &lab));
        assert_int_equal(lab.s.tour_step, n);
        assert_memory_equal(&lab.s, &lab.start, sizeof lab.s);
        assert_false(lab.ov.hud);
        assert_true(lab.ov.gizmo);
        assert_int_equal(lab.s.path, SL_DRAW_IMMEDIATE);
        assert_true(lab.s.depth >= 0 && lab.s.depth <= lab.max_depth);
        char err[256];
        if (!sl_scene_validate(&lab.s.scene, err, sizeof err))
            fail_msg("step %d: %s", n, err);
        compared_steps += lab.ov.compare;
        normalize_steps += lab.ov.compare && lab.ov.compare_set == SL_COMPARE_NORMALIZE;
        shading_steps += lab.ov.compare && lab.ov.compare_set == SL_COMPARE_SHADING;
        /* r after a key comes back to this step. */
        sl_state shown = lab.s;
        sl_lab_key(&lab, '+');
        sl_lab_key(&lab, SL_KEY_RIGHT);
        sl_lab_key(&lab, 'r');
        assert_memory_equal(&lab.s, &shown, sizeof shown);
    }
    /* Slide 49's comparison of the modes and of flat, Gouraud and Phong,
     * and slides 43-45's seven normalization cases, are the tour's three
     * compare steps. */
    assert_int_equal(compared_steps, 3);
    assert_int_equal(normalize_steps, 1);
    assert_int_equal(shading_steps, 1);
    sl_lab before = lab;
    assert_false(sl_tour_apply(t, 0, &lab));
    assert_false(sl_tour_apply(t, sl_tour_count(t) + 1, &lab));
    assert_memory_equal(&lab, &before, sizeof lab);
    sl_tour_free(t);
}

/* Known values of a few steps, so a step that silently lost a key (a
 * comment eating a value, a default leaking in) is seen. */
static void steps_hold_what_the_file_says(void **state)
{
    (void)state;
    const char *text = "[tour]\n"
                       "title = T\n"
                       "[step]\n"
                       "slides = 22-23\n"
                       "caption = w flipped\n"
                       "lesson = 7\n"
                       "scene = point\n"
                       "mode = subdivide\n"
                       "depth = 5\n"
                       "rotate = 20,-30\n"
                       "polygon = line\n"
                       "compare = true\n"
                       "[step]\n"
                       "slides = 3, 20, 40-43\n"
                       "caption = keys\n"
                       "keys = 3++<left>p\n"
                       "mode = interpolate\n";
    char err[512] = "";
    sl_tour *t = sl_tour_load_text("t.ini", text, strlen(text), err, sizeof err);
    if (!t)
        fail_msg("%s", err);
    assert_int_equal(sl_tour_count(t), 2);
    assert_string_equal(sl_tour_title(t), "T");
    assert_string_equal(sl_tour_step_caption(t, 1), "1/2 slides 22-23: w flipped");
    assert_string_equal(sl_tour_step_caption(t, 2), "2/2 slides 3, 20, 40-43: keys");
    assert_int_equal(sl_tour_lesson(t, 1), 7);
    assert_int_equal(sl_tour_lesson(t, 2), 0);
    assert_int_equal(sl_tour_first_slide(t, 2), 3);
    sl_lab lab;
    sl_lab_init(&lab);
    sl_tour_apply(t, 1, &lab);
    assert_int_equal(lab.s.mode, SL_MODE_SUBDIVIDE);
    assert_int_equal(lab.s.depth, 5);
    assert_true(lab.s.rot_x == 20.0f && lab.s.rot_y == 330.0f);
    assert_true(lab.s.line);
    assert_true(lab.ov.compare);
    assert_string_equal(lab.s.scene.name, "point");
    assert_true(lab.s.scene.lights[0].position[3] == 1.0f);
    /* The second step: the defaults, the mode, then the keys in order
     * (3 is subdivide, + + from depth 2, Left, p). */
    sl_tour_apply(t, 2, &lab);
    assert_int_equal(lab.s.mode, SL_MODE_SUBDIVIDE);
    assert_int_equal(lab.s.depth, 4);
    assert_true(lab.s.rot_y == 355.0f && lab.s.rot_x == 0.0f);
    assert_true(lab.s.line);
    assert_false(lab.ov.compare);
    assert_string_equal(lab.s.scene.name, "lecture");
    sl_tour_free(t);
}

/* ---- PgDn, PgUp, the HUD's caption, --keys and --step ---- */

static void pgdn_pgup_walk_the_tour(void **state)
{
    (void)state;
    sl_tour *t = lecture_tour();
    int count = sl_tour_count(t);
    sl_lab lab;
    sl_lab_init(&lab);
    /* Without a tour the keys say so and change nothing. */
    sl_lab plain = lab;
    sl_action a = sl_lab_key(&lab, SL_KEY_PAGE_DOWN);
    assert_non_null(a.message);
    assert_true(strstr(a.message, "--tour") != NULL);
    assert_memory_equal(&lab, &plain, sizeof lab);
    assert_null(sl_tour_caption(&lab));

    lab.tour = t;
    assert_null(sl_tour_caption(&lab)); /* off the tour until PgDn */
    a = sl_lab_key(&lab, SL_KEY_PAGE_UP);
    assert_int_equal(lab.s.tour_step, 0);
    for (int n = 1; n <= count; n++) {
        a = sl_lab_key(&lab, SL_KEY_PAGE_DOWN);
        assert_int_equal(lab.s.tour_step, n);
        assert_string_equal(a.message, sl_tour_step_caption(t, n));
        assert_string_equal(sl_tour_caption(&lab), sl_tour_step_caption(t, n));
    }
    sl_state last = lab.s;
    a = sl_lab_key(&lab, SL_KEY_PAGE_DOWN);
    assert_memory_equal(&lab.s, &last, sizeof last);
    assert_true(strstr(a.message, "last step") != NULL);
    for (int n = count - 1; n >= 1; n--) {
        sl_lab_key(&lab, SL_KEY_PAGE_UP);
        assert_int_equal(lab.s.tour_step, n);
    }
    a = sl_lab_key(&lab, SL_KEY_PAGE_UP);
    assert_int_equal(lab.s.tour_step, 1);
    assert_true(strstr(a.message, "first step") != NULL);
    /* The step reached by keys is the step applied directly. */
    sl_lab direct;
    sl_lab_init(&direct);
    sl_tour_apply(t, 1, &direct);
    assert_memory_equal(&lab.s, &direct.s, sizeof lab.s);
    sl_tour_free(t);
}

static bool parse(sl_front front, const char *const *args, sl_cli *cli, char *err, size_t errlen)
{
    char *argv[32];
    int argc = 0;
    argv[argc++] = "shading-render";
    for (; *args; args++)
        argv[argc++] = (char *)*args;
    argv[argc] = NULL;
    err[0] = '\0';
    return sl_cli_parse(argc, argv, front, cli, err, errlen);
}

static void keys_and_step_replay_the_tour(void **state)
{
    (void)state;
    sl_tour *t = lecture_tour();
    sl_lab want;
    sl_lab_init(&want);
    sl_tour_apply(t, 3, &want);
    char err[512];
    sl_cli cli;
    const char *keys[] = {"--tour", LECTURE_TOUR, "--keys", "<pgdn><pgdn><pgdn>", NULL};
    if (!parse(SL_FRONT_RENDER, keys, &cli, err, sizeof err))
        fail_msg("%s", err);
    assert_int_equal(cli.lab.s.tour_step, 3);
    assert_memory_equal(&cli.lab.s, &want.s, sizeof want.s);
    assert_ptr_equal(cli.lab.tour, cli.tour);
    sl_cli_free(&cli);
    assert_null(cli.tour);

    /* --step 4, then <pgup>: step 3 again; in the window's front end too. */
    const char *step[] = {"--tour", LECTURE_TOUR, "--step", "4", "--keys", "<pgup>", NULL};
    if (!parse(SL_FRONT_LAB, step, &cli, err, sizeof err))
        fail_msg("%s", err);
    assert_int_equal(cli.tour_step, 4);
    assert_memory_equal(&cli.lab.s, &want.s, sizeof want.s);
    sl_cli_free(&cli);

    /* The step replaces the state flags given before it; --keys go on. */
    const char *over[] = {"--mode", "reference", "--depth", "7", "--tour", LECTURE_TOUR,
                          "--step", "3", "--keys", "+", NULL};
    if (!parse(SL_FRONT_RENDER, over, &cli, err, sizeof err))
        fail_msg("%s", err);
    assert_int_equal(cli.lab.s.mode, want.s.mode);
    assert_int_equal(cli.lab.s.depth, want.s.depth + 1);
    assert_true(strstr(cli.depth_reason, "tour step 3") != NULL);
    sl_cli_free(&cli);
    sl_tour_free(t);
}

static void expect_cli_error(const char *const *args, const char *needle)
{
    char err[512];
    sl_cli cli;
    if (parse(SL_FRONT_RENDER, args, &cli, err, sizeof err))
        fail_msg("accepted; expected an error with '%s'", needle);
    if (!strstr(err, needle))
        fail_msg("expected '%s' in: %s", needle, err);
    assert_null(strchr(err, '\n'));
    assert_null(cli.tour);
}

static void cli_refuses_bad_tour_flags(void **state)
{
    (void)state;
    const char *past[] = {"--tour", LECTURE_TOUR, "--step", "99", "-o", "x.png", NULL};
    expect_cli_error(past, "--step '99' is not a step of");
    const char *zero[] = {"--tour", LECTURE_TOUR, "--step", "0", "-o", "x.png", NULL};
    expect_cli_error(zero, "expected an integer from 1 to");
    const char *word[] = {"--tour", LECTURE_TOUR, "--step", "two", NULL};
    expect_cli_error(word, "--step 'two'");
    const char *alone[] = {"--step", "2", "-o", "x.png", NULL};
    expect_cli_error(alone, "--step needs --tour FILE");
    const char *all_alone[] = {"--all", "--out", "d", NULL};
    expect_cli_error(all_alone, "--all needs --tour FILE");
    const char *no_out[] = {"--tour", LECTURE_TOUR, "--all", NULL};
    expect_cli_error(no_out, "--all needs --out DIR");
    const char *no_all[] = {"--tour", LECTURE_TOUR, "--out", "d", NULL};
    expect_cli_error(no_all, "--out DIR needs --all");
    const char *all_o[] = {"--tour", LECTURE_TOUR, "--all", "--out", "d", "-o", "x.png", NULL};
    expect_cli_error(all_o, "expected no -o");
    const char *all_keys[] = {"--tour", LECTURE_TOUR, "--all", "--out", "d", "--keys", "+", NULL};
    expect_cli_error(all_keys, "expected no --keys");
    const char *missing[] = {"--tour", "/nonexistent/t.ini", NULL};
    expect_cli_error(missing, "cannot open tour file '/nonexistent/t.ini'");
    const char *empty[] = {"--tour=", NULL};
    expect_cli_error(empty, "--tour '' is empty");
    /* A failure after the tour loaded (bad --keys) frees it: ASan and
     * valgrind would see the leak. */
    const char *keys[] = {"--tour", LECTURE_TOUR, "--keys", "<nope>", NULL};
    expect_cli_error(keys, "unknown key '<nope>'");
}

static void figure_names_and_wrapping(void **state)
{
    (void)state;
    sl_tour *t = lecture_tour();
    char name[64];
    assert_true(sl_tour_figure_name(t, 1, name, sizeof name));
    assert_string_equal(name, "step-01-slide-03.png");
    assert_false(sl_tour_figure_name(t, 0, name, sizeof name));
    assert_false(sl_tour_figure_name(t, 1, name, 8));
    sl_tour_free(t);

    size_t st[8], ln[8];
    const char *s = "the quick brown fox  jumps";
    assert_int_equal(sl_tour_wrap(s, 10, st, ln, 8), 3);
    assert_true(ln[0] == 9 && strncmp(s + st[0], "the quick", 9) == 0);
    assert_true(ln[1] == 9 && strncmp(s + st[1], "brown fox", 9) == 0);
    assert_true(ln[2] == 5 && strncmp(s + st[2], "jumps", 5) == 0);
    /* A word longer than the line is cut; max bounds what is written. */
    assert_int_equal(sl_tour_wrap("abcdefghij", 4, st, ln, 1), 3);
    assert_true(st[0] == 0 && ln[0] == 4);
    assert_int_equal(sl_tour_wrap("", 4, st, ln, 8), 0);
    assert_int_equal(sl_tour_wrap("   ", 4, st, ln, 8), 0);
}

/* ---- scene paths are the tour's, not the working directory's ---- */

static char *temp_dir(void)
{
    const char *base = getenv("TMPDIR");
    static char dir[512];
    snprintf(dir, sizeof dir, "%s/test_tour.XXXXXX", base && *base ? base : "/tmp");
    assert_non_null(mkdtemp(dir));
    return dir;
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

static void relative_scene_resolves_against_the_tour(void **state)
{
    (void)state;
    char *dir = temp_dir();
    char sub[600], scene[700], tour[700], err[512] = "";
    snprintf(sub, sizeof sub, "%s/scenes", dir);
    assert_int_equal(mkdir(sub, 0700), 0);
    snprintf(scene, sizeof scene, "%s/red.ini", sub);
    write_file(scene, "[light0]\ndiffuse = 1 0 0 1\n");
    snprintf(tour, sizeof tour, "%s/t.ini", dir);
    write_file(tour, "[step]\nslides = 1\ncaption = red\nscene = scenes/red.ini\n");
    sl_tour *t = sl_tour_load_file(tour, err, sizeof err);
    if (!t)
        fail_msg("%s", err);
    sl_lab lab;
    sl_lab_init(&lab);
    sl_tour_apply(t, 1, &lab);
    assert_true(lab.s.scene.lights[0].diffuse[1] == 0.0f);
    sl_tour_free(t);
    /* A scene that is not there names the tour's line and the path tried. */
    write_file(tour, "[step]\nslides = 1\ncaption = red\nscene = scenes/blue.ini\n");
    assert_null(sl_tour_load_file(tour, err, sizeof err));
    assert_true(strstr(err, "t.ini:4: [step] key 'scene' = 'scenes/blue.ini'") != NULL);
    assert_true(strstr(err, "/scenes/blue.ini': No such file") != NULL);
    unlink(scene);
    unlink(tour);
    rmdir(sub);
    rmdir(dir);
}

/* ---- bad tour files: one line "t.ini:LINE: ..." naming what was expected ---- */

static void expect_error(const char *text, int line, const char *needle)
{
    char err[512] = "";
    sl_tour *t = sl_tour_load_text("t.ini", text, strlen(text), err, sizeof err);
    if (t)
        fail_msg("accepted; expected line %d to be refused with '%s'", line, needle);
    char prefix[32];
    if (line > 0)
        snprintf(prefix, sizeof prefix, "t.ini:%d: ", line);
    else
        snprintf(prefix, sizeof prefix, "t.ini: ");
    if (strncmp(err, prefix, strlen(prefix)) != 0)
        fail_msg("expected '%s' at the start of: %s", prefix, err);
    if (!strstr(err, needle))
        fail_msg("expected '%s' in: %s", needle, err);
    assert_null(strchr(err, '\n'));
}

#define STEP "[step]\nslides = 3\ncaption = look\n"

static void bad_tours_are_refused_with_their_line(void **state)
{
    (void)state;
    expect_error(STEP "colour = red\n", 4,
                 "[step] has no key 'colour': expected one of slides, caption");
    expect_error(STEP "mode = gouraud\n", 4,
                 "[step] key 'mode' = 'gouraud': expected one of flat, interpolate, subdivide");
    expect_error(STEP "depth = 9\n", 4,
                 "[step] key 'depth' = '9': expected an integer from 0 to 8");
    expect_error(STEP "depth = -1\n", 4, "key 'depth' = '-1'");
    expect_error(STEP "depth = 2.5\n", 4, "key 'depth' = '2.5'");
    expect_error(STEP "rotate = 30\n", 4, "[step] key 'rotate' = '30': 1 number: expected 2");
    expect_error(STEP "rotate = nan,0\n", 4, "key 'rotate' = 'nan,0'");
    expect_error(STEP "rotate = 1,2,3\n", 4, "key 'rotate' = '1,2,3'");
    expect_error(STEP "polygon = point\n", 4, "expected one of fill, line");
    expect_error(STEP "compare = maybe\n", 4,
                 "[step] key 'compare' = 'maybe': expected true, false or a compare set "
                 "(modes, viewer, normalize, shading)");
    expect_error(STEP "compared = reference\n", 4,
                 "expected one of flat, interpolate, subdivide, faceted");
    expect_error(STEP "lesson = 0\n", 4, "[step] key 'lesson' = '0'");
    expect_error(STEP "scene = nosuch\n", 4, "[step] key 'scene' = 'nosuch' is unknown");
    expect_error(STEP "scene = /nonexistent/x.ini\n", 4, "cannot open scene file");
    expect_error(STEP "keys = 3<home>\n", 4, "[step] key 'keys' = '3<home>': unknown key '<home>'");
    expect_error(STEP "keys = +z\n", 4, "key z (light gizmo) does not change the picture");
    expect_error(STEP "keys = c\n", 4, "compare = true for the compare view");
    expect_error(STEP "keys = q\n", 4, "key q (quit)");
    expect_error(STEP "keys = <pgdn>\n", 4, "'<pgdn>' moves the tour");
    expect_error(STEP "mode = reference\nscene = fan\n", 4, "mode reference needs the sphere");
    /* The keys' line: the window refuses 4 on the fan (lab.c). */
    expect_error(STEP "keys = 4\nscene = fan\n", 4, "key 'keys': mode reference needs the sphere");
    expect_error(STEP "mode = flat\nmode = subdivide\n", 5,
                 "[step] key 'mode' is given twice (first on line 4)");
    expect_error("[step]\nslides = 3\nlesson = 2\n", 1, "[step] lacks key 'caption'");
    expect_error("[tour]\ntitle = t\n\n[step]\ncaption = c\n", 4, "[step] lacks key 'slides'");
    expect_error(STEP "[step]\nslides = 4\n", 4, "[step] lacks key 'caption'");
    expect_error("[step]\nslides = 9-3\ncaption = c\n", 2,
                 "key 'slides' = '9-3': expected slide numbers");
    expect_error("[step]\nslides = 3, x\ncaption = c\n", 2, "key 'slides' = '3, x'");
    expect_error("[step]\nslides = 1000\ncaption = c\n", 2, "from 1 to 999");
    expect_error("[step]\nslides = 3\ncaption = a; b\n", 3,
                 "[step] key 'caption' = 'a': the text stops at a ';' or '#'");
    expect_error("[step]\nslides = 3\ncaption = caf\xc3\xa9\n", 3, "expected printable ASCII");
    expect_error("[step]\nslides = 3\ncaption =\n", 3, "[step] key 'caption' is empty");
    expect_error("[steps]\n", 1, "unknown section '[steps]': expected [tour] or [step]");
    expect_error("[tour]\n[tour]\n", 2, "section [tour] appears twice (first on line 1)");
    expect_error("[tour]\nname = x\n", 2, "[tour] has no key 'name': expected title");
    expect_error("slides = 3\n", 1, "comes before any section");
    expect_error("[step\n", 1, "is not closed");
    expect_error(STEP "just words\n", 4, "is not a key = value line");
    expect_error("[step]\x01\n", 1, "byte 0x01: this is not a text file");
    /* Nothing to show: an empty file, comments only, a title only. */
    expect_error("", 0, "no [step] section: expected at least one step");
    expect_error("; nothing\n# here\n", 0, "no [step] section");
    expect_error("[tour]\ntitle = t\n", 0, "no [step] section");
    /* A line longer than inih reads. */
    char longline[400];
    snprintf(longline, sizeof longline, STEP "%0300d\n", 0);
    expect_error(longline, 4, "line is 300 characters long");
}

/* Lesson 10's table of materials: a step shows the plate (plate = true),
 * the steps either side do not, and a bad value is refused. */
static void a_step_shows_the_material_plate(void **state)
{
    (void)state;
    sl_tour *t = lecture_tour();
    sl_lab lab;
    sl_lab_init(&lab);
    int plates = 0, at = 0;
    for (int n = 1; n <= sl_tour_count(t); n++) {
        assert_true(sl_tour_apply(t, n, &lab));
        if (lab.ov.plate) {
            plates++;
            at = n;
        }
    }
    assert_int_equal(plates, 1);
    assert_non_null(strstr(sl_tour_step_caption(t, at), "P turns the page or returns"));
    assert_true(sl_tour_apply(t, at, &lab) && lab.ov.plate);
    assert_true(sl_tour_apply(t, at + 1, &lab) && !lab.ov.plate);
    sl_tour_free(t);
    expect_error(STEP "plate = maybe\n", 4, "[step] key 'plate' = 'maybe': expected true or false");
}

/* SL_TOUR_MAX_STEPS steps load; one more is refused at its header. */
static void step_count_is_bounded(void **state)
{
    (void)state;
    size_t cap = (SL_TOUR_MAX_STEPS + 1) * sizeof STEP + 1;
    char *text = malloc(cap);
    assert_non_null(text);
    text[0] = '\0';
    for (int i = 0; i < SL_TOUR_MAX_STEPS; i++)
        strcat(text, STEP);
    char err[512] = "";
    sl_tour *t = sl_tour_load_text("t.ini", text, strlen(text), err, sizeof err);
    if (!t)
        fail_msg("%s", err);
    assert_int_equal(sl_tour_count(t), SL_TOUR_MAX_STEPS);
    char name[64];
    assert_true(sl_tour_figure_name(t, SL_TOUR_MAX_STEPS, name, sizeof name));
    assert_string_equal(name, "step-256-slide-03.png");
    sl_tour_free(t);
    strcat(text, STEP);
    expect_error(text, 3 * SL_TOUR_MAX_STEPS + 1, "more than 256 steps");
    free(text);
}

/* ---- headless: every step draws ---- */

/* Pixels that are not the black background. */
static long lit_pixels(const sl_image *img)
{
    long n = 0;
    for (long i = 0; i < (long)img->width * img->height; i++) {
        const uint8_t *p = img->pixels + 3 * i;
        n += (p[0] | p[1] | p[2]) != 0;
    }
    return n;
}

static void every_step_renders(void **state)
{
    (void)state;
    enum { W = 64, H = 64 };
    sl_tour *t = lecture_tour();
    char err[512];
    sl_headless *ctx = sl_headless_create(W, H, err, sizeof err);
    if (!ctx)
        fail_msg("%s", err);
    sl_renderer *r = sl_renderer_create();
    assert_non_null(r);
    sl_lab lab;
    sl_lab_init(&lab);
    for (int n = 1; n <= sl_tour_count(t); n++) {
        assert_true(sl_tour_apply(t, n, &lab));
        if (!sl_render_lab(r, &lab, W, H, err, sizeof err))
            fail_msg("step %d: %s", n, err);
        sl_image img = {0};
        if (!sl_headless_read(ctx, &img, err, sizeof err))
            fail_msg("step %d: %s", n, err);
        /* The sphere covers about 35% of the picture, lines and the
         * error map less: a step that drew nothing is black. */
        long lit = lit_pixels(&img);
        if (lit < W * H / 50)
            fail_msg("step %d (%s) drew %ld non-black pixels of %d", n, sl_tour_step_caption(t, n),
                     lit, W * H);
        sl_image_free(&img);
    }
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    sl_tour_free(t);
}

/* ---- shading-render --all: the figures, their captions, captions.txt ---- */

static int run(const char *cmd)
{
    int rc = system(cmd);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

static void all_writes_every_figure_with_its_caption(void **state)
{
    (void)state;
    const char *render = getenv("SL_RENDER");
    if (!render)
        fail_msg("SL_RENDER is not set (tests/CMakeLists.txt sets it)");
    sl_tour *t = lecture_tour();
    int count = sl_tour_count(t);
    char *dir = temp_dir();
    char cmd[2048], path[700], step_png[700], err[512];
    snprintf(cmd, sizeof cmd, "%s --tour %s --all --out %s/fig --size 160x120", render,
             LECTURE_TOUR, dir);
    assert_int_equal(run(cmd), 0);
    for (int n = 1; n <= count; n++) {
        char name[64];
        assert_true(sl_tour_figure_name(t, n, name, sizeof name));
        snprintf(path, sizeof path, "%s/fig/%s", dir, name);
        sl_image fig = {0};
        if (!sl_png_read(path, &fig, err, sizeof err))
            fail_msg("%s", err);
        assert_int_equal(fig.width, 160);
        assert_true(fig.height > 120);
        /* The picture under the strip is exactly --step N's image: the
         * caption covers none of it. */
        snprintf(step_png, sizeof step_png, "%s/step.png", dir);
        snprintf(cmd, sizeof cmd, "%s --tour %s --step %d --size 160x120 -o %s", render,
                 LECTURE_TOUR, n, step_png);
        assert_int_equal(run(cmd), 0);
        sl_image one = {0};
        if (!sl_png_read(step_png, &one, err, sizeof err))
            fail_msg("%s", err);
        size_t strip = (size_t)(fig.height - 120) * 160 * 3;
        if (memcmp(fig.pixels + strip, one.pixels, (size_t)160 * 120 * 3) != 0)
            fail_msg("step %d: the figure's picture differs from --step %d's image", n, n);
        /* The strip holds the caption: light text on a dark backing. */
        sl_image top = {160, fig.height - 120, fig.pixels};
        if (lit_pixels(&top) < 100)
            fail_msg("step %d: no caption drawn above the picture", n);
        sl_image_free(&one);
        sl_image_free(&fig);
        unlink(step_png);
        unlink(path);
    }
    /* captions.txt: one line per figure, its name and its caption. */
    snprintf(path, sizeof path, "%s/fig/captions.txt", dir);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[1024];
    int lines = 0;
    while (fgets(line, sizeof line, f)) {
        lines++;
        char name[64];
        assert_true(sl_tour_figure_name(t, lines, name, sizeof name));
        assert_true(strncmp(line, name, strlen(name)) == 0);
        assert_non_null(strstr(line, sl_tour_step_caption(t, lines)));
    }
    fclose(f);
    assert_int_equal(lines, count);
    unlink(path);
    snprintf(path, sizeof path, "%s/fig", dir);
    assert_int_equal(rmdir(path), 0); /* nothing else was left in it */
    rmdir(dir);
    sl_tour_free(t);
}

static const struct CMUnitTest tour_tests[] = {
    cmocka_unit_test(lecture_tour_loads),
    cmocka_unit_test(a_step_shows_the_material_plate),
    cmocka_unit_test(every_lesson_has_a_step_in_order),
    cmocka_unit_test(apply_sets_the_state_and_keeps_overlays),
    cmocka_unit_test(steps_hold_what_the_file_says),
    cmocka_unit_test(pgdn_pgup_walk_the_tour),
    cmocka_unit_test(keys_and_step_replay_the_tour),
    cmocka_unit_test(cli_refuses_bad_tour_flags),
    cmocka_unit_test(figure_names_and_wrapping),
    cmocka_unit_test(relative_scene_resolves_against_the_tour),
    cmocka_unit_test(bad_tours_are_refused_with_their_line),
    cmocka_unit_test(step_count_is_bounded),
    cmocka_unit_test(every_step_renders),
    cmocka_unit_test(all_writes_every_figure_with_its_caption),
};

SL_TEST_MAIN(tour_tests)
