/*
 * web_headless.c - the browser backend of headless.h: shading-render's
 * "off-screen" context is the page's canvas (web_gl.h), sized to the
 * picture and read back as the native backends read theirs.
 */
#include "platform/headless.h"

#include <stdlib.h>

#include "gl/readback.h"
#include "platform/headless_common.h"
#include "platform/web_gl.h"

struct sl_headless {
    sl_headless_size size; /* the only member: the context is the page's */
};

const char *sl_headless_backend(void)
{
    return "webgl";
}

sl_headless *sl_headless_create(int width, int height, char *err, size_t errlen)
{
    sl_headless *h = sl_headless_alloc(sizeof *h, width, height, err, errlen);
    if (!h)
        return NULL;
    if (!sl_web_gl_open(width, height, err, errlen)) {
        free(h);
        return NULL;
    }
    return h;
}

bool sl_headless_read(sl_headless *h, sl_image *out, char *err, size_t errlen)
{
    return sl_read_rgb(0, 0, h->size.width, h->size.height, out, err, errlen);
}

/* The context stays: gl4es keeps its state for it (web_gl.h). */
void sl_headless_destroy(sl_headless *h)
{
    free(h);
}
