/*
 * sl_test.h - the one main() every cmocka test program uses.
 *
 * ctest runs "test_<module> <name>" once per test (cmake/testing.cmake reads
 * the names from the table).  A name that is not in the table is an error,
 * never a silent run of zero tests.  With no argument every test runs.
 */
#ifndef SL_TEST_H
#define SL_TEST_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

static inline int sl_test_main(int argc, char **argv, const struct CMUnitTest *tests, size_t n,
                               const char *group)
{
    if (argc > 1) {
        size_t i;
        for (i = 0; i < n; i++)
            if (strcmp(tests[i].name, argv[1]) == 0)
                break;
        if (i == n) {
            fprintf(stderr, "%s: no test named '%s'\n", group, argv[1]);
            return 1;
        }
        cmocka_set_test_filter(argv[1]);
    }
    return _cmocka_run_group_tests(group, tests, n, NULL, NULL);
}

#define SL_TEST_MAIN(tests)                                                                   \
    int main(int argc, char **argv)                                                           \
    {                                                                                         \
        return sl_test_main(argc, argv, tests, sizeof(tests) / sizeof((tests)[0]), #tests); \
    }

#endif
