/*
 * render.h - the one function that draws a frame, with legacy GL only.
 *
 * Both front ends call it: shading-lab in a freeglut window, shading-render
 * in a headless context.  It needs a current GL context and knows nothing
 * of which kind.  Every piece of GL state the frame depends on is set each
 * frame, so no state leaks from one mode to the next.
 */
#ifndef SHADING_RENDER_H
#define SHADING_RENDER_H

#include <stdbool.h>
#include <stddef.h>

#include "shading/frame.h"
#include "shading/image.h"
#include "shading/mesh_cache.h"

/* sl_frame, what one viewport shows, is frame.h's (core: no GL). */

/* Reads the colour of the rectangle (x, y, w, h) of the current read
 * buffer into out (allocated here) after glFinish, rows flipped top-first
 * as a PNG wants; false with a reason on a GL error.  Every read-back of
 * the lab (headless contexts, screenshots, the error view) goes through it. */
bool sl_read_rgb(int x, int y, int w, int h, sl_image *out, char *err, size_t errlen);
/* Which pixels of (x, y, w, h) a frame covered: cov[i] = 1 where the depth
 * buffer was written (depth < 1.0, the clear value), top row first like
 * sl_read_rgb's image; cov holds w * h bytes. */
bool sl_read_coverage(int x, int y, int w, int h, uint8_t *cov, char *err, size_t errlen);

/* GL's renderer and version strings of the current context, "unknown"
 * without one: for --stats and the goldens' provenance. */
const char *sl_gl_renderer(void);
const char *sl_gl_version(void);

typedef struct sl_renderer sl_renderer;

/* Creates a renderer (its mesh cache and GL objects).  Needs no context;
 * GL objects are made on first use in the current context. */
sl_renderer *sl_renderer_create(void);
/* Frees everything; GL objects are deleted, so the context it drew in
 * must be current (or already gone, with gl_alive false). */
void sl_renderer_destroy(sl_renderer *r, bool gl_alive);
sl_mesh_cache *sl_renderer_meshes(sl_renderer *r);

/* Draws one frame into the viewport (x, y, w, h) of the current drawable:
 * clears it, sets the projection of DESIGN.md's contract for its aspect,
 * the lights, the material and the geometry.  False with a reason when
 * the mesh cannot be built. */
bool sl_render(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h, char *err,
               size_t errlen);

/* Draws any mesh (a UV sphere, for the benchmark's comparisons) with
 * exactly sl_render's state; f->depth is ignored and m is drawn as it is
 * (pass a faceted copy with f->faceted for flat shading).  The immediate
 * path sends m with glBegin every frame; dlist and vbo compile m on first
 * use and keep one such GL copy, for the last mesh drawn, recognised by
 * its address, arrays and counts: after changing or freeing a mesh call
 * sl_render_forget_mesh, since a new one may reuse the address. */
bool sl_render_mesh(sl_renderer *r, const sl_frame *f, const sl_mesh *m, int x, int y, int w,
                    int h, char *err, size_t errlen);
void sl_render_forget_mesh(sl_renderer *r);

/* Issue 5's error figures (reference.h) of what the frame shows against
 * the reference, for a w x h image: the geometry frame is drawn at (0,0)
 * of the current drawable and read back (colour, and coverage from the
 * depth buffer); an error frame measures the geometry it compares, a
 * reference frame measures itself (all zero).  Leaves that image in the
 * drawable.  False with a reason (no memory, no sphere). */
struct sl_error_figures;
bool sl_render_error_figures(sl_renderer *r, const sl_frame *f, int w, int h,
                             struct sl_error_figures *out, char *err, size_t errlen);

#endif
