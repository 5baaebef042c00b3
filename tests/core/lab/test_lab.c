/* test_lab.c - the lab's state and its pure key handler (docs/design.md keys). */
#include "sl_test.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/lab/lab.h"
#include "core/lab/keys.h"

static sl_lab fresh(void)
{
    sl_lab lab;
    sl_lab_init(&lab);
    return lab;
}

static void init_state(void **state)
{
    (void)state;
    sl_lab lab = fresh();
    assert_int_equal(lab.s.mode, SL_MODE_FLAT);
    assert_int_equal(lab.s.depth, SL_LAB_DEFAULT_DEPTH);
    assert_int_equal(lab.max_depth, SL_LAB_MAX_DEPTH);
    assert_true(lab.s.rot_x == 0.0f && lab.s.rot_y == 0.0f);
    assert_false(lab.s.line);
    assert_string_equal(lab.s.scene.name, "lecture");
}

static void mode_keys(void **state)
{
    (void)state;
    sl_lab lab = fresh();
    sl_action a = sl_lab_key(&lab, '3');
    assert_int_equal(lab.s.mode, SL_MODE_SUBDIVIDE);
    assert_true(a.flags & SL_ACT_REDRAW);
    sl_lab_key(&lab, '2');
    assert_int_equal(lab.s.mode, SL_MODE_INTERPOLATE);
    sl_lab_key(&lab, '1');
    assert_int_equal(lab.s.mode, SL_MODE_FLAT);
}

static void m_cycles_every_mode(void **state)
{
    (void)state;
    sl_lab lab = fresh();
    int seen[SL_MODE_COUNT] = {0};
    for (int i = 0; i < SL_MODE_COUNT; i++) {
        seen[lab.s.mode]++;
        sl_lab_key(&lab, 'm');
    }
    assert_int_equal(lab.s.mode, SL_MODE_FLAT);
    for (int i = 0; i < SL_MODE_COUNT; i++)
        assert_int_equal(seen[i], 1);
}

/* The reference and error views are per-pixel Phong of the sphere
 * (reference.h): on the fan 4 and 5 switched the mode and the window
 * showed "error of flat, depth 2" over a plain fan, while --keys 5
 * exited 2.  They are refused, the state as it was, with a message that
 * says why; m passes them by. */
static void per_pixel_keys_refuse_a_scene_without_a_sphere(void **state)
{
    (void)state;
    sl_lab lab = fresh();
    sl_scene fan;
    assert_true(sl_scene_preset("fan", &fan));
    sl_lab_set_scene(&lab, &fan);
    sl_lab_key(&lab, '3');
    sl_lab before;
    memcpy(&before, &lab, sizeof before);
    for (const char *k = "45"; *k; k++) {
        sl_action a = sl_lab_key(&lab, *k);
        assert_true(a.flags & SL_ACT_REDRAW);
        assert_non_null(a.message);
        assert_non_null(strstr(a.message, "the fan is not a sphere"));
        assert_non_null(strstr(a.message, "reference models the sphere"));
        assert_memory_equal(&lab, &before, sizeof lab);
    }
    /* m: subdivide, faceted, flat, ... never a per-pixel view. */
    for (int i = 0; i < 2 * SL_MODE_COUNT; i++) {
        sl_action a = sl_lab_key(&lab, 'm');
        assert_true(sl_mode_is_geometry(lab.s.mode));
        if (lab.s.mode == SL_MODE_FACETED)
            assert_string_equal(a.message, "m skips reference and error: the fan is not a sphere");
    }
    assert_int_equal(lab.s.compared, before.s.compared);
    /* A sphere flattened by a zero scale has no reference either. */
    lab = fresh();
    lab.s.scene.scale[1] = 0.0f;
    sl_action a = sl_lab_key(&lab, '5');
    assert_int_equal(lab.s.mode, SL_MODE_FLAT);
    assert_non_null(a.message);
    assert_non_null(strstr(a.message, "scale of 0"));
    /* The sphere: 5 switches as ever, without a message. */
    lab = fresh();
    a = sl_lab_key(&lab, '5');
    assert_int_equal(lab.s.mode, SL_MODE_ERROR);
    assert_null(a.message);
}

static void depth_clamps_at_both_ends(void **state)
{
    (void)state;
    sl_lab lab = fresh();
    for (int i = 0; i < 20; i++)
        sl_lab_key(&lab, '-');
    assert_int_equal(lab.s.depth, 0);
    sl_action a = sl_lab_key(&lab, '-');
    assert_int_equal(lab.s.depth, 0);
    assert_non_null(a.message);
    for (int i = 0; i < 20; i++)
        sl_lab_key(&lab, i % 2 ? '+' : '=');
    assert_int_equal(lab.s.depth, SL_LAB_MAX_DEPTH);
    a = sl_lab_key(&lab, '+');
    assert_int_equal(lab.s.depth, SL_LAB_MAX_DEPTH);
    assert_non_null(a.message);
    assert_non_null(strstr(a.message, "cap"));
    sl_lab_key(&lab, '-');
    assert_int_equal(lab.s.depth, SL_LAB_MAX_DEPTH - 1);
}

static void arrows_rotate_by_5_degrees(void **state)
{
    (void)state;
    sl_lab lab = fresh();
    sl_lab_key(&lab, SL_KEY_RIGHT);
    assert_true(lab.s.rot_y == 5.0f && lab.s.rot_x == 0.0f);
    sl_lab_key(&lab, SL_KEY_DOWN);
    sl_lab_key(&lab, SL_KEY_DOWN);
    assert_true(lab.s.rot_x == 10.0f);
    sl_lab_key(&lab, SL_KEY_UP);
    assert_true(lab.s.rot_x == 5.0f);
    sl_lab_key(&lab, SL_KEY_LEFT);
    assert_true(lab.s.rot_y == 0.0f);
}

static void angles_wrap_around(void **state)
{
    (void)state;
    sl_lab lab = fresh();
    sl_lab_key(&lab, SL_KEY_LEFT);
    assert_true(lab.s.rot_y == 355.0f);
    sl_lab_key(&lab, SL_KEY_UP);
    assert_true(lab.s.rot_x == 355.0f);
    for (int i = 0; i < 72; i++)
        sl_lab_key(&lab, SL_KEY_RIGHT);
    assert_true(lab.s.rot_y == 355.0f);
    /* A thousand turns stay exact: 5-degree steps are integers in float. */
    for (int i = 0; i < 72000; i++)
        sl_lab_key(&lab, SL_KEY_DOWN);
    assert_true(lab.s.rot_x == 355.0f);
    assert_true(sl_wrap_degrees(-0.0f) == 0.0f);
    assert_true(sl_wrap_degrees(360.0f) == 0.0f);
    /* fmodf(-1e-8) + 360 rounds to 360.0f itself, which is out of range. */
    float w = sl_wrap_degrees(-1e-8f);
    assert_true(w >= 0.0f && w < 360.0f);
    assert_true(sl_wrap_degrees(725.0f) == 5.0f);
    assert_true(sl_wrap_degrees(-725.0f) == 355.0f);
    assert_true(sl_wrap_degrees(INFINITY) == 0.0f);
}

static void p_toggles_polygon_mode(void **state)
{
    (void)state;
    sl_lab lab = fresh();
    sl_lab_key(&lab, 'p');
    assert_true(lab.s.line);
    sl_lab_key(&lab, 'p');
    assert_false(lab.s.line);
}

static void r_resets_picture_keeps_window_choices(void **state)
{
    (void)state;
    sl_lab lab = fresh();
    sl_scene s;
    assert_true(sl_scene_preset("highlight", &s));
    sl_lab_set_scene(&lab, &s);
    lab.ov.hud = false;
    lab.max_depth = 9;
    sl_lab_key(&lab, '3');
    sl_lab_key(&lab, '+');
    sl_lab_key(&lab, 'p');
    sl_lab_key(&lab, SL_KEY_RIGHT);
    sl_lab_key(&lab, SL_KEY_UP);
    lab.s.scene.material.shininess = 3.0f;
    sl_lab_key(&lab, 'r');
    assert_int_equal(lab.s.mode, SL_MODE_FLAT);
    assert_int_equal(lab.s.depth, SL_LAB_DEFAULT_DEPTH);
    assert_false(lab.s.line);
    assert_true(lab.s.rot_x == 0.0f && lab.s.rot_y == 0.0f);
    assert_false(lab.ov.hud);
    assert_int_equal(lab.max_depth, 9);
    assert_string_equal(lab.s.scene.name, "highlight");
    assert_true(lab.s.scene.material.shininess == s.material.shininess);
}

static void h_and_c_toggle_overlays(void **state)
{
    (void)state;
    sl_lab lab = fresh();
    sl_lab_key(&lab, 'h');
    assert_true(lab.ov.help);
    sl_lab_key(&lab, 'h');
    assert_false(lab.ov.help);
    sl_lab_key(&lab, 'c');
    assert_true(lab.ov.compare);
}

static void s_q_esc_ask_the_front_end(void **state)
{
    (void)state;
    sl_lab lab = fresh(), before = lab;
    assert_true(sl_lab_key(&lab, 's').flags & SL_ACT_SAVE);
    assert_true(sl_lab_key(&lab, 'q').flags & SL_ACT_QUIT);
    assert_true(sl_lab_key(&lab, SL_KEY_ESC).flags & SL_ACT_QUIT);
    assert_memory_equal(&lab, &before, sizeof lab);
}

/* Unbound keys change nothing in the picture or the overlays; a key a
 * person can type is named once, "no key `: h lists the keys", then
 * passes quietly (codes no keyboard sends stay silent). */
static void unknown_keys_change_nothing(void **state)
{
    (void)state;
    const int keys[] = {'`', '~', '|', '\\', '^', 0, 1, 300, -5, 1000000};
    const bool named[] = {true, true, true, true, true, false, false, false, false, false};
    sl_lab lab = fresh(), before = lab;
    for (int round = 0; round < 2; round++)
        for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
            sl_action a = sl_lab_key(&lab, keys[i]);
            assert_int_equal(a.flags, SL_ACT_NONE);
            if (round == 0 && named[i]) {
                char want[64];
                snprintf(want, sizeof want, "no key %c: h lists the keys", keys[i]);
                assert_non_null(a.message);
                assert_string_equal(a.message, want);
            } else {
                assert_null(a.message);
            }
        }
    assert_memory_equal(&lab.s, &before.s, sizeof lab.s);
    assert_memory_equal(&lab.ov, &before.ov, sizeof lab.ov);
    /* Named keys: <space> as --keys spells it; r keeps what was told. */
    assert_string_equal(sl_lab_key(&lab, ' ').message, "no key <space>: h lists the keys");
    (void)sl_lab_key(&lab, 'r');
    assert_null(sl_lab_key(&lab, ' ').message);
}

/* The compare view shows neither the error figures nor the GL calls: e
 * and g did nothing there and said nothing.  They toggle as ever and say
 * when what they turned on will show. */
static void compare_view_g_and_e_say_why(void **state)
{
    (void)state;
    sl_lab lab = fresh();
    assert_null(sl_lab_key(&lab, 'e').message); /* one picture: the figures show */
    (void)sl_lab_key(&lab, 'e');
    (void)sl_lab_key(&lab, 'c');
    assert_true(lab.ov.compare);
    sl_action a = sl_lab_key(&lab, 'e');
    assert_true(lab.ov.error_hud);
    assert_non_null(strstr(a.message, "shown when c leaves the compare view"));
    a = sl_lab_key(&lab, 'g');
    assert_true(lab.ov.glcalls);
    assert_non_null(strstr(a.message, "GL-call panel on"));
    assert_non_null(strstr(a.message, "shown when c leaves the compare view"));
    assert_string_equal(sl_lab_key(&lab, 'g').message, "GL-call panel off");
    assert_string_equal(sl_lab_key(&lab, 'e').message, "error figures off");
    (void)sl_lab_key(&lab, 'c');
    assert_null(sl_lab_key(&lab, 'g').message);
}

static void mode_names_round_trip(void **state)
{
    (void)state;
    for (int i = 0; i < SL_MODE_COUNT; i++) {
        sl_mode m;
        assert_true(sl_mode_parse(sl_mode_name((sl_mode)i), &m));
        assert_int_equal(m, i);
        char list[SL_MODE_LIST_MAX];
        assert_non_null(strstr(sl_mode_list(list, sizeof list), sl_mode_name((sl_mode)i)));
    }
    sl_mode m;
    assert_false(sl_mode_parse("Flat", &m));
    assert_false(sl_mode_parse("", &m));
}

static void keys_parse_sequences(void **state)
{
    (void)state;
    int k[16];
    char err[256];
    int n = sl_keys_parse("3+<left><down>p<lt>", k, 16, err, sizeof err);
    assert_int_equal(n, 6);
    assert_int_equal(k[0], '3');
    assert_int_equal(k[1], '+');
    assert_int_equal(k[2], SL_KEY_LEFT);
    assert_int_equal(k[3], SL_KEY_DOWN);
    assert_int_equal(k[4], 'p');
    assert_int_equal(k[5], '<');
    assert_int_equal(sl_keys_parse("", k, 16, err, sizeof err), 0);
    assert_int_equal(sl_keys_parse("<esc><space><up><right>", k, 16, err, sizeof err), 4);
    assert_int_equal(k[0], SL_KEY_ESC);
}

static void keys_parse_rejects_bad_names(void **state)
{
    (void)state;
    int k[4];
    char err[256];
    assert_int_equal(sl_keys_parse("3<lfet>", k, 4, err, sizeof err), -1);
    assert_non_null(strstr(err, "<lfet>"));
    assert_int_equal(sl_keys_parse("<left", k, 4, err, sizeof err), -1);
    assert_non_null(strstr(err, "<left"));
    assert_int_equal(sl_keys_parse("a\tb", k, 4, err, sizeof err), -1);
    assert_non_null(strstr(err, "0x09"));
    assert_int_equal(sl_keys_parse("12345", k, 4, err, sizeof err), -1);
    assert_non_null(strstr(err, "more than 4"));
}

static const struct CMUnitTest lab_tests[] = {
    cmocka_unit_test(init_state),
    cmocka_unit_test(mode_keys),
    cmocka_unit_test(m_cycles_every_mode),
    cmocka_unit_test(per_pixel_keys_refuse_a_scene_without_a_sphere),
    cmocka_unit_test(depth_clamps_at_both_ends),
    cmocka_unit_test(arrows_rotate_by_5_degrees),
    cmocka_unit_test(angles_wrap_around),
    cmocka_unit_test(p_toggles_polygon_mode),
    cmocka_unit_test(r_resets_picture_keeps_window_choices),
    cmocka_unit_test(h_and_c_toggle_overlays),
    cmocka_unit_test(s_q_esc_ask_the_front_end),
    cmocka_unit_test(unknown_keys_change_nothing),
    cmocka_unit_test(compare_view_g_and_e_say_why),
    cmocka_unit_test(mode_names_round_trip),
    cmocka_unit_test(keys_parse_sequences),
    cmocka_unit_test(keys_parse_rejects_bad_names),
};

SL_TEST_MAIN(lab_tests)
