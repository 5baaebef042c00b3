/* headless_osmesa.c - the OSMesa backend of headless.h. */
#include "platform/headless.h"

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "gl/readback.h"
#include "platform/headless_common.h"

struct sl_headless {
    sl_headless_size size; /* first (headless_common.h) */
    OSMesaContext ctx;
    unsigned char *buffer;
};

const char *sl_headless_backend(void)
{
    return "osmesa";
}

sl_headless *sl_headless_create(int width, int height, char *err, size_t errlen)
{
    sl_headless *h = sl_headless_alloc(sizeof *h, width, height, err, errlen);
    if (!h)
        return NULL;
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
    return sl_read_rgb(0, 0, h->size.width, h->size.height, out, err, errlen);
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
