/*
 * test_light_named - the selected light's keys (y Y u U b B k w J) name
 * the light they change in every message, the HUD names the selection,
 * a directional light is never called a point light, and a light's
 * position in the HUD names its frame with the panel's digits.
 */
#include <stdio.h>
#include <string.h>

#include "core/lab/lab.h"
#include "core/scene/camera.h"
#include "core/ui/hud.h"
#include "core/ui/keepout.h"
#include "sl_test.h"
#include "lab_keys_helpers.h"

static bool hud_has(const sl_lab *lab, const char *want)
{
    sl_hud_item h[SL_HUD_ITEMS_MAX];
    int n = sl_hud_items(lab, NULL, h, SL_HUD_ITEMS_MAX);
    for (int i = 0; i < n; i++)
        if (strcmp(h[i].line.text, want) == 0)
            return true;
    for (int i = 0; i < n; i++)
        print_message("  hud: '%s'\n", h[i].line.text);
    return false;
}

/* The new user's run: --scene point, l l l, j j J, y changed black light
 * 2 while the picture stayed the same, and nothing said so. */
static void a_black_light_is_named_as_black(void **state)
{
    (void)state;
    sl_lab lab = lab_in("point");
    assert_true(hud_has(&lab, "selected light 0 (j): point, on"));
    press(&lab, "lll");
    const char *m = press(&lab, "jj");
    /* GL's lights 1-7 start directional, (0, 0, 1, 0), and black. */
    assert_string_equal(m, "light 2 (directional): selected (j), off: J y u b k w change it");
    assert_true(hud_has(&lab, "selected light 2 (j): directional, off, black"));
    m = press(&lab, "J");
    assert_non_null(strstr(m, "light 2 (directional): glEnable(GL_LIGHT2): on, but its colours "
                              "are GL's black"));
    assert_true(hud_has(&lab, "selected light 2 (j): directional, on, black"));
    m = press(&lab, "Y");
    assert_string_equal(m, "light 2 (directional): cutoff 90 changed, but its colours are GL's "
                           "black: g shows its numbers, Tab and Up raise them");
    /* Light 0, the spot-edge set-up's (l l l from point): the same key
     * says what the cone does. */
    press(&lab, "jjjjjj");
    assert_int_equal(lab.s.light_sel, 0);
    m = press(&lab, "Y");
    assert_string_equal(m, "light 0 (spot): GL_SPOT_CUTOFF 7: light outside the cone is cut "
                           "off (slides 13, 24)");
}

/* Every key of the selected light, on every light, names it. */
static void every_light_key_names_its_light(void **state)
{
    (void)state;
    sl_lab lab = lab_in("two-lights");
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        char want[32];
        snprintf(want, sizeof want, "light %d (", i);
        for (const char *k = "JyYuUbBkwJ"; *k; k++) {
            const char *m = sl_lab_key(&lab, *k).message;
            assert_non_null(m);
            if (strncmp(m, want, strlen(want)) != 0)
                fail_msg("light %d, key %c: '%s'", i, *k, m);
        }
        const char *m = sl_lab_key(&lab, 'j').message;
        snprintf(want, sizeof want, "light %d (", (i + 1) % SL_MAX_LIGHTS);
        assert_int_equal(strncmp(m, want, strlen(want)), 0);
    }
}

/* y on a directional light: its cone holds the whole sphere or none of
 * it (spec 2.14.1, w = 0), and at 180 it is still directional. */
static void y_on_a_directional_light_never_says_point(void **state)
{
    (void)state;
    sl_lab lab = lab_in("directional");
    assert_true(lab.s.scene.lights[0].position[3] == 0.0f);
    const char *keys = "yYYYYyyyyyyyyyyyyyyyuuUb";
    for (const char *k = keys; *k; k++) {
        const char *m = sl_lab_key(&lab, *k).message;
        assert_non_null(m);
        if (strncmp(m, "light 0 (directional): ", 23) != 0 || strstr(m, "point light") ||
            strstr(m, "point source"))
            fail_msg("key %c on the directional light: '%s'", *k, m);
    }
    assert_true(lab.s.scene.lights[0].spot_cutoff == 180.0f);
    const char *m = press(&lab, "y");
    assert_string_equal(m, "light 0 (directional): cutoff 180 already: no cone, parallel rays");
    m = press(&lab, "Y");
    assert_non_null(strstr(m, "whole sphere is inside the cone or not"));
    /* A point light's cone opened to 180 is a point source again. */
    m = press(&lab, "wy");
    assert_string_equal(m, "light 0 (point): GL_SPOT_CUTOFF 180: no cone, the spotlight is a "
                           "point source (slide 13)");
}

/* After an orbit the HUD named the drawn position with six digits,
 * "(-1.36603, 1, 0.366025)", for a light set at (-1, 1, 1): now the
 * numbers as set, the panel's digits, and the frame they are in. */
static void a_light_outside_the_view_is_named_as_set(void **state)
{
    (void)state;
    sl_lab lab = lab_in("point");
    sl_light *l = &lab.s.scene.lights[0];
    const float at[4] = {-3.0f, 1.0f, 1.25f, 1.0f};
    memcpy(l->position, at, sizeof at);
    sl_camera c = lab.s.camera;
    c.yaw = 30.0f;
    sl_light drawn;
    sl_light_as_drawn(&c, 0.0f, 0.0f, l, &drawn);
    assert_true(drawn.position[0] != at[0]); /* the orbit moved what is drawn */
    char note[160];
    sl_box cell = sl_box_make(0, 0, 600, 600);
    assert_true(sl_marker_note(&c, &drawn, l, 0, cell, note, sizeof note));
    assert_string_equal(note, "light 0 at (-3.0, 1.0, 1.25) world: outside the view");
    l->frame = SL_LIGHT_FRAME_EYE;
    sl_light_as_drawn(&c, 0.0f, 0.0f, l, &drawn);
    assert_true(sl_marker_note(&c, &drawn, l, 0, cell, note, sizeof note));
    assert_string_equal(note, "light 0 at (-3.0, 1.0, 1.25) eye: outside the view");
    /* w = 2: the point the panel's four numbers stand for. */
    const float half[4] = {-6.0f, 2.0f, 2.5f, 2.0f};
    memcpy(l->position, half, sizeof half);
    l->frame = SL_LIGHT_FRAME_WORLD;
    sl_light_as_drawn(&c, 0.0f, 0.0f, l, &drawn);
    assert_true(sl_marker_note(&c, &drawn, l, 0, cell, note, sizeof note));
    assert_string_equal(note, "light 0 at (-3.0, 1.0, 1.25) world: outside the view");
}

static const struct CMUnitTest light_named_tests[] = {
    cmocka_unit_test(a_black_light_is_named_as_black),
    cmocka_unit_test(every_light_key_names_its_light),
    cmocka_unit_test(y_on_a_directional_light_never_says_point),
    cmocka_unit_test(a_light_outside_the_view_is_named_as_set),
};

SL_TEST_MAIN(light_named_tests)
