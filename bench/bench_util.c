/* bench_util.c - read-back, silhouette error, UV matching (see bench_util.h). */
#include "bench_util.h"

#include "gl/readback.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool sl_bench_capture(sl_headless *ctx, int w, int h, sl_image *img, uint8_t *cov, char *err,
                      size_t errlen)
{
    if (!sl_headless_read(ctx, img, err, errlen))
        return false;
    if (!sl_read_coverage(0, 0, w, h, cov, err, errlen)) {
        sl_image_free(img);
        return false;
    }
    return true;
}

double sl_bench_silhouette_dist(const uint8_t *cov, int w, int h)
{
    const double r = (w < h ? w : h) / 3.0, cx = w / 2.0, cy = h / 2.0;
    double worst = 0.0;
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
            double d = sqrt(dx * dx + dy * dy);
            bool exact = d < r;
            if (exact != (cov[(size_t)y * (size_t)w + (size_t)x] != 0) && fabs(d - r) > worst)
                worst = fabs(d - r);
        }
    }
    return worst;
}

void sl_bench_uv_match(uint64_t target, int *slices, int *stacks)
{
    double best = INFINITY;
    *slices = 3;
    *stacks = 2;
    for (int st = 2; st <= 4096; st++) {
        long sl = lround((double)target / (2.0 * (st - 1)));
        if (sl < 3 || sl > 65536)
            continue;
        double tris = 2.0 * (double)sl * (st - 1);
        /* Count first, then gluSphere's usual shape (slices = 2 stacks). */
        double cost = fabs(tris - (double)target) / (double)target +
                      0.05 * fabs(log((double)sl / (2.0 * st)));
        if (cost < best) {
            best = cost;
            *slices = (int)sl;
            *stacks = st;
        }
    }
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double sl_bench_median(double *v, int n)
{
    if (n <= 0)
        return NAN;
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
