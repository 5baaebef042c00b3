/*
 * headless_common.h - what every backend of headless.h does alike
 * (headless_osmesa.c, headless_egl.c, web_headless.c): the size check and
 * the allocation before a context is made.
 *
 * Each backend's struct sl_headless begins with an sl_headless_size, so
 * that the allocation can fill it in whatever follows.
 */
#ifndef SHADING_HEADLESS_COMMON_H
#define SHADING_HEADLESS_COMMON_H

#include <stddef.h>

/* The first member of every backend's struct sl_headless. */
typedef struct sl_headless_size {
    int width, height;
} sl_headless_size;

/* A zeroed context of size bytes (a backend's struct sl_headless, which
 * begins with an sl_headless_size) whose size is width x height.  The
 * image limit is checked first, so that an absurd size is refused before
 * any buffer is allocated.  NULL with a reason. */
void *sl_headless_alloc(size_t size, int width, int height, char *err, size_t errlen);

#endif
