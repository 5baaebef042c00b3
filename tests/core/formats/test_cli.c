/* test_cli.c - the command line both front ends share. */
#include "sl_test.h"

#include "core/formats/cli.h"
#include "core/geom/mesh.h"

#define ARGV(...) ((char *[]){"prog", __VA_ARGS__, NULL})
#define ARGC(...) ((int)(sizeof((char *[]){"prog", __VA_ARGS__}) / sizeof(char *)))
#define PARSE(front, out, err, ...) \
    sl_cli_parse(ARGC(__VA_ARGS__), ARGV(__VA_ARGS__), front, out, err, sizeof err)

static void defaults(void **state)
{
    (void)state;
    sl_cli c;
    char err[256];
    char *argv[] = {"prog", NULL};
    assert_true(sl_cli_parse(1, argv, SL_FRONT_RENDER, &c, err, sizeof err));
    assert_int_equal(c.width, 512);
    assert_int_equal(c.height, 512);
    assert_int_equal(c.lab.s.mode, SL_MODE_FLAT);
    assert_string_equal(c.lab.s.scene.name, "lecture");
    assert_null(c.output);
    assert_int_equal(c.lab.s.path, SL_DRAW_DEFAULT);
    assert_int_equal(c.lab.start.path, SL_DRAW_DEFAULT);
    assert_int_equal(c.frames, 1);
    assert_true(sl_cli_parse(1, argv, SL_FRONT_LAB, &c, err, sizeof err));
    assert_int_equal(c.width, 600);
}

static void state_flags(void **state)
{
    (void)state;
    sl_cli c;
    char err[256];
    assert_true(PARSE(SL_FRONT_RENDER, &c, err, "--mode", "subdivide", "--depth=4", "--rotate",
                      "-30,400", "--polygon", "line", "--size", "320x200", "--scene", "highlight",
                      "-o", "x.png", "--stats", "--draw", "vbo", "--frames", "7"));
    assert_int_equal(c.lab.s.mode, SL_MODE_SUBDIVIDE);
    assert_int_equal(c.lab.s.depth, 4);
    assert_true(c.lab.s.rot_x == 330.0f && c.lab.s.rot_y == 40.0f);
    assert_true(c.lab.s.line);
    assert_int_equal(c.width, 320);
    assert_int_equal(c.height, 200);
    assert_string_equal(c.lab.s.scene.name, "highlight");
    assert_string_equal(c.output, "x.png");
    assert_true(c.stats);
    assert_int_equal(c.lab.s.path, SL_DRAW_VBO);
    assert_int_equal(c.lab.start.path, SL_DRAW_VBO); /* r keeps --draw's path */
    assert_int_equal(c.frames, 7);
}

/* --keys runs after every other flag, whatever the order on the line. */
static void keys_apply_after_flags(void **state)
{
    (void)state;
    sl_cli c;
    char err[256];
    assert_true(PARSE(SL_FRONT_RENDER, &c, err, "--keys", "+<right>p", "--mode", "subdivide",
                      "--depth", "3", "--rotate", "0,10"));
    assert_int_equal(c.lab.s.depth, 4);
    assert_true(c.lab.s.rot_y == 15.0f);
    assert_true(c.lab.s.line);
    /* q and s are the window's business: the picture is unchanged by them. */
    sl_cli d;
    assert_true(PARSE(SL_FRONT_RENDER, &d, err, "--keys", "3sq+"));
    assert_int_equal(d.lab.s.mode, SL_MODE_SUBDIVIDE);
    assert_int_equal(d.lab.s.depth, SL_LAB_DEFAULT_DEPTH + 1);
}

/* A depth past the interactive cap raises the cap, so - and + work from it. */
static void deep_depth_raises_key_cap(void **state)
{
    (void)state;
    sl_cli c;
    char err[256];
    assert_true(PARSE(SL_FRONT_RENDER, &c, err, "--depth", "10", "--keys", "+"));
    assert_int_equal(c.lab.s.depth, 10);
    assert_int_equal(c.lab.max_depth, 10);
}

static void expect_error(const char *needle, int argc, char **argv)
{
    sl_cli c;
    char err[256] = "";
    assert_false(sl_cli_parse(argc, argv, SL_FRONT_RENDER, &c, err, sizeof err));
    assert_null(strchr(err, '\n'));
    if (!strstr(err, needle))
        fail_msg("message '%s' lacks '%s'", err, needle);
}
#define EXPECT_ERROR(needle, ...) expect_error(needle, ARGC(__VA_ARGS__), ARGV(__VA_ARGS__))

static void bad_values_are_named(void **state)
{
    (void)state;
    EXPECT_ERROR("--depth '11'", "--depth", "11");
    EXPECT_ERROR("from 0 to 10", "--depth", "-1");
    EXPECT_ERROR("--depth 'abc'", "--depth", "abc");
    EXPECT_ERROR("--depth ''", "--depth", "");
    EXPECT_ERROR("--depth '2147483648'", "--depth", "2147483648");
    EXPECT_ERROR("--depth '3.5'", "--depth", "3.5");
    EXPECT_ERROR("--mode 'phong'", "--mode", "phong");
    EXPECT_ERROR("flat, interpolate", "--mode", "phong");
    EXPECT_ERROR("--polygon 'points'", "--polygon", "points");
    EXPECT_ERROR("--rotate 'nan,0'", "--rotate", "nan,0");
    EXPECT_ERROR("--rotate '1e30,0'", "--rotate", "1e30,0");
    EXPECT_ERROR("--rotate '30'", "--rotate", "30");
    EXPECT_ERROR("--rotate '30,'", "--rotate", "30,");
    EXPECT_ERROR("--draw 'gl4'", "--draw", "gl4");
    EXPECT_ERROR("--frames '0'", "--frames", "0");
    EXPECT_ERROR("--keys: unknown key '<foo>'", "--keys", "<foo>");
    EXPECT_ERROR("unknown scene 'nope'", "--scene", "nope");
    EXPECT_ERROR("--scene ''", "--scene", "");
    EXPECT_ERROR("-o ''", "-o", "");
    EXPECT_ERROR("unknown option '--bogus'", "--bogus");
    EXPECT_ERROR("unknown option 'stray'", "stray");
    EXPECT_ERROR("--depth needs a value", "--depth");
    EXPECT_ERROR("unknown option '--no-hud'", "--no-hud");
}

static void sizes_checked_before_allocating(void **state)
{
    (void)state;
    EXPECT_ERROR("--size '0x0'", "--size", "0x0");
    EXPECT_ERROR("--size '512'", "--size", "512");
    EXPECT_ERROR("--size 'x512'", "--size", "x512");
    EXPECT_ERROR("--size '-5x5'", "--size", "-5x5");
    EXPECT_ERROR("each from 1 to 16384", "--size", "20000x20");
    EXPECT_ERROR("too large", "--size", "16384x16384");
    EXPECT_ERROR("--size '1e30x5'", "--size", "1e30x5");
    sl_cli c;
    char err[256];
    assert_true(PARSE(SL_FRONT_RENDER, &c, err, "--size", "1x2000"));
    assert_int_equal(c.width, 1);
    assert_int_equal(c.height, 2000);
}

static void help_version_and_lab_flags(void **state)
{
    (void)state;
    sl_cli c;
    char err[256];
    assert_true(PARSE(SL_FRONT_RENDER, &c, err, "--help"));
    assert_true(c.help);
    assert_true(PARSE(SL_FRONT_RENDER, &c, err, "--version"));
    assert_true(c.version);
    assert_true(PARSE(SL_FRONT_LAB, &c, err, "--no-hud", "--mode", "interpolate"));
    assert_true(c.no_hud);
    assert_false(c.lab.ov.hud);
    assert_int_equal(c.lab.s.mode, SL_MODE_INTERPOLATE);
}

static void strict_number_parsers(void **state)
{
    (void)state;
    long v;
    double d;
    char err[256];
    assert_true(sl_parse_int("--x", "42", 0, 100, &v, err, sizeof err));
    assert_int_equal(v, 42);
    assert_false(sl_parse_int("--x", "42 ", 0, 100, &v, err, sizeof err));
    assert_false(sl_parse_int("--x", "0x10", 0, 100, &v, err, sizeof err));
    assert_false(sl_parse_int("--x", "99999999999999999999", 0, 100, &v, err, sizeof err));
    assert_true(sl_parse_float("--y", "-2.5e1", -100, 100, &d, err, sizeof err));
    assert_true(d == -25.0);
    assert_false(sl_parse_float("--y", "inf", -1e9, 1e9, &d, err, sizeof err));
    assert_false(sl_parse_float("--y", "1e400", -1e9, 1e9, &d, err, sizeof err));
    assert_non_null(strstr(err, "--y '1e400'"));
}

static const struct CMUnitTest cli_tests[] = {
    cmocka_unit_test(defaults),
    cmocka_unit_test(state_flags),
    cmocka_unit_test(keys_apply_after_flags),
    cmocka_unit_test(deep_depth_raises_key_cap),
    cmocka_unit_test(bad_values_are_named),
    cmocka_unit_test(sizes_checked_before_allocating),
    cmocka_unit_test(help_version_and_lab_flags),
    cmocka_unit_test(strict_number_parsers),
};

SL_TEST_MAIN(cli_tests)
