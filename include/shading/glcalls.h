/*
 * glcalls.h - the GL calls a frame makes, as C text with their current
 * values (no GL: a pure text generator).
 *
 * Nate Robins' tutors show, beside the picture, the calls that make it;
 * the lab does the same in the window's GL-call panel, and
 * shading-render --export-c writes the same calls into a standalone C
 * program (export_c.c).  One generator serves both, so the panel never
 * shows a call the program would not make.
 *
 * The text follows the lecture's style (slides 4, 20-28, 66-67): an array
 * named after the light and the parameter, then the call that takes it:
 *     GLfloat light0_position[] = {-1.0, 1.0, 1.0, 0.0};
 *     glLightfv(GL_LIGHT0, GL_POSITION, light0_position);
 * Each enabled light's colours and position and the whole material are
 * always written; a light's spot and attenuation parameters, the light
 * model's local viewer and two-side flags are written only when they
 * differ from GL's initial value, since in a fresh context such a call
 * changes nothing.  Numbers are the shortest decimal that reads back as
 * the same float, so the exported program draws the same image.
 */
#ifndef SHADING_GLCALLS_H
#define SHADING_GLCALLS_H

#include <stdbool.h>
#include <stddef.h>

#include "shading/frame.h"

/* A growing string.  After an allocation failure it stops growing and
 * `failed` is set; the text so far stays valid. */
typedef struct sl_text_buf {
    char *s;
    size_t len, cap;
    bool failed;
} sl_text_buf;

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
void sl_text_buf_printf(sl_text_buf *b, const char *fmt, ...);
void sl_text_buf_free(sl_text_buf *b);

/* The shortest decimal that reads back (as a C double literal converted
 * to float) to exactly v, with ".0" added to whole numbers: "0.2", "1.0",
 * "-1.5", "1e-05" (decimal.h's sl_decimal_float).  buf needs 32 bytes;
 * returns buf. */
const char *sl_glcalls_float(float v, char buf[32]);

/* The state a frame sets, one statement per line, each line starting
 * with `indent`: lighting on or off, the light model, each enabled light,
 * the material and colour material (or the glColor when lighting is
 * off), shade model, polygon mode, GL_NORMALIZE / GL_RESCALE_NORMAL and
 * the depth test.  Lights are set under the identity modelview, as
 * render.c does, so their positions are in eye coordinates. */
void sl_glcalls_state(sl_text_buf *b, const sl_frame *f, const char *indent);

/* The modelview a frame draws under: glRotatef about x, then y, then
 * glScalef when the scale is not 1 (slides 43-45). */
void sl_glcalls_transform(sl_text_buf *b, const sl_frame *f, const char *indent);

/* The projection of DESIGN.md's contract for a w x h viewport. */
void sl_glcalls_projection(sl_text_buf *b, int w, int h, const char *indent);

/* The whole panel: viewport and projection, state, transform and a line
 * naming what is drawn (the sphere's triangles, or the fan).  Returns a
 * malloc'd string (free it), or NULL when memory runs out. */
char *sl_glcalls_panel(const sl_frame *f, int w, int h);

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

/* Draws the panel for a frame drawn at w x h over the top-right of that
 * drawable, starting top_margin pixels below its top edge (room for a
 * HUD), in text.h's font (glcalls_draw.c, part of the renderer: it needs
 * a GL context).  Lines that do not fit end in a note saying so. */
void sl_glcalls_draw(const sl_frame *f, int w, int h, int top_margin);

/* GL's name of a colour-material mode: "GL_DIFFUSE", ... ("" for off). */
const char *sl_glcalls_cm_name(int color_material);

#endif
