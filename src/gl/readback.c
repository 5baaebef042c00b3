/* readback.c - pixels, coverage and strings read from the context (see readback.h). */
#include "gl/readback.h"

#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

bool sl_read_rgb(int x, int y, int w, int h, sl_image *out, char *err, size_t errlen)
{
    if (!sl_read_rgb_gl_rows(x, y, w, h, out, err, errlen))
        return false;
    sl_image_flip_rows(out);
    return true;
}

bool sl_read_rgb_gl_rows(int x, int y, int w, int h, sl_image *out, char *err, size_t errlen)
{
    if (!sl_image_alloc(out, w, h, err, errlen))
        return false;
    /* glReadPixels waits for the frame anyway; glFinish first says so,
     * as the OSMesa demos do, whatever the driver queues. */
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, w, h, GL_RGB, GL_UNSIGNED_BYTE, out->pixels);
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, errlen, "GL error 0x%04x while reading the image", (unsigned)e);
        sl_image_free(out);
        return false;
    }
    return true;
}

static bool read_coverage(int x, int y, int w, int h, bool top_first, uint8_t *cov, char *err,
                          size_t errlen)
{
    float *depth = malloc((size_t)w * (size_t)h * sizeof *depth);
    if (!depth) {
        snprintf(err, errlen, "out of memory reading a %dx%d depth buffer", w, h);
        return false;
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    /* GL's rows are bottom-up; the image and the reference are top-first. */
    for (int row = 0; row < h; row++) {
        const float *src = depth + (size_t)(top_first ? h - 1 - row : row) * w;
        for (int col = 0; col < w; col++)
            cov[(size_t)row * w + col] = src[col] < 1.0f;
    }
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
    return read_coverage(x, y, w, h, true, cov, err, errlen);
}

bool sl_read_coverage_gl_rows(int x, int y, int w, int h, uint8_t *cov, char *err,
                              size_t errlen)
{
    return read_coverage(x, y, w, h, false, cov, err, errlen);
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
