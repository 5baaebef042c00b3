/*
 * readback.h - what the lab reads back from the current GL context: the
 * colour of a rectangle, which of its pixels a frame covered, and the
 * context's renderer and version strings.
 *
 * Every read-back of the lab goes through here (the headless contexts,
 * the window's screenshot, the per-pixel error view, the benchmark), so
 * glFinish, the pack alignment and the row flip are written once.  Needs
 * a current context; knows nothing of which kind.
 */
#ifndef SHADING_READBACK_H
#define SHADING_READBACK_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/image/image.h"

/* Reads the colour of the rectangle (x, y, w, h) of the current read
 * buffer into out (allocated here) after glFinish, rows flipped top-first
 * as a PNG wants; false with a reason on a GL error. */
bool sl_read_rgb(int x, int y, int w, int h, sl_image *out, char *err, size_t errlen);
/* Which pixels of (x, y, w, h) a frame covered: cov[i] = 1 where the depth
 * buffer was written (below the cleared 1.0, read as integers: all ones
 * is 1.0 exactly), top row first like
 * sl_read_rgb's image; cov holds w * h bytes.  Robust where the lit colour
 * is black. */
bool sl_read_coverage(int x, int y, int w, int h, uint8_t *cov, char *err, size_t errlen);
/* The same two in GL's own row order, bottom row first, as glDrawPixels
 * takes them back (the per-pixel views keep their images so and flip
 * nothing), into the caller's memory: row r of (x, y, w, h) at rgb +
 * 3 * r * stride and cov + r * stride, so a rectangle can go straight
 * into its place in a larger image of stride columns. */
bool sl_read_rgb_gl_rows(int x, int y, int w, int h, uint8_t *rgb, size_t stride, char *err,
                         size_t errlen);
bool sl_read_coverage_gl_rows(int x, int y, int w, int h, uint8_t *cov, size_t stride,
                              char *err, size_t errlen);
/* Coverage from a mask in the colour buffer instead (render.h's
 * sl_render_mask: black where nothing was drawn), GL's row order:
 * cov[i] = 1 where the pixel is not black.  WebGL reads no depth buffer
 * (glReadPixels(GL_DEPTH_COMPONENT) is GL_INVALID_ENUM there); GL_RGBA
 * with GL_UNSIGNED_BYTE is the one read every GL and WebGL take. */
bool sl_read_mask_gl_rows(int x, int y, int w, int h, uint8_t *cov, char *err,
                          size_t errlen);

/* GL's renderer and version strings of the current context, "unknown"
 * without one: for --stats and the goldens' provenance. */
const char *sl_gl_renderer(void);
const char *sl_gl_version(void);

#endif
