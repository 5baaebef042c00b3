/*
 * mesh_draw.h - any mesh drawn as the scene frame draws the sphere: for
 * the benchmark, which sets the lab's icosphere beside a UV sphere and a
 * mesh rebuilt every frame under exactly the same GL state.
 *
 * The GL copy of the mesh (display list, buffer objects) is a handle the
 * caller owns (gl_mesh.h): the caller knows when its mesh changes, and
 * releases the handle then, instead of the renderer guessing from an
 * address that a freed mesh's successor may reuse.
 */
#ifndef SHADING_MESH_DRAW_H
#define SHADING_MESH_DRAW_H

#include <stdbool.h>
#include <stddef.h>

#include "core/state/frame.h"
#include "gl/gl_mesh.h"
#include "core/geom/mesh.h"

/* Draws m into the viewport (x, y, w, h) with sl_render's state for f
 * (render.h: sl_render_begin); f->depth is ignored and m is drawn as it
 * is (pass a faceted copy with f->faceted for flat shading).  Along
 * f->path: immediate sends m with glBegin every call, arrays from client
 * memory; dlist and vbo compile m into gl on first use and draw that copy
 * afterwards, so gl must be released (sl_gl_mesh_release) before m
 * changes or another mesh is drawn with it.  False with a reason when m
 * has no arrays or f asks for a per-pixel view. */
bool sl_render_mesh(const sl_frame *f, const sl_mesh *m, sl_gl_mesh *gl, int x, int y, int w,
                    int h, char *err, size_t errlen);

#endif
