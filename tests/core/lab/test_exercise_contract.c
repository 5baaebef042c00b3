/* test_exercise_contract.c - an exercise's contract (docs/design.md,
 * "Exercises and grading"; exercise.h, exercise_fields.h): every field of
 * the state outside `allow` is locked and named with both values when it
 * differs, presentation is not; an answer that changes an unlisted field
 * is refused when the file loads; the window undoes a key that changes a
 * locked field; feedback names the allowed fields without the target's
 * values; every number a hint states is the lab's; and the window's
 * verdict equals --check's on the same saved state for every exercise of
 * the starter set.
 */
#include "sl_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/formats/cli.h"
#include "core/formats/exercise_file.h"
#include "core/formats/state_file.h"
#include "core/lab/exercise.h"
#include "core/lab/exercise_fields.h"
#include "core/lab/keys.h"
#include "core/lab/lab.h"
#include "core/state/frame.h"
#include "gl/exercise_view.h"
#include "gl/pixel_views.h"
#include "gl/render.h"
#include "platform/headless.h"

#define LECTURE_SET SL_SOURCE_DIR "/exercises/lecture10.ini"

static sl_exercises *lecture_set(void)
{
    char err[512] = "";
    sl_exercises *x = sl_exercises_load_file(LECTURE_SET, err, sizeof err);
    if (!x)
        fail_msg("%s", err);
    return x;
}

static const sl_exercise *by_id(const sl_exercises *x, const char *id)
{
    int n = sl_exercise_find(x, id);
    if (!n)
        fail_msg("the starter set has no exercise '%s'", id);
    return sl_exercise_at(x, n);
}

/* Presses keys (--keys syntax) on the lab; the last key's message. */
static const char *press(sl_lab *lab, const char *keys)
{
    int codes[256];
    char err[256];
    int n = sl_keys_parse(keys, codes, 256, err, sizeof err);
    if (n < 0)
        fail_msg("keys '%s': %s", keys, err);
    const char *msg = NULL;
    for (int i = 0; i < n; i++)
        msg = sl_lab_key(lab, codes[i]).message;
    return msg;
}

/* ---- every field is locked, presentation is not ---- */

static void locked_field_named_with_both_values(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    const sl_exercise *e = by_id(x, "w-directional");
    sl_state s = e->start;
    char msg[SL_EXERCISE_LINE_MAX];
    assert_false(sl_exercise_locked(e, &s, msg, sizeof msg));
    assert_string_equal(msg, "");
    /* The try: a point light moved far away, w kept at 1. */
    s.scene.lights[0].position[0] = -1000.0f;
    s.scene.lights[0].position[1] = 1000.0f;
    s.scene.lights[0].position[2] = 1000.0f;
    assert_true(sl_exercise_locked(e, &s, msg, sizeof msg));
    assert_string_equal(msg, "locked in this exercise: light0.position.x is -1000, the start has -1");
    /* w is the one number allowed. */
    s = e->start;
    s.scene.lights[0].position[3] = 0.0f;
    assert_false(sl_exercise_locked(e, &s, msg, sizeof msg));
    sl_exercises_free(x);
}

/* One change per field of the state, and the name the message gives it. */
static const char *mutate(sl_state *s, int i)
{
    sl_scene *sc = &s->scene;
    switch (i) {
    case 0: sc->lights[3].enabled = !sc->lights[3].enabled; return "light3.enabled";
    case 1: sc->lights[0].frame = SL_LIGHT_FRAME_MODEL; return "light0.frame";
    case 2: sc->lights[0].ambient[2] += 0.25f; return "light0.ambient.b";
    case 3: sc->lights[0].diffuse[0] += 0.25f; return "light0.diffuse.r";
    case 4: sc->lights[0].specular[1] += 0.25f; return "light0.specular.g";
    case 5: sc->lights[0].position[2] += 1.0f; return "light0.position.z";
    case 6: sc->lights[0].spot_direction[1] += 1.0f; return "light0.spot_direction.y";
    case 7: sc->lights[0].spot_cutoff = 45.0f; return "light0.spot_cutoff";
    case 8: sc->lights[0].spot_exponent += 2.0f; return "light0.spot_exponent";
    case 9: sc->lights[0].attenuation[2] += 0.5f; return "light0.attenuation.quadratic";
    case 10: sc->lights[7].position[0] += 1.0f; return "light7.position.x";
    case 11: sc->model_ambient[0] += 0.1f; return "model.ambient.r";
    case 12: sc->color[3] = 0.5f; return "color.a";
    case 13: sc->material.ambient[0] += 0.1f; return "material.ambient.r";
    case 14: sc->material.diffuse[1] += 0.1f; return "material.diffuse.g";
    case 15: sc->material.specular[2] += 0.1f; return "material.specular.b";
    case 16: sc->material.emission[0] += 0.1f; return "material.emission.r";
    case 17: sc->material.shininess += 1.0f; return "material.shininess";
    case 18: s->rot_x = sl_wrap_degrees(s->rot_x + 5.0f); return "rotate.x";
    case 19: s->rot_y = sl_wrap_degrees(s->rot_y + 5.0f); return "rotate.y";
    case 20: s->depth += 1; return "depth";
    case 21: s->camera.pitch = sl_wrap_degrees(s->camera.pitch + 5.0f); return "orbit.pitch";
    case 22: s->camera.yaw = sl_wrap_degrees(s->camera.yaw + 5.0f); return "orbit.yaw";
    case 23: sc->lighting = !sc->lighting; return "lighting";
    case 24: sc->local_viewer = !sc->local_viewer; return "model.local_viewer";
    case 25: sc->two_side = !sc->two_side; return "model.two_side";
    case 26: sc->clip = !sc->clip; return "clip";
    case 27: sc->color_material = SL_CM_EMISSION; return "color_material";
    case 28: sc->scale[1] = 0.5f; return "scale.y";
    case 29: sc->normalize = SL_NORMALIZE_RESCALE; return "normalize";
    case 30: sc->shade = SL_SHADE_SMOOTH; return "shade";
    case 31: sc->object = SL_OBJECT_FAN; return "object";
    case 32: s->mode = SL_MODE_FLAT; return "mode";
    case 33: s->line = !s->line; return "polygon";
    case 34: s->camera.projection = SL_PROJ_PERSPECTIVE; return "camera";
    case 35: s->normals = SL_NORMALS_AVERAGE; return "normals";
    case 36: s->solid = SL_SOLID_OCTAHEDRON; return "solid";
    case 37: s->subdivision = SL_SUBDIV_BISECT; return "subdivision";
    /* In reference mode the compared mode is drawn: part of the mode. */
    case 38: s->mode = SL_MODE_REFERENCE; return "mode";
    case 39: sc->back_own = true; return "back_material";
    default: return NULL;
    }
}

static void every_field_is_locked_presentation_is_not(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    const sl_exercise *e = by_id(x, "w-directional"); /* allow = light0.position.w */
    char msg[SL_EXERCISE_LINE_MAX], want[128];
    int checked = 0;
    for (int i = 0;; i++) {
        sl_state s = e->start;
        const char *name = mutate(&s, i);
        if (!name)
            break;
        if (!sl_exercise_locked(e, &s, msg, sizeof msg))
            fail_msg("change %d (%s) is not locked", i, name);
        snprintf(want, sizeof want, "locked in this exercise: %s is ", name);
        if (strncmp(msg, want, strlen(want)) != 0)
            fail_msg("change %d: '%s', expected it to start '%s'", i, msg, want);
        checked++;
    }
    assert_int_equal(checked, 40);
    /* The compared mode outside reference and error draws nothing. */
    sl_state s = e->start;
    s.compared = SL_MODE_FLAT;
    assert_false(sl_exercise_locked(e, &s, msg, sizeof msg));
    s.mode = SL_MODE_ERROR;
    s.compared = SL_MODE_FLAT;
    assert_true(sl_exercise_locked(e, &s, msg, sizeof msg));
    assert_non_null(strstr(msg, "mode is error of flat, the start has subdivide"));
    /* Presentation: the draw path, the key cycles' positions, the tour
     * step, the scene's name. */
    s = e->start;
    s.path = s.path == SL_DRAW_IMMEDIATE ? SL_DRAW_DLIST : SL_DRAW_IMMEDIATE;
    s.light_sel = 5;
    s.light_setup = 3;
    s.material = 2;
    s.norm_case = 4;
    s.tour_step = 7;
    snprintf(s.scene.name, sizeof s.scene.name, "renamed");
    assert_false(sl_exercise_locked(e, &s, msg, sizeof msg));
    sl_exercises_free(x);
}

static void allow_names_parse_and_print_back(void **state)
{
    (void)state;
    static const char *const names[] = {
        "light0.position.w", "light.specular",  "light7.enabled", "light2.frame",
        "model.ambient.a",   "lighting",        "model.two_side", "color_material",
        "scale.y",           "normalize",       "mode",           "orbit.yaw",
        "material.shininess", "depth",          "camera",         "subdivision",
        "back_material",     "back_material.diffuse.g", "back_material.shininess"};
    char buf[64];
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        int k, l, c;
        if (!sl_exercise_field_parse(names[i], &k, &l, &c))
            fail_msg("'%s' does not parse", names[i]);
        assert_string_equal(sl_exercise_field_name(k, l, c, buf, sizeof buf), names[i]);
    }
    static const char *const bad[] = {"light8.enabled", "lighting.x", "light0.lighting",
                                      "enabled",        "depth.x",    "light0.position.q",
                                      "lights.ambient", "scale.w",    ""};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int k, l, c;
        if (sl_exercise_field_parse(bad[i], &k, &l, &c))
            fail_msg("'%s' parses", bad[i]);
    }
}

/* The back faces' own material (K, [back_material]): the switch is
 * locked, and its numbers where either state has a back of its own;
 * while neither has, they light nothing (K twice leaves them the
 * preset's) and are no change. */
static void back_material_locked_where_it_lights(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    const sl_exercise *e = by_id(x, "w-directional");
    static sl_exercise start;
    start = *e;
    char msg[SL_EXERCISE_LINE_MAX];
    sl_state s = e->start;
    s.scene.back.diffuse[1] += 0.25f;
    assert_false(sl_exercise_locked(e, &s, msg, sizeof msg));
    start.start.scene.back_own = true;
    s = start.start;
    assert_false(sl_exercise_locked(&start, &s, msg, sizeof msg));
    s.scene.back.diffuse[1] += 0.25f;
    assert_true(sl_exercise_locked(&start, &s, msg, sizeof msg));
    assert_non_null(strstr(msg, "locked in this exercise: back_material.diffuse.g is "));
    s = start.start;
    s.scene.back_own = false;
    assert_true(sl_exercise_locked(&start, &s, msg, sizeof msg));
    assert_string_equal(msg, "locked in this exercise: back_material is off, the start has on");
    /* The window undoes K in an exercise that does not allow it. */
    static sl_lab lab, before;
    sl_lab_init(&lab);
    lab.exercises = x;
    sl_exercise_apply(x, sl_exercise_find(x, "w-directional"), &lab);
    before = lab;
    const char *said = press(&lab, "K");
    assert_non_null(said);
    assert_string_equal(said, "locked in this exercise: back_material is on, the start has off");
    assert_memory_equal(&lab.s, &before.s, sizeof lab.s);
    sl_exercises_free(x);
}

/* ---- the file: an answer outside allow ---- */

static void answer_outside_allow_refused_with_its_line(void **state)
{
    (void)state;
    static const char text[] = "[exercise]\n"
                               "id = a\n"
                               "slides = 20\n"
                               "prompt = p\n"
                               "answer = Jaaaaaa\n"
                               "allow = model.ambient\n"
                               "rmse = 0.5\n"
                               "max = 8\n";
    char err[512] = "";
    assert_null(sl_exercises_load_text("x.ini", text, strlen(text), err, sizeof err));
    assert_non_null(strstr(err, "x.ini:5: [exercise] key 'answer' = 'Jaaaaaa' changes a field "
                                "its allow does not list (locked in this exercise: "
                                "light0.enabled is off, the start has on): expected allow "
                                "(line 6) to name it"));
    /* Listing it loads. */
    char fixed[512];
    snprintf(fixed, sizeof fixed, "%s", text);
    char *at = strstr(fixed, "allow = model.ambient");
    snprintf(at, sizeof fixed - (size_t)(at - fixed),
             "allow = model.ambient, light0.enabled\nrmse = 0.5\nmax = 8\n");
    sl_exercises *x = sl_exercises_load_text("x.ini", fixed, strlen(fixed), err, sizeof err);
    if (!x)
        fail_msg("%s", err);
    sl_exercises_free(x);
    /* size: the exercise's own, 512 x 512 unless it says. */
    static const char sized[] = "[exercise]\nid = a\nslides = 20\nprompt = p\nanswer = +\n"
                                "allow = depth\nrmse = 0.5\nmax = 8\nsize = 64 48\n";
    x = sl_exercises_load_text("x.ini", sized, strlen(sized), err, sizeof err);
    if (!x)
        fail_msg("%s", err);
    assert_int_equal(sl_exercise_at(x, 1)->width, 64);
    assert_int_equal(sl_exercise_at(x, 1)->height, 48);
    sl_exercises_free(x);
    static const char badsize[] = "[exercise]\nsize = 100000 100000\n";
    assert_null(sl_exercises_load_text("x.ini", badsize, strlen(badsize), err, sizeof err));
    assert_non_null(strstr(err, "x.ini:2: [exercise] key 'size' = '100000 100000': expected W H"));
    x = lecture_set();
    for (int n = 1; n <= sl_exercises_count(x); n++)
        assert_true(sl_exercise_at(x, n)->width == 512 && sl_exercise_at(x, n)->height == 512);
    sl_exercises_free(x);
}

/* ---- the window: a key that changes a locked field is undone ---- */

static void window_refuses_locked_keys(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    static sl_lab lab, before;
    sl_lab_init(&lab);
    lab.exercises = x;
    sl_exercise_apply(x, sl_exercise_find(x, "light-stays-in-the-world"), &lab);
    before = lab;
    /* The model-frame route: f (the light's frame), then the arrows. */
    const char *msg = press(&lab, "f");
    assert_non_null(msg);
    assert_non_null(strstr(msg, "locked in this exercise: light0.frame is "));
    assert_memory_equal(&lab.s, &before.s, sizeof lab.s);
    msg = press(&lab, "<left>");
    assert_string_equal(msg, "locked in this exercise: rotate.y is 355, the start has 0");
    assert_memory_equal(&lab.s, &before.s, sizeof lab.s);
    /* The allowed camera turns. */
    press(&lab, "]");
    assert_true(lab.s.camera.yaw != before.s.camera.yaw);
    /* O would move a locked light 0 on the window's timer. */
    sl_exercise_apply(x, sl_exercise_find(x, "w-directional"), &lab);
    msg = press(&lab, "O");
    assert_non_null(strstr(msg, "locked in this exercise: light0.position"));
    assert_false(lab.ov.light_orbit);
    /* ambient-only's answer works key by key, as its allow now says. */
    const sl_exercise *e = by_id(x, "ambient-only");
    sl_exercise_apply(x, sl_exercise_find(x, "ambient-only"), &lab);
    press(&lab, e->answer);
    assert_memory_equal(&lab.s.scene, &e->target.scene, sizeof lab.s.scene);
    /* Outside an exercise nothing is refused. */
    sl_lab_init(&lab);
    press(&lab, "f<left>");
    assert_true(lab.s.rot_y != 0.0f);
    sl_exercises_free(x);
}

/* ---- feedback: the allowed fields that differ, no values ---- */

static void feedback_names_allowed_fields_without_values(void **state)
{
    (void)state;
    sl_exercises *x = lecture_set();
    const sl_exercise *e = by_id(x, "gouraud-depth");
    sl_exercise_match m = {.rmse = 100.0, .max = 200};
    sl_state s = e->start;
    s.depth = 6; /* one deeper than the target's 5 */
    sl_exercise_judge(e, &s, &m);
    assert_false(m.pass);
    assert_string_equal(m.reason, "depth: more than needed");
    s.depth = 4;
    sl_exercise_judge(e, &s, &m);
    assert_string_equal(m.reason, "depth: not yet");
    e = by_id(x, "spot-soft");
    s = e->start;
    s.scene.lights[0].spot_cutoff = e->target.scene.lights[0].spot_cutoff;
    s.scene.lights[0].spot_exponent = e->target.scene.lights[0].spot_exponent - 8.0f;
    sl_exercise_judge(e, &s, &m);
    assert_string_equal(m.reason, "light0.spot_exponent: not yet");
    s.scene.lights[0].spot_exponent = 0.0f;
    s.scene.lights[0].spot_cutoff = e->start.scene.lights[0].spot_cutoff - 5.0f;
    sl_exercise_judge(e, &s, &m);
    assert_string_equal(m.reason, "light0.spot_cutoff: the other way, light0.spot_exponent: the "
                                  "other way");
    /* A locked field speaks first, and the picture cannot save it. */
    e = by_id(x, "w-directional");
    s = e->target;
    s.scene.lights[0].position[1] = 5.0f;
    m = (sl_exercise_match){.rmse = 0.0};
    sl_exercise_judge(e, &s, &m);
    assert_false(m.pass);
    assert_true(m.locked);
    assert_string_equal(m.reason, "locked in this exercise: light0.position.y is 5, the start has 1");
    /* No target value in any feedback: no digit outside the names. */
    for (int n = 1; n <= sl_exercises_count(x); n++) {
        e = sl_exercise_at(x, n);
        m = (sl_exercise_match){.rmse = 100.0, .max = 200};
        sl_exercise_judge(e, &e->start, &m);
        assert_true(m.reason[0] != '\0');
        char copy[sizeof m.reason];
        snprintf(copy, sizeof copy, "%s", m.reason);
        for (char *l = strstr(copy, "light"); l; l = strstr(l + 1, "light"))
            if (l[5] >= '0' && l[5] <= '7')
                l[5] = 'N';
        if (strpbrk(copy, "0123456789"))
            fail_msg("%s's feedback on its start states a number: '%s'", e->id, m.reason);
    }
    sl_exercises_free(x);
}

/* ---- every number a hint states is the lab's ---- */

typedef struct hint_claim {
    const char *id;
    int hint;          /* 1-based */
    const char *number; /* as the hint writes it */
    double (*lab)(const sl_exercise *e, sl_renderer *r); /* the lab's figure */
    double tolerance;  /* the hint's rounding */
} hint_claim;

static sl_lab claim_lab;

/* The start with keys pressed, in the exercise. */
static const sl_state *after(const sl_exercises *x, const sl_exercise *e, const char *keys)
{
    sl_lab_init(&claim_lab);
    claim_lab.exercises = x;
    sl_exercise_apply(x, sl_exercise_find(x, e->id), &claim_lab);
    press(&claim_lab, keys);
    return &claim_lab.s;
}

static const sl_exercises *claim_set;
static double w_start(const sl_exercise *e, sl_renderer *r) { (void)r; return e->start.scene.lights[0].position[3]; }
static double w_target(const sl_exercise *e, sl_renderer *r) { (void)r; return e->target.scene.lights[0].position[3]; }
static double mat_spec(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    const float *k = e->start.scene.material.specular;
    return k[0] == k[1] && k[1] == k[2] ? k[0] : -1.0;
}
static double light_spec_start(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    const float *k = e->start.scene.lights[0].specular;
    return k[0] == k[1] && k[1] == k[2] ? k[0] : -1.0;
}
static double light_spec_target(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    const float *k = e->target.scene.lights[0].specular;
    return k[0] == k[1] && k[1] == k[2] ? k[0] : -1.0;
}
static double x_step(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    return after(claim_set, e, "x")->scene.lights[0].specular[0] - e->start.scene.lights[0].specular[0];
}
static double y_step(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    return after(claim_set, e, "y")->scene.lights[0].spot_cutoff - e->start.scene.lights[0].spot_cutoff;
}
static double u_step(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    return after(claim_set, e, "u")->scene.lights[0].spot_exponent -
           e->start.scene.lights[0].spot_exponent;
}
static double cutoff_target(const sl_exercise *e, sl_renderer *r) { (void)r; return e->target.scene.lights[0].spot_cutoff; }
static double exponent_target(const sl_exercise *e, sl_renderer *r) { (void)r; return e->target.scene.lights[0].spot_exponent; }
/* GL's range of cutoffs: the lab refuses just past either end, 180 aside. */
static double cutoff_low(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    sl_scene s = e->start.scene;
    char err[256];
    s.lights[0].spot_cutoff = -0.5f;
    return sl_scene_validate(&s, err, sizeof err) ? -1.0 : 0.0;
}
static double cutoff_high(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    sl_scene s = e->start.scene;
    char err[256];
    s.lights[0].spot_cutoff = 90.0f;
    bool in = sl_scene_validate(&s, err, sizeof err);
    s.lights[0].spot_cutoff = 90.5f;
    return in && !sl_scene_validate(&s, err, sizeof err) ? 90.0 : -1.0;
}
/* The y press that takes the cone past 90: its cutoff before and after. */
static double last_before_180(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    const char *keys = "yyyyyyyyy"; /* one short of the answer */
    return after(claim_set, e, keys)->scene.lights[0].spot_cutoff;
}
static double spot_factor_180(const sl_exercise *e, sl_renderer *r)
{
    (void)r; /* cutoff 180 is the target's, and its spot factor is 1: no cone */
    return e->target.scene.lights[0].spot_cutoff == 180.0f ? 1.0 : -1.0;
}
static double a_step(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    return after(claim_set, e, "Ja")->scene.model_ambient[0] - e->start.scene.model_ambient[0];
}
static double ambient_start(const sl_exercise *e, sl_renderer *r) { (void)r; return e->start.scene.model_ambient[0]; }
static double ambient_target(const sl_exercise *e, sl_renderer *r) { (void)r; return e->target.scene.model_ambient[0]; }
/* The error figure `e` shows at depth d, at the exercise's size. */
static double depth_figure(const sl_exercise *e, sl_renderer *r, int d)
{
    sl_lab lab = claim_lab;
    sl_lab_init(&lab);
    lab.s = e->start;
    lab.s.depth = d;
    sl_frame f = sl_frame_for(&lab, lab.s.mode);
    sl_error_figures ef;
    char err[256];
    if (!sl_render_error_figures(r, &f, e->width, e->height, &ef, err, sizeof err))
        fail_msg("%s", err);
    return ef.rmse;
}
static double depth_asked(const sl_exercise *e, sl_renderer *r) { (void)r; return e->target.depth - 1; }
static double figure_d4(const sl_exercise *e, sl_renderer *r) { return depth_figure(e, r, 4); }
/* "under 1": the answer's depth is under it, the one before is not. */
static double under_one(const sl_exercise *e, sl_renderer *r)
{
    return depth_figure(e, r, e->target.depth) < 1.0 && depth_figure(e, r, e->target.depth - 1) >= 1.0
               ? 1.0
               : -1.0;
}
static double flat_key(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    return after(claim_set, e, "1")->mode == SL_MODE_FLAT ? 1.0 : -1.0;
}
static double orbit_step(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    return after(claim_set, e, "]")->camera.yaw - e->start.camera.yaw;
}
static double quarter(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    return fmod(e->target.camera.yaw - e->start.camera.yaw + 360.0, 360.0);
}
static double presses(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    return (double)strlen(e->answer);
}

/* "light 0": the light the keys change (j selects it). */
static double keys_light(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    return e->start.light_sel;
}

/* subdivision-method: the triangles the picture has after keys, as the
 * HUD and M's message count them, and the methods' fan-outs. */
static double triangles_after(const sl_exercise *e, const char *keys)
{
    const sl_state *s = after(claim_set, e, keys);
    sl_frame f = sl_frame_for(&claim_lab, s->mode);
    return (double)sl_frame_count(&f).triangles;
}
static double method_fanout(const sl_exercise *e, sl_renderer *r) { (void)r; return sl_subdivision_fanout(e->target.subdivision); }
static double method_triangles(const sl_exercise *e, sl_renderer *r) { (void)r; return triangles_after(e, e->answer); }
static double method_depth(const sl_exercise *e, sl_renderer *r) { (void)r; return e->target.depth; }
static double centre_fanout(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    return after(claim_set, e, "MMM")->subdivision == SL_SUBDIV_CENTRE ? sl_subdivision_fanout(SL_SUBDIV_CENTRE) : -1.0;
}
static double centre_triangles(const sl_exercise *e, sl_renderer *r)
{
    (void)r;
    return after(claim_set, e, "MMM")->subdivision == SL_SUBDIV_CENTRE ? triangles_after(e, "MMM") : -1.0;
}

static const hint_claim claims[] = {
    {"w-directional", 2, "1", w_start, 0.0},
    {"w-directional", 2, "0", w_target, 0.0},
    {"highlight", 1, "0", light_spec_start, 0.0},
    {"highlight", 2, "1", mat_spec, 0.0},
    {"highlight", 2, "0", light_spec_start, 0.0},
    {"highlight", 3, "0", keys_light, 0.0},
    {"highlight", 3, "0.05", x_step, 1e-6},
    {"highlight", 3, "1", light_spec_target, 1e-6},
    {"spot-soft", 3, "5", y_step, 0.0},
    {"spot-soft", 3, "8", u_step, 0.0},
    {"spot-soft", 3, "22", cutoff_target, 0.0},
    {"spot-soft", 3, "34", exponent_target, 0.0},
    {"cutoff-180", 1, "0", cutoff_low, 0.0},
    {"cutoff-180", 1, "90", cutoff_high, 0.0},
    {"cutoff-180", 2, "180", cutoff_target, 0.0},
    {"cutoff-180", 2, "1", spot_factor_180, 0.0},
    {"cutoff-180", 3, "5", y_step, 0.0},
    {"cutoff-180", 3, "90", last_before_180, 0.0},
    {"cutoff-180", 3, "180", cutoff_target, 0.0},
    {"ambient-only", 2, "0", keys_light, 0.0},
    {"ambient-only", 3, "0", keys_light, 0.0},
    {"ambient-only", 3, "0.05", a_step, 1e-6},
    {"ambient-only", 3, "0.2", ambient_start, 1e-6},
    {"ambient-only", 3, "0.5", ambient_target, 1e-6},
    {"gouraud-depth", 3, "4", depth_asked, 0.0},
    {"gouraud-depth", 3, "1.6", figure_d4, 0.05},
    {"gouraud-depth", 3, "1", under_one, 0.0},
    {"gouraud-depth", 3, "512", NULL, 0.0}, /* the size: checked below */
    {"fan-flat", 3, "1", flat_key, 0.0},
    {"light-stays-in-the-world", 2, "5", orbit_step, 0.0},
    {"light-stays-in-the-world", 3, "90", quarter, 0.0},
    {"light-stays-in-the-world", 3, "18", presses, 0.0},
    {"subdivision-method", 3, "6", method_fanout, 0.0},
    {"subdivision-method", 3, "720", method_triangles, 0.0},
    {"subdivision-method", 3, "2", method_depth, 0.0},
    {"subdivision-method", 3, "3", centre_fanout, 0.0},
    {"subdivision-method", 3, "180", centre_triangles, 0.0},
};
#define CLAIMS ((int)(sizeof claims / sizeof claims[0]))

/* The numbers of a hint, a slide reference ("Slide 22", "Slides 3 and
 * 20") left out; each is matched against the claims, which are checked. */
static void every_number_a_hint_states_is_the_labs(void **state)
{
    (void)state;
    char err[512];
    sl_headless *ctx = sl_headless_create(512, 512, err, sizeof err);
    if (!ctx)
        fail_msg("%s", err);
    sl_renderer *r = sl_renderer_create();
    sl_exercises *x = lecture_set();
    claim_set = x;
    bool used[CLAIMS] = {false};
    int numbers = 0;
    for (int n = 1; n <= sl_exercises_count(x); n++) {
        const sl_exercise *e = sl_exercise_at(x, n);
        for (int h = 0; h < e->hint_count; h++) {
            const char *t = e->hints[h];
            bool slide = false;
            for (const char *c = t; *c;) {
                if (strncmp(c, "Slide", 5) == 0)
                    slide = true;
                if (*c == ':' || *c == ',' || *c == '-' || (*c == '.' && !(c[1] >= '0' && c[1] <= '9')))
                    slide = false;
                bool starts = *c >= '0' && *c <= '9' && (c == t || !((c[-1] >= 'a' && c[-1] <= 'z') ||
                                                                    (c[-1] >= 'A' && c[-1] <= 'Z') ||
                                                                    c[-1] == '_' || c[-1] == '.'));
                if (!starts) {
                    c++;
                    continue;
                }
                size_t len = strspn(c, "0123456789.");
                while (len && c[len - 1] == '.')
                    len--;
                char num[32];
                snprintf(num, sizeof num, "%.*s", (int)len, c);
                c += len;
                if (slide)
                    continue;
                numbers++;
                int k = 0;
                while (k < CLAIMS && !(strcmp(claims[k].id, e->id) == 0 &&
                                       claims[k].hint == h + 1 && strcmp(claims[k].number, num) == 0))
                    k++;
                if (k == CLAIMS)
                    fail_msg("%s hint %d states %s, which no test checks: '%s'", e->id, h + 1, num, t);
                used[k] = true;
            }
        }
    }
    for (int k = 0; k < CLAIMS; k++) {
        if (!used[k])
            fail_msg("claim %s hint %d '%s' is in no hint", claims[k].id, claims[k].hint,
                     claims[k].number);
        const sl_exercise *e = by_id(x, claims[k].id);
        double want = atof(claims[k].number);
        double got = claims[k].lab ? claims[k].lab(e, r) : (double)e->width;
        if (!(fabs(got - want) <= claims[k].tolerance))
            fail_msg("%s hint %d says %s: the lab's figure is %.4f", e->id, claims[k].hint,
                     claims[k].number, got);
    }
    assert_true(numbers >= CLAIMS);
    sl_exercises_free(x);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* ---- the window's verdict equals --check's ---- */

/* Keys a student might press, before or after the answer: the issue's
 * routes and one of each kind of key that changes the picture. */
static const char *const tries[] = {
    "ff<left>", "w", "J", "i", "+", "-", "]", "l", "t", "1", "o", "y", "a", "<s-left>",
};

static void window_verdict_equals_check(void **state)
{
    (void)state;
    enum { WIN_W = 600, WIN_H = 600 };
    char err[512];
    const char *tmp = getenv("TMPDIR");
    char tmpl[512];
    snprintf(tmpl, sizeof tmpl, "%s/sl-contract.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(tmpl))
        fail_msg("mkdtemp: %s", tmpl);
    char path[600];
    snprintf(path, sizeof path, "%s/state.ini", tmpl);
    sl_headless *ctx = sl_headless_create(WIN_W, WIN_H, err, sizeof err);
    if (!ctx)
        fail_msg("%s", err);
    sl_renderer *r = sl_renderer_create();
    sl_exercises *x = lecture_set();
    static sl_lab lab;
    static sl_cli cli;
    int cases = 0, passes = 0, locked_refusals = 0;
    for (int n = 1; n <= sl_exercises_count(x); n++) {
        const sl_exercise *e = sl_exercise_at(x, n);
        int ntries = (int)(sizeof tries / sizeof tries[0]);
        for (int t = -2; t < 2 * ntries; t++) {
            char keys[256];
            if (t == -2)
                keys[0] = '\0';
            else if (t == -1)
                snprintf(keys, sizeof keys, "%s", e->answer);
            else if (t < ntries)
                snprintf(keys, sizeof keys, "%s%s", tries[t], e->answer);
            else
                snprintf(keys, sizeof keys, "%s%s", e->answer, tries[t - ntries]);
            sl_lab_init(&lab);
            lab.exercises = x;
            sl_exercise_apply(x, n, &lab);
            int codes[256];
            int k = sl_keys_parse(keys, codes, 256, err, sizeof err);
            for (int i = 0; i < k; i++) {
                sl_action a = sl_lab_key(&lab, codes[i]);
                locked_refusals += a.message && strncmp(a.message, "locked in this exercise", 23) == 0;
            }
            sl_exercise_match win, chk, small;
            if (!sl_exercise_view_draw(r, &lab, 0, 0, WIN_W, WIN_H, WIN_W, WIN_H, &win, err,
                                       sizeof err))
                fail_msg("%s '%s': %s", e->id, keys, err);
            /* A window smaller than the exercise never says solved (seen:
             * gouraud-depth at depth 6 in 480x300, which --check fails). */
            if (!sl_exercise_view_draw(r, &lab, 0, 0, 480, 300, 480, 300, &small, err,
                                       sizeof err))
                fail_msg("%s '%s': %s", e->id, keys, err);
            if (small.pass || small.at_size)
                fail_msg("%s after '%s': a 480x300 window gives a verdict", e->id, keys);
            sl_write_fail wf;
            if (!sl_state_save(path, &lab, WIN_W, WIN_H, &wf, err, sizeof err))
                fail_msg("%s", err);
            char *argv[] = {"shading-render", "--exercise", LECTURE_SET, "--check", path};
            if (!sl_cli_parse(5, argv, SL_FRONT_RENDER, &cli, err, sizeof err))
                fail_msg("%s '%s': %s", e->id, keys, err);
            assert_int_equal(cli.check_named, n);
            const sl_exercise *ce = sl_exercise_at(cli.exercises, n);
            if (!sl_exercise_grade(r, ce, &cli.check, ce->width, ce->height, &chk, err, sizeof err))
                fail_msg("%s", err);
            sl_cli_free(&cli);
            if (win.pass != chk.pass)
                fail_msg("%s after '%s': the window says %s (rmse %.3f max %d, %s), --check %s "
                         "(rmse %.3f max %d, %s)",
                         e->id, keys, win.pass ? "solved" : "not yet", win.rmse, win.max,
                         win.reason, chk.pass ? "pass" : "no", chk.rmse, chk.max, chk.reason);
            if ((t == -1) != chk.pass && t < 0)
                fail_msg("%s after '%s': %s", e->id, keys, chk.pass ? "passes" : chk.reason);
            cases++;
            passes += chk.pass;
        }
    }
    printf("%d states, %d pass, %d keys refused as locked\n", cases, passes, locked_refusals);
    assert_true(passes >= sl_exercises_count(x));
    assert_true(locked_refusals > 0);
    unlink(path);
    rmdir(tmpl);
    sl_exercises_free(x);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(locked_field_named_with_both_values),
        cmocka_unit_test(every_field_is_locked_presentation_is_not),
        cmocka_unit_test(allow_names_parse_and_print_back),
        cmocka_unit_test(back_material_locked_where_it_lights),
        cmocka_unit_test(answer_outside_allow_refused_with_its_line),
        cmocka_unit_test(window_refuses_locked_keys),
        cmocka_unit_test(feedback_names_allowed_fields_without_values),
        cmocka_unit_test(every_number_a_hint_states_is_the_labs),
        cmocka_unit_test(window_verdict_equals_check),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
