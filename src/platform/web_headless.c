/*
 * web_headless.c - the browser backend of headless.h: shading-render's
 * "off-screen" context is the page's canvas (web_gl.h), sized to the
 * picture and read back as the native backends read theirs.
 */
#include "platform/headless.h"

#include <stdio.h>
#include <stdlib.h>

#include "gl/readback.h"
#include "platform/web_gl.h"

struct sl_headless {
    int width, height;
};

const char *sl_headless_backend(void)
{
    return "webgl";
}

sl_headless *sl_headless_create(int width, int height, char *err, size_t errlen)
{
    if (!sl_image_size_ok(width, height, err, errlen))
        return NULL;
    sl_headless *h = calloc(1, sizeof *h);
    if (!h) {
        snprintf(err, errlen, "out of memory creating a %dx%d context", width, height);
        return NULL;
    }
    h->width = width;
    h->height = height;
    if (!sl_web_gl_open(width, height, err, errlen)) {
        free(h);
        return NULL;
    }
    return h;
}

bool sl_headless_read(sl_headless *h, sl_image *out, char *err, size_t errlen)
{
    return sl_read_rgb(0, 0, h->width, h->height, out, err, errlen);
}

/* The context stays: gl4es keeps its state for it (web_gl.h). */
void sl_headless_destroy(sl_headless *h)
{
    free(h);
}
