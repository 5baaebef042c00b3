/* headless_common.c - the headless backends' shared steps (headless_common.h). */
#include "platform/headless_common.h"

#include <stdio.h>
#include <stdlib.h>

#include "core/image/image.h"

void *sl_headless_alloc(size_t size, int width, int height, char *err, size_t errlen)
{
    if (!sl_image_size_ok(width, height, err, errlen))
        return NULL;
    sl_headless_size *s = calloc(1, size);
    if (!s) {
        snprintf(err, errlen, "out of memory creating a %dx%d context", width, height);
        return NULL;
    }
    s->width = width;
    s->height = height;
    return s;
}
