/* headless_osmesa.c - the OSMesa backend of headless.h. */
#include "shading/headless.h"

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

struct sl_headless {
    OSMesaContext ctx;
    unsigned char *buffer;
    int width, height;
};

const char *sl_headless_backend(void)
{
    return "osmesa";
}

sl_headless *sl_headless_create(int width, int height, char *err, size_t errlen)
{
    /* The image limit is checked first so that an absurd size is refused
     * before any buffer is allocated. */
    if (!sl_image_size_ok(width, height, err, errlen))
        return NULL;

    sl_headless *h = calloc(1, sizeof *h);
    if (!h) {
        snprintf(err, errlen, "out of memory creating a %dx%d context", width, height);
        return NULL;
    }
    h->width = width;
    h->height = height;
    h->buffer = malloc((size_t)width * (size_t)height * 4);
    /* RGBA with a 24-bit depth buffer, no stencil or accumulation. */
    h->ctx = h->buffer ? OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL) : NULL;
    if (!h->ctx || !OSMesaMakeCurrent(h->ctx, h->buffer, GL_UNSIGNED_BYTE, width, height)) {
        snprintf(err, errlen, "cannot create an OSMesa context of %dx%d", width, height);
        sl_headless_destroy(h);
        return NULL;
    }
    /* OSMesa's buffer is bottom-up like GL's, which glReadPixels also is. */
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    return h;
}

bool sl_headless_read(sl_headless *h, sl_image *out, char *err, size_t errlen)
{
    if (!sl_image_alloc(out, h->width, h->height, err, errlen))
        return false;
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, h->width, h->height, GL_RGB, GL_UNSIGNED_BYTE, out->pixels);
    sl_image_flip_rows(out);
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, errlen, "GL error 0x%04x while reading the image", (unsigned)e);
        sl_image_free(out);
        return false;
    }
    return true;
}

void sl_headless_destroy(sl_headless *h)
{
    if (!h)
        return;
    if (h->ctx)
        OSMesaDestroyContext(h->ctx);
    free(h->buffer);
    free(h);
}
