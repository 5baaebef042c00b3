/* test_scene.c - GL's defaults, the presets and validation. */
#include "sl_test.h"

#include <math.h>

#include "core/scene/scene.h"
#include "core/formats/state_file.h"

static void gl_defaults_match_the_spec(void **state)
{
    (void)state;
    sl_scene s;
    sl_scene_gl_defaults(&s);
    assert_true(s.lighting);
    assert_true(s.model_ambient[0] == 0.2f && s.model_ambient[3] == 1.0f);
    assert_true(s.material.ambient[0] == 0.2f && s.material.diffuse[0] == 0.8f);
    assert_true(s.material.specular[0] == 0.0f && s.material.shininess == 0.0f);
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &s.lights[i];
        assert_false(l->enabled);
        assert_true(l->position[2] == 1.0f && l->position[3] == 0.0f);
        assert_true(l->spot_direction[2] == -1.0f && l->spot_cutoff == 180.0f);
        assert_true(l->attenuation[0] == 1.0f && l->attenuation[1] == 0.0f);
        /* Only light 0 starts white (OpenGL 2.1 table 6.9). */
        float white = i == 0 ? 1.0f : 0.0f;
        assert_true(l->diffuse[0] == white && l->specular[1] == white);
        assert_true(l->diffuse[3] == 1.0f);
    }
    assert_true(s.scale[0] == 1.0f && s.scale[2] == 1.0f);
}

/* docs/design.md's default scene: slides 66-67 exactly. */
static void lecture_preset_is_slides_66_67(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("lecture", &s));
    const sl_light *l = &s.lights[0];
    assert_true(l->enabled);
    const float amb[4] = {0.2f, 0.2f, 0.2f, 1.0f}, dif[4] = {1, 1, 1, 1}, spe[4] = {0, 0, 0, 1};
    assert_memory_equal(l->ambient, amb, sizeof amb);
    assert_memory_equal(l->diffuse, dif, sizeof dif);
    assert_memory_equal(l->specular, spe, sizeof spe);
    const float pos[4] = {0, 0, 1, 0};
    assert_memory_equal(l->position, pos, sizeof pos);
    const float mat[4] = {0.8f, 0.6f, 0.4f, 1.0f};
    assert_memory_equal(s.material.ambient, mat, sizeof mat);
    assert_memory_equal(s.material.diffuse, mat, sizeof mat);
    assert_memory_equal(s.material.specular, spe, sizeof spe);
    assert_true(s.material.shininess == 20.0f);
    assert_memory_equal(s.model_ambient, amb, sizeof amb);
    for (int i = 1; i < SL_MAX_LIGHTS; i++)
        assert_false(s.lights[i].enabled);
}

/* Slide 5 sets GL_AMBIENT twice; the preset takes slide 26's reading. */
static void slide4_preset_fixes_the_double_ambient(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("slide4", &s));
    const float mat[4] = {0.1f, 0.5f, 0.8f, 1.0f};
    assert_memory_equal(s.material.diffuse, mat, sizeof mat);
    assert_memory_equal(s.material.ambient, mat, sizeof mat);
    const float pos[4] = {-1, 1, -1, 0};
    assert_memory_equal(s.lights[0].position, pos, sizeof pos);
    assert_true(s.lights[0].specular[0] == 1.0f && s.material.shininess == 5.0f);
}

static void every_preset_is_valid_and_named(void **state)
{
    (void)state;
    assert_true(sl_scene_preset_count() >= 3);
    char list[512];
    sl_scene_preset_list(list, sizeof list);
    for (int i = 0; i < sl_scene_preset_count(); i++) {
        sl_scene s;
        char err[256];
        const char *name = sl_scene_preset_name(i);
        assert_non_null(name);
        assert_non_null(sl_scene_preset_summary(i));
        assert_true(sl_scene_preset(name, &s));
        assert_string_equal(s.name, name);
        if (!sl_scene_validate(&s, err, sizeof err))
            fail_msg("preset %s: %s", name, err);
        assert_non_null(strstr(list, name));
    }
    assert_null(sl_scene_preset_name(-1));
    assert_null(sl_scene_preset_name(sl_scene_preset_count()));
}

static void unknown_scene_names_the_value(void **state)
{
    (void)state;
    sl_scene s;
    char err[512];
    assert_false(sl_scene_resolve("no-such-scene-x", &s, err, sizeof err));
    assert_non_null(strstr(err, "no-such-scene-x"));
    assert_non_null(strstr(err, "lecture"));
}

static void expect_invalid(sl_scene *s, const char *needle)
{
    char err[256] = "";
    assert_false(sl_scene_validate(s, err, sizeof err));
    if (!strstr(err, needle))
        fail_msg("message '%s' lacks '%s'", err, needle);
}

static void validate_rejects_gl_invalid_values(void **state)
{
    (void)state;
    sl_scene base, s;
    sl_scene_preset("lecture", &base);
    char err[256];
    assert_true(sl_scene_validate(&base, err, sizeof err));

    s = base; s.lights[0].spot_cutoff = 90.5f; expect_invalid(&s, "spot_cutoff 90.5");
    s = base; s.lights[0].spot_cutoff = -1.0f; expect_invalid(&s, "spot_cutoff -1");
    s = base; s.lights[0].spot_cutoff = 179.0f; expect_invalid(&s, "expected 0 to 90, or 180");
    s = base; s.lights[0].spot_cutoff = 90.0f; assert_true(sl_scene_validate(&s, err, sizeof err));
    s = base; s.lights[0].spot_cutoff = 0.0f; assert_true(sl_scene_validate(&s, err, sizeof err));
    s = base; s.lights[0].spot_exponent = 128.5f; expect_invalid(&s, "spot_exponent");
    s = base; s.lights[0].spot_exponent = 128.0f; assert_true(sl_scene_validate(&s, err, sizeof err));
    s = base; s.material.shininess = -0.5f; expect_invalid(&s, "shininess -0.5");
    s = base; s.material.shininess = 129.0f; expect_invalid(&s, "expected 0 to 128");
    s = base; s.lights[0].attenuation[1] = -0.1f; expect_invalid(&s, "attenuation factor 1");
    s = base; s.lights[0].attenuation[0] = 0.0f; expect_invalid(&s, "0 0 0");
    s = base; s.lights[0].attenuation[0] = 0.0f; s.lights[0].attenuation[2] = 1e-30f;
    assert_true(sl_scene_validate(&s, err, sizeof err));
    s = base; s.lights[0].spot_cutoff = 45.0f; memset(s.lights[0].spot_direction, 0, 12);
    expect_invalid(&s, "spot_direction is zero");
    s = base; s.lights[0].position[1] = NAN; expect_invalid(&s, "light0 position");
    s = base; s.material.diffuse[2] = INFINITY; expect_invalid(&s, "material");
    s = base; s.lights[3].enabled = true; s.lights[3].spot_cutoff = 100.0f; expect_invalid(&s, "light3");
}

/* A light that is off is not checked: GL never sees its values. */
static void validate_ignores_lights_that_are_off(void **state)
{
    (void)state;
    sl_scene s;
    sl_scene_preset("lecture", &s);
    s.lights[5].spot_cutoff = 100.0f;
    s.lights[5].attenuation[0] = 0.0f;
    char err[256];
    assert_true(sl_scene_validate(&s, err, sizeof err));
}

static const struct CMUnitTest scene_tests[] = {
    cmocka_unit_test(gl_defaults_match_the_spec),
    cmocka_unit_test(lecture_preset_is_slides_66_67),
    cmocka_unit_test(slide4_preset_fixes_the_double_ambient),
    cmocka_unit_test(every_preset_is_valid_and_named),
    cmocka_unit_test(unknown_scene_names_the_value),
    cmocka_unit_test(validate_rejects_gl_invalid_values),
    cmocka_unit_test(validate_ignores_lights_that_are_off),
};

SL_TEST_MAIN(scene_tests)
