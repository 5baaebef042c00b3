/*
 * mesh_variants.h - the lecture's mesh made the other ways it discusses,
 * to show why it is made the way it is (no GL):
 *
 *   - other base solids: the octahedron and the tetrahedron beside the
 *     icosahedron (slide 51 starts from the icosahedron: its 20 faces are
 *     the most any regular solid has, so it starts closest to the sphere);
 *   - bisection without pushing the midpoints onto the sphere (slides
 *     60-61): the triangles get smaller but stay in the base solid's
 *     planes, so the silhouette never gets rounder;
 *   - vertex normals averaged from the adjacent faces (slides 46-47), the
 *     way a mesh without an exact surface gets its smooth normals.
 *
 * The icosahedron pushed onto the sphere stays mesh.h's sl_mesh_icosphere:
 * these builders make everything else, with mesh.h's conventions (CCW
 * from outside, unit normals, shared vertices, child k of triangle t is
 * triangle 4t + k, as in the slides' recursion).
 */
#ifndef SHADING_MESH_VARIANTS_H
#define SHADING_MESH_VARIANTS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/geom/mesh.h"

/* The solid subdivision starts from.  Zero is the lecture's. */
typedef enum sl_solid {
    SL_SOLID_ICOSAHEDRON = 0, /* 20 faces (slides 52-53) */
    SL_SOLID_OCTAHEDRON,      /* 8 faces: the unit axes */
    SL_SOLID_TETRAHEDRON,     /* 4 faces: alternate corners of a cube */
    SL_SOLID_COUNT
} sl_solid;

/* What a bisection does with its midpoints.  Zero is the lecture's.  The
 * first SL_SUBDIV_COUNT are uniform (every triangle split depth times:
 * mesh kinds, sl_mesh_variant); the adaptive one is pushed too, but split
 * only where the picture's error is, for one view (mesh_adaptive.h), so
 * the renderer builds it per frame instead of the mesh cache per depth. */
typedef enum sl_subdivision {
    SL_SUBDIV_PUSH = 0, /* onto the unit sphere (slides 62-63) */
    SL_SUBDIV_BISECT,   /* left where they are, on the base solid's faces */
    SL_SUBDIV_COUNT,
    SL_SUBDIV_ADAPTIVE = SL_SUBDIV_COUNT, /* pushed, refined where the error is */
    SL_SUBDIV_ALL
} sl_subdivision;

/* The vertex normals a geometry mode draws with.  Zero follows the mode
 * (docs/design.md: flat face normals, interpolate and subdivide sphere ones). */
typedef enum sl_normals {
    SL_NORMALS_MODE = 0,
    SL_NORMALS_FACE,    /* each triangle's own (slide 55) */
    SL_NORMALS_AVERAGE, /* the normalized sum of the adjacent faces' unit normals */
    SL_NORMALS_SPHERE,  /* the exact sphere's: the vertex's direction from the centre */
    SL_NORMALS_COUNT
} sl_normals;

/* Names for flags, [view] and --stats ("octahedron", "bisect", "adaptive",
 * "average"); NULL / false outside the enum. */
const char *sl_solid_name(sl_solid s);
bool sl_solid_parse(const char *name, sl_solid *out);
const char *sl_subdivision_name(sl_subdivision s);
bool sl_subdivision_parse(const char *name, sl_subdivision *out);
const char *sl_normals_name(sl_normals n);
bool sl_normals_parse(const char *name, sl_normals *out);

/* A base solid's table: vertices on the unit sphere, faces CCW from
 * outside.  False outside the enum. */
bool sl_solid_table(sl_solid s, const float (**vertices)[3], const uint32_t (**faces)[3],
                    uint32_t *vertex_count, uint32_t *face_count);

/* Counts at depth d: faces F * 4^d, shared vertices F * 4^d / 2 + 2
 * (Euler, with E = 3F / 2), whichever the midpoints' fate. */
uint64_t sl_solid_triangles(sl_solid s, int depth);
uint64_t sl_solid_vertices(sl_solid s, int depth);

/* The solid bisected depth times (0 <= depth <= SL_MESH_MAX_DEPTH), the
 * midpoints pushed or not.  Each midpoint is made once and shared by the
 * two triangles of its edge.  Normals are the sphere's, the normalized
 * positions (the positions themselves where every vertex is on the
 * sphere).  The icosahedron pushed is sl_mesh_icosphere's mesh.  False
 * with a reason for a bad argument or no memory. */
bool sl_mesh_variant(sl_solid solid, sl_subdivision sub, int depth, sl_mesh *out, char *err,
                     size_t errlen);

/* A copy of src (shared vertices) whose normals are averaged (slides
 * 46-47): each vertex's is the normalized sum of the unit normals
 * (sl_triangle_normal) of the triangles that use it, summed in double.
 * The positions and indices are src's. */
bool sl_mesh_average_normals(const sl_mesh *src, sl_mesh *out, char *err, size_t errlen);

#endif
