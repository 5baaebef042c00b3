/*
 * test_ini_lines - the file reader the three INI formats share
 * (sl_ini_read_file): every way a path can fail says so in one line that
 * names the file, and a file of exactly the limit is read whole.  Files
 * are made in a temporary directory of the test's own.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/formats/ini_lines.h"
#include "sl_test.h"

static char dir[64];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/sl_ini_lines.XXXXXX");
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char path[128];
    const char *names[] = {"exact.ini", "over.ini", "empty.ini"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        remove(path);
    }
    return rmdir(dir);
}

static void write_bytes(const char *path, size_t n)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    for (size_t i = 0; i < n; i++)
        fputc(i % 64 == 63 ? '\n' : 'a', f);
    assert_int_equal(fclose(f), 0);
}

static void reads_up_to_the_limit_and_refuses_more(void **state)
{
    (void)state;
    char path[128], err[512], *text;
    size_t len;
    snprintf(path, sizeof path, "%s/exact.ini", dir);
    write_bytes(path, 100);
    assert_true(sl_ini_read_file(path, "scene file", 100, &text, &len, err, sizeof err));
    assert_int_equal(len, 100);
    assert_true(text[0] == 'a' && text[63] == '\n');
    free(text);
    snprintf(path, sizeof path, "%s/over.ini", dir);
    write_bytes(path, 101);
    assert_false(sl_ini_read_file(path, "tour file", 100, &text, &len, err, sizeof err));
    assert_null(text);
    assert_non_null(strstr(err, "tour file '"));
    assert_non_null(strstr(err, "over.ini' is over 100 bytes: expected a small text file"));
    /* An empty file is a file: its text is empty. */
    snprintf(path, sizeof path, "%s/empty.ini", dir);
    write_bytes(path, 0);
    assert_true(sl_ini_read_file(path, "exercise file", 100, &text, &len, err, sizeof err));
    assert_int_equal(len, 0);
    free(text);
}

static void missing_and_unreadable_paths_say_so(void **state)
{
    (void)state;
    char path[128], err[512], *text = (char *)"x";
    size_t len = 7;
    snprintf(path, sizeof path, "%s/no-such.ini", dir);
    assert_false(sl_ini_read_file(path, "scene file", 100, &text, &len, err, sizeof err));
    assert_null(text);
    assert_int_equal(len, 0);
    assert_non_null(strstr(err, "cannot open scene file '"));
    assert_non_null(strstr(err, "No such file"));
    /* A directory opens on Linux and fails on the first read. */
    assert_false(sl_ini_read_file(dir, "tour file", 100, &text, &len, err, sizeof err));
    assert_null(text);
    assert_true(strstr(err, "cannot read tour file '") || strstr(err, "cannot open tour file '"));
    assert_null(strchr(err, '\n'));
}

static const struct CMUnitTest ini_lines_tests[] = {
    cmocka_unit_test_setup_teardown(reads_up_to_the_limit_and_refuses_more, setup, teardown),
    cmocka_unit_test_setup_teardown(missing_and_unreadable_paths_say_so, setup, teardown),
};

SL_TEST_MAIN(ini_lines_tests)
