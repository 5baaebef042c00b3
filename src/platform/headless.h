/*
 * headless.h - an off-screen GL context for shading-render and the tests.
 *
 * One small interface so the backend can change without touching the core
 * (headless_osmesa.c or headless_egl.c implements it, one per program):
 * OSMesa today (Mesa <= 25.0); an EGL surfaceless backend is its successor
 * (Mesa 25.1 removed OSMesa).  The context renders legacy (compatibility
 * profile) GL into an RGBA colour buffer with a 24-bit depth buffer.
 */
#ifndef SHADING_HEADLESS_H
#define SHADING_HEADLESS_H

#include <stdbool.h>
#include <stddef.h>

#include "core/image/image.h"

typedef struct sl_headless sl_headless;

/* Creates a w x h context and makes it current.  NULL with a reason when
 * the size is beyond the backend's or the image limit, or GL fails. */
sl_headless *sl_headless_create(int width, int height, char *err, size_t errlen);
/* glFinish, then reads the colour buffer into out (allocated here), rows
 * flipped to top-first as a PNG wants. */
bool sl_headless_read(sl_headless *h, sl_image *out, char *err, size_t errlen);
void sl_headless_destroy(sl_headless *h);
/* "osmesa" or "egl".  (GL's renderer and version strings are readback.h's
 * sl_gl_renderer and sl_gl_version, whatever the backend.) */
const char *sl_headless_backend(void);

#endif
