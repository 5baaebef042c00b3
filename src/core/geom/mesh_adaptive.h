/*
 * mesh_adaptive.h - a unit-sphere mesh refined only where the picture
 * needs it: along the outline, and where Gouraud shading misses the lit
 * colour (the specular highlight, the terminator); coarse elsewhere, and
 * the hidden half coarsest.  Plain data, no GL: the result is an sl_mesh
 * (mesh.h) with sphere normals, like the icosphere's, drawn the same way.
 *
 * Why: a frame's cost on llvmpipe follows the triangles it sets up, and
 * the uniform icosphere spends them evenly while the error is not even.
 * At the depth --depth auto picks (depth_auto.h), the outline decides the
 * lecture scene and the highlight the specular one; the rest of the sphere
 * meets the bound several levels coarser (docs/bench.md has the figures).
 *
 * How (conforming red-green refinement of the lecture's icosphere):
 *   - start from the icosahedron (slides 52-53); a triangle whose estimated
 *     error exceeds the tolerance is split into the four of slide 63, the
 *     midpoints made by sl_sphere_midpoint, so wherever the mesh is refined
 *     to depth d its triangles and vertices are the depth-d icosphere's,
 *     bit for bit;
 *   - closure: a triangle two of whose edges were split by its neighbours,
 *     or whose neighbour is two levels finer along an edge, is split too;
 *     then a triangle with one split edge is bisected from that edge's
 *     midpoint to the opposite corner (the "green" pair).  Every edge of
 *     the result is shared by exactly two triangles with the same two
 *     vertices: no T-junction, no crack, a closed surface;
 *   - the green pairs and the triangles the closure split are estimated
 *     too, and split again while one exceeds the tolerance.
 *
 * The error estimate of one triangle, for an orthographic view along
 * `view` (docs/design.md's contract) and the unit sphere:
 *   - outline: where the sphere's outline (the great circle view.p = 0)
 *     crosses a triangle, the drawn outline lies inside it by at most the
 *     facet's radial gap along that direction; the largest over the arc,
 *     times radius_px, in pixels (for the whole icosphere this is within 2%
 *     of the hull's own shortfall: 0.76 against 0.75 px at depth 3, 512²);
 *   - shading (front-facing triangles only; a back face is hidden by the
 *     front ones of the closed sphere): at ten points of the triangle (its
 *     edge midpoints, its centroid, three points towards the corners and
 *     three between the centroid and the edge midpoints) and at the pixel
 *     of each highlight (the half vector h = normalize(l + view), where
 *     (n.h)^s peaks, when it falls on this triangle), the colour Gouraud
 *     gives the pixel (the vertex colours, clamped to [0,255] as GL clamps
 *     them, interpolated) against the colour per-pixel lighting gives the
 *     exact sphere point under the same pixel, the largest channel
 *     difference.  This holds both of Gouraud's errors: the interpolation
 *     and the rim (the facet lies inside the sphere, so near the outline
 *     the pixel's sphere point is not the facet point's).  Points within
 *     margin_px of the outline are left to the outline criterion, as the
 *     bound's interior figures leave them (reference.h,
 *     SL_ERROR_INTERIOR_MARGIN); a point beyond the margin is moved onto it
 *     along its direction from the centre, where the rim error of a
 *     triangle across the margin is largest.  On a dense grid the result
 *     stays within 12% of the tolerance (tests/test_mesh_adaptive.c);
 *     with small_px2 set, a triangle smaller than that on screen may err
 *     more, in proportion to 1 / sqrt(its area): for an RMSE bound, where
 *     a thin band of large error costs little.
 * The lit colour is GL's for directional lights and a distant viewer
 * (spec 2.14.1): base + sum over lights of diffuse max(n.l, 0) +
 * specular (n.h)^shininess where n.l > 0, per channel, clamped.
 * depth_auto.h's sl_auto_adaptive_params fills it from a scene.
 */
#ifndef SHADING_MESH_ADAPTIVE_H
#define SHADING_MESH_ADAPTIVE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/geom/mesh.h"

#define SL_ADAPTIVE_MAX_LIGHTS 8
/* The default triangle budget: the depth-8 icosphere's count. */
#define SL_ADAPTIVE_MAX_TRIANGLES (20u << 16)

typedef struct sl_adaptive_light {
    double dir[3];      /* towards the light, model frame; any nonzero length */
    double diffuse[3];  /* levels per channel at n.l = 1 (255 kd Ld) */
    double specular[3]; /* levels per channel at n.h = 1 (255 ks Ls) */
    double shininess;   /* [0, 128], GL's range */
} sl_adaptive_light;

typedef struct sl_adaptive_params {
    double view[3];          /* towards the viewer, model frame; any nonzero length */
    double base[3];          /* the colour's constant part per channel, levels:
                                emission and ambient terms */
    sl_adaptive_light lights[SL_ADAPTIVE_MAX_LIGHTS];
    int n_lights;            /* [0, SL_ADAPTIVE_MAX_LIGHTS] */
    double radius_px;        /* the sphere's radius on screen, pixels */
    double silhouette_px;    /* the outline may be off by at most this, pixels */
    double tolerance;        /* shading: the largest estimated error of a
                                triangle, 8-bit levels, in (0, 255] */
    double margin_px;        /* shading is not estimated this close to the outline */
    double small_px2;        /* 0, or: a triangle covering fewer pixels than this is
                                held to tolerance * sqrt(small_px2 / its area), so
                                that its share of the image's squared error is at
                                most a small_px2 triangle's at the tolerance (for an
                                RMSE bound; 0 holds every triangle to the tolerance) */
    int max_depth;           /* no triangle finer than the icosphere's at this
                                depth, [0, SL_MESH_MAX_DEPTH] */
    uint32_t max_triangles;  /* refused above this, >= 20 */
} sl_adaptive_params;

typedef struct sl_adaptive_stats {
    uint32_t triangles, vertices;
    int deepest;                              /* the finest level used */
    uint32_t per_level[SL_MESH_MAX_DEPTH + 1]; /* output triangles by level (a green
                                                 pair counts at its parent's level) */
    uint32_t green;                           /* triangles bisected to meet a finer
                                                 neighbour (each gives two) */
    double silhouette_px;                     /* the result's largest estimate */
    double shading_levels;
} sl_adaptive_stats;

/* No lights, view +z, silhouette 0.5 px and 1 level (depth_auto.h's
 * bound), margin 2 px, every triangle held to the tolerance (small_px2
 * 0), radius 1 px, max depth 8, the default budget. */
void sl_adaptive_params_init(sl_adaptive_params *p);

/* Checks p: false with a reason naming the field for a view or light
 * direction with no direction (zero, NaN, infinite), NaN or infinite
 * colours, shininess outside [0, 128], a radius, silhouette or tolerance
 * that is not positive and finite, a tolerance above 255 levels (the
 * whole range of a channel: nothing would be refined), a negative margin
 * or small-triangle area,
 * a depth outside [0, SL_MESH_MAX_DEPTH], a budget under 20 triangles. */
bool sl_adaptive_params_check(const sl_adaptive_params *p, char *err, size_t errlen);

/* Whether a and b build the same mesh: every field, the first n_lights
 * lights (a renderer keeps a mesh until its parameters change). */
bool sl_adaptive_params_equal(const sl_adaptive_params *a, const sl_adaptive_params *b);

/* Builds the mesh for p into out (positions = normals, CCW from outside,
 * depth -1; free with sl_mesh_free) and, when stats is not NULL, its
 * figures.  Deterministic: the same p gives the same bits.  False with a
 * reason, out empty, for bad parameters (sl_adaptive_params_check), when
 * memory runs out, when the budget would be exceeded, and when the
 * tolerance cannot be met within max_depth (a huge radius, a tolerance
 * finer than float positions resolve): the reason names the figure. */
bool sl_mesh_adaptive(const sl_adaptive_params *p, sl_mesh *out, sl_adaptive_stats *stats,
                      char *err, size_t errlen);

/* The same estimate for any unit-sphere mesh with sphere normals (the
 * uniform icosphere, to compare like with like): the largest outline
 * error in pixels and shading error in levels over its triangles.  False
 * with a reason for bad parameters or no memory. */
bool sl_mesh_adaptive_error(const sl_mesh *m, const sl_adaptive_params *p, double *silhouette_px,
                            double *shading_levels, char *err, size_t errlen);

#endif
