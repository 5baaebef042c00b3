/*
 * export_c.h - a frame written as a standalone C program (no GL).
 */
#ifndef SHADING_EXPORT_C_H
#define SHADING_EXPORT_C_H

#include <stdbool.h>
#include <stddef.h>
#include "core/state/frame.h"

/* The frame as a standalone C program in the lecture's style (GLUT,
 * legacy GL only, the icosahedron of slides 52-53 with mesh.c's two
 * fixes, the recursion of slides 61-65) that draws the same image at
 * w x h.  Built with -DSHADING_EXPORT_HEADLESS and linked with -lOSMesa
 * -lm it takes an output path as its only argument and writes the image
 * there as a binary PPM instead of opening a window.  `origin` goes into
 * the header comment (the command that made it).  Returns a malloc'd
 * string, or NULL when memory runs out. */
char *sl_export_c(const sl_frame *f, int w, int h, const char *origin);
/* Writes sl_export_c's text to path atomically (a temporary file in the
 * same directory, then rename): a failure leaves path as it was. */
bool sl_export_c_write(const char *path, const sl_frame *f, int w, int h, const char *origin,
                       char *err, size_t errlen);

#endif
