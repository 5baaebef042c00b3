/*
 * bench_util.h - what shading-bench and tests/test_depth_auto.c share:
 * reading back an image with its coverage, the measured silhouette error,
 * and the UV sphere that matches an icosphere's triangle count.
 */
#ifndef SHADING_BENCH_UTIL_H
#define SHADING_BENCH_UTIL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "platform/headless.h"
#include "core/image/image.h"

/* glFinish, then the colour buffer into img (allocated here, top row
 * first) and the coverage into cov (w * h bytes, top row first, 1 where
 * the depth buffer was written: robust for a scene whose lit colour is
 * black somewhere). */
bool sl_bench_capture(sl_headless *ctx, int w, int h, sl_image *img, uint8_t *cov, char *err,
                      size_t errlen);

/* The silhouette error of a coverage mask against the exact unit sphere of
 * the contract's view (centre of the viewport, radius min(w,h)/3 pixels):
 * the largest distance in pixels between the exact outline and a pixel
 * centre covered by one and not the other; 0 when they agree. */
double sl_bench_silhouette_dist(const uint8_t *cov, int w, int h);

/* The UV sphere (slices x stacks, gluSphere's layout, slices about twice
 * stacks as gluSphere is usually called) whose 2 * slices * (stacks - 1)
 * triangles are nearest to target. */
void sl_bench_uv_match(uint64_t target, int *slices, int *stacks);

/* Median of n doubles (sorts in place). */
double sl_bench_median(double *v, int n);

#endif
