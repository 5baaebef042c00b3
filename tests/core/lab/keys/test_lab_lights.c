/* test_lab_lights.c - the light and material keys: what each does, that repeated
 * presses stay inside GL's valid ranges, and that no key sequence reaches
 * a scene sl_scene_validate refuses. */
#include "sl_test.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "core/image/golden.h"
#include "platform/headless.h"
#include "core/lab/lab.h"
#include "gl/lab_frame.h"
#include "core/scene/materials.h"
#include "core/scene/scene.h"
#include "core/lab/keys.h"

static void press(sl_lab *lab, int key, int times)
{
    for (int i = 0; i < times; i++)
        (void)sl_lab_key(lab, key);
}

static void assert_valid(const sl_lab *lab)
{
    char err[256];
    if (!sl_scene_validate(&lab->s.scene, err, sizeof err))
        fail_msg("%s", err);
}

static void l_cycles_light_types_and_keeps_material(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_material before = lab.s.scene.material;
    sl_action a = sl_lab_key(&lab, 'l');
    assert_true(a.flags & SL_ACT_REDRAW);
    assert_non_null(a.message);
    /* The lecture's set-up is shown already: the first l moves on. */
    assert_int_equal(lab.s.light_setup, 1);
    press(&lab, 'l', 1);                  /* ambient, then directional */
    sl_scene want;
    assert_true(sl_scene_preset("directional", &want));
    assert_memory_equal(lab.s.scene.lights, want.lights, sizeof want.lights);
    assert_memory_equal(&lab.s.scene.material, &before, sizeof before);
    /* The directional preset has a material of its own: the name says
     * the lecture's is kept. */
    assert_string_equal(lab.s.scene.name, "light directional, material lecture");
    int seen = 0;
    for (int i = 0; i < 40; i++) {
        (void)sl_lab_key(&lab, 'l');
        seen |= 1 << lab.s.light_setup;
        assert_valid(&lab);
    }
    assert_true(seen >= 0x1ff); /* nine set-ups, all reached, wrapping */
    int at = lab.s.light_setup;
    (void)sl_lab_key(&lab, 'L');
    (void)sl_lab_key(&lab, 'l');
    assert_int_equal(lab.s.light_setup, at);
}

static void t_cycles_the_material_table(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_action a = sl_lab_key(&lab, 'T'); /* backwards from none: the last */
    assert_int_equal(lab.s.material, sl_material_count() - 1);
    assert_string_equal(a.message, sl_material_at(lab.s.material)->name);
    press(&lab, 't', 1); /* wraps to the first */
    assert_int_equal(lab.s.material, 0);
    int brass = sl_material_find("brass");
    assert_true(brass > 0);
    press(&lab, 't', brass);
    assert_memory_equal(&lab.s.scene.material, &sl_material_at(brass)->material, sizeof(sl_material));
    assert_string_equal(lab.s.scene.name, "lecture, brass");
    press(&lab, 'l', 3); /* from the lecture's: ambient, directional, point */
    assert_string_equal(lab.s.scene.name, "point, brass");
    press(&lab, 'r', 1);
    assert_string_equal(lab.s.scene.name, "lecture");
    assert_valid(&lab);
}

static void intensity_keys_step_and_clamp(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab); /* light 0: ambient 0.2, diffuse 1, specular 0 */
    const sl_light *l = &lab.s.scene.lights[0];
    press(&lab, 'a', 1);
    assert_true(fabsf(l->ambient[0] - 0.25f) < 1e-6f && l->ambient[3] == 1.0f);
    press(&lab, 'a', 100);
    assert_true(l->ambient[0] == 1.0f && l->ambient[2] == 1.0f);
    press(&lab, 'A', 100);
    assert_true(l->ambient[0] == 0.0f);
    press(&lab, 'd', 5);
    assert_true(l->diffuse[1] == 1.0f);
    press(&lab, 'D', 2);
    assert_true(fabsf(l->diffuse[1] - 0.9f) < 1e-6f);
    press(&lab, 'D', 100);
    assert_true(l->diffuse[1] == 0.0f);
    press(&lab, 'x', 3);
    assert_true(fabsf(l->specular[0] - 0.15f) < 1e-6f);
    press(&lab, 'x', 100);
    assert_true(l->specular[0] == 1.0f);
    press(&lab, 'X', 100);
    assert_true(l->specular[0] == 0.0f);
    assert_valid(&lab);
}

/* With light 0 off (global ambient only) a/A change the global ambient. */
static void ambient_keys_without_a_light(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    press(&lab, 'l', 1); /* ambient only (the lecture's is shown) */
    assert_false(lab.s.scene.lights[0].enabled);
    float g = lab.s.scene.model_ambient[0];
    sl_action a = sl_lab_key(&lab, 'a');
    assert_non_null(a.message);
    assert_true(fabsf(lab.s.scene.model_ambient[0] - (g + 0.05f)) < 1e-6f);
    a = sl_lab_key(&lab, 'd');
    assert_non_null(a.message); /* says the light is off */
    press(&lab, 'a', 100);
    assert_true(lab.s.scene.model_ambient[1] == 1.0f);
}

/* The picture sl_render_lab draws of the lab, headless, as its hash. */
static uint64_t picture_hash(const sl_lab *lab)
{
    enum { SIZE = 96 };
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    if (!ctx)
        fail_msg("context: %s", err);
    sl_renderer *r = sl_renderer_create();
    assert_non_null(r);
    if (!sl_render_lab(r, lab, SIZE, SIZE, err, sizeof err))
        fail_msg("render: %s", err);
    sl_image img;
    if (!sl_headless_read(ctx, &img, err, sizeof err))
        fail_msg("read: %s", err);
    uint64_t h = sl_image_hash(&img);
    sl_image_free(&img);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    return h;
}

/* The first press of a cycle shows something new: l and t started at the
 * set-up and material already shown, and looked broken.  The picture is
 * compared, not the state: a changed number the picture does not show
 * would pass a comparison of the state. */
static void first_l_and_t_change_the_picture(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    const uint64_t start = picture_hash(&lab);
    /* The comparison sees a key that changes nothing shown: x raises the
     * light's specular, which the lecture's specular-0 material hides. */
    (void)sl_lab_key(&lab, 'x');
    assert_true(picture_hash(&lab) == start);
    const int keys[] = {'l', 't', 'T'};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        sl_lab_init(&lab);
        (void)sl_lab_key(&lab, keys[i]);
        if (picture_hash(&lab) == start)
            fail_msg("the first %c draws the start's picture", keys[i]);
    }
}

/* The scene's name says what the keys made of it, once: t then T is the
 * lecture's own material again (seen: "scene lecture, lecture"). */
static void a_material_and_back_names_the_scene_once(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    (void)sl_lab_key(&lab, 't');
    assert_string_not_equal(lab.s.scene.name, "lecture");
    assert_non_null(strstr(lab.s.scene.name, ", "));
    (void)sl_lab_key(&lab, 'T');
    assert_string_equal(lab.s.scene.name, "lecture");
}

/* Keys that cannot show anything in this scene say why, and what to press. */
static void keys_that_show_nothing_say_why(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab); /* the lecture's material: specular 0 */
    sl_action a = sl_lab_key(&lab, 'x');
    assert_non_null(a.message);
    assert_non_null(strstr(a.message, "specular"));
    a = sl_lab_key(&lab, 'n');
    assert_non_null(a.message);
    assert_non_null(strstr(a.message, "specular"));
    sl_lab_init(&lab);
    press(&lab, 't', 1); /* slide 5's material: white specular */
    a = sl_lab_key(&lab, 'x');
    /* Shown: the key says the new value and no reason. */
    assert_non_null(a.message);
    assert_non_null(strstr(a.message, "GL_SPECULAR"));
    assert_null(strstr(a.message, "no highlight"));
    /* Light 0's diffuse is 1 in the lecture's scene: d cannot raise it,
     * and says so (seen: d changed nothing and said nothing); D lowers
     * it and says to what. */
    sl_lab_init(&lab);
    a = sl_lab_key(&lab, 'd');
    assert_non_null(a.message);
    assert_non_null(strstr(a.message, "GL_DIFFUSE is at 1, the end of the lab's range"));
    a = sl_lab_key(&lab, 'D');
    assert_non_null(a.message);
    assert_string_equal(a.message, "light 0's GL_DIFFUSE 0.95");
    a = sl_lab_key(&lab, 'a');
    assert_non_null(a.message);
    assert_non_null(strstr(a.message, "light 0's GL_AMBIENT 0.25"));
    sl_lab_init(&lab);
    a = sl_lab_key(&lab, '+'); /* flat mode draws the 20 faces */
    assert_non_null(a.message);
    assert_non_null(strstr(a.message, "subdivide"));
    (void)sl_lab_key(&lab, '3');
    a = sl_lab_key(&lab, '+');
    assert_null(a.message);
}

/* Ten steps of 0.05 land on 0.5 exactly, not 0.50000006 (the panel
 * prints the stored float). */
static void intensity_steps_stay_on_the_step(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    lab.s.scene.lights[0].specular[0] = 0.0f;
    press(&lab, 'x', 10);
    assert_true(lab.s.scene.lights[0].specular[0] == 0.5f);
    press(&lab, 'X', 3);
    assert_true(lab.s.scene.lights[0].specular[0] == 0.35f);
    press(&lab, 'a', 7);
    float a = lab.s.scene.lights[0].ambient[0];
    assert_true(a == (float)(round((double)a * 20.0) / 20.0));
}

/* The fan is unlit (slides 33-38): its light keys change nothing and say
 * so, and its name stays (l renamed it to "lecture" and drew the same). */
static void fan_light_keys_say_unlit(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_scene fan;
    assert_true(sl_scene_preset("fan", &fan));
    sl_lab_set_scene(&lab, &fan);
    static const int keys[] = {'l', 'L', 't', 'T', 'a', 'd', 'x', 'n', 'o', SL_KEY_SHIFT_LEFT};
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
        sl_state before = lab.s;
        sl_action a = sl_lab_key(&lab, keys[k]);
        assert_non_null(a.message);
        assert_memory_equal(&lab.s, &before, sizeof before);
    }
    assert_string_equal(lab.s.scene.name, "fan");
}

/* l to the lecture's light in --scene point kept the point scene's
 * material and the HUD said "scene lecture": the name says both. */
static void l_names_the_material_it_kept(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_scene point, lecture;
    assert_true(sl_scene_preset("point", &point));
    assert_true(sl_scene_preset("lecture", &lecture));
    sl_lab_set_scene(&lab, &point);
    int guard = 0;
    while (lab.s.light_setup != 0 && guard++ < 20)
        (void)sl_lab_key(&lab, 'l');
    assert_memory_equal(lab.s.scene.lights, lecture.lights, sizeof lecture.lights);
    assert_memory_equal(&lab.s.scene.material, &point.material, sizeof point.material);
    assert_string_equal(lab.s.scene.name, "light lecture, material point");
    /* Its own material under its own light: the preset's name alone. */
    sl_lab_set_scene(&lab, &lecture);
    lab.s.light_setup = -1;
    press(&lab, 'l', 1);
    press(&lab, 'L', 1);
    assert_string_equal(lab.s.scene.name, "lecture");
    /* A material picked by t is named by t. */
    sl_lab_set_scene(&lab, &point);
    lab.s.light_setup = -1;
    press(&lab, 't', 1);
    press(&lab, 'L', 1);
    assert_non_null(strstr(lab.s.scene.name, ", "));
    assert_null(strstr(lab.s.scene.name, "material"));
}

static void shininess_keys_clamp_to_0_128(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab); /* shininess 20 */
    press(&lab, 'n', 1);
    assert_true(lab.s.scene.material.shininess == 24.0f);
    press(&lab, 'n', 100);
    assert_true(lab.s.scene.material.shininess == 128.0f);
    press(&lab, 'N', 100);
    assert_true(lab.s.scene.material.shininess == 0.0f);
    assert_valid(&lab);
}

static void shift_arrows_move_the_light_within_range(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    press(&lab, 'l', 4); /* point light at (-1,1,1,1) */
    const float *p = lab.s.scene.lights[0].position;
    press(&lab, SL_KEY_SHIFT_RIGHT, 2);
    assert_true(p[0] == -0.5f && p[1] == 1.0f && p[3] == 1.0f);
    press(&lab, SL_KEY_SHIFT_DOWN, 1);
    assert_true(p[1] == 0.75f);
    press(&lab, SL_KEY_SHIFT_UP, 1000);
    assert_true(p[1] == SL_LAB_LIGHT_MOVE_MAX);
    press(&lab, SL_KEY_SHIFT_LEFT, 1000);
    assert_true(p[0] == -SL_LAB_LIGHT_MOVE_MAX);
    assert_valid(&lab);
}

/* A directional light's direction (x, y, 0, 0) must never reach zero. */
static void directional_light_never_loses_its_direction(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    sl_light *l = &lab.s.scene.lights[0];
    l->position[0] = 0.25f;
    l->position[1] = 0.0f;
    l->position[2] = 0.0f;
    l->position[3] = 0.0f;
    sl_action a = sl_lab_key(&lab, SL_KEY_SHIFT_LEFT);
    assert_non_null(a.message);
    assert_true(l->position[0] == 0.25f);
    press(&lab, SL_KEY_SHIFT_UP, 1);
    press(&lab, SL_KEY_SHIFT_LEFT, 1);
    assert_true(l->position[0] == 0.0f && l->position[1] == 0.25f);
}

static void o_cycles_the_normalization_lesson(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    press(&lab, 'o', 2);
    assert_true(lab.s.scene.scale[0] == 0.5f && lab.s.scene.scale[1] == 0.5f);
    assert_int_equal(lab.s.scene.normalize, SL_NORMALIZE_RESCALE);
    press(&lab, 'o', 4);
    assert_true(lab.s.scene.scale[0] == 1.0f && lab.s.scene.scale[1] == 0.5f);
    assert_int_equal(lab.s.scene.normalize, SL_NORMALIZE_ON);
    press(&lab, 'o', 1); /* wraps to no scaling */
    assert_true(lab.s.scene.scale[1] == 1.0f);
    assert_int_equal(lab.s.scene.normalize, SL_NORMALIZE_OFF);
}

static void g_and_z_toggle_and_survive_reset(void **state)
{
    (void)state;
    sl_lab lab;
    sl_lab_init(&lab);
    assert_false(lab.ov.glcalls || lab.ov.gizmo);
    press(&lab, 'g', 1);
    press(&lab, 'z', 1);
    press(&lab, 'n', 3);
    assert_true(lab.ov.glcalls && lab.ov.gizmo);
    press(&lab, 'r', 1);
    assert_true(lab.ov.glcalls && lab.ov.gizmo);
    assert_true(lab.s.scene.material.shininess == 20.0f);
    press(&lab, 'g', 1);
    press(&lab, 'z', 1);
    assert_false(lab.ov.glcalls || lab.ov.gizmo);
}

/* 20 000 seeded random presses of every light and material key: the
 * scene stays valid and every colour in [0,1] after each. */
static void random_presses_stay_valid(void **state)
{
    (void)state;
    static const int keys[] = {'l', 'L', 't', 'T', 'a', 'A', 'd', 'D', 'x', 'X', 'n', 'N', 'o',
                               SL_KEY_SHIFT_LEFT, SL_KEY_SHIFT_RIGHT, SL_KEY_SHIFT_UP,
                               SL_KEY_SHIFT_DOWN, 'g', 'z', 'r'};
    sl_lab lab;
    sl_lab_init(&lab);
    unsigned x = 4u;
    for (int i = 0; i < 20000; i++) {
        x = x * 1664525u + 1013904223u;
        (void)sl_lab_key(&lab, keys[(x >> 16) % (sizeof keys / sizeof keys[0])]);
        assert_valid(&lab);
        for (int k = 0; k < SL_MAX_LIGHTS; k++)
            for (int c = 0; c < 4; c++) {
                const sl_light *l = &lab.s.scene.lights[k];
                assert_true(l->ambient[c] >= 0.0f && l->ambient[c] <= 1.0f);
                assert_true(l->diffuse[c] >= 0.0f && l->diffuse[c] <= 1.0f);
                assert_true(l->specular[c] >= 0.0f && l->specular[c] <= 1.0f);
                assert_true(fabsf(l->position[c]) <= SL_LAB_LIGHT_MOVE_MAX);
            }
        const float *d = lab.s.scene.lights[0].position;
        if (lab.s.scene.lights[0].enabled && d[3] == 0.0f)
            assert_true(d[0] != 0.0f || d[1] != 0.0f || d[2] != 0.0f);
    }
}

static void every_key_is_in_the_help_table(void **state)
{
    (void)state;
    static const int keys[] = {'l', 'L', 't', 'T', 'a', 'A', 'd', 'D', 'x', 'X', 'n', 'N', 'o',
                               SL_KEY_SHIFT_LEFT, SL_KEY_SHIFT_RIGHT, SL_KEY_SHIFT_UP,
                               SL_KEY_SHIFT_DOWN, 'g', 'z'};
    size_t n;
    const sl_key_info *table = sl_lab_keys(&n);
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
        bool found = false;
        for (size_t i = 0; i < n; i++)
            found = found || table[i].key == keys[k];
        if (!found)
            fail_msg("key %d is handled but not in the help table", keys[k]);
        sl_lab lab;
        sl_lab_init(&lab);
        assert_true(sl_lab_key(&lab, keys[k]).flags & SL_ACT_REDRAW);
    }
}

static void keys_names_for_shift_arrows(void **state)
{
    (void)state;
    int codes[8];
    char err[256];
    assert_int_equal(sl_keys_parse("<s-left><s-right><s-up><s-down>lz", codes, 8, err, sizeof err), 6);
    assert_int_equal(codes[0], SL_KEY_SHIFT_LEFT);
    assert_int_equal(codes[1], SL_KEY_SHIFT_RIGHT);
    assert_int_equal(codes[2], SL_KEY_SHIFT_UP);
    assert_int_equal(codes[3], SL_KEY_SHIFT_DOWN);
    assert_int_equal(codes[4], 'l');
    assert_int_equal(sl_keys_parse("<s-middle>", codes, 8, err, sizeof err), -1);
    assert_non_null(strstr(err, "<s-left>"));
}

static const struct CMUnitTest lab_lights_tests[] = {
    cmocka_unit_test(first_l_and_t_change_the_picture),
    cmocka_unit_test(l_names_the_material_it_kept),
    cmocka_unit_test(keys_that_show_nothing_say_why),
    cmocka_unit_test(a_material_and_back_names_the_scene_once),
    cmocka_unit_test(intensity_steps_stay_on_the_step),
    cmocka_unit_test(fan_light_keys_say_unlit),
    cmocka_unit_test(l_cycles_light_types_and_keeps_material),
    cmocka_unit_test(t_cycles_the_material_table),
    cmocka_unit_test(intensity_keys_step_and_clamp),
    cmocka_unit_test(ambient_keys_without_a_light),
    cmocka_unit_test(shininess_keys_clamp_to_0_128),
    cmocka_unit_test(shift_arrows_move_the_light_within_range),
    cmocka_unit_test(directional_light_never_loses_its_direction),
    cmocka_unit_test(o_cycles_the_normalization_lesson),
    cmocka_unit_test(g_and_z_toggle_and_survive_reset),
    cmocka_unit_test(random_presses_stay_valid),
    cmocka_unit_test(every_key_is_in_the_help_table),
    cmocka_unit_test(keys_names_for_shift_arrows),
};

SL_TEST_MAIN(lab_lights_tests)
