/*
 * calls_run.h - the executor of a frame's call list (core/state/calls.h):
 * each operation becomes its GL call, and nothing is decided here, so
 * what runs is what the panel and the export print from the same list.
 */
#ifndef SHADING_CALLS_RUN_H
#define SHADING_CALLS_RUN_H

#include <stdint.h>

#include "core/state/calls.h"
#include "gl/gl_mesh.h"

/* The GL copies a list's geometry draws with: one per (kind, depth), the
 * bits of the paths each holds (calls.h's sl_calls_env.compiled, updated
 * here when a copy is made) and the adaptive mesh's. */
typedef struct sl_calls_gl {
    sl_gl_mesh (*meshes)[SL_MESH_MAX_DEPTH + 1];
    uint8_t (*compiled)[SL_MESH_MAX_DEPTH + 1];
    sl_gl_mesh *adaptive;
} sl_calls_gl;

/* Runs c's calls in the current context, in order.  gl may be NULL for a
 * list that draws nothing. */
void sl_calls_run(const sl_calls *c, const sl_calls_gl *gl);

/* WebGL has no flat interpolation (GLES 2 has no glShadeModel): the
 * browser build (web/CMakeLists.txt defines SL_FLAT_BY_PROVOKING_VERTEX)
 * draws a GL_FLAT frame's triangles each in its provoking vertex's
 * colour: the fan's own, or for a lit mesh the colour the list carries
 * (sl_call_draw.face_rgba: the lighting equation in core at that vertex,
 * provoking.h, computed while the list is built), drawn unlit; so the
 * picture is GL's, and the code panel shows the same calls. */
#ifdef SL_FLAT_BY_PROVOKING_VERTEX
#define SL_CALLS_FLAT_BY_PROVOKING_VERTEX true
#else
#define SL_CALLS_FLAT_BY_PROVOKING_VERTEX false
#endif

#endif
