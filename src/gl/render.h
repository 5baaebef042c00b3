/*
 * render.h - the scene frame: one viewport of the sphere (or the fan) with
 * legacy GL only, and the renderer that keeps what frames reuse.
 *
 * Both front ends draw through it: shading-lab in a freeglut window,
 * shading-render in a headless context.  A frame is its call list
 * (core/state/calls.h), built with the renderer's meshes and then run
 * (calls_run.h).  It needs a current GL context
 * and knows nothing of which kind.  Every piece of GL state the frame
 * depends on is set each frame, so no state leaks from one mode to the
 * next.  What is drawn over or instead of the frame lives beside it: the
 * light gizmo (gizmo.h), the per-pixel views (pixel_views.h), a lab
 * state's whole picture (lab_frame.h); read-back is readback.h's.
 */
#ifndef SHADING_RENDER_H
#define SHADING_RENDER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/state/frame.h"
#include "core/geom/mesh_cache.h"
#include "gl/view_cache.h"

/* sl_frame, what one viewport shows, is frame.h's (core: no GL). */

typedef struct sl_renderer sl_renderer;

/* Creates a renderer: its mesh cache, the GL copies of those meshes, the
 * per-pixel views' cache.  Needs no context; GL objects are made on first
 * use in the current context. */
sl_renderer *sl_renderer_create(void);
/* Frees everything; GL objects are deleted, so the context it drew in
 * must be current (or already gone, with gl_alive false). */
void sl_renderer_destroy(sl_renderer *r, bool gl_alive);
sl_mesh_cache *sl_renderer_meshes(sl_renderer *r);
/* The images of the per-pixel views drawn with this renderer (pixel_views.c
 * fills it): owned here so that one handle holds every cache a front end
 * draws with. */
sl_view_cache *sl_renderer_views(sl_renderer *r);

/* Draws one geometry frame into the viewport (x, y, w, h) of the current
 * drawable: clears it, sets the projection of docs/design.md's contract for its
 * aspect, the lights, the material and the geometry.  A frame whose view
 * is computed per pixel is refused (lab_frame.h's sl_render_view draws
 * either); the gizmo is not drawn here either.  False with a reason when
 * the mesh cannot be built. */
bool sl_render(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h, char *err,
               size_t errlen);

/* The same frame as sl_render, its geometry drawn white on black with
 * lighting, texturing, blending, fog and dithering off: the same clear,
 * viewport, depth test, culling and clip planes, so exactly the pixels
 * sl_render covers are non-zero.  For coverage where the depth buffer
 * cannot be read (WebGL, readback.h's sl_read_mask_gl_rows).  The
 * capabilities and current colour it changes are as before on return;
 * the clear and the depth buffer are the mask's, so sl_render follows to
 * draw the picture. */
bool sl_render_mask(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h, char *err,
                    size_t errlen);

/* The adaptive mesh (frame.h's f->adaptive, mesh_adaptive.h) is built for
 * the frame's view, lights and viewport size by the renderer, and rebuilt
 * when they change.  Its tolerance, the largest shading error a triangle
 * may show, is the largest of SL_RENDER_ADAPTIVE_TOLS whose image meets
 * --depth auto's bound as measured against the per-pixel reference
 * (pixel_views.h's sl_render_adaptive_prepare picks it, per view, as
 * shading-bench does); the renderer keeps the picks.  A frame drawn
 * before its view was picked takes SL_RENDER_ADAPTIVE_DEFAULT_TOL. */
#define SL_RENDER_ADAPTIVE_DEFAULT_TOL 2.0
#define SL_RENDER_ADAPTIVE_N_TOLS 11
extern const double sl_render_adaptive_tols[SL_RENDER_ADAPTIVE_N_TOLS]; /* largest first */

sl_adaptive_info sl_render_adaptive_info(const sl_renderer *r);
/* While tolerance > 0, every adaptive frame is built with it (the pick
 * trying one); 0 ends that. */
void sl_render_adaptive_force(sl_renderer *r, double tolerance);
/* The tolerance picked for f's view in a w x h viewport: false when none
 * was.  The second keeps one (with the interior RMSE it measured). */
bool sl_render_adaptive_picked(const sl_renderer *r, const sl_frame *f, int w, int h,
                               double *tolerance, double *interior_rmse);
void sl_render_adaptive_keep(sl_renderer *r, const sl_frame *f, int w, int h, double tolerance,
                             double interior_rmse);

/* The path f's mesh goes to GL along: f->path, or for SL_DRAW_AUTO the
 * one measured best for a mesh of that many triangles (core/state/calls.c
 * has the figures).  sl_render_mesh resolves its path the same way. */
sl_draw_path sl_render_path(const sl_frame *f);
sl_draw_path sl_render_path_for(sl_draw_path path, uint64_t triangles);

/* The frame's state without its geometry: clears the viewport (x, y, w,
 * h) and sets everything sl_render sets, the model transform included.
 * sl_render is this, the sphere or the fan, then sl_render_end, so a mesh
 * drawn between the two (mesh_draw.h) or pixels drawn over the cleared
 * viewport (pixel_views.h) get exactly the frame's state. */
void sl_render_begin(const sl_frame *f, int x, int y, int w, int h);
/* sl_render_begin without its clear: the frame's state over the picture
 * a frame has just drawn at the same viewport. */
void sl_render_begin_over(const sl_frame *f, int x, int y, int w, int h);
/* Back to filled polygons and no face culling, for what is drawn next. */
void sl_render_end(void);

#endif
