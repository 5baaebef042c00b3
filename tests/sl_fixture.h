/*
 * sl_fixture.h - what the file-writing, image, PNG and golden tests share: one fresh
 * directory per test under the build tree, removed afterwards (the tests
 * run as root, so nothing outside it is touched), whole-file reads and
 * writes, a directory's names, and seeded noise images.
 */
#ifndef SL_FIXTURE_H
#define SL_FIXTURE_H

#include <limits.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/types.h>

#include "core/image/image.h"

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

struct tmpdir {
    char path[PATH_MAX];
    mode_t umask; /* the process's at set-up, given back at tear-down */
};

/* cmocka set-up and tear-down: *state is the struct tmpdir; a test may
 * change the umask, the tear-down restores it. */
int make_tmpdir(void **state);
int remove_tmpdir(void **state);
/* name inside the test's directory, in buf (asserts it fits). */
const char *in_dir(void **state, const char *name, char *buf, size_t len);
/* Names in dir (not . and ..), sorted, joined by ','; a leftover temp file
 * shows up here by name. */
void list_dir(const char *dir, char *out, size_t len);
/* A whole file, with one spare byte for a terminating NUL; freed by the caller. */
uint8_t *slurp(const char *path, size_t *size);
void spit(const char *path, const void *data, size_t size);
/* The same for text: the file as a NUL-terminated string, and a string
 * written as the whole file. */
char *slurp_text(const char *path);
void spit_text(const char *path, const char *text);
/* Deterministic noise: incompressible enough to make files of known bulk. */
void fill_noise(sl_image *img, uint32_t seed);
void make_image(sl_image *img, int w, int h, uint32_t seed);
uint8_t *px(const sl_image *img, int x, int y);

#define assert_rgb(p, r, g, b)                                                                \
    do {                                                                                      \
        const uint8_t *p_ = (p);                                                              \
        assert_int_equal(p_[0], (r));                                                         \
        assert_int_equal(p_[1], (g));                                                         \
        assert_int_equal(p_[2], (b));                                                         \
    } while (0)

#define assert_contains(haystack, needle)                                                     \
    do {                                                                                      \
        if (strstr((haystack), (needle)) == NULL)                                             \
            fail_msg("\"%s\" does not contain \"%s\"", (haystack), (needle));                \
    } while (0)

#endif
