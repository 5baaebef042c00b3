/*
 * image.c - the RGB image buffer: allocation, limits, row order.
 * (PNG files are png.c's, the golden comparison golden.c's.)
 */
#include "core/image/image.h"
#include "core/math/parse.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* One place decides the limits, so that sl_image_alloc, the contexts and
 * the PNG reader (which must refuse before libpng allocates its row
 * buffers) agree. */
bool sl_image_size_ok(int width, int height, char *err, size_t errlen)
{
    if (width <= 0 || height <= 0) {
        sl_fail(err, errlen, "invalid image size %dx%d (must be at least 1x1)", width, height);
        return false;
    }
    if (width > SL_IMAGE_MAX_DIM || height > SL_IMAGE_MAX_DIM ||
        (uint64_t)width * (uint64_t)height * 3u > SL_IMAGE_MAX_BYTES) {
        sl_fail(err, errlen, "image %dx%d exceeds the limit (%dx%d, %u MiB of RGB)", width,
                height, SL_IMAGE_MAX_DIM, SL_IMAGE_MAX_DIM, SL_IMAGE_MAX_BYTES / (1024u * 1024u));
        return false;
    }
    return true;
}

bool sl_image_alloc(sl_image *img, int width, int height, char *err, size_t errlen)
{
    if (!img) {
        sl_fail(err, errlen, "image: no image to allocate into");
        return false;
    }
    img->width = 0;
    img->height = 0;
    img->pixels = NULL;
    if (!sl_image_size_ok(width, height, err, errlen))
        return false;
    img->pixels = calloc((size_t)width * (size_t)height, 3);
    if (!img->pixels) {
        sl_fail(err, errlen, "image: out of memory allocating %dx%d", width, height);
        return false;
    }
    img->width = width;
    img->height = height;
    return true;
}

void sl_image_free(sl_image *img)
{
    if (!img)
        return;
    free(img->pixels);
    img->pixels = NULL;
    img->width = 0;
    img->height = 0;
}

void sl_image_flip_rows(sl_image *img)
{
    /* A fixed chunk keeps this allocation-free, so it cannot fail. */
    uint8_t tmp[256];
    size_t stride;
    int top, bottom;

    if (!img || !img->pixels || img->width <= 0 || img->height <= 1)
        return;
    stride = (size_t)img->width * 3;
    for (top = 0, bottom = img->height - 1; top < bottom; top++, bottom--) {
        uint8_t *a = img->pixels + (size_t)top * stride;
        uint8_t *b = img->pixels + (size_t)bottom * stride;
        size_t off = 0;
        while (off < stride) {
            size_t n = stride - off < sizeof tmp ? stride - off : sizeof tmp;
            memcpy(tmp, a + off, n);
            memcpy(a + off, b + off, n);
            memcpy(b + off, tmp, n);
            off += n;
        }
    }
}
