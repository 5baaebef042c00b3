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
 *   - slide 61's other two methods, each pushed onto the sphere as slides
 *     62-63 push the midpoints: computing the centre (3 triangles from
 *     each, by the centroid) and bisecting the angles (6, by the three
 *     bisectors through the incentre);
 *   - vertex normals averaged from the adjacent faces (slides 46-47), the
 *     way a mesh without an exact surface gets its smooth normals.
 *
 * The icosahedron pushed onto the sphere stays mesh.h's sl_mesh_icosphere:
 * these builders make everything else, with mesh.h's conventions (CCW
 * from outside, unit normals, shared vertices, child k of triangle t is
 * triangle nt + k for a split into n, as in the slides' recursion).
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
    SL_SUBDIV_CENTRE,   /* slide 61's "computing center": 3 by the centroid, pushed */
    SL_SUBDIV_ANGLES,   /* slide 61's "bisecting angles": 6 by the bisectors, pushed */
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

/* Names for flags, [view] and --stats ("octahedron", "bisect", "centre",
 * "angles", "adaptive", "average"); NULL / false outside the enum.  The
 * new methods are named by slide 61's own words ("computing center",
 * "bisecting angles"), one word each like push and bisect; "centre" is
 * spelled as the rest of the lab spells it. */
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

/* Counts at depth d for bisected sides: faces F * 4^d, shared vertices
 * F * 4^d / 2 + 2 (Euler, with E = 3F / 2), whichever the midpoints'
 * fate. */
uint64_t sl_solid_triangles(sl_solid s, int depth);
uint64_t sl_solid_vertices(sl_solid s, int depth);

/* The uniform mesh a subdivision draws: adaptive outside the frames it
 * applies to (frame.h) and anything out of the enum draw the pushed one. */
sl_subdivision sl_subdivision_uniform(sl_subdivision sub);
/* Triangles one triangle splits into: 4 (sides), 3 (centre), 6 (angles). */
int sl_subdivision_fanout(sl_subdivision sub);
/* Counts at depth d of the uniform mesh of sub (sl_subdivision_uniform):
 * triangles F * n^d (n its fan-out).  Vertices F * n^d / 2 + 2 where the
 * mesh is closed: sides and centre at every depth (centre's new vertices
 * are the centroids, the sides stay whole: 12 + 10 (3^d - 1) from the
 * icosahedron), angles to SL_ANGLES_SHARED_DEPTH.  Deeper, each angles
 * level makes three feet and the incentre for every triangle, shared with
 * no neighbour: V(d) = V(2) + 4 F (6^d - 36) / 5. */
uint64_t sl_subdiv_triangles(sl_solid s, sl_subdivision sub, int depth);
uint64_t sl_subdiv_vertices(sl_solid s, sl_subdivision sub, int depth);

/* The deepest depth of sub with no more triangles than bisected sides at
 * push_depth (the lab's cap for push: SL_MESH_MAX_DEPTH for a picture,
 * the window's max_depth for +): push_depth for the four of fan-out 4 or
 * less, for angles the largest d with 6^d <= 4^push_depth (7 for 10, 6 for
 * 8): 20 * 6^8 would be 33.6 million triangles. */
int sl_subdivision_max_depth(sl_subdivision sub, int push_depth);
/* Whether depth is within sub's cap for push_depth; false with a one-line
 * reason naming the depth, the method and the range otherwise (the
 * flag's, the file's and the key's message). */
bool sl_subdivision_depth_ok(sl_subdivision sub, int depth, int push_depth, char *err,
                             size_t errlen);

/* The depths to which the angles mesh shares a side's foot between the
 * side's two triangles.  To depth 2 every side's two triangles are mirror
 * images (the base solid's symmetry, then each child's mirror in its
 * parent's bisector), so their feet are one point: measured within
 * 1.2e-7 (float rounding).  From depth 3 the two triangles are not mirror
 * images and the bisectors meet the side at different points (on the
 * icosahedron at least 2.0e-3 apart, largest coordinate difference,
 * building depth 3, 3.5e-4 building 4, 7.9e-6 building 5; building 6,
 * 3100 sides' feet are within 1.5e-7 where the mirrored sides, doubling
 * from 360 at depth 3, are 2880, so no distance tells a shared foot from
 * two).  From depth 3 each triangle
 * keeps its own feet and the side is a T-junction (docs/models.md). */
#define SL_ANGLES_SHARED_DEPTH 2

/* Slide 61's "bisecting angles" on the triangle v1 v2 v3: the feet of the
 * bisectors, each dividing its side as the two sides beside it (on v1 v2
 * from v3: (a v1 + b v2) / (a + b), with a = |v2 v3|, b = |v3 v1|), feet[0]
 * on v1 v2, feet[1] on v2 v3, feet[2] on v3 v1, and the incentre (a v1 +
 * b v2 + c v3) / (a + b + c) where they meet; each pushed onto the unit
 * sphere as slide 62 pushes a midpoint.  In float, the mesh's arithmetic.
 * False, the outputs zero, for a side of zero length (no bisector) or a
 * point that does not normalize: never a NaN. */
bool sl_angles_points(const float v1[3], const float v2[3], const float v3[3], float feet[3][3],
                      float incentre[3]);

/* The solid subdivided depth times (0 <= depth <= sub's cap for
 * SL_MESH_MAX_DEPTH): bisected, the midpoints pushed or not, or split by
 * the centroid or the angle bisectors, pushed.  Each midpoint (and each
 * foot to SL_ANGLES_SHARED_DEPTH) is made once and shared by the two
 * triangles of its edge.  Normals are the sphere's, the normalized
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
