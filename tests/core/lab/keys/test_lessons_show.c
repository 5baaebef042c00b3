/*
 * test_lessons_show - keys whose lesson cannot show in the scene say why
 * or pick what shows it: C's local-viewer pair without a highlight, and W's
 * two-sided lighting under a light on the view axis (a solid egg).
 */
#include <string.h>

#include "core/lab/keys/lab_lights.h"
#include "core/lab/lab.h"
#include "core/lab/plate.h"
#include "core/scene/materials.h"
#include "sl_test.h"
#include "lab_keys_helpers.h"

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

/* The plate under the lecture's light showed chrome and silver as matte
 * grey, and with default flags drew flat 20-face icosahedra. */
static void plate_lights_the_metals_on_smooth_spheres(void **state)
{
    (void)state;
    sl_lab lab = lab_in("lecture");
    int chrome = sl_material_find("chrome");
    assert_true(chrome >= 0);
    sl_scene s;
    sl_frame f = sl_plate_frame(&lab, chrome, &s);
    assert_ptr_equal(f.scene, &s);
    assert_true(sl_plate_borrows_light(&lab));
    assert_true(sl_lights_have_specular(&s));
    assert_memory_equal(&s.material, &sl_material_at(chrome)->material, sizeof s.material);
    assert_true(f.depth >= SL_PLATE_MIN_DEPTH);
    sl_frame_counts c = sl_frame_count(&f);
    assert_true(c.triangles >= 20u * 64u); /* subdivided, not the 20 faces */
    assert_non_null(strstr(press(&lab, "P"), "under the highlight scene's light"));
    /* A scene with a highlight keeps its own light, and a deeper depth. */
    lab = lab_in("highlight");
    lab.s.mode = SL_MODE_SUBDIVIDE;
    lab.s.depth = 5;
    f = sl_plate_frame(&lab, chrome, &s);
    assert_false(sl_plate_borrows_light(&lab));
    assert_memory_equal(s.lights, lab.s.scene.lights, sizeof s.lights);
    assert_int_equal(f.depth, 5);
    assert_string_equal(press(&lab, "P"), "the material plate: a click picks a material, P returns");
}

static const struct CMUnitTest lessons_show_tests[] = {
    cmocka_unit_test(local_viewer_pair_says_when_there_is_no_highlight),
    cmocka_unit_test(two_sided_cut_moves_a_light_on_the_view_axis),
    cmocka_unit_test(plate_lights_the_metals_on_smooth_spheres),
};

SL_TEST_MAIN(lessons_show_tests)
