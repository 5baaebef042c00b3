/* test_state_file.c - a saved state reopens exactly: the lab's state
 * written as a scene file (state_file.h) and read back (scene_file.c)
 * is the same state bit for bit, for every preset and for keys that change
 * each part of it; [view]'s values are checked like every other key's. */
#include "sl_test.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/lab/exercise.h"
#include "core/lab/lab.h"
#include "core/lab/keys/lab_lights.h"
#include "core/scene/materials.h"
#include "core/geom/mesh.h"
#include "core/scene/scene.h"
#include "core/formats/state_file.h"
#include "core/formats/scene_file.h"
#include "core/formats/exercise_file.h"
#include "core/lab/keys.h"

/* Bytes after a name's NUL are whatever a longer name left there: not
 * part of the state. */
static void clean_name(sl_state *s)
{
    size_t n = strlen(s->scene.name);
    memset(s->scene.name + n, 0, sizeof s->scene.name - n);
}

static void apply_keys(sl_lab *lab, const char *keys)
{
    int codes[256];
    char err[256];
    int n = sl_keys_parse(keys, codes, 256, err, sizeof err);
    if (n < 0)
        fail_msg("%s", err);
    for (int i = 0; i < n; i++)
        (void)sl_lab_key(lab, codes[i]);
}

/* Reads text back the way --scene does: the scene, then [view] over a
 * fresh lab. */
static void reopen(const char *text, sl_lab *out, sl_view *view)
{
    char err[512];
    sl_scene scene;
    if (!sl_scene_load_text_view("state.ini", text, strlen(text), &scene, view, err, sizeof err))
        fail_msg("the saved state does not load: %s\n%s", err, text);
    sl_lab_init(out);
    sl_view_apply(view, out);
    sl_lab_set_scene(out, &scene);
}

/* Saves lab, reopens it and compares: the state bit for bit, the overlays
 * that show in the image, the size, and the text written again. */
static void round_trip(const sl_lab *lab, int w, int h, const char *what)
{
    char *text = sl_state_text(lab, w, h);
    assert_non_null(text);
    sl_lab back;
    sl_view view;
    reopen(text, &back, &view);
    sl_state a = lab->s, b = back.s;
    clean_name(&a);
    clean_name(&b);
    char *again = sl_state_text(&back, view.width, view.height);
    assert_non_null(again);
    if (strcmp(text, again) != 0)
        fail_msg("%s: the reopened state writes other text:\n%s\n---\n%s", what, text, again);
    if (memcmp(&a, &b, sizeof a) != 0)
        fail_msg("%s: the reopened state differs in a field the file does not hold:\n%s", what,
                 text);
    assert_int_equal(back.ov.compare, lab->ov.compare);
    assert_int_equal(back.ov.compare_set, lab->ov.compare_set);
    assert_int_equal(back.ov.gizmo, lab->ov.gizmo);
    assert_int_equal(back.ov.plate, lab->ov.plate);
    assert_int_equal(view.width, w);
    assert_int_equal(view.height, h);
    if (lab->s.depth > SL_LAB_MAX_DEPTH)
        assert_true(back.max_depth >= lab->s.depth);
    free(text);
    free(again);
}

/* Keys that change each part of the state: modes, depth, rotation, line
 * mode, light set-ups, materials, each light colour, shininess, light 0's
 * position, the normalization lesson, the compare view and the gizmo. */
static const char *const key_runs[] = {
    "",
    "3++<left><up><up>",
    "2<right><right><down>p",
    "1<left><left><left><left><left><left><left><left>",
    "4", "5", "35", "24",
    "l", "lll", "LL", "lllllllll",
    "t", "tttt", "T", "TTTlt",
    "aaa", "AAAAAA", "dd", "DDD", "xxx", "XX",
    "nnnnn", "NNNNNNNNNN",
    "<s-left><s-up><s-up>", "<s-right><s-right><s-down>",
    "o", "ooo", "ooooooo",
    "c", "z", "cz",
    "3+++++++++", "3-----",
    "mmm", "lltTnnaxxd3+<up>o",
    /* The camera, the lights' frames and the lecture's switches. */
    "v", "v[[{", "]]]}}}", "f", "ff", "fff", "jjy", "jJ", "W", "WW", "E", "k", "w", "i",
};

static void every_preset_and_key_run_reopens_exactly(void **state)
{
    (void)state;
    int cases = 0;
    for (int p = 0; p < sl_scene_preset_count(); p++) {
        for (size_t k = 0; k < sizeof key_runs / sizeof key_runs[0]; k++) {
            sl_lab lab;
            sl_lab_init(&lab);
            sl_scene s;
            assert_true(sl_scene_preset(sl_scene_preset_name(p), &s));
            sl_lab_set_scene(&lab, &s);
            apply_keys(&lab, key_runs[k]);
            char what[128];
            snprintf(what, sizeof what, "--scene %s --keys '%s'", sl_scene_preset_name(p),
                     key_runs[k]);
            round_trip(&lab, 512, 512, what);
            cases++;
        }
    }
    assert_true(cases > 500);
}

/* Every value of every [view] key that takes a name, and the ends of the
 * numeric ones. */
static void every_view_value_reopens(void **state)
{
    (void)state;
    for (int m = 0; m < SL_MODE_COUNT; m++) {
        for (int c = 0; c < SL_MODE_COUNT; c++) {
            if (!sl_mode_is_geometry((sl_mode)c))
                continue;
            sl_lab lab;
            sl_lab_init(&lab);
            lab.s.mode = (sl_mode)m;
            lab.s.compared = (sl_mode)c;
            round_trip(&lab, 300, 200, "mode and compared");
        }
    }
    for (int d = 0; d < SL_DRAW_COUNT; d++) {
        sl_lab lab;
        sl_lab_init(&lab);
        sl_lab_set_path(&lab, (sl_draw_path)d);
        lab.s.line = d & 1;
        lab.s.depth = d == 3 ? SL_MESH_MAX_DEPTH : d;
        round_trip(&lab, 1, 1, "draw path, polygon, depth");
    }
    for (int i = -1; i < sl_material_count(); i++) {
        sl_lab lab;
        sl_lab_init(&lab);
        lab.s.material = i;
        lab.s.norm_case = (i + 1) % sl_norm_case_count();
        round_trip(&lab, 64, 48, "material and norm_case");
    }
    for (int i = -1; sl_light_setup_name(i) || i < 0; i++) {
        sl_lab lab;
        sl_lab_init(&lab);
        lab.s.light_setup = i;
        lab.ov.plate = i & 1;
        round_trip(&lab, 0, 0, "light_setup, plate, no size");
    }
    for (int k = 0; k < SL_COMPARE_SET_COUNT; k++) {
        sl_lab lab;
        sl_lab_init(&lab);
        lab.ov.compare = true;
        lab.ov.compare_set = (sl_compare_set)k;
        round_trip(&lab, 320, 200, "compare and its set");
    }
    /* Angles: [0, 360) by the state's rule, the last float below 360
     * included. */
    static const float angles[] = {0.0f, 359.99997f, 0.1f, 45.0f, 1e-30f, 123.456f};
    for (size_t i = 0; i < sizeof angles / sizeof angles[0]; i++) {
        sl_lab lab;
        sl_lab_init(&lab);
        lab.s.rot_x = angles[i];
        lab.s.rot_y = angles[(i + 1) % 6];
        round_trip(&lab, 8, 8, "angles");
    }
}

/* Floats of every magnitude in every field of the scene come back as the
 * same bits: the shortest decimal reads back exactly. */
static void random_scene_floats_reopen_bit_for_bit(void **state)
{
    (void)state;
    unsigned x = 2024u;
    for (int run = 0; run < 300; run++) {
        sl_lab lab;
        sl_lab_init(&lab);
        sl_scene *s = &lab.s.scene;
        float *vs[] = {s->model_ambient, s->color, s->material.ambient, s->material.diffuse,
                       s->material.specular, s->material.emission};
        for (size_t k = 0; k < sizeof vs / sizeof vs[0]; k++) {
            for (int c = 0; c < 4; c++) {
                x = x * 1103515245u + 12345u;
                /* Any bit pattern that is a finite float within the
                 * reader's +-3.4e38. */
                unsigned bits = x ^ (x >> 7) * 2654435761u;
                float f;
                memcpy(&f, &bits, sizeof f);
                if (!(f == f) || f > 3.4e38f || f < -3.4e38f)
                    f = (float)(x % 1000u) / 7.0f;
                vs[k][c] = f;
            }
        }
        x = x * 1103515245u + 12345u;
        s->material.shininess = (float)(x >> 8) / 16777216.0f * 128.0f;
        for (int l = 0; l < SL_MAX_LIGHTS; l++) {
            sl_light *li = &s->lights[l];
            li->enabled = (x >> l) & 1u;
            for (int c = 0; c < 4; c++) {
                x = x * 1103515245u + 12345u;
                li->position[c] = (float)((int)(x >> 4) - (1 << 27)) / 3e5f;
                li->diffuse[c] = (float)(x >> 9) / 8388608.0f;
            }
            li->spot_cutoff = (x & 1u) ? 180.0f : (float)(x >> 8) / 16777216.0f * 90.0f;
            li->spot_exponent = (float)(x >> 9) / 8388608.0f * 128.0f;
            li->attenuation[0] = 1e-7f + (float)(x >> 10) / 1e4f;
            li->attenuation[2] = (float)(x >> 12) * 1e-9f;
            li->spot_direction[0] = 0.3f + (float)(x & 255u);
        }
        lab.s.rot_x = sl_wrap_degrees((float)x * 1e-5f);
        lab.s.rot_y = sl_wrap_degrees((float)(x >> 3) * 1.7e-4f);
        char err[256];
        assert_true(sl_scene_validate(s, err, sizeof err));
        round_trip(&lab, 640, 480, "random floats");
    }
}

/* A light that is off but holds a preset's values is written with
 * enabled = false, and stays off. */
static void a_light_that_is_off_keeps_its_values(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_scene s;
    assert_true(sl_scene_preset("ambient", &s));
    assert_false(s.lights[0].enabled);
    sl_lab_set_scene(&lab, &s);
    char *text = sl_state_text(&lab, 0, 0);
    assert_non_null(strstr(text, "[light0]\nenabled = false\n"));
    /* Lights with GL's values that are off are left out. */
    assert_null(strstr(text, "[light1]"));
    sl_lab back;
    sl_view view;
    reopen(text, &back, &view);
    assert_false(back.s.scene.lights[0].enabled);
    assert_memory_equal(back.s.scene.lights[0].ambient, s.lights[0].ambient, sizeof(float[4]));
    free(text);
}

/* Only the keys a [view] gives change the lab: the rest stays as the
 * flags before --scene left it. */
static void view_sets_only_the_keys_it_gives(void **state)
{
    (void)state;
    static const char text[] = "[view]\ndepth = 9\nrotate = 370, -10\ndraw = vbo\n[model]\n";
    sl_scene scene;
    sl_view view;
    char err[256];
    assert_true(sl_scene_load_text_view("v.ini", text, strlen(text), &scene, &view, err,
                                        sizeof err));
    assert_true(sl_view_gives(&view, "depth"));
    assert_false(sl_view_gives(&view, "mode"));
    assert_false(sl_view_gives(&view, "size"));
    sl_lab lab;
    sl_lab_init(&lab);
    lab.s.mode = SL_MODE_INTERPOLATE;
    lab.s.line = true;
    lab.ov.gizmo = true;
    sl_view_apply(&view, &lab);
    assert_int_equal(lab.s.mode, SL_MODE_INTERPOLATE);
    assert_true(lab.s.line);
    assert_true(lab.ov.gizmo);
    assert_int_equal(lab.s.depth, 9);
    assert_int_equal(lab.max_depth, 9);
    /* Wrapped as --rotate wraps. */
    assert_true(lab.s.rot_x == 10.0f);
    assert_true(lab.s.rot_y == 350.0f);
    assert_int_equal(lab.s.path, SL_DRAW_VBO);
    assert_int_equal(lab.start.path, SL_DRAW_VBO);
    /* No name key: the file's base name. */
    assert_string_equal(scene.name, "v");
    /* sl_scene_load_text reads [view] and keeps only the scene. */
    assert_true(sl_scene_load_text("v.ini", text, strlen(text), &scene, err, sizeof err));
}

static void name_key_names_the_scene(void **state)
{
    (void)state;
    static const char text[] = "[view]\nname = point, brass\n";
    sl_scene scene;
    char err[256];
    assert_true(sl_scene_load_text("lab-0001.ini", text, strlen(text), &scene, err, sizeof err));
    assert_string_equal(scene.name, "point, brass");
    /* A comment character or a control byte cannot stand in the file: it
     * is written as '_', blanks at the ends go (inih strips them), and a
     * name that is left empty is not written (the file's name names the
     * scene then).  Bytes past ASCII stay as they are. */
    sl_lab lab;
    sl_lab_init(&lab);
    snprintf(lab.s.scene.name, sizeof lab.s.scene.name, " a;b#c\x01 d\xc3\xa9 ");
    char *t = sl_state_text(&lab, 0, 0);
    assert_non_null(strstr(t, "\nname = a_b_c_ d\xc3\xa9\n"));
    free(t);
    snprintf(lab.s.scene.name, sizeof lab.s.scene.name, "  ");
    t = sl_state_text(&lab, 0, 0);
    assert_null(strstr(t, "name ="));
    free(t);
}

/* A bad [view] value: exit-2 material, with the file, the line, the key
 * and what is allowed. */
static void expect_error(const char *text, int line, const char *needle)
{
    sl_scene s;
    sl_view v;
    memset(&s, 0x5a, sizeof s);
    sl_scene before = s;
    char err[512] = "";
    if (sl_scene_load_text_view("bad.ini", text, strlen(text), &s, &v, err, sizeof err))
        fail_msg("accepted:\n%s", text);
    char where[32];
    snprintf(where, sizeof where, "bad.ini:%d: ", line);
    if (strncmp(err, where, strlen(where)) != 0 || !strstr(err, needle))
        fail_msg("expected '%s...%s', got '%s'", where, needle, err);
    assert_null(strchr(err, '\n'));
    assert_memory_equal(&s, &before, sizeof s);
}

static void bad_view_values_are_refused_with_their_line(void **state)
{
    (void)state;
    expect_error("[model]\n[view]\nmode = gouraud\n", 3,
                 "[view] key 'mode' = 'gouraud': expected one of flat, interpolate, subdivide");
    expect_error("[view]\ncompared = error\n", 2,
                 "[view] key 'compared' = 'error': expected one of flat, interpolate, subdivide");
    expect_error("[view]\n\ndepth = 11\n", 3, "[view] key 'depth' = '11': expected an integer from 0 to 10");
    expect_error("[view]\ndepth = 2.5\n", 2, "expected an integer from 0");
    expect_error("[view]\ndepth = -1\n", 2, "expected an integer from 0");
    expect_error("[view]\nrotate = 30\n", 2, "[view] key 'rotate' = '30': 1 number: expected 2");
    expect_error("[view]\nrotate = 30 nan\n", 2, "'nan' is not finite");
    expect_error("[view]\nrotate = 30 x\n", 2, "'x' is not a number");
    expect_error("[view]\npolygon = point\n", 2, "expected one of fill, line");
    expect_error("[view]\ndraw = vertexbuffer\n", 2, "expected one of immediate, dlist, arrays, vbo");
    expect_error("[view]\nmaterial = unobtainium\n", 2, "expected one of none, lecture, slide5");
    expect_error("[view]\nlight_setup = sun\n", 2, "expected one of none, lecture, ambient");
    expect_error("[view]\nnorm_case = 7\n", 2, "expected an integer from 0 to 6");
    expect_error("[view]\ncompare = maybe\n", 2, "[view] key 'compare' = 'maybe': expected true or false");
    expect_error("[view]\ngizmo =\n", 2, "expected true or false");
    expect_error("[view]\nsize = 0 10\n", 2, "expected W H, whole numbers from 1 to 16384");
    expect_error("[view]\nsize = 640.5 480\n", 2, "whole numbers");
    expect_error("[view]\nsize = 16384 16384\n", 2, "expected at most 256 MiB");
    expect_error("[view]\nname =\n", 2, "expected 1 to 63 characters");
    expect_error("[view]\nzoom = 2\n", 2, "[view] has no key 'zoom': expected one of name, mode");
    expect_error("[view]\nmode = flat\nmode = flat\n", 3,
                 "[view] key 'mode' is given twice (first on line 2)");
    expect_error("[view]\n[model]\n[view]\n", 3, "section [view] appears twice (first on line 1)");
    expect_error("[light0]\nenabled = sometimes\n", 2,
                 "[light0] key 'enabled' = 'sometimes': expected true or false");
}

/* A state saved while an exercise shows names it, in [view]: the key
 * reads back into the view (and nowhere into the lab: the exercises are
 * the command line's), the rest of the state reopens bit for bit, and the
 * same lab with the same exercise writes the same text.  A file without
 * the key -- every file saved before it, or outside an exercise -- reads
 * as ever, naming none.  A malformed id is refused with its line. */
static void saved_state_names_its_exercise(void **state)
{
    (void)state;
    char err[512];
    sl_exercises *x =
        sl_exercises_load_file(SL_SOURCE_DIR "/exercises/lecture10.ini", err, sizeof err);
    if (!x)
        fail_msg("%s", err);
    static sl_lab lab, back;
    sl_lab_init(&lab);
    lab.exercises = x;
    assert_true(sl_exercise_apply(x, 2, &lab));
    apply_keys(&lab, "xx<right>");
    char *text = sl_state_text(&lab, 320, 240);
    assert_non_null(text);
    const char *key = strstr(text, "\nexercise = highlight\n");
    if (!key || strstr(key + 1, "\nexercise ="))
        fail_msg("expected one 'exercise = highlight' line:\n%s", text);
    /* In [view]: before the first section after it. */
    assert_true(key < strstr(text, "\n[model]"));
    assert_true(key > strstr(text, "[view]"));
    sl_view view;
    reopen(text, &back, &view);
    assert_string_equal(view.exercise, "highlight");
    assert_true(sl_view_gives(&view, "exercise"));
    assert_int_equal(back.ov.exercise, 0);
    sl_state a = lab.s, b = back.s;
    clean_name(&a);
    clean_name(&b);
    assert_memory_equal(&a, &b, sizeof a);
    back.exercises = x;
    back.ov.exercise = 2;
    char *again = sl_state_text(&back, view.width, view.height);
    assert_string_equal(text, again);
    free(again);
    free(text);

    /* Outside an exercise: no key, and the file reads as one without it. */
    lab.ov.exercise = 0;
    text = sl_state_text(&lab, 0, 0);
    assert_null(strstr(text, "exercise ="));
    reopen(text, &back, &view);
    assert_string_equal(view.exercise, "");
    assert_false(sl_view_gives(&view, "exercise"));
    free(text);
    static const char old[] = "[view]\nname = lecture\nmode = subdivide\ndepth = 3\n";
    reopen(old, &back, &view);
    assert_string_equal(view.exercise, "");
    assert_int_equal(back.s.depth, 3);

    expect_error("[view]\nexercise = High Light\n", 2,
                 "[view] key 'exercise' = 'High Light': expected the id of the exercise the "
                 "state answers: 1 to 32 of a-z 0-9 - _");
    expect_error("[view]\nexercise =\n", 2, "[view] key 'exercise'");
    expect_error("[view]\nexercise = abcdefghijklmnopqrstuvwxyz0123456\n", 2,
                 "expected the id of the exercise");
    expect_error("[view]\nexercise = a\nexercise = b\n", 3,
                 "[view] key 'exercise' is given twice (first on line 2)");
    sl_exercises_free(x);
}

/* sl_state_save writes through the atomic writer: the file is there and
 * reads back; a directory is refused as bad input and nothing is made. */
static void save_writes_atomically(void **state)
{
    (void)state;
    char dir[] = "/tmp/state_file-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char path[256], err[512];
    snprintf(path, sizeof path, "%s/lab-0001.ini", dir);
    sl_lab lab;
    sl_lab_init(&lab);
    apply_keys(&lab, "3+<left>ltn");
    sl_write_fail fail;
    assert_true(sl_state_save(path, &lab, 600, 600, &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_OK);
    sl_scene scene;
    sl_view view;
    assert_true(sl_scene_load_file_view(path, &scene, &view, err, sizeof err));
    assert_string_equal(scene.name, lab.s.scene.name);
    assert_int_equal(view.width, 600);
    assert_false(sl_state_save(dir, &lab, 600, 600, &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_BAD_INPUT);
    assert_non_null(strstr(err, dir));
    snprintf(path, sizeof path, "%s/missing/x.ini", dir);
    assert_false(sl_state_save(path, &lab, 0, 0, &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_RUNTIME);
    snprintf(path, sizeof path, "%s/lab-0001.ini", dir);
    assert_int_equal(unlink(path), 0);
    assert_int_equal(rmdir(dir), 0);
}

static const struct CMUnitTest state_file_tests[] = {
    cmocka_unit_test(every_preset_and_key_run_reopens_exactly),
    cmocka_unit_test(every_view_value_reopens),
    cmocka_unit_test(random_scene_floats_reopen_bit_for_bit),
    cmocka_unit_test(a_light_that_is_off_keeps_its_values),
    cmocka_unit_test(view_sets_only_the_keys_it_gives),
    cmocka_unit_test(name_key_names_the_scene),
    cmocka_unit_test(bad_view_values_are_refused_with_their_line),
    cmocka_unit_test(save_writes_atomically),
    cmocka_unit_test(saved_state_names_its_exercise),
};

SL_TEST_MAIN(state_file_tests)
