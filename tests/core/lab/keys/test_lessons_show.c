/*
 * test_lessons_show - keys whose lesson cannot show in the scene say why
 * or pick what shows it: C's local-viewer pair without a highlight, and W's
 * two-sided lighting under a light on the view axis (a solid egg).
 */
#include <string.h>

#include "core/lab/lab.h"
#include "sl_test.h"

static sl_lab lab_in(const char *preset)
{
    sl_lab lab;
    sl_lab_init(&lab);
    sl_scene s;
    assert_true(sl_scene_preset(preset, &s));
    sl_lab_set_scene(&lab, &s);
    return lab;
}

static const char *press(sl_lab *lab, const char *keys)
{
    const char *m = NULL;
    for (const char *k = keys; *k; k++)
        m = sl_lab_key(lab, *k).message;
    return m;
}

/* The lecture's scene has no specular at all (slides 66-67): the local
 * viewer's two cells were the same picture and nothing said so. */
static void local_viewer_pair_says_when_there_is_no_highlight(void **state)
{
    (void)state;
    sl_lab lab = lab_in("lecture");
    const char *m = press(&lab, "CC");
    assert_int_equal(lab.ov.compare_set, SL_COMPARE_VIEWER);
    assert_string_equal(m, "compare: the local viewer off and on look alike here: no specular "
                           "light or material (slides 66-67): x raises the light's and t "
                           "picks a shiny material, or use the highlight scene");
    /* A shiny material under the lecture's black specular light: x. */
    lab.s.scene.material.specular[0] = 0.5f;
    m = press(&lab, "CCCC");
    assert_int_equal(lab.ov.compare_set, SL_COMPARE_VIEWER);
    assert_string_equal(m, "compare: the local viewer off and on look alike here: no specular "
                           "light: press x, or use the highlight scene");
    /* x raises light 0's specular: the lesson shows, the usual words. */
    press(&lab, "xxxx");
    m = press(&lab, "CCCC");
    assert_string_equal(m, "compare: the local viewer off and on, the eye 6 units away (slide "
                           "7's v)");
    lab = lab_in("highlight");
    m = press(&lab, "CC");
    assert_null(strstr(m, "alike"));
}

/* W W under the lecture's light (0, 0, 1, 0): the reversed inner normals
 * face it as the outer ones do, a solid egg.  Light 0 moves off the axis;
 * a light already off it stays. */
static void two_sided_cut_moves_a_light_on_the_view_axis(void **state)
{
    (void)state;
    sl_lab lab = lab_in("lecture");
    const char *m = press(&lab, "W");
    assert_true(lab.s.scene.clip && !lab.s.scene.two_side);
    m = press(&lab, "W");
    assert_true(lab.s.scene.clip && lab.s.scene.two_side);
    const float *p = lab.s.scene.lights[0].position;
    assert_true(p[0] == -1.0f && p[1] == 1.0f && p[2] == 1.0f && p[3] == 0.0f);
    assert_non_null(strstr(m, "light 0 moved to (-1, 1, 1, 0)"));
    press(&lab, "r");
    assert_true(lab.s.scene.lights[0].position[0] == 0.0f);

    lab = lab_in("highlight");
    float before[4];
    memcpy(before, lab.s.scene.lights[0].position, sizeof before);
    m = press(&lab, "WW");
    assert_true(lab.s.scene.two_side);
    assert_memory_equal(lab.s.scene.lights[0].position, before, sizeof before);
    assert_null(strstr(m, "moved"));
}

static const struct CMUnitTest lessons_show_tests[] = {
    cmocka_unit_test(local_viewer_pair_says_when_there_is_no_highlight),
    cmocka_unit_test(two_sided_cut_moves_a_light_on_the_view_axis),
};

SL_TEST_MAIN(lessons_show_tests)
