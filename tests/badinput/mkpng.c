/*
 * mkpng - writes the PNG fixtures of the bad-input tests with libpng
 * directly (not with sl_png_write, so the reader is tried against a second
 * encoder):
 *
 *   mkpng FORMAT WIDTH HEIGHT OUT.png     FORMAT: rgb8 rgb16 rgba8 grey8
 *
 * Every format carries the same picture: rgb16 holds each 8-bit value
 * times 257 (exactly v after scaling back), rgba8 adds an opaque alpha,
 * grey8 is the picture's red channel (so a grey golden equals an RGB
 * actual only where r = g = b, which this pattern never is).
 */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned channel(int x, int y, int c)
{
    static const unsigned k[3][2] = {{31, 7}, {5, 47}, {13, 3}};
    return (unsigned)(x * (int)k[c][0] + y * (int)k[c][1] + 40 * c) & 255u;
}

int main(int argc, char **argv)
{
    if (argc != 5) {
        fprintf(stderr, "usage: mkpng rgb8|rgb16|rgba8|grey8 W H OUT.png\n");
        return 2;
    }
    const char *fmt = argv[1];
    int w = atoi(argv[2]), h = atoi(argv[3]);
    int type, depth = 8, ch;
    if (strcmp(fmt, "rgb8") == 0) {
        type = PNG_COLOR_TYPE_RGB;
        ch = 3;
    } else if (strcmp(fmt, "rgb16") == 0) {
        type = PNG_COLOR_TYPE_RGB;
        ch = 3;
        depth = 16;
    } else if (strcmp(fmt, "rgba8") == 0) {
        type = PNG_COLOR_TYPE_RGBA;
        ch = 4;
    } else if (strcmp(fmt, "grey8") == 0) {
        type = PNG_COLOR_TYPE_GRAY;
        ch = 1;
    } else {
        fprintf(stderr, "mkpng: unknown format '%s'\n", fmt);
        return 2;
    }
    if (w < 1 || h < 1 || w > 4096 || h > 4096) {
        fprintf(stderr, "mkpng: size %dx%d out of range\n", w, h);
        return 2;
    }
    FILE *f = fopen(argv[4], "wb");
    if (!f) {
        perror(argv[4]);
        return 1;
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    size_t stride = (size_t)w * (size_t)ch * (size_t)(depth / 8);
    unsigned char *row = malloc(stride);
    if (!png || !info || !row || setjmp(png_jmpbuf(png))) {
        fprintf(stderr, "mkpng: libpng failed\n");
        fclose(f);
        return 1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, depth, type, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < h; y++) {
        unsigned char *p = row;
        for (int x = 0; x < w; x++) {
            for (int c = 0; c < ch; c++) {
                unsigned v = c == 3 ? 255u : channel(x, y, ch == 1 ? 0 : c);
                if (depth == 16) {
                    *p++ = (unsigned char)v; /* v * 257: high and low byte both v */
                    *p++ = (unsigned char)v;
                } else {
                    *p++ = (unsigned char)v;
                }
            }
        }
        png_write_row(png, row);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    free(row);
    return fclose(f) == 0 ? 0 : 1;
}
