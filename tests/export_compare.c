/* export_compare.c - compares the binary PPM an exported program wrote
 * with shading-render's PNG: same size, every channel within 2 levels
 * Prints the figures; exit 0 on a match, 1 on a mismatch, 2
 * on unreadable input. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/image/image.h"
#include "core/image/png.h"

static bool read_ppm(const char *path, sl_image *img, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "cannot open '%s'", path);
        return false;
    }
    int w = 0, h = 0, maxv = 0;
    bool ok = fscanf(f, "P6 %d %d %d", &w, &h, &maxv) == 3 && maxv == 255 && fgetc(f) != EOF &&
              sl_image_alloc(img, w, h, err, errlen);
    if (ok && fread(img->pixels, 1, (size_t)w * (size_t)h * 3, f) != (size_t)w * (size_t)h * 3) {
        sl_image_free(img);
        ok = false;
    }
    if (!ok)
        snprintf(err, errlen, "'%s' is not a complete binary PPM (P6, 255)", path);
    fclose(f);
    return ok;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: export_compare EXPORTED.ppm RENDERED.png\n");
        return 2;
    }
    char err[512];
    sl_image a = {0}, b = {0};
    if (!read_ppm(argv[1], &a, err, sizeof err) || !sl_png_read(argv[2], &b, err, sizeof err)) {
        fprintf(stderr, "export_compare: %s\n", err);
        return 2;
    }
    if (a.width != b.width || a.height != b.height) {
        printf("size %dx%d != %dx%d\n", a.width, a.height, b.width, b.height);
        return 1;
    }
    int maxd = 0;
    size_t bad = 0, differ = 0, n = (size_t)a.width * (size_t)a.height;
    for (size_t i = 0; i < n; i++) {
        int m = 0;
        for (int c = 0; c < 3; c++) {
            int d = abs((int)a.pixels[3 * i + c] - (int)b.pixels[3 * i + c]);
            if (d > m)
                m = d;
        }
        if (m > maxd)
            maxd = m;
        differ += m > 0;
        bad += m > 2;
    }
    printf("size=%dx%d max=%d differing_px=%zu over_2_px=%zu\n", a.width, a.height, maxd, differ, bad);
    sl_image_free(&a);
    sl_image_free(&b);
    return bad ? 1 : 0;
}
