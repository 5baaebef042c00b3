/*
 * pngeq - the Wine tests' picture check: two PNGs hold the same pixels,
 * every channel of every pixel, no tolerance.
 *
 *   pngeq A.png B.png     exit 0 equal, 1 different (how many pixels, the
 *                         first one and its values), 2 unreadable
 *
 * The pixels, not the bytes: both builds' libpng and zlib are 1.6.39 and
 * 1.2.13 today, but a PNG may be encoded differently and hold the same
 * picture.
 */
#include <stdio.h>
#include <string.h>

#include "core/image/png.h"

int main(int argc, char **argv)
{
    sl_image a = {0}, b = {0};
    char err[512];
    if (argc != 3) {
        fprintf(stderr, "usage: pngeq A.png B.png\n");
        return 2;
    }
    if (!sl_png_read(argv[1], &a, err, sizeof err) || !sl_png_read(argv[2], &b, err, sizeof err)) {
        fprintf(stderr, "pngeq: %s\n", err);
        sl_image_free(&a);
        return 2;
    }
    int st = 0;
    if (a.width != b.width || a.height != b.height) {
        printf("sizes differ: %dx%d against %dx%d\n", a.width, a.height, b.width, b.height);
        st = 1;
    } else {
        long n = 0, first = -1;
        for (long i = 0; i < (long)a.width * a.height; i++)
            if (memcmp(a.pixels + 3 * i, b.pixels + 3 * i, 3) != 0 && n++ == 0)
                first = i;
        if (n) {
            const uint8_t *p = a.pixels + 3 * first, *q = b.pixels + 3 * first;
            printf("%ld of %ld pixels differ; the first at (%ld,%ld): %d,%d,%d against %d,%d,%d\n",
                   n, (long)a.width * a.height, first % a.width, first / a.width, p[0], p[1],
                   p[2], q[0], q[1], q[2]);
            st = 1;
        } else {
            printf("%dx%d, every pixel equal\n", a.width, a.height);
        }
    }
    sl_image_free(&a);
    sl_image_free(&b);
    return st;
}
