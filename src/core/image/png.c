/*
 * png.c - PNG files (libpng): reading any PNG as 8-bit RGB, writing one
 * through sl_write_file (file_write.c), atomically.
 *
 * libpng reports errors by longjmp.  Every setjmp here lives in a small
 * function whose own locals are all set before the setjmp; the state that
 * changes while decoding lives in a context struct owned by the caller, so
 * nothing the error path reads is an indeterminate automatic variable.
 */
#include "core/image/png.h"
#include "core/math/parse.h"

#include <errno.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <png.h>

#include "core/image/file_write.h"

/* The image limits (image.c) with the file's name in front. */
static bool dims_ok(png_uint_32 width, png_uint_32 height, const char *name, char *err,
                    size_t errlen)
{
    char why[200];
    /* PNG caps both at 2^31 - 1, so they fit an int. */
    if (width > PNG_UINT_31_MAX || height > PNG_UINT_31_MAX) {
        sl_fail(err, errlen, "%s: image %lux%lu exceeds the limit", name, (unsigned long)width,
                (unsigned long)height);
        return false;
    }
    if (sl_image_size_ok((int)width, (int)height, why, sizeof why))
        return true;
    sl_fail(err, errlen, "%s: %s", name, why);
    return false;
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
    if (!sl_image_size_ok((int)width, (int)height, NULL, 0)) {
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
        sl_fail(err, errlen, "%s: out of memory (libpng read struct)", c->name);
        return false;
    }
    info = png_create_info_struct(png);
    if (!info) {
        png_destroy_read_struct(&png, NULL, NULL);
        sl_fail(err, errlen, "%s: out of memory (libpng info struct)", c->name);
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
        sl_fail(err, errlen, "%s: truncated PNG (data ends after %zu bytes)", c->name, c->pos);
        break;
    case FAIL_IO:
        sl_fail(err, errlen, "%s: read error (%s)", c->name, strerror(c->io_errno));
        break;
    case FAIL_LIMITS:
        dims_ok(c->width, c->height, c->name, err, errlen);
        break;
    case FAIL_FORMAT:
        sl_fail(err, errlen, "%s: %s", c->name, c->msg);
        break;
    case FAIL_NOMEM:
        sl_fail(err, errlen, "%s: out of memory for the pixels", c->name);
        break;
    case FAIL_LIBPNG:
    case FAIL_NONE:
    default:
        sl_fail(err, errlen, "%s: truncated or corrupt PNG (libpng: %s)", c->name, c->msg);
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
        sl_fail(err, errlen, "%s: not a PNG file (empty)", name);
        return false;
    }
    if (n < 8 || png_sig_cmp(sig, 0, 8) != 0) {
        sl_fail(err, errlen, "%s: not a PNG file (bad signature)", name);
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
        sl_fail(err, errlen, "%s: no image to read into", path ? path : "(null)");
        return false;
    }
    out->width = out->height = 0;
    out->pixels = NULL;
    if (!path) {
        sl_fail(err, errlen, "(null): no file name");
        return false;
    }
    memset(&c, 0, sizeof c);
    c.name = path;
    c.fp = fopen(path, "rb");
    if (!c.fp) {
        sl_fail(err, errlen, "%s: cannot open (%s)", path, strerror(errno));
        return false;
    }
    n = fread(sig, 1, sizeof sig, c.fp);
    if (n < sizeof sig && ferror(c.fp)) {
        sl_fail(err, errlen, "%s: read error (%s)", path, strerror(errno));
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
        sl_fail(err, errlen, "<memory>: no image to read into");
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

/* The emitter sl_write_file runs: encodes into the temporary file (or the
 * device), the reason without the path. */
static bool emit_png(FILE *f, void *ctx, char *err, size_t errlen)
{
    struct png_wctx c;

    memset(&c, 0, sizeof c);
    c.fp = f;
    if (encode(&c, ctx))
        return true;
    if (c.io_errno)
        sl_fail(err, errlen, "%s", strerror(c.io_errno));
    else
        sl_fail(err, errlen, "cannot encode PNG (libpng: %s)", c.msg);
    return false;
}

bool sl_png_write(const char *path, const sl_image *img, char *err, size_t errlen)
{
    char why[200];

    if (!path || !*path) {
        sl_fail(err, errlen, "cannot write '': the file name is empty: expected a path");
        return false;
    }
    if (!img || !img->pixels) {
        sl_fail(err, errlen, "cannot write '%.240s': no image to write", path);
        return false;
    }
    if (!sl_image_size_ok(img->width, img->height, why, sizeof why)) {
        sl_fail(err, errlen, "cannot write '%.240s': %s", path, why);
        return false;
    }
    return sl_write_file(path, emit_png, (void *)img, NULL, err, errlen);
}
