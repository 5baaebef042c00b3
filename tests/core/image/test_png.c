/*
 * test_png.c - PNG files (src/core/image/png.c, libpng; the writer underneath is
 * test_file_write.c's): write and read back, every way a file can be
 * broken, every colour type, bit depth and interlace the reader must take,
 * and atomic writes that leave nothing behind.
 *
 * The odd-format PNGs are written with libpng directly, not with
 * sl_png_write, so that the reader is checked against a second encoder
 * rather than against itself.  Over 500 lines: one module's cases, each a
 * short test of its own so that ctest names the one that broke.
 */
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <png.h>

#include "sl_test.h"
#include "sl_fixture.h"

#include "core/image/image.h"
#include "core/image/golden.h" /* sl_image_hash: a read-back image is the written one */
#include "core/image/png.h"

/* ------------------------------------------------------------------ */
/* A second PNG encoder: libpng used directly, any colour type.        */

struct raw_png {
    int width, height, color_type, bit_depth, interlace;
    const uint8_t *rows; /* height rows of packed bytes, as PNG stores them */
    size_t stride;
    const png_color *palette;
    int npalette;
    const uint8_t *trns;
    int ntrns;
};

static bool write_raw_png_body(FILE *f, const struct raw_png *r, png_structp png, png_infop info)
{
    png_bytep rows[64];
    int y;

    if (setjmp(png_jmpbuf(png)))
        return false;
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)r->width, (png_uint_32)r->height, r->bit_depth,
                 r->color_type, r->interlace, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (r->palette)
        png_set_PLTE(png, info, r->palette, r->npalette);
    if (r->trns)
        png_set_tRNS(png, info, r->trns, r->ntrns, NULL);
    png_write_info(png, info);
    for (y = 0; y < r->height; y++)
        rows[y] = (png_bytep)(uintptr_t)(r->rows + (size_t)y * r->stride);
    png_write_image(png, rows); /* handles the interlace passes itself */
    png_write_end(png, info);
    return true;
}

static void write_raw_png(const char *path, const struct raw_png *r)
{
    FILE *f = fopen(path, "wb");
    png_structp png;
    png_infop info;
    bool ok;

    assert_non_null(f);
    assert_true(r->height <= 64);
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    assert_non_null(png);
    info = png_create_info_struct(png);
    assert_non_null(info);
    ok = write_raw_png_body(f, r, png, info);
    png_destroy_write_struct(&png, &info);
    assert_int_equal(fclose(f), 0);
    assert_true(ok);
}

static void read_ok(const char *path, sl_image *img, int w, int h)
{
    char err[512] = "";
    if (!sl_png_read(path, img, err, sizeof err))
        fail_msg("read %s: %s", path, err);
    assert_int_equal(img->width, w);
    assert_int_equal(img->height, h);
    assert_non_null(img->pixels);
}

/* ------------------------------------------------------------------ */
/* Write and read back                                                 */

static void roundtrip_odd_sizes(void **state)
{
    static const int sizes[][2] = {{1, 1}, {3, 7}, {7, 3}, {31, 2}, {1, 40}};
    size_t i;

    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        char path[PATH_MAX], name[64], err[512] = "";
        sl_image src, back;
        int w = sizes[i][0], h = sizes[i][1];

        snprintf(name, sizeof name, "rt-%dx%d.png", w, h);
        in_dir(state, name, path, sizeof path);
        make_image(&src, w, h, (uint32_t)i + 1);
        if (!sl_png_write(path, &src, err, sizeof err))
            fail_msg("%s", err);
        read_ok(path, &back, w, h);
        assert_memory_equal(back.pixels, src.pixels, (size_t)w * (size_t)h * 3);
        assert_true(sl_image_hash(&back) == sl_image_hash(&src));
        sl_image_free(&src);
        sl_image_free(&back);
    }
}

static void read_mem_matches_file(void **state)
{
    char path[PATH_MAX], err[512] = "";
    sl_image src, back;
    uint8_t *data;
    size_t size;

    in_dir(state, "mem.png", path, sizeof path);
    make_image(&src, 5, 4, 9);
    assert_true(sl_png_write(path, &src, err, sizeof err));
    data = slurp(path, &size);
    assert_true(sl_png_read_mem(data, size, &back, err, sizeof err));
    assert_int_equal(back.width, 5);
    assert_int_equal(back.height, 4);
    assert_memory_equal(back.pixels, src.pixels, 5 * 4 * 3);
    sl_image_free(&back);
    free(data);
    sl_image_free(&src);
}

/* Every proper prefix of a valid PNG must fail cleanly - the cheap version
 * of what the fuzzer does, and valgrind checks the error paths leak nothing. */
static void read_mem_every_prefix_fails(void **state)
{
    char path[PATH_MAX], err[512];
    sl_image src, back;
    uint8_t *data;
    size_t size, n;

    in_dir(state, "prefix.png", path, sizeof path);
    make_image(&src, 4, 3, 5);
    assert_true(sl_png_write(path, &src, err, sizeof err));
    data = slurp(path, &size);
    for (n = 0; n < size; n++) {
        err[0] = '\0';
        back.pixels = (uint8_t *)data; /* must be reset, not freed */
        if (sl_png_read_mem(data, n, &back, err, sizeof err))
            fail_msg("prefix of %zu of %zu bytes was accepted", n, size);
        assert_null(back.pixels);
        assert_int_equal(back.width, 0);
        assert_contains(err, "<memory>");
    }
    assert_true(sl_png_read_mem(data, size, &back, err, sizeof err));
    sl_image_free(&back);
    free(data);
    sl_image_free(&src);
}

static void read_truncated_file(void **state)
{
    char path[PATH_MAX], err[512] = "";
    sl_image src, back;
    struct stat st;

    in_dir(state, "cut.png", path, sizeof path);
    make_image(&src, 20, 20, 3);
    assert_true(sl_png_write(path, &src, err, sizeof err));
    assert_int_equal(stat(path, &st), 0);
    assert_true(st.st_size > 100);
    assert_int_equal(truncate(path, st.st_size / 2), 0);
    assert_false(sl_png_read(path, &back, err, sizeof err));
    assert_null(back.pixels);
    assert_contains(err, path);
    assert_contains(err, "truncated");
    assert_null(strchr(err, '\n'));
    sl_image_free(&src);
}

static void read_corrupt_crc(void **state)
{
    char path[PATH_MAX], err[512] = "";
    sl_image src, back;
    uint8_t *data, *idat = NULL;
    size_t size, i;

    in_dir(state, "crc.png", path, sizeof path);
    make_image(&src, 8, 8, 4);
    assert_true(sl_png_write(path, &src, err, sizeof err));
    data = slurp(path, &size);
    for (i = 0; i + 4 < size; i++)
        if (memcmp(data + i, "IDAT", 4) == 0) {
            idat = data + i;
            break;
        }
    assert_non_null(idat);
    idat[8] ^= 0x40; /* a data byte: the chunk CRC no longer matches */
    spit(path, data, size);
    assert_false(sl_png_read(path, &back, err, sizeof err));
    assert_null(back.pixels);
    assert_contains(err, path);
    assert_contains(err, "corrupt");
    assert_contains(err, "libpng:");
    free(data);
    sl_image_free(&src);
}

static void read_not_png(void **state)
{
    char path[PATH_MAX], err[512] = "";
    sl_image back;
    const char text[] = "P3\n1 1\n255\n0 0 0\n this is a PPM, not a PNG";

    in_dir(state, "text.png", path, sizeof path);
    spit(path, text, sizeof text - 1);
    assert_false(sl_png_read(path, &back, err, sizeof err));
    assert_null(back.pixels);
    assert_contains(err, path);
    assert_contains(err, "not a PNG file");
    assert_false(sl_png_read_mem((const uint8_t *)text, sizeof text - 1, &back, err, sizeof err));
    assert_contains(err, "not a PNG file");
}

static void read_empty_file(void **state)
{
    char path[PATH_MAX], err[512] = "";
    sl_image back;

    in_dir(state, "empty.png", path, sizeof path);
    spit(path, "", 0);
    assert_false(sl_png_read(path, &back, err, sizeof err));
    assert_null(back.pixels);
    assert_contains(err, path);
    assert_contains(err, "empty");
}

static void read_missing_file(void **state)
{
    char path[PATH_MAX], err[512] = "";
    sl_image back;

    in_dir(state, "no-such.png", path, sizeof path);
    assert_false(sl_png_read(path, &back, err, sizeof err));
    assert_null(back.pixels);
    assert_contains(err, path);
    assert_contains(err, strerror(ENOENT));
}

static uint32_t crc32_png(const uint8_t *p, size_t n)
{
    uint32_t c = 0xffffffffu;
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        c ^= p[i];
        for (k = 0; k < 8; k++)
            c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

static size_t put_chunk(uint8_t *out, const char *type, const uint8_t *data, uint32_t len)
{
    uint32_t crc;
    out[0] = (uint8_t)(len >> 24);
    out[1] = (uint8_t)(len >> 16);
    out[2] = (uint8_t)(len >> 8);
    out[3] = (uint8_t)len;
    memcpy(out + 4, type, 4);
    if (len)
        memcpy(out + 8, data, len);
    crc = crc32_png(out + 4, len + 4);
    out[8 + len] = (uint8_t)(crc >> 24);
    out[9 + len] = (uint8_t)(crc >> 16);
    out[10 + len] = (uint8_t)(crc >> 8);
    out[11 + len] = (uint8_t)crc;
    return 12 + len;
}

/* A valid header claiming a huge image, and no pixel data to speak of: the
 * reader must refuse from the header alone, before allocating. */
static void read_oversized_header_refused(void **state)
{
    static const uint32_t dims[][2] = {{20000, 20000}, {16384, 16384}, {2000000, 1}};
    size_t k;
    (void)state;

    for (k = 0; k < sizeof dims / sizeof dims[0]; k++) {
        static const uint8_t sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
        uint8_t buf[128], ihdr[13] = {0};
        char err[512] = "", want[64];
        size_t n = 0;
        sl_image back;
        int i;

        for (i = 0; i < 4; i++) {
            ihdr[i] = (uint8_t)(dims[k][0] >> (24 - 8 * i));
            ihdr[4 + i] = (uint8_t)(dims[k][1] >> (24 - 8 * i));
        }
        ihdr[8] = 8; /* depth */
        ihdr[9] = 2; /* RGB */
        memcpy(buf, sig, 8);
        n = 8;
        n += put_chunk(buf + n, "IHDR", ihdr, 13);
        n += put_chunk(buf + n, "IDAT", (const uint8_t *)"\x78\x9c", 2);
        n += put_chunk(buf + n, "IEND", NULL, 0);
        assert_false(sl_png_read_mem(buf, n, &back, err, sizeof err));
        assert_null(back.pixels);
        snprintf(want, sizeof want, "%ux%u", (unsigned)dims[k][0], (unsigned)dims[k][1]);
        assert_contains(err, want);
        assert_contains(err, "exceeds");
    }
}

static void read_grey_8bit(void **state)
{
    static const uint8_t rows[] = {0, 77, 255};
    struct raw_png r = {3, 1, PNG_COLOR_TYPE_GRAY, 8, PNG_INTERLACE_NONE, rows, 3,
                        NULL, 0, NULL, 0};
    char path[PATH_MAX];
    sl_image img;

    write_raw_png(in_dir(state, "g8.png", path, sizeof path), &r);
    read_ok(path, &img, 3, 1);
    assert_rgb(px(&img, 0, 0), 0, 0, 0);
    assert_rgb(px(&img, 1, 0), 77, 77, 77);
    assert_rgb(px(&img, 2, 0), 255, 255, 255);
    sl_image_free(&img);
}

static void read_grey_2bit(void **state)
{
    /* Four 2-bit samples 0,1,2,3 packed in one byte; a second row 3,2,1,0. */
    static const uint8_t rows[] = {0x1b, 0xe4};
    struct raw_png r = {4, 2, PNG_COLOR_TYPE_GRAY, 2, PNG_INTERLACE_NONE, rows, 1,
                        NULL, 0, NULL, 0};
    char path[PATH_MAX];
    sl_image img;

    write_raw_png(in_dir(state, "g2.png", path, sizeof path), &r);
    read_ok(path, &img, 4, 2);
    assert_rgb(px(&img, 0, 0), 0, 0, 0);
    assert_rgb(px(&img, 1, 0), 85, 85, 85);
    assert_rgb(px(&img, 2, 0), 170, 170, 170);
    assert_rgb(px(&img, 3, 0), 255, 255, 255);
    assert_rgb(px(&img, 0, 1), 255, 255, 255);
    assert_rgb(px(&img, 3, 1), 0, 0, 0);
    sl_image_free(&img);
}

static void read_grey_16bit(void **state)
{
    /* Big-endian samples v * 257, which are exactly v in 8 bits. */
    static const uint8_t rows[] = {0x00, 0x00, 0x4d, 0x4d, 0xff, 0xff};
    struct raw_png r = {3, 1, PNG_COLOR_TYPE_GRAY, 16, PNG_INTERLACE_NONE, rows, 6,
                        NULL, 0, NULL, 0};
    char path[PATH_MAX];
    sl_image img;

    write_raw_png(in_dir(state, "g16.png", path, sizeof path), &r);
    read_ok(path, &img, 3, 1);
    assert_rgb(px(&img, 0, 0), 0, 0, 0);
    assert_rgb(px(&img, 1, 0), 77, 77, 77);
    assert_rgb(px(&img, 2, 0), 255, 255, 255);
    sl_image_free(&img);
}

static void read_grey_alpha(void **state)
{
    static const uint8_t rows[] = {50, 0, 150, 255};
    struct raw_png r = {2, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, PNG_INTERLACE_NONE, rows, 4,
                        NULL, 0, NULL, 0};
    char path[PATH_MAX];
    sl_image img;

    write_raw_png(in_dir(state, "ga.png", path, sizeof path), &r);
    read_ok(path, &img, 2, 1);
    assert_rgb(px(&img, 0, 0), 50, 50, 50); /* alpha dropped, not composited */
    assert_rgb(px(&img, 1, 0), 150, 150, 150);
    sl_image_free(&img);
}

static void read_palette_4bit_trns(void **state)
{
    static const png_color pal[3] = {{10, 20, 30}, {200, 100, 50}, {0, 255, 0}};
    static const uint8_t trns[2] = {255, 0}; /* entry 1 fully transparent */
    /* Width 3 at 4 bits: indices 0,1 | 2,pad and 2,2 | 1,pad. */
    static const uint8_t rows[] = {0x01, 0x20, 0x22, 0x10};
    struct raw_png r = {3, 2, PNG_COLOR_TYPE_PALETTE, 4, PNG_INTERLACE_NONE, rows, 2,
                        pal, 3, trns, 2};
    char path[PATH_MAX];
    sl_image img;

    write_raw_png(in_dir(state, "pal.png", path, sizeof path), &r);
    read_ok(path, &img, 3, 2);
    assert_rgb(px(&img, 0, 0), 10, 20, 30);
    assert_rgb(px(&img, 1, 0), 200, 100, 50);
    assert_rgb(px(&img, 2, 0), 0, 255, 0);
    assert_rgb(px(&img, 0, 1), 0, 255, 0);
    assert_rgb(px(&img, 1, 1), 0, 255, 0);
    assert_rgb(px(&img, 2, 1), 200, 100, 50);
    sl_image_free(&img);
}

static void read_rgb_16bit(void **state)
{
    static const uint8_t rows[] = {0x0a, 0x0a, 0x14, 0x14, 0x1e, 0x1e,
                                   0xfa, 0xfa, 0x80, 0x80, 0x01, 0x01};
    struct raw_png r = {2, 1, PNG_COLOR_TYPE_RGB, 16, PNG_INTERLACE_NONE, rows, 12,
                        NULL, 0, NULL, 0};
    char path[PATH_MAX];
    sl_image img;

    write_raw_png(in_dir(state, "rgb16.png", path, sizeof path), &r);
    read_ok(path, &img, 2, 1);
    assert_rgb(px(&img, 0, 0), 10, 20, 30);
    assert_rgb(px(&img, 1, 0), 250, 128, 1);
    sl_image_free(&img);
}

static void read_rgba(void **state)
{
    static const uint8_t rows[] = {1, 2, 3, 0, 4, 5, 6, 255, 7, 8, 9, 128};
    struct raw_png r = {3, 1, PNG_COLOR_TYPE_RGB_ALPHA, 8, PNG_INTERLACE_NONE, rows, 12,
                        NULL, 0, NULL, 0};
    char path[PATH_MAX];
    sl_image img;

    write_raw_png(in_dir(state, "rgba.png", path, sizeof path), &r);
    read_ok(path, &img, 3, 1);
    assert_rgb(px(&img, 0, 0), 1, 2, 3);
    assert_rgb(px(&img, 1, 0), 4, 5, 6);
    assert_rgb(px(&img, 2, 0), 7, 8, 9);
    sl_image_free(&img);
}

static void read_interlaced(void **state)
{
    char path[PATH_MAX];
    sl_image src, img;
    struct raw_png r;

    make_image(&src, 11, 9, 21); /* odd sizes give every Adam7 pass a remainder */
    memset(&r, 0, sizeof r);
    r.width = 11;
    r.height = 9;
    r.color_type = PNG_COLOR_TYPE_RGB;
    r.bit_depth = 8;
    r.interlace = PNG_INTERLACE_ADAM7;
    r.rows = src.pixels;
    r.stride = 11 * 3;
    write_raw_png(in_dir(state, "adam7.png", path, sizeof path), &r);
    read_ok(path, &img, 11, 9);
    assert_memory_equal(img.pixels, src.pixels, 11 * 9 * 3);
    sl_image_free(&img);
    sl_image_free(&src);
}

/* ------------------------------------------------------------------ */
/* Atomic writes                                                       */

static void write_missing_directory(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], missing[PATH_MAX], err[512] = "", names[1024];
    sl_image img;
    struct stat st;

    in_dir(state, "missing", missing, sizeof missing);
    in_dir(state, "missing/a.png", path, sizeof path);
    make_image(&img, 2, 2, 1);
    assert_false(sl_png_write(path, &img, err, sizeof err));
    assert_contains(err, path);
    assert_contains(err, "cannot write '");
    assert_contains(err, strerror(ENOENT));
    assert_int_equal(stat(missing, &st), -1);
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "");
    sl_image_free(&img);
}

static void write_onto_directory(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], err[512] = "", names[1024];
    sl_image img;
    struct stat st;

    in_dir(state, "sub", path, sizeof path);
    assert_int_equal(mkdir(path, 0755), 0);
    make_image(&img, 2, 2, 1);
    assert_false(sl_png_write(path, &img, err, sizeof err));
    assert_contains(err, path);
    assert_contains(err, "directory");
    assert_int_equal(stat(path, &st), 0);
    assert_true(S_ISDIR(st.st_mode));
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "sub");
    list_dir(path, names, sizeof names);
    assert_string_equal(names, "");
    sl_image_free(&img);
}

static void write_replaces_existing(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], err[512] = "", names[1024];
    sl_image a, b, back;
    struct stat st;
    mode_t mask;

    in_dir(state, "gold.png", path, sizeof path);
    make_image(&a, 6, 5, 1);
    make_image(&b, 6, 5, 2);
    assert_true(sl_png_write(path, &a, err, sizeof err));
    assert_true(sl_png_write(path, &b, err, sizeof err));
    read_ok(path, &back, 6, 5);
    assert_memory_equal(back.pixels, b.pixels, 6 * 5 * 3);
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "gold.png");
    /* Not mkstemp's 0600: what creating the file normally would give. */
    mask = umask(022);
    umask(mask);
    assert_int_equal(stat(path, &st), 0);
    assert_int_equal(st.st_mode & 0777, 0666 & ~mask);
    sl_image_free(&a);
    sl_image_free(&b);
    sl_image_free(&back);
}

/* The failure comes after the temporary file exists (the file-size limit
 * stops the encode midway), which works even as root. */
static void write_failure_keeps_destination(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], err[512] = "", names[1024];
    sl_image small, big;
    uint8_t *before, *after;
    size_t nbefore, nafter;
    struct rlimit old, lim;
    void (*old_handler)(int);
    bool ok;

    in_dir(state, "keep.png", path, sizeof path);
    make_image(&small, 4, 4, 1);
    make_image(&big, 128, 128, 2); /* ~48 KiB of noise, well past the limit */
    assert_true(sl_png_write(path, &small, err, sizeof err));
    before = slurp(path, &nbefore);

    assert_int_equal(getrlimit(RLIMIT_FSIZE, &old), 0);
    lim = old;
    lim.rlim_cur = 4096;
    old_handler = signal(SIGXFSZ, SIG_IGN);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &lim), 0);
    ok = sl_png_write(path, &big, err, sizeof err);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &old), 0);
    signal(SIGXFSZ, old_handler);

    assert_false(ok);
    assert_contains(err, path);
    assert_contains(err, strerror(EFBIG));
    after = slurp(path, &nafter);
    assert_int_equal(nafter, nbefore);
    assert_memory_equal(after, before, nbefore);
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "keep.png");
    free(before);
    free(after);
    sl_image_free(&small);
    sl_image_free(&big);
}

static void write_readonly_directory(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], err[512] = "", names[1024];
    sl_image a, b;
    uint8_t *before, *after;
    size_t nbefore, nafter;
    bool ok;

    if (geteuid() == 0)
        skip(); /* root writes into a 0555 directory regardless */
    in_dir(state, "ro.png", path, sizeof path);
    make_image(&a, 3, 3, 1);
    make_image(&b, 3, 3, 2);
    assert_true(sl_png_write(path, &a, err, sizeof err));
    before = slurp(path, &nbefore);
    assert_int_equal(chmod(t->path, 0555), 0);
    ok = sl_png_write(path, &b, err, sizeof err);
    assert_int_equal(chmod(t->path, 0755), 0);
    assert_false(ok);
    assert_contains(err, path);
    assert_contains(err, strerror(EACCES));
    after = slurp(path, &nafter);
    assert_int_equal(nafter, nbefore);
    assert_memory_equal(after, before, nbefore);
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "ro.png");
    free(before);
    free(after);
    sl_image_free(&a);
    sl_image_free(&b);
}

static void write_rejects_invalid_image(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], err[512] = "", names[1024];
    uint8_t pix[3] = {0};
    sl_image none = {2, 2, NULL};
    sl_image empty = {0, 1, pix};
    sl_image negative = {-1, 1, pix};

    in_dir(state, "bad.png", path, sizeof path);
    assert_false(sl_png_write(path, &none, err, sizeof err));
    assert_contains(err, path);
    err[0] = '\0';
    assert_false(sl_png_write(path, &empty, err, sizeof err));
    assert_contains(err, path);
    err[0] = '\0';
    assert_false(sl_png_write(path, &negative, err, sizeof err));
    assert_contains(err, path);
    assert_false(sl_png_write(path, NULL, err, sizeof err));
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "");
}

static const struct CMUnitTest png_tests[] = {
    cmocka_unit_test_setup_teardown(roundtrip_odd_sizes, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_mem_matches_file, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_mem_every_prefix_fails, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_truncated_file, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_corrupt_crc, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_not_png, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_empty_file, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_missing_file, make_tmpdir, remove_tmpdir),
    cmocka_unit_test(read_oversized_header_refused),
    cmocka_unit_test_setup_teardown(read_grey_8bit, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_grey_2bit, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_grey_16bit, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_grey_alpha, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_palette_4bit_trns, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_rgb_16bit, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_rgba, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(read_interlaced, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(write_missing_directory, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(write_onto_directory, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(write_replaces_existing, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(write_failure_keeps_destination, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(write_readonly_directory, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(write_rejects_invalid_image, make_tmpdir, remove_tmpdir),
};

SL_TEST_MAIN(png_tests)
