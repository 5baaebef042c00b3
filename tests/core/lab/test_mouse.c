/* test_mouse.c - the mouse as keys (mouse.h), the keys the window adds
 * (lab_view.h) and --depth auto following the size and the scene. */
#include "sl_test.h"

#include <string.h>

#include "core/lab/lab.h"
#include "core/lab/keys/lab_view.h"
#include "core/lab/mouse.h"
#include "core/lab/keys.h"

static int drag(sl_drag kind, int x0, int y0, int (*path)[2], int n, int *keys, int max)
{
    sl_mouse m;
    memset(&m, 0, sizeof m);
    sl_mouse_press(&m, kind, x0, y0);
    int k = 0;
    for (int i = 0; i < n; i++)
        k += sl_mouse_move(&m, path[i][0], path[i][1], keys + k, max - k);
    sl_mouse_release(&m);
    return k;
}

static int count(const int *keys, int n, int key)
{
    int c = 0;
    for (int i = 0; i < n; i++)
        c += keys[i] == key;
    return c;
}

/* 100 pixels right and 50 down in small steps: 10 Right and 5 Down, the
 * same as one jump; the remainders carry over between events. */
static void left_drag_is_arrow_keys(void **state)
{
    (void)state;
    int keys[256];
    int path[40][2];
    for (int i = 0; i < 40; i++) {
        path[i][0] = 100 + (i + 1) * 100 / 40;
        path[i][1] = 100 + (i + 1) * 50 / 40;
    }
    int n = drag(SL_DRAG_TURN, 100, 100, path, 40, keys, 256);
    assert_int_equal(n, 15);
    assert_int_equal(count(keys, n, SL_KEY_RIGHT), 10);
    assert_int_equal(count(keys, n, SL_KEY_DOWN), 5);
    int jump[1][2] = {{200, 150}};
    assert_int_equal(drag(SL_DRAG_TURN, 100, 100, jump, 1, keys, 256), 15);
    /* 27 pixels left is two steps; 3 more make the third. */
    int back[2][2] = {{73, 100}, {70, 100}};
    n = drag(SL_DRAG_TURN, 100, 100, back, 1, keys, 256);
    assert_int_equal(n, 2);
    assert_int_equal(drag(SL_DRAG_TURN, 100, 100, back, 2, keys, 256), 3);
    assert_int_equal(keys[2], SL_KEY_LEFT);
    /* Up is Up. */
    int up[1][2] = {{100, 80}};
    n = drag(SL_DRAG_TURN, 100, 100, up, 1, keys, 256);
    assert_int_equal(n, 2);
    assert_int_equal(keys[0], SL_KEY_UP);
}

static void shift_drag_is_fine_keys(void **state)
{
    (void)state;
    int keys[64];
    int p[1][2] = {{130, 90}};
    int n = drag(SL_DRAG_TURN_FINE, 100, 100, p, 1, keys, 64);
    assert_int_equal(n, 4);
    assert_int_equal(count(keys, n, SL_KEY_CTRL_RIGHT), 3);
    assert_int_equal(count(keys, n, SL_KEY_CTRL_UP), 1);
}

static void right_drag_moves_the_light(void **state)
{
    (void)state;
    int keys[64];
    int p[1][2] = {{50, 130}};
    int n = drag(SL_DRAG_LIGHT, 100, 100, p, 1, keys, 64);
    assert_int_equal(count(keys, n, SL_KEY_SHIFT_LEFT), 5);
    assert_int_equal(count(keys, n, SL_KEY_SHIFT_DOWN), 3);
    assert_int_equal(n, 8);
}

/* The middle button orbits the camera with its keys: right is [, down
 * is }; without a drag nothing is sent. */
static void middle_drag_orbits_the_camera(void **state)
{
    (void)state;
    int keys[64];
    int p[1][2] = {{130, 80}};
    int n = drag(SL_DRAG_ORBIT, 100, 100, p, 1, keys, 64);
    assert_int_equal(count(keys, n, '['), 3);
    assert_int_equal(count(keys, n, '{'), 2);
    assert_int_equal(n, 5);
    sl_mouse m;
    memset(&m, 0, sizeof m);
    assert_int_equal(sl_mouse_move(&m, 500, 500, keys, 64), 0);
}

/* A jump of the whole screen sends a bounded burst, and keeps the rest. */
static void a_long_jump_is_bounded(void **state)
{
    (void)state;
    int keys[SL_MOUSE_MAX_KEYS * 2];
    sl_mouse m;
    memset(&m, 0, sizeof m);
    sl_mouse_press(&m, SL_DRAG_TURN, 0, 0);
    int n = sl_mouse_move(&m, 100000, 0, keys, SL_MOUSE_MAX_KEYS * 2);
    assert_int_equal(n, SL_MOUSE_MAX_KEYS);
    assert_true(m.acc_x > 0);
}

static void wheel_is_plus_and_minus(void **state)
{
    (void)state;
    assert_int_equal(sl_mouse_wheel_key(1), '+');
    assert_int_equal(sl_mouse_wheel_key(-1), '-');
}

/* Ctrl+arrows turn 1 degree, and the same state as 5 of them is one arrow. */
static void fine_turn_keys(void **state)
{
    (void)state;
    sl_lab a, b;
    sl_lab_init(&a);
    sl_lab_init(&b);
    for (int i = 0; i < 5; i++)
        sl_lab_key(&a, SL_KEY_CTRL_RIGHT);
    sl_lab_key(&b, SL_KEY_RIGHT);
    assert_true(a.s.rot_y == b.s.rot_y);
    sl_lab_key(&a, SL_KEY_CTRL_UP);
    assert_true(a.s.rot_x == 359.0f);
    sl_lab_key(&a, SL_KEY_CTRL_DOWN);
    sl_lab_key(&a, SL_KEY_CTRL_LEFT);
    assert_true(a.s.rot_x == 0.0f && a.s.rot_y == 4.0f);
    int keys[8];
    char err[256];
    assert_int_equal(sl_keys_parse("<c-left><c-right><c-up><c-down>>", keys, 8, err, sizeof err),
                     5);
    assert_int_equal(keys[0], SL_KEY_CTRL_LEFT);
    assert_int_equal(keys[3], SL_KEY_CTRL_DOWN);
    assert_int_equal(keys[4], '>');
    /* And back: the window's trace names each key as --keys spells it. */
    char buf[16];
    assert_string_equal(sl_keys_name(SL_KEY_CTRL_LEFT, buf, sizeof buf), "<c-left>");
    assert_string_equal(sl_keys_name('>', buf, sizeof buf), "<gt>");
    assert_string_equal(sl_keys_name('<', buf, sizeof buf), "<lt>");
    assert_string_equal(sl_keys_name('t', buf, sizeof buf), "t");
    assert_null(sl_keys_name(0x7f, buf, sizeof buf));
    for (int k = 0; k < 600; k++) {
        int back[2];
        char err[256];
        if (!sl_keys_name(k, buf, sizeof buf))
            continue;
        assert_int_equal(sl_keys_parse(buf, back, 2, err, sizeof err), 1);
        assert_int_equal(back[0], k);
    }
}

/* > walks 1, 2, 3, 4, then back to the window's; r keeps it (an overlay). */
static void text_scale_key_cycles(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    assert_int_equal(lab.ov.text_scale, 0);
    for (int want = 1; want <= 4; want++) {
        sl_action a = sl_lab_key(&lab, '>');
        assert_int_equal(lab.ov.text_scale, want);
        assert_non_null(a.message);
    }
    sl_lab_key(&lab, 'r');
    assert_int_equal(lab.ov.text_scale, 4);
    sl_lab_key(&lab, '>');
    assert_int_equal(lab.ov.text_scale, 0);
}

/* --depth auto picks again for a new size and after a scene key; + stops
 * it, r starts it again. */
static void depth_auto_follows(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_depth_follow f = {true, true, ""};
    sl_depth_choice small, big;
    sl_depth_auto(100, 100, &lab.s.scene, 12, &small);
    sl_depth_auto(1500, 1500, &lab.s.scene, 12, &big);
    assert_true(big.depth > small.depth);
    sl_depth_follow_update(&f, &lab, -1, 100, 100);
    assert_int_equal(lab.s.depth, small.depth);
    assert_true(sl_depth_follow_update(&f, &lab, -1, 1500, 1500));
    assert_int_equal(lab.s.depth, big.depth);
    assert_non_null(strstr(f.reason, "depth"));
    /* A scene key: the highlight scene needs more than the lecture's. */
    sl_scene hi;
    assert_true(sl_scene_preset("highlight", &hi));
    sl_depth_choice hc;
    sl_depth_auto(600, 600, &hi, 12, &hc);
    sl_depth_follow_update(&f, &lab, -1, 600, 600);
    lab.s.scene = hi;
    sl_depth_follow_update(&f, &lab, 't', 600, 600);
    assert_int_equal(lab.s.depth, hc.depth);
    /* + takes over. */
    sl_lab_key(&lab, '+');
    int d = lab.s.depth;
    sl_depth_follow_update(&f, &lab, '+', 600, 600);
    assert_false(f.on);
    assert_false(sl_depth_follow_update(&f, &lab, -1, 100, 100));
    assert_int_equal(lab.s.depth, d);
    /* r: back to the start, following again. */
    sl_lab_key(&lab, 'r');
    sl_depth_follow_update(&f, &lab, 'r', 100, 100);
    assert_true(f.on);
    assert_int_equal(lab.s.depth, small.depth);
    /* Without --depth auto nothing follows. */
    sl_depth_follow off = {false, false, ""};
    lab.s.depth = 3;
    assert_false(sl_depth_follow_update(&off, &lab, -1, 1500, 1500));
    assert_int_equal(lab.s.depth, 3);
}

static const struct CMUnitTest mouse_tests[] = {
    cmocka_unit_test(left_drag_is_arrow_keys),
    cmocka_unit_test(shift_drag_is_fine_keys),
    cmocka_unit_test(right_drag_moves_the_light),
    cmocka_unit_test(middle_drag_orbits_the_camera),
    cmocka_unit_test(a_long_jump_is_bounded),
    cmocka_unit_test(wheel_is_plus_and_minus),
    cmocka_unit_test(fine_turn_keys),
    cmocka_unit_test(text_scale_key_cycles),
    cmocka_unit_test(depth_auto_follows),
};

SL_TEST_MAIN(mouse_tests)
