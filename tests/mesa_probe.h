/*
 * mesa_probe.h - Mesa's own vertex colours under the renderer's GL state,
 * and the reference's colour for the same vertex: what test_mesa_vertex
 * (hand-picked hard cases) and test_mesa_diff (random scenes) compare.
 *
 * Both GL paths let render.c set every piece of lighting state (lights,
 * material, light model, colour material, GL_NORMALIZE / RESCALE, the
 * modelview of the frame), so the tests check the lab's renderer and not
 * a copy of its GL calls:
 *   - mesa_probe_pixel: the renderer's state, then one GL_FLAT triangle
 *     whose last vertex is the case, read back at the viewport's centre.
 *     Any eye-space position (the projection is placed around it).
 *   - mesa_probe_feedback: a mesh drawn by sl_render_mesh (mesh_draw.h), in GL
 *     feedback mode (GL_3D_COLOR): every vertex's colour as a float, many
 *     vertices per draw.  Positions must lie inside the view volume
 *     (mesa_probe_state gives the matrices that say where it is).
 */
#ifndef MESA_PROBE_H
#define MESA_PROBE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/state/frame.h"
#include "core/geom/mesh.h"
#include "gl/render.h"
#include "core/scene/scene.h"

/* One vertex: eye-space position, the object-space normal given to
 * glNormal, and whether its polygon faces away from the viewer. */
typedef struct probe_vertex {
    double pos[3];
    float normal[3];
    bool back;
} probe_vertex;

/* The modelview the reference assumes for a frame of scene s rotated by
 * (rot_x, rot_y), the camera at home: reference.h's, in double.  The
 * sphere's centre is at (0,0,-6) in eye space (camera.h). */
void mesa_probe_modelview(const sl_scene *s, double rot_x, double rot_y, double mv[16]);

/* Lets the renderer set its whole GL state for frame f in a w x h
 * viewport at (0, 0) (render.h's sl_render_begin), then returns the
 * modelview and projection GL holds, column-major.  The caller may draw
 * under that state. */
void mesa_probe_state(sl_renderer *r, const sl_frame *f, int w, int h, double mv[16],
                      double proj[16]);

/* Inverse of a column-major 4x4; false when it is singular. */
bool mesa_probe_invert4(const double m[16], double inv[16]);

/* The reference's colour of the vertex under modelview mv, RGBA in
 * [0,1]: sl_reference_vertex_color_driver with the given departures (0:
 * the specification), the scene's lights (world or eye frame) taken to
 * eye space as the renderer sets them with the camera at home. */
void mesa_probe_reference(const sl_scene *s, const double mv[16], const probe_vertex *v,
                          unsigned departures, double rgba[4]);

/* True when the vertex sits on a discontinuity of the equation, where
 * float (Mesa) and double (the reference) may take different sides: the
 * reference's 8-bit colour jumps by more than a level within a relative
 * 1e-5 of the vertex's normal or position (n.l = 0 where the specular
 * steps), or -l.s is within 1e-5 of a spotlight's cos(cutoff) (the cone's
 * edge).  The exact jumps are hard cases with inputs exact in float, in
 * test_mesa_vertex. */
bool mesa_probe_near_jump(const sl_scene *s, const double mv[16], const probe_vertex *v,
                          unsigned departures);

/* Largest channel difference (RGB, and alpha when with_alpha) between an
 * 8-bit Mesa colour and the reference's colour rounded to 8 bits. */
int mesa_probe_diff_u8(const uint8_t got[4], const double want[4], bool with_alpha);

/* How mesa_probe_pixel gives the colour: per vertex unless
 * color_before_begin, which leaves the renderer's glColor before glBegin
 * as the only one; after_state, when set, runs after the renderer has
 * set its state and before the triangle (to replay a GL sequence). */
typedef struct probe_options {
    bool color_before_begin;
    void (*after_state)(const sl_scene *s);
} probe_options;

/* Mesa's 8-bit colour of the vertex: the renderer sets its state for
 * frame f (flat shading), the probe places a projection around the
 * vertex and draws one triangle whose last vertex is it under the
 * renderer's modelview, then reads the viewport's centre.  Any eye-space
 * position.  The current context must be at least 16x16; opt may be NULL. */
void mesa_probe_pixel(sl_renderer *r, const sl_frame *f, const probe_vertex *v,
                      const probe_options *opt, uint8_t rgba[4]);

/* Mesa's colours of every vertex of mesh m drawn by sl_render_mesh for
 * frame f in a w x h viewport, in feedback mode: rgba[i] for vertex i of
 * the triangle list (3 per triangle, in index order).  Every triangle
 * must lie inside the view volume, unclipped; a triangle that comes back
 * clipped, culled or elsewhere than GL's own matrices put it is an error.
 * False with a reason. */
bool mesa_probe_feedback(sl_renderer *r, const sl_frame *f, const sl_mesh *m, int w, int h,
                         float (*rgba)[4], char *err, size_t errlen);

#endif
