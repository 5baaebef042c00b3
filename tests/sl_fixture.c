/* sl_fixture.c - the file-writing, image, PNG and golden tests' fixture (see
 * sl_fixture.h). */
#include "sl_fixture.h"

#include <dirent.h>
#include <errno.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sl_test.h"

int make_tmpdir(void **state)
{
    struct tmpdir *t = calloc(1, sizeof *t);
    if (!t)
        return -1;
    if (mkdir(SL_BINARY_DIR "/test-tmp", 0777) != 0 && errno != EEXIST) {
        free(t);
        return -1;
    }
    snprintf(t->path, sizeof t->path, "%s", SL_BINARY_DIR "/test-tmp/t-XXXXXX");
    if (!mkdtemp(t->path)) {
        free(t);
        return -1;
    }
    t->umask = umask(022);
    umask(t->umask);
    *state = t;
    return 0;
}

static int remove_tree(const char *path)
{
    struct stat st;
    if (lstat(path, &st) != 0)
        return errno == ENOENT ? 0 : -1;
    if (S_ISDIR(st.st_mode)) {
        DIR *d;
        struct dirent *e;
        chmod(path, 0700); /* a test may have made it read-only */
        d = opendir(path);
        if (!d)
            return -1;
        while ((e = readdir(d)) != NULL) {
            char child[PATH_MAX];
            int n;
            if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
                continue;
            n = snprintf(child, sizeof child, "%s/%s", path, e->d_name);
            if (n > 0 && (size_t)n < sizeof child)
                remove_tree(child);
        }
        closedir(d);
        return rmdir(path);
    }
    return unlink(path);
}

int remove_tmpdir(void **state)
{
    struct tmpdir *t = *state;
    umask(t->umask);
    int rc = remove_tree(t->path);
    free(t);
    return rc;
}

const char *in_dir(void **state, const char *name, char *buf, size_t len)
{
    struct tmpdir *t = *state;
    int n = snprintf(buf, len, "%s/%s", t->path, name);
    assert_true(n > 0 && (size_t)n < len);
    return buf;
}

/* Names in dir (not . and ..), sorted, joined by ','; a leftover temp file
 * shows up here by name. */
void list_dir(const char *dir, char *out, size_t len)
{
    char names[32][256];
    int n = 0, i, j;
    DIR *d = opendir(dir);
    struct dirent *e;

    out[0] = '\0';
    assert_non_null(d);
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        assert_true(n < 32);
        snprintf(names[n++], sizeof names[0], "%s", e->d_name);
    }
    closedir(d);
    for (i = 1; i < n; i++)
        for (j = i; j > 0 && strcmp(names[j - 1], names[j]) > 0; j--) {
            char tmp[256];
            memcpy(tmp, names[j], sizeof tmp);
            memcpy(names[j], names[j - 1], sizeof tmp);
            memcpy(names[j - 1], tmp, sizeof tmp);
        }
    for (i = 0; i < n; i++) {
        size_t used = strlen(out);
        snprintf(out + used, len - used, "%s%s", i ? "," : "", names[i]);
    }
}

uint8_t *slurp(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    uint8_t *buf;
    long n;

    assert_non_null(f);
    assert_int_equal(fseek(f, 0, SEEK_END), 0);
    n = ftell(f);
    assert_true(n >= 0);
    rewind(f);
    buf = malloc((size_t)n + 1);
    assert_non_null(buf);
    assert_int_equal(fread(buf, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    *size = (size_t)n;
    return buf;
}

void spit(const char *path, const void *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    if (size)
        assert_int_equal(fwrite(data, 1, size, f), size);
    assert_int_equal(fclose(f), 0);
}

/* Deterministic noise: incompressible enough to make files of known bulk. */
void fill_noise(sl_image *img, uint32_t seed)
{
    size_t i, n = (size_t)img->width * (size_t)img->height * 3;
    uint32_t x = seed * 2654435761u + 1u;
    for (i = 0; i < n; i++) {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        img->pixels[i] = (uint8_t)(x >> 11);
    }
}

void make_image(sl_image *img, int w, int h, uint32_t seed)
{
    char err[256] = "";
    assert_true(sl_image_alloc(img, w, h, err, sizeof err));
    fill_noise(img, seed);
}

uint8_t *px(const sl_image *img, int x, int y)
{
    return img->pixels + ((size_t)y * (size_t)img->width + (size_t)x) * 3;
}

char *slurp_text(const char *path)
{
    size_t n;
    uint8_t *buf = slurp(path, &n);
    buf[n] = '\0';
    return (char *)buf;
}

void spit_text(const char *path, const char *text)
{
    spit(path, text, strlen(text));
}
