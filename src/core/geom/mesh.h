/*
 * mesh.h - the lecture's icosahedron, its subdivision onto the unit sphere,
 * and a UV sphere for comparison.  Plain data: no GL in here.
 *
 * CONVENTIONS (see vec.h for the full list): right-handed, triangles
 * counter-clockwise seen from outside, unit normals, 32-bit indices
 * (GL_UNSIGNED_INT), three floats per position and per normal.
 *
 * Sizes of the subdivided icosahedron at depth d (Euler: V - E + F = 2):
 *   triangles 20 * 4^d, edges 30 * 4^d, shared vertices 10 * 4^d + 2.
 */
#ifndef SHADING_MESH_H
#define SHADING_MESH_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Deepest subdivision the lab builds: depth 10 is 20.9 M triangles and
 * about 0.5 GiB; one more level would be 2 GiB for no visible gain at any
 * GL_MAX_VIEWPORT_DIMS (the radial error at 10 is 2.8e-7, under a pixel
 * at 3.5 million pixels of radius). */
#define SL_MESH_MAX_DEPTH 10

/* The lecture's icosahedron (slides 52-53), corrected where the slides'
 * transcription is wrong: see mesh.c. */
#define SL_ICO_X 0.525731112119133606
#define SL_ICO_Z 0.850650808352039932
extern const float sl_ico_vertices[12][3];
extern const uint32_t sl_ico_faces[20][3];

typedef struct sl_mesh {
    float *positions;    /* vertex_count * 3 */
    float *normals;      /* vertex_count * 3; may be the same array as
                            positions (unit sphere: the normal is the point) */
    uint32_t *indices;   /* triangle_count * 3, CCW from outside */
    uint32_t vertex_count;
    uint32_t triangle_count;
    int depth;           /* subdivision depth, or -1 for other meshes */
} sl_mesh;

/* Exact counts for depth d (0 <= d <= SL_MESH_MAX_DEPTH). */
uint64_t sl_icosphere_triangles(int depth);
uint64_t sl_icosphere_vertices(int depth);

/* Subdivides the icosahedron depth times by bisecting each edge and
 * pushing the midpoint onto the unit sphere (slides 61-63).  Every
 * midpoint is computed once and shared by the two triangles of its edge,
 * so the mesh is watertight and has exactly the counts above; positions
 * are bit-identical to the slides' recursion and triangles come out in its
 * order (child k of triangle t is triangle 4t + k).  Normals are the
 * sphere normals (the positions themselves).  Depth 0 is the icosahedron.
 * False with a reason for a depth outside [0, SL_MESH_MAX_DEPTH] or when
 * memory runs out. */
bool sl_mesh_icosphere(int depth, sl_mesh *out, char *err, size_t errlen);

/* A faceted copy of a mesh for flat shading: three vertices of its own per
 * triangle, each carrying the triangle's unit face normal (slide 55,
 * bit-identical to sl_triangle_normal).  The positions are the source's,
 * unchanged; vertex 3t + k is corner k of triangle t.  A degenerate
 * triangle gets the normalized centroid direction instead of a NaN.
 * From SL_FACETED_THREAD_MIN triangles up the copy is written by up to
 * SL_FACETED_MAX_THREADS threads (one per online CPU), each its own range
 * of triangles: the same bits for any number of threads. */
#define SL_FACETED_THREAD_MIN 65536
#define SL_FACETED_MAX_THREADS 4
bool sl_mesh_faceted(const sl_mesh *src, sl_mesh *out, char *err, size_t errlen);
/* The same with the number of threads given (1 to SL_FACETED_MAX_THREADS;
 * 0 chooses as above), for the benchmark and the tests. */
bool sl_mesh_faceted_threads(const sl_mesh *src, int threads, sl_mesh *out, char *err,
                             size_t errlen);

/* A UV sphere in gluSphere's layout (slices around z, stacks from +z to
 * -z), unit radius, sphere normals, poles as triangle fans.  Triangles:
 * 2 * slices * (stacks - 1); vertices: slices * (stacks - 1) + 2.
 * slices >= 3, stacks >= 2. */
bool sl_mesh_uv_sphere(int slices, int stacks, sl_mesh *out, char *err, size_t errlen);

void sl_mesh_free(sl_mesh *m);

/* The midpoint of a and b pushed onto the unit sphere, computed exactly as
 * slides 62-63 do ((a+b)/2.0 in float, then normalize): every builder and
 * draw path that needs one calls this, so they agree bit for bit. */
void sl_sphere_midpoint(const float a[3], const float b[3], float out[3]);
/* A triangle's unit normal for flat shading (slide 55); a degenerate
 * triangle gets its centroid's direction (or +z) instead of a NaN. */
void sl_triangle_normal(const float a[3], const float b[3], const float c[3], float out[3]);

/* Geometric error of a mesh against the unit sphere, in double: the
 * largest radial gap between a triangle and the sphere (sagitta: 1 minus
 * the distance from the origin to the nearest point of the triangle, taken
 * at its vertices, edge midpoints and centroid, over all triangles) and the
 * largest angle in degrees between a triangle's face normal and the sphere
 * normal anywhere over it (checked at its vertices). */
typedef struct sl_mesh_error {
    double radial;
    double normal_deg;
} sl_mesh_error;
sl_mesh_error sl_mesh_sphere_error(const sl_mesh *m);

#endif
