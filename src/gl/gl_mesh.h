/*
 * gl_mesh.h - a mesh's GL copy: the display list or buffer objects made
 * from it on first use, held in a handle its owner keeps.
 *
 * The handle holds GL names only, never a pointer to the mesh, so it
 * cannot be fooled by a freed mesh whose address comes back: its owner
 * knows what it was made from and releases it when that changes.  The
 * renderer keeps one per (kind, depth), a pure function of the two, so
 * its copies stay valid when the mesh cache drops the CPU arrays; the
 * benchmark keeps one per mesh it builds.  Needs a current GL context.
 */
#ifndef SHADING_GL_MESH_H
#define SHADING_GL_MESH_H

#include <stdbool.h>

#include "core/geom/draw_path.h"
#include "core/geom/mesh.h"

/* Zero-initialise (= {0}) before first use.  GLuint and GLsizei are
 * unsigned int and int (gl_mesh.c checks), so this header needs no GL. */
typedef struct sl_gl_mesh {
    unsigned int list;   /* display list, 0 until compiled */
    unsigned int vbo[3]; /* positions, normals (0 when shared), indices */
    int index_count;
} sl_gl_mesh;

/* Draws m along path with the current GL state: the display list and the
 * buffer objects are made from m on first use and kept in g; immediate
 * sends m with glBegin, arrays from client memory, both every call. */
void sl_gl_mesh_draw(sl_gl_mesh *g, const sl_mesh *m, sl_draw_path path);
/* Draws g's own copy when it holds one for path (dlist or vbo) and
 * returns true; false, drawing nothing, otherwise.  Needs no CPU mesh. */
bool sl_gl_mesh_draw_compiled(const sl_gl_mesh *g, sl_draw_path path);
/* Deletes g's GL objects (in the context they were made in) and zeroes it. */
void sl_gl_mesh_release(sl_gl_mesh *g);

#endif
