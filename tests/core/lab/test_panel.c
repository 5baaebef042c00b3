/* test_panel.c - the live code panel (panel.h): every editable number is
 * in the text where its span says, changes by its step, stops at its
 * range with a message, stays on its step, and the keys, the API and the
 * mouse's drag make the same edits.
 *
 * Over 500 lines: one module's cases, each a test of its own so that ctest
 * names the one that broke.
 */
#include "sl_test.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/codegen/glcalls.h"
#include "core/lab/lab.h"
#include "core/scene/materials.h"
#include "core/lab/panel.h"
#include "core/scene/scene.h"
#include "core/lab/keys.h"

static void lab_with(sl_lab *lab, const char *preset, sl_mode mode)
{
    sl_lab_init(lab);
    sl_scene s;
    assert_true(sl_scene_preset(preset, &s));
    sl_lab_set_scene(lab, &s);
    lab->s.mode = mode;
}

static void keys(sl_lab *lab, const char *seq)
{
    int codes[512];
    char err[256];
    int n = sl_keys_parse(seq, codes, 512, err, sizeof err);
    if (n < 0)
        fail_msg("%s", err);
    for (int i = 0; i < n; i++)
        (void)sl_lab_key(lab, codes[i]);
}

static sl_panel_sel sel(int kind, int light, int channel)
{
    sl_panel_sel f = {kind, light, channel};
    return f;
}

/* The characters of a span, as a string. */
static void span_text(const sl_panel *p, int i, char *buf, size_t size)
{
    const sl_panel_span *s = &p->spans[i];
    const char *line = p->text;
    for (int l = 0; l < s->line; l++)
        line = strchr(line, '\n') + 1;
    snprintf(buf, size, "%.*s", s->col1 - s->col0, line + s->col0);
}

/* Every span's characters are its field's value, printed shortest. */
static void check_spans(const sl_lab *lab, const char *what)
{
    sl_panel p;
    assert_true(sl_panel_build(lab, 600, 600, &p));
    assert_true(p.count > 0);
    for (int i = 0; i < p.count; i++) {
        char t[64];
        span_text(&p, i, t, sizeof t);
        double v = sl_panel_get(lab, p.spans[i].field);
        double got = strtod(t, NULL);
        if (p.spans[i].field.kind == SL_PK_DEPTH ? got != v : (float)got != (float)v)
            fail_msg("%s: span %d reads '%s', the field is %.9g", what, i, t, v);
        assert_int_equal(sl_panel_find(&p, p.spans[i].field), i);
    }
    sl_panel_free(&p);
}

static void spans_hold_their_fields_values(void **state)
{
    (void)state;
    static const char *const presets[] = {"lecture", "two-lights", "spot", "attenuation",
                                          "color-material", "highlight", "norm-uniform-off"};
    for (size_t i = 0; i < sizeof presets / sizeof presets[0]; i++) {
        for (int m = 0; m < SL_MODE_COUNT; m++) {
            sl_lab lab;
            lab_with(&lab, presets[i], (sl_mode)m);
            lab.s.rot_x = 12.5f;
            check_spans(&lab, presets[i]);
        }
    }
}

/* What the panel lets a student touch: each kind at least once, every
 * channel, for each enabled light. */
static void every_number_of_the_brief_is_editable(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, "two-lights", SL_MODE_SUBDIVIDE);
    lab.s.scene.color_material = SL_CM_DIFFUSE;
    sl_panel p;
    assert_true(sl_panel_build(&lab, 600, 600, &p));
    for (int l = 0; l < 2; l++) {
        for (int c = 0; c < 4; c++) {
            assert_true(sl_panel_find(&p, sel(SL_PK_LIGHT_AMBIENT, l, c)) >= 0);
            assert_true(sl_panel_find(&p, sel(SL_PK_LIGHT_DIFFUSE, l, c)) >= 0);
            assert_true(sl_panel_find(&p, sel(SL_PK_LIGHT_SPECULAR, l, c)) >= 0);
            assert_true(sl_panel_find(&p, sel(SL_PK_LIGHT_POSITION, l, c)) >= 0);
        }
        for (int c = 0; c < 3; c++) {
            assert_true(sl_panel_find(&p, sel(SL_PK_SPOT_DIRECTION, l, c)) >= 0);
            assert_true(sl_panel_find(&p, sel(SL_PK_ATTENUATION, l, c)) >= 0);
        }
        assert_true(sl_panel_find(&p, sel(SL_PK_SPOT_CUTOFF, l, 0)) >= 0);
        assert_true(sl_panel_find(&p, sel(SL_PK_SPOT_EXPONENT, l, 0)) >= 0);
    }
    assert_int_equal(sl_panel_find(&p, sel(SL_PK_LIGHT_AMBIENT, 2, 0)), -1);
    for (int c = 0; c < 4; c++) {
        assert_true(sl_panel_find(&p, sel(SL_PK_MODEL_AMBIENT, 0, c)) >= 0);
        assert_true(sl_panel_find(&p, sel(SL_PK_COLOR, 0, c)) >= 0);
        assert_true(sl_panel_find(&p, sel(SL_PK_MAT_AMBIENT, 0, c)) >= 0);
        assert_true(sl_panel_find(&p, sel(SL_PK_MAT_DIFFUSE, 0, c)) >= 0);
        assert_true(sl_panel_find(&p, sel(SL_PK_MAT_SPECULAR, 0, c)) >= 0);
        assert_true(sl_panel_find(&p, sel(SL_PK_MAT_EMISSION, 0, c)) >= 0);
    }
    assert_true(sl_panel_find(&p, sel(SL_PK_SHININESS, 0, 0)) >= 0);
    assert_true(sl_panel_find(&p, sel(SL_PK_ROT_X, 0, 0)) >= 0);
    assert_true(sl_panel_find(&p, sel(SL_PK_ROT_Y, 0, 0)) >= 0);
    assert_true(sl_panel_find(&p, sel(SL_PK_DEPTH, 0, 0)) >= 0);
    assert_true(sl_panel_find(&p, sel(SL_PK_CAM_PITCH, 0, 0)) >= 0);
    assert_true(sl_panel_find(&p, sel(SL_PK_CAM_YAW, 0, 0)) >= 0);
    /* 2 lights x 24, 4 x 6 vectors, shininess, 2 angles, depth, the
     * camera's pitch and yaw. */
    assert_int_equal(p.count, 2 * 24 + 24 + 1 + 2 + 1 + 2);
    sl_panel_free(&p);
    /* The depth is a number only where the mode subdivides. */
    lab.s.mode = SL_MODE_FLAT;
    assert_true(sl_panel_build(&lab, 600, 600, &p));
    assert_int_equal(sl_panel_find(&p, sel(SL_PK_DEPTH, 0, 0)), -1);
    sl_panel_free(&p);
}

/* One step up of every number of a panel: it moves by its step (or stops
 * with a message), prints short, and the scene stays valid. */
static void every_number_steps_and_prints_short(void **state)
{
    (void)state;
    static const char *const presets[] = {"lecture", "two-lights", "spot", "attenuation",
                                          "color-material"};
    for (size_t pi = 0; pi < sizeof presets / sizeof presets[0]; pi++) {
        for (int dir = -1; dir <= 1; dir += 2) {
            for (int fine = 0; fine < 2; fine++) {
                sl_lab base;
                lab_with(&base, presets[pi], SL_MODE_SUBDIVIDE);
                sl_panel p;
                assert_true(sl_panel_build(&base, 600, 600, &p));
                for (int i = 0; i < p.count; i++) {
                    sl_lab lab = base;
                    sl_panel_sel f = p.spans[i].field;
                    double before = sl_panel_get(&lab, f);
                    const char *msg = sl_panel_nudge(&lab, f, dir * 3, fine);
                    double after = sl_panel_get(&lab, f);
                    char err[256];
                    if (!sl_scene_validate(&lab.s.scene, err, sizeof err))
                        fail_msg("%s span %d: %s", presets[pi], i, err);
                    if (after == before && !msg)
                        fail_msg("%s span %d: no change and no message", presets[pi], i);
                    /* Printed on its step: at most 4 decimals. */
                    sl_panel q;
                    assert_true(sl_panel_build(&lab, 600, 600, &q));
                    char t[64];
                    span_text(&q, sl_panel_find(&q, f), t, sizeof t);
                    const char *dot = strchr(t, '.');
                    if (strchr(t, 'e') || (dot && strlen(dot + 1) > 2))
                        fail_msg("%s span %d: printed '%s'", presets[pi], i, t);
                    sl_panel_free(&q);
                }
                sl_panel_free(&p);
            }
        }
    }
}

static void expect_stop(sl_lab *lab, sl_panel_sel f, int dir, double at, const char *needle)
{
    const char *msg = sl_panel_nudge(lab, f, dir * 1000, false);
    if (sl_panel_get(lab, f) != at)
        fail_msg("stopped at %.9g, expected %g", sl_panel_get(lab, f), at);
    if (!msg || !strstr(msg, needle))
        fail_msg("message '%s', expected '%s'", msg ? msg : "(none)", needle);
    char d[200];
    (void)sl_panel_describe(f, lab, d, sizeof d);
    assert_non_null(strchr(d, ':'));
}

static void numbers_stop_at_both_ends_of_their_range(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, "spot", SL_MODE_SUBDIVIDE);
    expect_stop(&lab, sel(SL_PK_SHININESS, 0, 0), 1, 128.0,
                "GL_SHININESS stops at 128: GL's range is 0 to 128");
    expect_stop(&lab, sel(SL_PK_SHININESS, 0, 0), -1, 0.0, "GL_SHININESS stops at 0");
    expect_stop(&lab, sel(SL_PK_SPOT_EXPONENT, 0, 0), 1, 128.0,
                "GL_SPOT_EXPONENT of light 0 stops at 128: GL's range is 0 to 128");
    expect_stop(&lab, sel(SL_PK_SPOT_EXPONENT, 0, 0), -1, 0.0, "stops at 0");
    expect_stop(&lab, sel(SL_PK_SPOT_CUTOFF, 0, 0), -1, 0.0,
                "GL_SPOT_CUTOFF of light 0 stops at 0: GL's range is 0 to 90, or 180");
    expect_stop(&lab, sel(SL_PK_SPOT_CUTOFF, 0, 0), 1, 180.0, "stops at 180");
    expect_stop(&lab, sel(SL_PK_MAT_DIFFUSE, 0, 1), 1, 1.0,
                "GL_DIFFUSE of the material, green stops at 1: the lab's range is 0 to 1");
    expect_stop(&lab, sel(SL_PK_LIGHT_SPECULAR, 0, 3), -1, 0.0,
                "GL_SPECULAR of light 0, alpha stops at 0");
    expect_stop(&lab, sel(SL_PK_MODEL_AMBIENT, 0, 0), 1, 1.0, "GL_LIGHT_MODEL_AMBIENT, red stops at 1");
    expect_stop(&lab, sel(SL_PK_LIGHT_POSITION, 0, 0), 1, 10.0,
                "GL_POSITION of light 0, x stops at 10: the lab's range is -10 to 10");
    expect_stop(&lab, sel(SL_PK_LIGHT_POSITION, 0, 1), -1, -10.0, "stops at -10");
    expect_stop(&lab, sel(SL_PK_LIGHT_POSITION, 0, 3), 1, 1.0,
                "GL_POSITION of light 0, w stops at 1: GL's range is 0 (directional) or 1");
    expect_stop(&lab, sel(SL_PK_LIGHT_POSITION, 0, 3), -1, 0.0, "w stops at 0");
    expect_stop(&lab, sel(SL_PK_SPOT_DIRECTION, 0, 2), -1, -10.0, "stops at -10");
    expect_stop(&lab, sel(SL_PK_ATTENUATION, 0, 1), 1, 10.0, "GL_LINEAR_ATTENUATION of light 0 stops at 10");
    expect_stop(&lab, sel(SL_PK_ATTENUATION, 0, 2), -1, 0.0,
                "GL_QUADRATIC_ATTENUATION of light 0 stops at 0: GL's range is 0 or more");
    expect_stop(&lab, sel(SL_PK_DEPTH, 0, 0), 1, SL_LAB_MAX_DEPTH, "the subdivision depth stops at 8");
    expect_stop(&lab, sel(SL_PK_DEPTH, 0, 0), -1, 0.0, "depth stops at 0");
    char err[256];
    assert_true(sl_scene_validate(&lab.s.scene, err, sizeof err));
}

/* GL takes a cutoff of 0 to 90 or exactly 180: the step across the gap
 * is one jump each way, said so. */
static void cutoff_jumps_between_90_and_180(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, "lecture", SL_MODE_SUBDIVIDE);
    sl_panel_sel f = sel(SL_PK_SPOT_CUTOFF, 0, 0);
    assert_true(sl_panel_get(&lab, f) == 180.0);
    const char *m = sl_panel_nudge(&lab, f, -1, false);
    assert_true(sl_panel_get(&lab, f) == 90.0);
    assert_non_null(strstr(m, "jumps from 180 to 90"));
    assert_null(sl_panel_nudge(&lab, f, -1, false));
    assert_true(sl_panel_get(&lab, f) == 85.0);
    assert_null(sl_panel_nudge(&lab, f, 1, true));
    assert_true(sl_panel_get(&lab, f) == 86.0);
    /* 88 + 5 stops at 90 first, then jumps. */
    assert_null(sl_panel_nudge(&lab, f, 2, true));
    assert_null(sl_panel_nudge(&lab, f, 1, false));
    assert_true(sl_panel_get(&lab, f) == 90.0);
    m = sl_panel_nudge(&lab, f, 1, true);
    assert_true(sl_panel_get(&lab, f) == 180.0);
    assert_non_null(strstr(m, "jumps from 90 to 180"));
    char d[200];
    assert_string_equal(sl_panel_describe(f, &lab, d, sizeof d),
                        "GL_SPOT_CUTOFF of light 0: 0 to 90, or 180 (no spotlight)");
}

/* Attenuation: never all three 0 (1/0); a directional light keeps a
 * direction; a spotlight's direction is never 0 0 0. */
static void refused_combinations_say_why(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, "lecture", SL_MODE_SUBDIVIDE);
    sl_panel_sel a = sel(SL_PK_ATTENUATION, 0, 0);
    const char *m = sl_panel_nudge(&lab, a, -100, false);
    assert_true(sl_panel_get(&lab, a) == 0.1f);
    assert_non_null(strstr(m, "cannot be all 0"));
    assert_null(sl_panel_nudge(&lab, sel(SL_PK_ATTENUATION, 0, 2), 1, true));
    assert_null(sl_panel_nudge(&lab, a, -1, false));
    assert_true(sl_panel_get(&lab, a) == 0.0);
    /* Light 0 is at (0,0,1,0): z down to 0 would leave no direction. */
    sl_panel_sel z = sel(SL_PK_LIGHT_POSITION, 0, 2);
    m = sl_panel_nudge(&lab, z, -4, false);
    assert_true(sl_panel_get(&lab, z) == 0.25f);
    assert_non_null(strstr(m, "needs a direction"));
    /* As a positional light it may sit at the origin. */
    assert_null(sl_panel_nudge(&lab, sel(SL_PK_LIGHT_POSITION, 0, 3), 1, false));
    assert_null(sl_panel_nudge(&lab, z, -1, false));
    assert_true(sl_panel_get(&lab, z) == 0.0);
    m = sl_panel_nudge(&lab, sel(SL_PK_LIGHT_POSITION, 0, 3), -1, false);
    assert_non_null(strstr(m, "needs a direction"));
    sl_panel_sel d = sel(SL_PK_SPOT_DIRECTION, 0, 2);
    m = sl_panel_nudge(&lab, d, 100, false);
    assert_non_null(strstr(m, "cannot be 0 0 0"));
    assert_true(sl_panel_get(&lab, d) == -0.1f);
    char err[256];
    assert_true(sl_scene_validate(&lab.s.scene, err, sizeof err));
}

/* Values stay on their step: ten 0.05 steps from 0 are 0.5 exactly (float
 * sums made 0.50000006), a value off the grid (a preset's) joins it. */
static void values_stay_on_their_step(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, "lecture", SL_MODE_SUBDIVIDE);
    sl_panel_sel f = sel(SL_PK_LIGHT_SPECULAR, 0, 0);
    assert_true(sl_panel_get(&lab, f) == 0.0);
    for (int i = 0; i < 10; i++)
        assert_null(sl_panel_nudge(&lab, f, 1, false));
    assert_true(lab.s.scene.lights[0].specular[0] == 0.5f);
    for (int i = 0; i < 7; i++)
        assert_null(sl_panel_nudge(&lab, f, 1, true));
    assert_true(lab.s.scene.lights[0].specular[0] == 0.57f);
    char b[32];
    assert_string_equal(sl_glcalls_float(lab.s.scene.lights[0].specular[0], b), "0.57");
    /* emerald's specular red 0.633: one step up is 0.68 on the 0.01 grid. */
    lab.s.scene.material = sl_material_at(sl_material_find("emerald"))->material;
    f = sel(SL_PK_MAT_SPECULAR, 0, 0);
    assert_true(lab.s.scene.material.specular[0] == 0.633f);
    assert_null(sl_panel_nudge(&lab, f, 1, false));
    assert_true(lab.s.scene.material.specular[0] == 0.68f);
    /* Angles wrap instead of stopping. */
    sl_panel_sel r = sel(SL_PK_ROT_Y, 0, 0);
    assert_null(sl_panel_nudge(&lab, r, -1, false));
    assert_true(lab.s.rot_y == 355.0f);
    assert_null(sl_panel_nudge(&lab, r, 2, false));
    assert_true(lab.s.rot_y == 5.0f);
}

/* Tab walks the numbers in reading order, then to none; Shift+Tab back;
 * Tab shows a hidden panel. */
static void tab_order_is_reading_order(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, "two-lights", SL_MODE_SUBDIVIDE);
    sl_panel p;
    assert_true(sl_panel_build(&lab, 1, 1, &p));
    for (int i = 1; i < p.count; i++) {
        const sl_panel_span *a = &p.spans[i - 1], *b = &p.spans[i];
        assert_true(a->line < b->line || (a->line == b->line && a->col1 <= b->col0));
    }
    assert_false(lab.ov.glcalls);
    sl_action act = sl_lab_key(&lab, SL_KEY_TAB);
    assert_true(lab.ov.glcalls);
    assert_non_null(act.message);
    assert_int_equal(sl_panel_find(&p, lab.ov.panel), 0);
    assert_string_equal(act.message, "GL_LIGHT_MODEL_AMBIENT, red: 0 to 1 (the lab's range: GL takes any value)");
    for (int i = 1; i < p.count; i++) {
        (void)sl_lab_key(&lab, SL_KEY_TAB);
        assert_int_equal(sl_panel_find(&p, lab.ov.panel), i);
    }
    act = sl_lab_key(&lab, SL_KEY_TAB);
    assert_int_equal(lab.ov.panel.kind, SL_PK_NONE);
    assert_non_null(strstr(act.message, "no panel number selected"));
    (void)sl_lab_key(&lab, SL_KEY_SHIFT_TAB);
    assert_int_equal(sl_panel_find(&p, lab.ov.panel), p.count - 1);
    (void)sl_lab_key(&lab, SL_KEY_SHIFT_TAB);
    assert_int_equal(sl_panel_find(&p, lab.ov.panel), p.count - 2);
    /* g hides the panel: Tab shows it again on the same number. */
    (void)sl_lab_key(&lab, 'g');
    (void)sl_lab_key(&lab, SL_KEY_TAB);
    assert_true(lab.ov.glcalls);
    assert_int_equal(sl_panel_find(&p, lab.ov.panel), p.count - 2);
    sl_panel_free(&p);
}

/* Up and Down edit only while the panel shows a selected number;
 * otherwise they turn the model, and Shift+Up moves light 0. */
static void arrows_edit_only_with_a_selection(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, "point", SL_MODE_SUBDIVIDE);
    sl_lab before = lab;
    keys(&lab, "<up>");
    assert_true(lab.s.rot_x == 355.0f);
    keys(&lab, "<s-up>");
    assert_true(lab.s.scene.lights[0].position[1] == before.s.scene.lights[0].position[1] + 0.25f);
    lab = before;
    keys(&lab, "<tab><up><up><s-down>");
    assert_true(lab.s.rot_x == 0.0f);
    assert_true(lab.s.scene.model_ambient[0] == 0.29f);
    /* Panel hidden: the arrows turn again, the selection stays. */
    keys(&lab, "g<down>");
    assert_true(lab.s.rot_x == 5.0f);
    assert_true(lab.s.scene.model_ambient[0] == 0.29f);
    keys(&lab, "g<down>");
    assert_true(lab.s.scene.model_ambient[0] == 0.24f);
    /* A selected number the panel no longer shows (light 1 turned off by
     * l) leaves the arrows to the model. */
    lab_with(&lab, "two-lights", SL_MODE_SUBDIVIDE);
    lab.ov.glcalls = true;
    lab.ov.panel = sel(SL_PK_LIGHT_DIFFUSE, 1, 0);
    assert_true(sl_panel_editing(&lab));
    keys(&lab, "l");
    assert_false(sl_panel_editing(&lab));
    keys(&lab, "<up>");
    assert_true(lab.s.rot_x == 355.0f);
}

/* The camera's numbers in the panel are the orbit keys' own: Up on the
 * yaw is ], on the pitch }, and both wrap at 360 as the keys do. */
static void camera_numbers_edit_the_orbit(void **state)
{
    (void)state;
    sl_lab a, b;
    lab_with(&a, "highlight", SL_MODE_SUBDIVIDE);
    b = a;
    a.ov.glcalls = true;
    a.ov.panel = sel(SL_PK_CAM_YAW, 0, 0);
    assert_true(sl_panel_editing(&a));
    keys(&a, "<up><up>");
    keys(&b, "]]");
    assert_true(a.s.camera.yaw == 10.0f && b.s.camera.yaw == 10.0f);
    a.ov.panel = sel(SL_PK_CAM_PITCH, 0, 0);
    keys(&a, "<down>");
    keys(&b, "{");
    assert_true(a.s.camera.pitch == 355.0f && b.s.camera.pitch == 355.0f);
    assert_memory_equal(&a.s, &b.s, sizeof a.s);
    /* The panel shows the yaw itself, turned about -y. */
    sl_panel p;
    assert_true(sl_panel_build(&a, 600, 600, &p));
    int i = sl_panel_find(&p, sel(SL_PK_CAM_YAW, 0, 0));
    assert_true(i >= 0);
    char text[32];
    span_text(&p, i, text, sizeof text);
    assert_string_equal(text, "10.0");
    sl_panel_free(&p);
}

/* --keys "g<tab><tab><up>" is the same edit as the API's. */
static void keys_replay_equals_the_api(void **state)
{
    (void)state;
    static const char *const runs[] = {"g<tab><tab><up>", "<tab><tab><tab><tab><tab><down><down>",
                                       "3<s-tab><up><up><up>", "<s-tab><s-tab><s-tab><s-down>",
                                       "l<tab><tab><tab><tab><tab><tab><tab><tab><s-up><up>"};
    for (size_t r = 0; r < sizeof runs / sizeof runs[0]; r++) {
        sl_lab a, b;
        lab_with(&a, "spot", SL_MODE_SUBDIVIDE);
        b = a;
        keys(&a, runs[r]);
        /* The same by the API: mode and light keys as keys, the panel's
         * part through panel.h. */
        const char *s = runs[r];
        int idx = -1;
        while (*s) {
            if (strncmp(s, "<tab>", 5) == 0) {
                idx++;
                s += 5;
            } else if (strncmp(s, "<s-tab>", 7) == 0) {
                sl_panel p;
                assert_true(sl_panel_build(&b, 1, 1, &p));
                idx = idx < 0 ? p.count - 1 : idx - 1;
                sl_panel_free(&p);
                s += 7;
            } else if (*s == '<') {
                sl_panel p;
                assert_true(sl_panel_build(&b, 1, 1, &p));
                bool fine = s[1] == 's';
                int dir = strncmp(s + (fine ? 3 : 1), "up", 2) == 0 ? 1 : -1;
                (void)sl_panel_nudge(&b, p.spans[idx].field, dir, fine);
                sl_panel_free(&p);
                s = strchr(s, '>') + 1;
            } else {
                char k[2] = {*s++, 0};
                keys(&b, k);
            }
        }
        assert_memory_equal(&a.s.scene, &b.s.scene, sizeof a.s.scene);
        assert_true(a.s.rot_x == b.s.rot_x && a.s.rot_y == b.s.rot_y && a.s.depth == b.s.depth);
    }
}

/* The mouse: a pixel over a number hits its span, one beside it does not,
 * and a drag is as many steps as key presses. */
static void hit_test_and_drag(void **state)
{
    (void)state;
    sl_lab lab;
    lab_with(&lab, "spot", SL_MODE_SUBDIVIDE);
    sl_panel p;
    assert_true(sl_panel_build(&lab, 600, 600, &p));
    sl_panel_layout l = {.x = 100, .top = 580, .cell_w = 8, .cell_h = 13, .first_line = 2,
                         .shown = 30};
    int tested = 0;
    for (int i = 0; i < p.count; i++) {
        const sl_panel_span *s = &p.spans[i];
        int row = s->line - l.first_line;
        int y = l.top - row * l.cell_h - 6;
        int x = l.x + s->col0 * l.cell_w + 3;
        if (row < 0 || row >= l.shown) {
            assert_int_equal(sl_panel_hit(&p, &l, x, y), -1);
            continue;
        }
        assert_int_equal(sl_panel_hit(&p, &l, x, y), i);
        assert_int_equal(sl_panel_hit(&p, &l, l.x + s->col1 * l.cell_w - 1, l.top - row * l.cell_h - 1), i);
        assert_int_equal(sl_panel_hit(&p, &l, l.x + s->col0 * l.cell_w - 1, y),
                         i > 0 && p.spans[i - 1].line == s->line &&
                                 p.spans[i - 1].col1 == s->col0 ? i - 1 : -1);
        tested++;
    }
    assert_true(tested > 10);
    assert_int_equal(sl_panel_hit(&p, &l, 99, 570), -1);
    assert_int_equal(sl_panel_hit(&p, &l, 200, 580), -1);
    /* Drag the shininess up 3.5 steps' worth, then back below the start:
     * the same as 3 Up presses, then 2 Down presses from the start. */
    sl_panel_sel f = sel(SL_PK_SHININESS, 0, 0);
    sl_lab keyed = lab;
    double start = sl_panel_get(&lab, f);
    (void)sl_panel_drag(&lab, f, start, 3 * SL_PANEL_DRAG_PX + SL_PANEL_DRAG_PX / 2, false);
    (void)sl_panel_nudge(&keyed, f, 3, false);
    assert_true(sl_panel_get(&lab, f) == sl_panel_get(&keyed, f));
    (void)sl_panel_drag(&lab, f, start, -2 * SL_PANEL_DRAG_PX, true);
    keyed.s.scene.material.shininess = (float)start;
    (void)sl_panel_nudge(&keyed, f, -2, true);
    assert_true(sl_panel_get(&lab, f) == sl_panel_get(&keyed, f));
    sl_panel_free(&p);
}

/* Random panel keys never leave a state GL would refuse. */
static void panel_key_flood_stays_valid(void **state)
{
    (void)state;
    static const int pool[] = {SL_KEY_TAB, SL_KEY_SHIFT_TAB, SL_KEY_UP, SL_KEY_DOWN,
                               SL_KEY_SHIFT_UP, SL_KEY_SHIFT_DOWN, 'g', 'l', 't', '3', '+'};
    sl_lab lab;
    lab_with(&lab, "two-lights", SL_MODE_SUBDIVIDE);
    unsigned x = 7u;
    for (int i = 0; i < 6000; i++) {
        x = x * 1103515245u + 12345u;
        int k = pool[(x >> 16) % (sizeof pool / sizeof pool[0])];
        /* Edits far more often than the rest, so values reach their ends. */
        if ((x >> 8) % 4)
            k = (x >> 10) % 2 ? SL_KEY_UP : SL_KEY_DOWN;
        (void)sl_lab_key(&lab, k);
        char err[256];
        if (!sl_scene_validate(&lab.s.scene, err, sizeof err))
            fail_msg("after %d keys: %s", i, err);
        assert_true(lab.s.depth >= 0 && lab.s.depth <= lab.max_depth);
    }
}

static const struct CMUnitTest panel_tests[] = {
    cmocka_unit_test(spans_hold_their_fields_values),
    cmocka_unit_test(every_number_of_the_brief_is_editable),
    cmocka_unit_test(every_number_steps_and_prints_short),
    cmocka_unit_test(numbers_stop_at_both_ends_of_their_range),
    cmocka_unit_test(cutoff_jumps_between_90_and_180),
    cmocka_unit_test(refused_combinations_say_why),
    cmocka_unit_test(values_stay_on_their_step),
    cmocka_unit_test(tab_order_is_reading_order),
    cmocka_unit_test(arrows_edit_only_with_a_selection),
    cmocka_unit_test(camera_numbers_edit_the_orbit),
    cmocka_unit_test(keys_replay_equals_the_api),
    cmocka_unit_test(hit_test_and_drag),
    cmocka_unit_test(panel_key_flood_stays_valid),
};

SL_TEST_MAIN(panel_tests)
