/*
 * image.c - RGB images, PNG files (libpng) and the golden-image comparison.
 *
 * libpng reports errors by longjmp.  Every setjmp here lives in a small
 * function whose own locals are all set before the setjmp; the state that
 * changes while decoding lives in a context struct owned by the caller, so
 * nothing the error path reads is an indeterminate automatic variable.
 */
#include "shading/image.h"

#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <png.h>

static void set_err(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    if (!err || errlen == 0)
        return;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

/* One place decides the limits so that sl_image_alloc and the PNG reader
 * (which must refuse before libpng allocates its row buffers) agree. */
static bool dims_ok(long width, long height, const char *name, char *err, size_t errlen)
{
    const char *prefix = name ? name : "", *sep = name ? ": " : "";
    if (width <= 0 || height <= 0) {
        set_err(err, errlen, "%s%sinvalid image size %ldx%ld (must be at least 1x1)", prefix,
                sep, width, height);
        return false;
    }
    if (width > SL_IMAGE_MAX_DIM || height > SL_IMAGE_MAX_DIM ||
        (uint64_t)width * (uint64_t)height * 3u > SL_IMAGE_MAX_BYTES) {
        set_err(err, errlen, "%s%simage %ldx%ld exceeds the limit (%dx%d, %u MiB of RGB)", prefix,
                sep, width, height, SL_IMAGE_MAX_DIM, SL_IMAGE_MAX_DIM,
                SL_IMAGE_MAX_BYTES / (1024u * 1024u));
        return false;
    }
    return true;
}

bool sl_image_size_ok(int width, int height, char *err, size_t errlen)
{
    return dims_ok(width, height, NULL, err, errlen);
}

bool sl_image_alloc(sl_image *img, int width, int height, char *err, size_t errlen)
{
    if (!img) {
        set_err(err, errlen, "image: no image to allocate into");
        return false;
    }
    img->width = 0;
    img->height = 0;
    img->pixels = NULL;
    if (!dims_ok(width, height, NULL, err, errlen))
        return false;
    img->pixels = calloc((size_t)width * (size_t)height, 3);
    if (!img->pixels) {
        set_err(err, errlen, "image: out of memory allocating %dx%d", width, height);
        return false;
    }
    img->width = width;
    img->height = height;
    return true;
}

void sl_image_free(sl_image *img)
{
    if (!img)
        return;
    free(img->pixels);
    img->pixels = NULL;
    img->width = 0;
    img->height = 0;
}

void sl_image_flip_rows(sl_image *img)
{
    /* A fixed chunk keeps this allocation-free, so it cannot fail. */
    uint8_t tmp[256];
    size_t stride;
    int top, bottom;

    if (!img || !img->pixels || img->width <= 0 || img->height <= 1)
        return;
    stride = (size_t)img->width * 3;
    for (top = 0, bottom = img->height - 1; top < bottom; top++, bottom--) {
        uint8_t *a = img->pixels + (size_t)top * stride;
        uint8_t *b = img->pixels + (size_t)bottom * stride;
        size_t off = 0;
        while (off < stride) {
            size_t n = stride - off < sizeof tmp ? stride - off : sizeof tmp;
            memcpy(tmp, a + off, n);
            memcpy(a + off, b + off, n);
            memcpy(b + off, tmp, n);
            off += n;
        }
    }
}

/* ------------------------------------------------------------------ */
/* Reading                                                             */

enum png_failure {
    FAIL_NONE = 0,
    FAIL_LIBPNG,  /* libpng rejected the data: msg holds its reason */
    FAIL_EOF,     /* the data ended early */
    FAIL_IO,      /* the read itself failed: io_errno */
    FAIL_LIMITS,  /* valid header, but past SL_IMAGE_MAX_*: msg holds it */
    FAIL_FORMAT,  /* transforms did not yield 8-bit RGB: msg holds it */
    FAIL_NOMEM,
};

struct png_ctx {
    const char *name;
    /* Exactly one source: a stream, or a memory buffer. */
    FILE *fp;
    const uint8_t *data;
    size_t size;
    size_t pos; /* bytes consumed, for either source */
    enum png_failure failure;
    int io_errno;
    png_uint_32 width, height; /* from IHDR, for the FAIL_LIMITS message */
    char msg[256];
};

static void on_png_error(png_structp png, png_const_charp msg)
{
    struct png_ctx *c = png_get_error_ptr(png);
    /* A failure the read callback already classified (EOF, I/O) is more
     * precise than libpng's generic wording, so keep it. */
    if (c->failure == FAIL_NONE) {
        c->failure = FAIL_LIBPNG;
        snprintf(c->msg, sizeof c->msg, "%s", msg ? msg : "unknown error");
    }
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    /* Warnings (bad ancillary chunks, colour profile quibbles) never change
     * the decoded pixels, and this library must not print; drop them. */
    (void)png;
    (void)msg;
}

static void read_source(png_structp png, png_bytep buf, size_t len)
{
    struct png_ctx *c = png_get_io_ptr(png);
    if (c->fp) {
        size_t got = fread(buf, 1, len, c->fp);
        c->pos += got;
        if (got == len)
            return;
        if (ferror(c->fp)) {
            c->failure = FAIL_IO;
            c->io_errno = errno;
        } else {
            c->failure = FAIL_EOF;
        }
        png_error(png, "read failed");
    }
    if (len > c->size - c->pos) {
        c->pos = c->size;
        c->failure = FAIL_EOF;
        png_error(png, "unexpected end of data");
    }
    memcpy(buf, c->data + c->pos, len);
    c->pos += len;
}

/* Everything after the setjmp: may longjmp out at any point, leaving what
 * it allocated reachable through out->pixels. */
static bool decode_body(png_structp png, png_infop info, struct png_ctx *c, sl_image *out)
{
    png_uint_32 width, height, y;
    int bit_depth, color_type, interlace, passes, pass;
    size_t stride;

    png_set_sig_bytes(png, 8);
    /* libpng's own size limit (1e6) would reject big headers as "errors";
     * lift it so that our limit, with its clearer message, decides. */
    png_set_user_limits(png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
    png_read_info(png, info);
    png_get_IHDR(png, info, &width, &height, &bit_depth, &color_type, &interlace, NULL, NULL);
    if (!dims_ok((long)width, (long)height, NULL, NULL, 0)) {
        c->width = width;
        c->height = height;
        c->failure = FAIL_LIMITS;
        return false;
    }

    /* Goldens compare raw stored values, so no gamma or background. */
    png_set_expand(png); /* palette -> RGB, grey 1/2/4 -> 8, tRNS -> alpha */
#ifdef PNG_READ_SCALE_16_TO_8_SUPPORTED
    png_set_scale_16(png); /* rounds, where strip_16 truncates */
#else
    png_set_strip_16(png);
#endif
    png_set_strip_alpha(png);
    png_set_gray_to_rgb(png);
    passes = png_set_interlace_handling(png);
    png_read_update_info(png, info);

    stride = (size_t)width * 3;
    if (png_get_channels(png, info) != 3 || png_get_bit_depth(png, info) != 8 ||
        png_get_rowbytes(png, info) != stride) {
        c->failure = FAIL_FORMAT;
        snprintf(c->msg, sizeof c->msg, "cannot convert to 8-bit RGB (colour type %d, depth %d)",
                 color_type, bit_depth);
        return false;
    }

    out->pixels = malloc(stride * height);
    if (!out->pixels) {
        c->failure = FAIL_NOMEM;
        return false;
    }
    out->width = (int)width;
    out->height = (int)height;
    /* Row by row into the final buffer: no row-pointer array, and each
     * interlace pass combines into the rows the earlier passes filled. */
    for (pass = 0; pass < passes; pass++)
        for (y = 0; y < height; y++)
            png_read_row(png, out->pixels + (size_t)y * stride, NULL);
    /* Reads through IEND so that a file cut after its image data, or a
     * bad CRC in a trailing chunk, still counts as damaged. */
    png_read_end(png, NULL);
    return true;
}

static bool decode(struct png_ctx *c, sl_image *out, char *err, size_t errlen)
{
    png_structp png;
    png_infop info;
    bool ok;

    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, c, on_png_error, on_png_warning);
    if (!png) {
        set_err(err, errlen, "%s: out of memory (libpng read struct)", c->name);
        return false;
    }
    info = png_create_info_struct(png);
    if (!info) {
        png_destroy_read_struct(&png, NULL, NULL);
        set_err(err, errlen, "%s: out of memory (libpng info struct)", c->name);
        return false;
    }
    png_set_read_fn(png, c, read_source);

    if (setjmp(png_jmpbuf(png)))
        ok = false;
    else
        ok = decode_body(png, info, c, out);
    png_destroy_read_struct(&png, &info, NULL);
    if (ok)
        return true;

    sl_image_free(out);
    switch (c->failure) {
    case FAIL_EOF:
        set_err(err, errlen, "%s: truncated PNG (data ends after %zu bytes)", c->name, c->pos);
        break;
    case FAIL_IO:
        set_err(err, errlen, "%s: read error (%s)", c->name, strerror(c->io_errno));
        break;
    case FAIL_LIMITS:
        dims_ok((long)c->width, (long)c->height, c->name, err, errlen);
        break;
    case FAIL_FORMAT:
        set_err(err, errlen, "%s: %s", c->name, c->msg);
        break;
    case FAIL_NOMEM:
        set_err(err, errlen, "%s: out of memory for the pixels", c->name);
        break;
    case FAIL_LIBPNG:
    case FAIL_NONE:
    default:
        set_err(err, errlen, "%s: truncated or corrupt PNG (libpng: %s)", c->name, c->msg);
        break;
    }
    return false;
}

/* Checked here rather than by libpng so that "not a PNG" reads as such
 * instead of as libpng's "Not a PNG file" longjmp. */
static bool signature_ok(const uint8_t *sig, size_t n, const char *name, char *err,
                         size_t errlen)
{
    if (n == 0) {
        set_err(err, errlen, "%s: not a PNG file (empty)", name);
        return false;
    }
    if (n < 8 || png_sig_cmp(sig, 0, 8) != 0) {
        set_err(err, errlen, "%s: not a PNG file (bad signature)", name);
        return false;
    }
    return true;
}

bool sl_png_read(const char *path, sl_image *out, char *err, size_t errlen)
{
    struct png_ctx c;
    uint8_t sig[8];
    size_t n;
    bool ok;

    if (!out) {
        set_err(err, errlen, "%s: no image to read into", path ? path : "(null)");
        return false;
    }
    out->width = out->height = 0;
    out->pixels = NULL;
    if (!path) {
        set_err(err, errlen, "(null): no file name");
        return false;
    }
    memset(&c, 0, sizeof c);
    c.name = path;
    c.fp = fopen(path, "rb");
    if (!c.fp) {
        set_err(err, errlen, "%s: cannot open (%s)", path, strerror(errno));
        return false;
    }
    n = fread(sig, 1, sizeof sig, c.fp);
    if (n < sizeof sig && ferror(c.fp)) {
        set_err(err, errlen, "%s: read error (%s)", path, strerror(errno));
        fclose(c.fp);
        return false;
    }
    if (!signature_ok(sig, n, path, err, errlen)) {
        fclose(c.fp);
        return false;
    }
    c.pos = n;
    ok = decode(&c, out, err, errlen);
    fclose(c.fp);
    return ok;
}

bool sl_png_read_mem(const uint8_t *data, size_t size, sl_image *out, char *err, size_t errlen)
{
    struct png_ctx c;

    if (!out) {
        set_err(err, errlen, "<memory>: no image to read into");
        return false;
    }
    out->width = out->height = 0;
    out->pixels = NULL;
    if (!data)
        size = 0;
    if (!signature_ok(data, size < 8 ? size : 8, "<memory>", err, errlen))
        return false;
    memset(&c, 0, sizeof c);
    c.name = "<memory>";
    c.data = data;
    c.size = size;
    c.pos = 8;
    return decode(&c, out, err, errlen);
}

/* ------------------------------------------------------------------ */
/* Writing                                                             */

struct png_wctx {
    FILE *fp;
    int io_errno; /* errno of the failed fwrite/fflush, 0 if libpng failed */
    char msg[256];
};

static void on_png_write_error(png_structp png, png_const_charp msg)
{
    struct png_wctx *c = png_get_error_ptr(png);
    snprintf(c->msg, sizeof c->msg, "%s", msg ? msg : "unknown error");
    png_longjmp(png, 1);
}

/* Our own writer, because libpng's default one loses errno ("Write
 * Error"), and ENOSPC / EFBIG are what a person needs to see. */
static void write_sink(png_structp png, png_bytep buf, size_t len)
{
    struct png_wctx *c = png_get_io_ptr(png);
    if (fwrite(buf, 1, len, c->fp) != len) {
        c->io_errno = errno ? errno : EIO;
        png_error(png, "write failed");
    }
}

static void flush_sink(png_structp png)
{
    struct png_wctx *c = png_get_io_ptr(png);
    if (fflush(c->fp) != 0) {
        c->io_errno = errno ? errno : EIO;
        png_error(png, "flush failed");
    }
}

static void encode_body(png_structp png, png_infop info, const sl_image *img)
{
    size_t stride = (size_t)img->width * 3;
    int y;

    png_set_IHDR(png, info, (png_uint_32)img->width, (png_uint_32)img->height, 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (y = 0; y < img->height; y++)
        png_write_row(png, img->pixels + (size_t)y * stride);
    png_write_end(png, info);
}

static bool encode(struct png_wctx *c, const sl_image *img)
{
    png_structp png;
    png_infop info;
    bool ok;

    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, c, on_png_write_error, on_png_warning);
    if (!png) {
        snprintf(c->msg, sizeof c->msg, "out of memory (libpng write struct)");
        return false;
    }
    info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        snprintf(c->msg, sizeof c->msg, "out of memory (libpng info struct)");
        return false;
    }
    png_set_write_fn(png, c, write_sink, flush_sink);
    if (setjmp(png_jmpbuf(png))) {
        ok = false;
    } else {
        encode_body(png, info, img);
        ok = true;
    }
    png_destroy_write_struct(&png, &info);
    return ok;
}

/* mkstemp creates mode 0600; a PNG should get the mode open(2) would give
 * it.  Reading the umask means setting it briefly, which races only with
 * other threads creating files - acceptable for this tool. */
static mode_t default_file_mode(void)
{
    mode_t mask = umask(022);
    umask(mask);
    return 0666 & ~mask;
}

bool sl_png_write(const char *path, const sl_image *img, char *err, size_t errlen)
{
    static const char suffix[] = ".tmpXXXXXX";
    struct png_wctx c;
    struct stat st;
    char *tmp;
    int fd;
    size_t len;

    if (!path || !*path) {
        set_err(err, errlen, "(null): no file name");
        return false;
    }
    if (!img || !img->pixels) {
        set_err(err, errlen, "%s: no image to write", path);
        return false;
    }
    if (!dims_ok(img->width, img->height, path, err, errlen))
        return false;
    /* rename(2) would refuse too, but only after the whole encode, and
     * with a less obvious message. */
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        set_err(err, errlen, "%s: cannot write (%s)", path, strerror(EISDIR));
        return false;
    }
    /* The rename would replace a read-only file as if it were writable
     * (it needs only the directory's permission), and root passes every
     * access() check: a file nobody may write is refused by its mode. */
    if (stat(path, &st) == 0 && S_ISREG(st.st_mode) &&
        ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 || access(path, W_OK) != 0)) {
        set_err(err, errlen, "%s: cannot write (read-only file: %s)", path, strerror(EACCES));
        return false;
    }

    len = strlen(path);
    tmp = malloc(len + sizeof suffix);
    if (!tmp) {
        set_err(err, errlen, "%s: out of memory", path);
        return false;
    }
    memcpy(tmp, path, len);
    memcpy(tmp + len, suffix, sizeof suffix);
    fd = mkstemp(tmp);
    if (fd < 0) {
        set_err(err, errlen, "%s: cannot create file (%s)", path, strerror(errno));
        free(tmp);
        return false;
    }
    if (fchmod(fd, default_file_mode()) != 0) {
        set_err(err, errlen, "%s: cannot set file mode (%s)", path, strerror(errno));
        goto fail_fd;
    }
    memset(&c, 0, sizeof c);
    c.fp = fdopen(fd, "wb");
    if (!c.fp) {
        set_err(err, errlen, "%s: cannot open stream (%s)", path, strerror(errno));
        goto fail_fd;
    }
    if (!encode(&c, img)) {
        if (c.io_errno)
            set_err(err, errlen, "%s: cannot write (%s)", path, strerror(c.io_errno));
        else
            set_err(err, errlen, "%s: cannot encode PNG (libpng: %s)", path, c.msg);
        fclose(c.fp);
        goto fail_unlink;
    }
    /* Without the fsync a crash soon after the rename can leave an empty
     * golden on some file systems - the very thing the rename avoids. */
    if (fflush(c.fp) != 0 || fsync(fileno(c.fp)) != 0) {
        set_err(err, errlen, "%s: cannot write (%s)", path, strerror(errno));
        fclose(c.fp);
        goto fail_unlink;
    }
    if (fclose(c.fp) != 0) {
        set_err(err, errlen, "%s: cannot write (%s)", path, strerror(errno));
        goto fail_unlink;
    }
    if (rename(tmp, path) != 0) {
        set_err(err, errlen, "%s: cannot replace destination (%s)", path, strerror(errno));
        goto fail_unlink;
    }
    free(tmp);
    return true;

fail_fd:
    close(fd);
fail_unlink:
    unlink(tmp);
    free(tmp);
    return false;
}

/* ------------------------------------------------------------------ */
/* Comparison                                                          */

/* The size goes into the hash as fixed little-endian 32-bit values so that
 * a hash printed on one machine means the same on another, and so that a
 * 2x3 and a 3x2 image with the same bytes differ. */
static uint64_t fnv1a(uint64_t h, const uint8_t *p, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        h ^= p[i];
        h *= UINT64_C(1099511628211);
    }
    return h;
}

uint64_t sl_image_hash(const sl_image *img)
{
    uint64_t h = UINT64_C(14695981039346656037);
    uint8_t size[8];
    uint32_t w = 0, hgt = 0;
    int i;

    if (img) {
        w = (uint32_t)img->width;
        hgt = (uint32_t)img->height;
    }
    for (i = 0; i < 4; i++) {
        size[i] = (uint8_t)(w >> (8 * i));
        size[4 + i] = (uint8_t)(hgt >> (8 * i));
    }
    h = fnv1a(h, size, sizeof size);
    if (img && img->pixels && img->width > 0 && img->height > 0)
        h = fnv1a(h, img->pixels, (size_t)img->width * (size_t)img->height * 3);
    return h;
}

static int channel_diff(uint8_t a, uint8_t b)
{
    return a > b ? a - b : b - a;
}

static bool pixel_bad(const sl_image *a, const sl_image *b, size_t idx, int tol)
{
    const uint8_t *p = a->pixels + idx * 3, *q = b->pixels + idx * 3;
    return channel_diff(p[0], q[0]) > tol || channel_diff(p[1], q[1]) > tol ||
           channel_diff(p[2], q[2]) > tol;
}

/* Recomputes badness on demand instead of keeping a per-pixel mask, so the
 * comparison needs no allocation and so cannot fail.  Called only when at
 * least 9 pixels are bad; the first miss in a block usually ends it. */
static bool find_bad_block(const sl_image *a, const sl_image *b, int tol)
{
    int x, y, dx, dy;
    size_t w = (size_t)a->width;

    for (y = 0; y + 2 < a->height; y++)
        for (x = 0; x + 2 < a->width; x++) {
            bool all = true;
            for (dy = 0; dy < 3 && all; dy++)
                for (dx = 2; dx >= 0 && all; dx--)
                    all = pixel_bad(a, b, (size_t)(y + dy) * w + (size_t)(x + dx), tol);
            if (all)
                return true;
        }
    return false;
}

sl_cmp_result sl_image_compare_tol(const sl_image *actual, const sl_image *expected,
                                   int channel_tol, long bad_budget)
{
    sl_cmp_result r;
    size_t npix, i;
    uint64_t sum_sq = 0;

    memset(&r, 0, sizeof r);
    r.hash_actual = sl_image_hash(actual);
    r.hash_expected = sl_image_hash(expected);
    if (!actual || !expected || actual->width != expected->width ||
        actual->height != expected->height || actual->width < 0 || actual->height < 0) {
        r.size_mismatch = true;
        r.verdict = SL_CMP_FAIL;
        return r;
    }
    npix = (size_t)actual->width * (size_t)actual->height;
    if (npix > 0 && (!actual->pixels || !expected->pixels)) {
        /* Not an image at all; never report it as a match. */
        r.verdict = SL_CMP_FAIL;
        return r;
    }

    for (i = 0; i < npix; i++) {
        const uint8_t *p = actual->pixels + i * 3, *q = expected->pixels + i * 3;
        bool bad = false;
        int c;
        for (c = 0; c < 3; c++) {
            int d = channel_diff(p[c], q[c]);
            sum_sq += (uint64_t)(d * d);
            if (d > r.max_diff)
                r.max_diff = d;
            if (d > channel_tol)
                bad = true;
        }
        if (bad)
            r.bad_pixels++;
    }
    /* Summed exactly in integers, divided in double: no rounding drift
     * however large the image. */
    r.rmse = npix ? sqrt((double)sum_sq / ((double)npix * 3.0)) : 0.0;
    if (r.bad_pixels >= 9)
        r.bad_block = find_bad_block(actual, expected, channel_tol);

    if (r.max_diff == 0)
        r.verdict = SL_CMP_EXACT;
    else if (r.bad_pixels > bad_budget || r.bad_block)
        r.verdict = SL_CMP_FAIL;
    else
        r.verdict = SL_CMP_DRIFT;
    return r;
}

sl_cmp_result sl_image_compare(const sl_image *actual, const sl_image *expected)
{
    return sl_image_compare_tol(actual, expected, SL_CMP_CHANNEL_TOL, SL_CMP_BAD_BUDGET);
}

const char *sl_cmp_verdict_name(sl_cmp_verdict v)
{
    switch (v) {
    case SL_CMP_EXACT:
        return "exact";
    case SL_CMP_DRIFT:
        return "drift";
    case SL_CMP_FAIL:
        return "fail";
    }
    return "unknown";
}

bool sl_image_diff(const sl_image *a, const sl_image *b, int gain, int tol, sl_image *out,
                   char *err, size_t errlen)
{
    size_t npix, i;

    if (!out) {
        set_err(err, errlen, "diff: no image to write into");
        return false;
    }
    out->width = out->height = 0;
    out->pixels = NULL;
    if (!a || !b || !a->pixels || !b->pixels) {
        set_err(err, errlen, "diff: missing input image");
        return false;
    }
    if (a->width != b->width || a->height != b->height) {
        set_err(err, errlen, "diff: images differ in size (%dx%d vs %dx%d)", a->width, a->height,
                b->width, b->height);
        return false;
    }
    if (gain < 0) {
        set_err(err, errlen, "diff: negative gain %d", gain);
        return false;
    }
    if (!sl_image_alloc(out, a->width, a->height, err, errlen))
        return false;
    /* Any non-zero difference times 255 already saturates; capping the
     * gain there keeps d * gain from overflowing. */
    if (gain > 255)
        gain = 255;
    npix = (size_t)a->width * (size_t)a->height;
    for (i = 0; i < npix; i++) {
        uint8_t *o = out->pixels + i * 3;
        int c;
        if (pixel_bad(a, b, i, tol)) {
            o[0] = 255;
            o[1] = 0;
            o[2] = 0;
            continue;
        }
        for (c = 0; c < 3; c++) {
            int v = channel_diff(a->pixels[i * 3 + c], b->pixels[i * 3 + c]) * gain;
            o[c] = (uint8_t)(v > 255 ? 255 : v);
        }
    }
    return true;
}
