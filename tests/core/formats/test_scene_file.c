/* test_scene_file.c - INI scene files: every key read, GL's defaults for
 * keys left out, and one test per kind of bad input (each must
 * name the file, the line, the key and what is allowed).
 *
 * Over 500 lines: one format's keys, and one test per kind of bad input.
 */
#include "sl_test.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/scene/materials.h"
#include "core/scene/scene.h"
#include "core/formats/state_file.h"

static bool load(const char *text, sl_scene *s, char *err, size_t errlen)
{
    return sl_scene_load_text("t.ini", text, strlen(text), s, err, errlen);
}

/* The load must fail with one line "t.ini:LINE: ..." that contains every
 * needle, and must leave the scene it was given alone. */
static void expect_error(const char *text, int line, const char *n1, const char *n2)
{
    sl_scene s, before;
    memset(&s, 0x5a, sizeof s);
    before = s;
    char err[512] = "";
    assert_false(load(text, &s, err, sizeof err));
    char prefix[32];
    snprintf(prefix, sizeof prefix, "t.ini:%d: ", line);
    if (strncmp(err, prefix, strlen(prefix)) != 0)
        fail_msg("expected '%s' at the start of: %s", prefix, err);
    if (n1 && !strstr(err, n1))
        fail_msg("expected '%s' in: %s", n1, err);
    if (n2 && !strstr(err, n2))
        fail_msg("expected '%s' in: %s", n2, err);
    assert_null(strchr(err, '\n'));
    assert_memory_equal(&s, &before, sizeof s);
}

static void f4(const float *v, float a, float b, float c, float d)
{
    assert_true(v[0] == a && v[1] == b && v[2] == c && v[3] == d);
}

/* ---- good files ---- */

static void every_key_is_read(void **state)
{
    (void)state;
    const char *text =
        "; a full scene\n"
        "[model]\n"
        "ambient = 0.1 0.2 0.3 1\n"
        "local_viewer = true\n"
        "two_side = true\n"
        "color_material = ambient_and_diffuse\n"
        "color = 0.5, 0.25, 0.125, 1\n"
        "lighting = true\n"
        "object = sphere\n"
        "scale = 1 0.5 2\n"
        "normalize = rescale\n"
        "shade = smooth\n"
        "[material]\n"
        "ambient = 0.1 0.1 0.1 1\n"
        "diffuse = 0.2 0.3 0.4 1\n"
        "specular = 1 1 1 1\n"
        "emission = 0.05 0 0 1\n"
        "shininess = 64\n"
        "[light3]\n"
        "position = 1 2 3 1\n"
        "ambient = 0.1 0.1 0.1 1\n"
        "diffuse = 0.9 0.8 0.7 1\n"
        "specular = 0.5 0.5 0.5 1\n"
        "spot_direction = 0 0 -1\n"
        "spot_cutoff = 30\n"
        "spot_exponent = 8\n"
        "attenuation = 1 0.5 0.25\n";
    sl_scene s;
    char err[512];
    if (!load(text, &s, err, sizeof err))
        fail_msg("%s", err);
    f4(s.model_ambient, 0.1f, 0.2f, 0.3f, 1.0f);
    assert_true(s.local_viewer && s.two_side && s.lighting);
    assert_int_equal(s.color_material, SL_CM_AMBIENT_AND_DIFFUSE);
    f4(s.color, 0.5f, 0.25f, 0.125f, 1.0f);
    assert_int_equal(s.object, SL_OBJECT_SPHERE);
    assert_true(s.scale[0] == 1.0f && s.scale[1] == 0.5f && s.scale[2] == 2.0f);
    assert_int_equal(s.normalize, SL_NORMALIZE_RESCALE);
    assert_int_equal(s.shade, SL_SHADE_SMOOTH);
    f4(s.material.diffuse, 0.2f, 0.3f, 0.4f, 1.0f);
    f4(s.material.emission, 0.05f, 0.0f, 0.0f, 1.0f);
    assert_true(s.material.shininess == 64.0f);
    const sl_light *l = &s.lights[3];
    assert_true(l->enabled);
    f4(l->position, 1, 2, 3, 1);
    f4(l->diffuse, 0.9f, 0.8f, 0.7f, 1.0f);
    assert_true(l->spot_direction[2] == -1.0f && l->spot_cutoff == 30.0f && l->spot_exponent == 8.0f);
    assert_true(l->attenuation[0] == 1.0f && l->attenuation[1] == 0.5f && l->attenuation[2] == 0.25f);
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        assert_true(s.lights[i].enabled == (i == 3));
    assert_string_equal(s.name, "t");
}

/* A key left out takes GL's value: light 1's colours are black, light 0's
 * white (OpenGL 2.1 table 6.9), the material and model are GL's. */
static void missing_keys_take_gl_defaults(void **state)
{
    (void)state;
    sl_scene s, gl;
    char err[512];
    assert_true(load("[light0]\n[light1]\nposition = 0 1 0 0\n", &s, err, sizeof err));
    sl_scene_gl_defaults(&gl);
    assert_true(s.lights[0].enabled && s.lights[1].enabled && !s.lights[2].enabled);
    f4(s.lights[0].diffuse, 1, 1, 1, 1);
    f4(s.lights[0].position, 0, 0, 1, 0);
    f4(s.lights[1].diffuse, 0, 0, 0, 1);
    f4(s.lights[1].specular, 0, 0, 0, 1);
    f4(s.lights[1].position, 0, 1, 0, 0);
    assert_true(s.lights[1].spot_cutoff == 180.0f && s.lights[1].attenuation[0] == 1.0f);
    assert_memory_equal(&s.material, &gl.material, sizeof gl.material);
    assert_memory_equal(s.model_ambient, gl.model_ambient, sizeof gl.model_ambient);
    assert_false(s.local_viewer || s.two_side);
}

static void comments_with_semicolon_and_hash(void **state)
{
    (void)state;
    sl_scene s;
    char err[512];
    const char *text = "# hash comment\n; semicolon comment\n[light0]   ; on\n"
                       "  diffuse = 0.5 0.5 0.5 1 # inline\n\r\n"
                       "specular = 0 0 0 1 ; inline\r\n";
    if (!load(text, &s, err, sizeof err))
        fail_msg("%s", err);
    f4(s.lights[0].diffuse, 0.5f, 0.5f, 0.5f, 1.0f);
    f4(s.lights[0].specular, 0, 0, 0, 1);
}

static void material_preset_then_keys(void **state)
{
    (void)state;
    sl_scene s;
    char err[512];
    assert_true(load("[material]\npreset = brass\nshininess = 10\n[light0]\n", &s, err, sizeof err));
    const sl_material *brass = &sl_material_at(sl_material_find("brass"))->material;
    assert_memory_equal(s.material.diffuse, brass->diffuse, sizeof brass->diffuse);
    assert_true(s.material.shininess == 10.0f);
}

/* [back_material] gives the back faces their own material (GL_BACK),
 * with [material]'s keys; without it the back is the front's. */
static void back_material_section(void **state)
{
    (void)state;
    sl_scene s;
    char err[512];
    assert_true(load("[material]\npreset = brass\n[light0]\n", &s, err, sizeof err));
    assert_false(s.back_own);
    assert_true(load("[back_material]\npreset = turquoise\nshininess = 3\n[material]\n"
                     "preset = brass\n[light0]\n",
                     &s, err, sizeof err));
    assert_true(s.back_own);
    const sl_material *t = &sl_material_at(sl_material_find("turquoise"))->material;
    const sl_material *brass = &sl_material_at(sl_material_find("brass"))->material;
    assert_memory_equal(s.back.diffuse, t->diffuse, sizeof t->diffuse);
    assert_true(s.back.shininess == 3.0f);
    assert_memory_equal(s.material.diffuse, brass->diffuse, sizeof brass->diffuse);
    expect_error("[back_material]\nshininess = 200\n", 2, "[back_material] key 'shininess' = 200",
                 "expected 0 to 128");
    expect_error("[back_material]\nambient = 1 1 1 1\npreset = ruby\n", 3,
                 "[back_material] key 'preset' comes after", NULL);
    expect_error("[back_material]\nglow = 1\n", 2, "[back_material] has no key 'glow'", NULL);
}

/* The edges of GL's ranges are allowed. */
static void range_edges_are_accepted(void **state)
{
    (void)state;
    sl_scene s;
    char err[512];
    assert_true(load("[light0]\nspot_cutoff = 90\nspot_exponent = 128\n[light1]\nspot_cutoff = 180\n"
                     "[light2]\nspot_cutoff = 0\nspot_exponent = 0\nattenuation = 0 0 1\n"
                     "[material]\nshininess = 128\n",
                     &s, err, sizeof err));
    assert_true(s.lights[0].spot_cutoff == 90.0f && s.lights[2].spot_cutoff == 0.0f);
    assert_true(load("[light7]\n[material]\nshininess = 0\n", &s, err, sizeof err));
    assert_true(s.lights[7].enabled);
}

/* Every file in scenes/ loads and passes validation. */
static void example_scenes_load(void **state)
{
    (void)state;
    DIR *d = opendir(SL_SOURCE_DIR "/scenes");
    assert_non_null(d);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        size_t len = strlen(e->d_name);
        if (len < 5 || strcmp(e->d_name + len - 4, ".ini") != 0)
            continue;
        char path[512], err[512];
        snprintf(path, sizeof path, "%s/scenes/%s", SL_SOURCE_DIR, e->d_name);
        sl_scene s;
        if (!sl_scene_resolve(path, &s, err, sizeof err))
            fail_msg("%s", err);
        n++;
    }
    closedir(d);
    assert_true(n >= 3);
}

/* ---- bad input: one test per case ---- */

static void bad_unknown_section(void **state)
{
    (void)state;
    expect_error("[model]\n\n[lights]\n", 3, "unknown section '[lights]'", "expected [model], [material]");
}

static void bad_unknown_key(void **state)
{
    (void)state;
    expect_error("[light0]\ndifuse = 1 1 1 1\n", 2, "[light0] has no key 'difuse'", "diffuse");
}

static void bad_unknown_key_in_model(void **state)
{
    (void)state;
    expect_error("[model]\nshininess = 3\n", 2, "[model] has no key 'shininess'", "local_viewer");
}

static void bad_too_few_numbers(void **state)
{
    (void)state;
    expect_error("[light0]\ndiffuse = 1 1 1\n", 2, "key 'diffuse'", "3 numbers: expected 4");
}

static void bad_too_many_numbers(void **state)
{
    (void)state;
    expect_error("[light0]\nspot_direction = 0 0 -1 0\n", 2, "key 'spot_direction'", "4 numbers: expected 3");
}

static void bad_empty_value(void **state)
{
    (void)state;
    expect_error("[material]\nshininess =\n", 2, "key 'shininess'", "0 numbers: expected 1");
}

static void bad_not_a_number(void **state)
{
    (void)state;
    expect_error("[material]\nambient = 0.2 0.2 zero 1\n", 2, "'zero' is not a number", "key 'ambient'");
}

static void bad_number_with_junk(void **state)
{
    (void)state;
    expect_error("[light0]\nspot_cutoff = 45deg\n", 2, "'45deg' is not a number", "key 'spot_cutoff'");
}

static void bad_nan(void **state)
{
    (void)state;
    expect_error("[light0]\nposition = 0 nan 1 0\n", 2, "key 'position'", "not finite");
}

static void bad_infinity(void **state)
{
    (void)state;
    expect_error("[model]\nambient = inf 0 0 1\n", 2, "key 'ambient'", "not finite");
}

static void bad_float_overflow(void **state)
{
    (void)state;
    expect_error("[model]\nambient = 1e39 0 0 1\n", 2, "key 'ambient'", "not finite");
}

static void bad_cutoff_above_90(void **state)
{
    (void)state;
    expect_error("[light2]\nspot_cutoff = 95\n", 2, "[light2] key 'spot_cutoff' = 95", "expected 0 to 90, or 180");
}

/* Just past GL's edge: the file's own check must refuse it with its line
 * (a looser file check still left the scene refused by validation, but
 * without the line number). */
static void bad_cutoff_just_above_90(void **state)
{
    (void)state;
    expect_error("[light0]\nposition = 0 0 1 1\nspot_cutoff = 90.5\n", 3,
                 "[light0] key 'spot_cutoff' = 90.5", "expected 0 to 90, or 180");
}

static void bad_cutoff_negative(void **state)
{
    (void)state;
    expect_error("[light0]\nspot_cutoff = -1\n", 2, "key 'spot_cutoff' = -1", "expected 0 to 90, or 180");
}

static void bad_cutoff_between_90_and_180(void **state)
{
    (void)state;
    expect_error("[light0]\n\nspot_cutoff = 179.9\n", 3, "key 'spot_cutoff' = 179.9", "or 180");
}

static void bad_exponent_above_128(void **state)
{
    (void)state;
    expect_error("[light0]\nspot_exponent = 129\n", 2, "key 'spot_exponent' = 129", "expected 0 to 128");
}

static void bad_exponent_negative(void **state)
{
    (void)state;
    expect_error("[light0]\nspot_exponent = -2\n", 2, "key 'spot_exponent' = -2", "expected 0 to 128");
}

static void bad_shininess_above_128(void **state)
{
    (void)state;
    expect_error("[material]\nshininess = 200\n", 2, "[material] key 'shininess' = 200", "expected 0 to 128");
}

static void bad_shininess_negative(void **state)
{
    (void)state;
    expect_error("[material]\nshininess = -0.5\n", 2, "key 'shininess' = -0.5", "expected 0 to 128");
}

static void bad_attenuation_negative(void **state)
{
    (void)state;
    expect_error("[light0]\nattenuation = 1 -0.1 0\n", 2, "key 'attenuation'", "factor 2 is negative");
}

static void bad_attenuation_all_zero(void **state)
{
    (void)state;
    expect_error("[light0]\nattenuation = 0 0 0\n", 2, "key 'attenuation'", "all three factors are 0");
}

static void bad_attenuation_count(void **state)
{
    (void)state;
    expect_error("[light0]\nattenuation = 1\n", 2, "key 'attenuation'", "1 number: expected 3");
}

static void bad_spot_direction_zero(void **state)
{
    (void)state;
    expect_error("[light0]\nspot_direction = 0 0 0\n", 2, "key 'spot_direction'", "is zero");
}

static void bad_light_index_past_limit(void **state)
{
    (void)state;
    expect_error("[light0]\n[light8]\n", 2, "light index '8'", "expected [light0] to [light7]");
}

static void bad_light_index_huge(void **state)
{
    (void)state;
    expect_error("[light99999999999999999999]\n", 1, "past the limit", "[light7]");
}

static void bad_light_index_not_a_number(void **state)
{
    (void)state;
    expect_error("[light1a]\n", 1, "unknown section '[light1a]'", NULL);
}

static void bad_unclosed_section(void **state)
{
    (void)state;
    expect_error("[model]\nambient = 0 0 0 1\n[light0\ndiffuse = 1 1 1 1\n", 3, "'[light0' is not closed",
                 "expected ']'");
}

static void bad_text_after_section(void **state)
{
    (void)state;
    expect_error("[light0] x\n", 1, "after section header", NULL);
}

static void bad_duplicate_section(void **state)
{
    (void)state;
    expect_error("[light0]\n[model]\n[light0]\n", 3, "[light0] appears twice", "first on line 1");
}

static void bad_duplicate_key(void **state)
{
    (void)state;
    expect_error("[light0]\ndiffuse = 1 1 1 1\ndiffuse = 0 0 0 1\n", 3, "key 'diffuse' is given twice",
                 "first on line 2");
}

static void bad_line_without_equals(void **state)
{
    (void)state;
    expect_error("[light0]\ndiffuse 1 1 1 1\n", 2, "is not a key = value line", NULL);
}

static void bad_colon_separator(void **state)
{
    (void)state;
    expect_error("[light0]\ndiffuse: 1 1 1 1\n", 2, "is not a key = value line", NULL);
}

static void bad_key_before_section(void **state)
{
    (void)state;
    expect_error("ambient = 0 0 0 1\n[model]\n", 1, "before any section", NULL);
}

static void bad_bool(void **state)
{
    (void)state;
    expect_error("[model]\nlocal_viewer = maybe\n", 2, "key 'local_viewer' = 'maybe'", "expected true or false");
}

static void bad_color_material_value(void **state)
{
    (void)state;
    expect_error("[model]\ncolor_material = shiny\n", 2, "key 'color_material' = 'shiny'",
                 "off, ambient, diffuse, ambient_and_diffuse, specular, emission");
}

static void bad_shade_value(void **state)
{
    (void)state;
    expect_error("[model]\nshade = gouraud\n", 2, "key 'shade' = 'gouraud'", "mode, flat, smooth");
}

static void bad_material_preset(void **state)
{
    (void)state;
    expect_error("[material]\npreset = unobtanium\n", 2, "'unobtanium' is unknown", "brass");
}

static void bad_material_preset_not_first(void **state)
{
    (void)state;
    expect_error("[material]\nshininess = 3\npreset = gold\n", 3, "key 'preset' comes after", NULL);
}

static void bad_zero_scale(void **state)
{
    (void)state;
    expect_error("[model]\nscale = 1 0 1\n", 2, "key 'scale'", "non-zero");
}

static void bad_nul_byte(void **state)
{
    (void)state;
    static const char text[] = "[model]\nambient = 0 0 0 1\n\0\0\0\x01PNG";
    sl_scene s;
    char err[512];
    assert_false(sl_scene_load_text("t.ini", text, sizeof text - 1, &s, err, sizeof err));
    assert_non_null(strstr(err, "t.ini:3: "));
    assert_non_null(strstr(err, "byte 0x00"));
    assert_non_null(strstr(err, "not a text file"));
}

/* A real binary file from the repository: a golden PNG. */
static void bad_binary_file(void **state)
{
    (void)state;
    sl_scene s;
    char err[512];
    const char *png = SL_SOURCE_DIR "/golden_images/flat-fill-r0_0.png";
    assert_false(sl_scene_load_file(png, &s, err, sizeof err));
    assert_non_null(strstr(err, png));
    assert_non_null(strstr(err, "not a text file"));
}

static void bad_long_line(void **state)
{
    (void)state;
    char text[600];
    int n = snprintf(text, sizeof text, "[light0]\ndiffuse = 1 1 1 1");
    while (n < 400)
        text[n++] = ' ';
    memcpy(text + n, "\n", 2);
    expect_error(text, 2, "characters long", "expected at most");
}

static void bad_missing_file(void **state)
{
    (void)state;
    sl_scene s;
    char err[512];
    assert_false(sl_scene_resolve("/nonexistent/dir/scene.ini", &s, err, sizeof err));
    assert_non_null(strstr(err, "/nonexistent/dir/scene.ini"));
    assert_non_null(strstr(err, "No such file"));
}

static void bad_directory(void **state)
{
    (void)state;
    sl_scene s;
    char err[512];
    assert_false(sl_scene_load_file(SL_SOURCE_DIR "/scenes", &s, err, sizeof err));
    assert_non_null(strstr(err, "cannot read"));
}

/* A bare word that is neither a preset nor a file lists the presets. */
static void bad_unknown_preset_word(void **state)
{
    (void)state;
    sl_scene s;
    char err[1200];
    assert_false(sl_scene_resolve("spotlight", &s, err, sizeof err));
    assert_non_null(strstr(err, "unknown scene 'spotlight'"));
    assert_non_null(strstr(err, "spot-edge"));
}

static void every_preset_validates(void **state)
{
    (void)state;
    for (int i = 0; i < sl_scene_preset_count(); i++) {
        sl_scene s;
        char err[512];
        assert_true(sl_scene_preset(sl_scene_preset_name(i), &s));
        if (!sl_scene_validate(&s, err, sizeof err))
            fail_msg("%s: %s", sl_scene_preset_name(i), err);
    }
}

static const struct CMUnitTest scene_file_tests[] = {
    cmocka_unit_test(every_key_is_read),
    cmocka_unit_test(missing_keys_take_gl_defaults),
    cmocka_unit_test(comments_with_semicolon_and_hash),
    cmocka_unit_test(material_preset_then_keys),
    cmocka_unit_test(back_material_section),
    cmocka_unit_test(range_edges_are_accepted),
    cmocka_unit_test(example_scenes_load),
    cmocka_unit_test(every_preset_validates),
    cmocka_unit_test(bad_unknown_section),
    cmocka_unit_test(bad_unknown_key),
    cmocka_unit_test(bad_unknown_key_in_model),
    cmocka_unit_test(bad_too_few_numbers),
    cmocka_unit_test(bad_too_many_numbers),
    cmocka_unit_test(bad_empty_value),
    cmocka_unit_test(bad_not_a_number),
    cmocka_unit_test(bad_number_with_junk),
    cmocka_unit_test(bad_nan),
    cmocka_unit_test(bad_infinity),
    cmocka_unit_test(bad_float_overflow),
    cmocka_unit_test(bad_cutoff_above_90),
    cmocka_unit_test(bad_cutoff_just_above_90),
    cmocka_unit_test(bad_cutoff_negative),
    cmocka_unit_test(bad_cutoff_between_90_and_180),
    cmocka_unit_test(bad_exponent_above_128),
    cmocka_unit_test(bad_exponent_negative),
    cmocka_unit_test(bad_shininess_above_128),
    cmocka_unit_test(bad_shininess_negative),
    cmocka_unit_test(bad_attenuation_negative),
    cmocka_unit_test(bad_attenuation_all_zero),
    cmocka_unit_test(bad_attenuation_count),
    cmocka_unit_test(bad_spot_direction_zero),
    cmocka_unit_test(bad_light_index_past_limit),
    cmocka_unit_test(bad_light_index_huge),
    cmocka_unit_test(bad_light_index_not_a_number),
    cmocka_unit_test(bad_unclosed_section),
    cmocka_unit_test(bad_text_after_section),
    cmocka_unit_test(bad_duplicate_section),
    cmocka_unit_test(bad_duplicate_key),
    cmocka_unit_test(bad_line_without_equals),
    cmocka_unit_test(bad_colon_separator),
    cmocka_unit_test(bad_key_before_section),
    cmocka_unit_test(bad_bool),
    cmocka_unit_test(bad_color_material_value),
    cmocka_unit_test(bad_shade_value),
    cmocka_unit_test(bad_material_preset),
    cmocka_unit_test(bad_material_preset_not_first),
    cmocka_unit_test(bad_zero_scale),
    cmocka_unit_test(bad_nul_byte),
    cmocka_unit_test(bad_binary_file),
    cmocka_unit_test(bad_long_line),
    cmocka_unit_test(bad_missing_file),
    cmocka_unit_test(bad_directory),
    cmocka_unit_test(bad_unknown_preset_word),
};

SL_TEST_MAIN(scene_file_tests)
