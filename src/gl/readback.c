/* readback.c - pixels, coverage and strings read from the context (see readback.h). */
#include "gl/readback.h"

#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/math/simd.h"

static SL_SIMD_CLONES void rgba_to_rgb(const uint8_t *p, uint8_t *q, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        q[3 * i] = p[4 * i];
        q[3 * i + 1] = p[4 * i + 1];
        q[3 * i + 2] = p[4 * i + 2];
    }
}

static SL_SIMD_CLONES void covered_row(const GLuint *d, uint8_t *cov, int w)
{
    for (int i = 0; i < w; i++)
        cov[i] = d[i] != 0xFFFFFFFFu;
}

bool sl_read_rgb(int x, int y, int w, int h, sl_image *out, char *err, size_t errlen)
{
    if (!sl_image_alloc(out, w, h, err, errlen))
        return false;
    if (!sl_read_rgb_gl_rows(x, y, w, h, out->pixels, (size_t)w, err, errlen)) {
        sl_image_free(out);
        return false;
    }
    sl_image_flip_rows(out);
    return true;
}

bool sl_read_rgb_gl_rows(int x, int y, int w, int h, uint8_t *rgb, size_t stride, char *err,
                         size_t errlen)
{
    /* RGBA, then RGB here: Mesa reads RGBA by copying rows, and RGB by
     * converting each pixel, 5x the time at 600x600 (measured on
     * llvmpipe; the conversion below is a SIMD loop). */
    uint8_t *rgba = malloc(4 * (size_t)w * (size_t)h);
    if (!rgba) {
        snprintf(err, errlen, "out of memory reading a %dx%d image", w, h);
        return false;
    }
    /* glReadPixels waits for the frame anyway; glFinish first says so,
     * as the OSMesa demos do, whatever the driver queues. */
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, errlen, "GL error 0x%04x while reading the image", (unsigned)e);
        free(rgba);
        return false;
    }
    for (int row = 0; row < h; row++)
        rgba_to_rgb(rgba + 4 * (size_t)row * (size_t)w, rgb + 3 * (size_t)row * stride,
                    (size_t)w);
    free(rgba);
    return true;
}

static bool read_coverage(int x, int y, int w, int h, bool top_first, uint8_t *cov,
                          size_t stride, char *err, size_t errlen)
{
    GLuint *depth = malloc((size_t)w * (size_t)h * sizeof *depth);
    if (!depth) {
        snprintf(err, errlen, "out of memory reading a %dx%d depth buffer", w, h);
        return false;
    }
    /* As unsigned integers: the depth buffer's own fixed-point values
     * scaled to 32 bits, the cleared 1.0 all ones (the spec's conversion
     * of the largest value), so "written" is "not all ones", exactly;
     * and Mesa converts to float in twice the time (measured). */
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
    /* GL's rows are bottom-up; the image and the reference are top-first. */
    for (int row = 0; row < h; row++)
        covered_row(depth + (size_t)(top_first ? h - 1 - row : row) * (size_t)w,
                    cov + (size_t)row * stride, w);
    free(depth);
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, errlen, "GL error 0x%04x while reading the depth buffer", (unsigned)e);
        return false;
    }
    return true;
}

bool sl_read_coverage(int x, int y, int w, int h, uint8_t *cov, char *err, size_t errlen)
{
    return read_coverage(x, y, w, h, true, cov, (size_t)w, err, errlen);
}

bool sl_read_coverage_gl_rows(int x, int y, int w, int h, uint8_t *cov, size_t stride,
                              char *err, size_t errlen)
{
    return read_coverage(x, y, w, h, false, cov, stride, err, errlen);
}

bool sl_read_mask_gl_rows(int x, int y, int w, int h, uint8_t *cov, char *err,
                          size_t errlen)
{
    uint8_t *rgba = malloc((size_t)w * (size_t)h * 4);
    if (!rgba) {
        snprintf(err, errlen, "out of memory reading a %dx%d mask", w, h);
        return false;
    }
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) {
        /* The colour channels only: a drawable without alpha reads 255. */
        for (size_t i = 0; i < (size_t)w * (size_t)h; i++) {
            const uint8_t *p = rgba + 4 * i;
            cov[i] = (p[0] | p[1] | p[2]) != 0;
        }
    }
    free(rgba);
    if (e != GL_NO_ERROR) {
        snprintf(err, errlen, "GL error 0x%04x while reading the mask", (unsigned)e);
        return false;
    }
    return true;
}

const char *sl_gl_renderer(void)
{
    const GLubyte *s = glGetString(GL_RENDERER);
    return s ? (const char *)s : "unknown";
}

const char *sl_gl_version(void)
{
    const GLubyte *s = glGetString(GL_VERSION);
    return s ? (const char *)s : "unknown";
}
