/*
 * wincmp - window captures for the real-window tests.
 *
 *   wincmp png CAPTURE.xwd OUT.png          convert an xwd capture to PNG
 *   wincmp same A B OUTDIR NAME             pass when every channel of every
 *                                           pixel is within 2 levels
 *   wincmp differ A B                       pass when some channel differs
 *                                           by more than 2 (negative checks)
 *
 * A and B are PNG or xwd files (told apart by the PNG signature).  The
 * window must equal shading-render's image to 2 levels per channel with no
 * bad-pixel budget, which is stricter than the goldens' check.  On a
 * failure "same" writes NAME.window.png, NAME.render.png and NAME.diff.png
 * (x16) into OUTDIR and prints their paths.  Exit 0 pass, 1 fail, 2 usage
 * or unreadable input.
 *
 * xwd's format (X11/XWDFile.h): a header of 25 big-endian 32-bit fields,
 * the window name, ncolors 12-byte colour entries, then the ZPixmap rows.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "core/image/golden.h"
#include "core/image/image.h"
#include "core/image/png.h"

#define TOL 2

static uint32_t be32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* The shift and width of a channel mask, e.g. 0xff0000 -> 16, 8. */
static void mask_shift(uint32_t mask, int *shift, int *bits)
{
    *shift = 0;
    *bits = 0;
    if (!mask)
        return;
    while (!(mask & 1u)) {
        mask >>= 1;
        ++*shift;
    }
    while (mask & 1u) {
        mask >>= 1;
        ++*bits;
    }
}

static bool read_xwd(const char *path, sl_image *out, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open", path);
        return false;
    }
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    uint8_t *d = size > 0 ? malloc((size_t)size) : NULL;
    bool ok = d && fread(d, 1, (size_t)size, f) == (size_t)size;
    fclose(f);
    if (!ok || size < 100) {
        free(d);
        snprintf(err, errlen, "%s: not an xwd file (too short)", path);
        return false;
    }
    uint32_t h[25];
    for (int i = 0; i < 25; i++)
        h[i] = be32(d + 4 * i);
    uint32_t header_size = h[0], version = h[1], format = h[2], width = h[4], height = h[5];
    uint32_t byte_order = h[7], bpp = h[11], bpl = h[12];
    uint32_t rmask = h[14], gmask = h[15], bmask = h[16], ncolors = h[19];
    uint64_t data_at = (uint64_t)header_size + 12ull * ncolors;
    if (version != 7 || format != 2 || (bpp != 32 && bpp != 24) || width < 1 || height < 1 ||
        width > SL_IMAGE_MAX_DIM || height > SL_IMAGE_MAX_DIM || bpl < width * (bpp / 8) ||
        data_at + (uint64_t)bpl * height > (uint64_t)size) {
        free(d);
        snprintf(err, errlen,
                 "%s: not a capture this tool reads: expected xwd version 7, ZPixmap, 24 or "
                 "32 bits per pixel",
                 path);
        return false;
    }
    if (!sl_image_alloc(out, (int)width, (int)height, err, errlen)) {
        free(d);
        return false;
    }
    int rs, rb, gs, gb, bs, bb;
    mask_shift(rmask, &rs, &rb);
    mask_shift(gmask, &gs, &gb);
    mask_shift(bmask, &bs, &bb);
    const uint32_t bytes = bpp / 8;
    for (uint32_t y = 0; y < height; y++) {
        const uint8_t *row = d + data_at + (uint64_t)y * bpl;
        for (uint32_t x = 0; x < width; x++) {
            const uint8_t *p = row + x * bytes;
            uint32_t v = 0;
            for (uint32_t k = 0; k < bytes; k++)
                v |= (uint32_t)p[k] << (byte_order == 0 ? 8 * k : 8 * (bytes - 1 - k));
            uint8_t *o = &out->pixels[3 * ((size_t)y * width + x)];
            /* 8-bit channels on every visual Xvfb offers at depth 24. */
            o[0] = (uint8_t)((v >> rs) & ((1u << rb) - 1));
            o[1] = (uint8_t)((v >> gs) & ((1u << gb) - 1));
            o[2] = (uint8_t)((v >> bs) & ((1u << bb) - 1));
        }
    }
    free(d);
    return true;
}

static bool read_any(const char *path, sl_image *out, char *err, size_t errlen)
{
    uint8_t sig[8] = {0};
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open", path);
        return false;
    }
    size_t n = fread(sig, 1, sizeof sig, f);
    fclose(f);
    if (n == 8 && memcmp(sig, "\x89PNG\r\n\x1a\n", 8) == 0)
        return sl_png_read(path, out, err, errlen);
    return read_xwd(path, out, err, errlen);
}

int main(int argc, char **argv)
{
    char err[512];
    sl_image a = {0}, b = {0};
    if (argc == 4 && strcmp(argv[1], "png") == 0) {
        if (!read_any(argv[2], &a, err, sizeof err) || !sl_png_write(argv[3], &a, err, sizeof err)) {
            fprintf(stderr, "wincmp: %s\n", err);
            return 2;
        }
        sl_image_free(&a);
        return 0;
    }
    bool same = argc == 6 && strcmp(argv[1], "same") == 0;
    bool differ = argc == 4 && strcmp(argv[1], "differ") == 0;
    if (!same && !differ) {
        fprintf(stderr, "usage: wincmp png IN OUT.png | same A B OUTDIR NAME | differ A B\n");
        return 2;
    }
    if (!read_any(argv[2], &a, err, sizeof err) || !read_any(argv[3], &b, err, sizeof err)) {
        fprintf(stderr, "wincmp: %s\n", err);
        return 2;
    }
    sl_cmp_result r = sl_image_compare_tol(&a, &b, TOL, 0);
    bool equal = r.verdict != SL_CMP_FAIL;
    if (r.size_mismatch)
        printf("sizes differ: %dx%d and %dx%d\n", a.width, a.height, b.width, b.height);
    else
        printf("%s: max %d levels, rmse %.3f, %ld pixels beyond %d\n",
               r.verdict == SL_CMP_EXACT ? "exact" : equal ? "within tolerance" : "DIFFERENT",
               r.max_diff, r.rmse, r.bad_pixels, TOL);
    if (same && !equal) {
        char path[4096];
        mkdir(argv[4], 0777);
        snprintf(path, sizeof path, "%s/%s.window.png", argv[4], argv[5]);
        if (sl_png_write(path, &a, err, sizeof err))
            printf("  window: %s\n", path);
        snprintf(path, sizeof path, "%s/%s.render.png", argv[4], argv[5]);
        if (sl_png_write(path, &b, err, sizeof err))
            printf("  render: %s\n", path);
        sl_image d;
        if (!r.size_mismatch && sl_image_diff(&a, &b, 16, TOL, &d, err, sizeof err)) {
            snprintf(path, sizeof path, "%s/%s.diff.png", argv[4], argv[5]);
            if (sl_png_write(path, &d, err, sizeof err))
                printf("  diff:   %s (x16, red = beyond %d levels)\n", path, TOL);
            sl_image_free(&d);
        }
    }
    sl_image_free(&a);
    sl_image_free(&b);
    return (same ? equal : !equal) ? 0 : 1;
}
