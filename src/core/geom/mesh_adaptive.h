/*
 * mesh_adaptive.h - a unit-sphere mesh refined only where the picture
 * needs it: along the outline, and where Gouraud shading misses the lit
 * colour; coarse elsewhere, the hidden half coarsest.  Plain data, no GL:
 * an sl_mesh (mesh.h) with sphere normals.  Wherever it is refined to depth
 * d its triangles are the depth-d icosphere's, bit for bit, and it is
 * closed (no T-junction).  The refinement and its error estimate are
 * derived in docs/models.md.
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
