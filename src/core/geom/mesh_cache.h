/*
 * mesh_cache.h - meshes built once per (kind, depth) and kept: never per
 * frame.  Plain data, no GL; the renderer keeps its GL objects beside it.
 */
#ifndef SHADING_MESH_CACHE_H
#define SHADING_MESH_CACHE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/geom/mesh.h"
#include "core/geom/mesh_variants.h"

typedef enum sl_mesh_kind {
    SL_MESH_SMOOTH = 0, /* shared vertices, sphere normals */
    SL_MESH_FACETED,    /* three vertices per triangle, face normals */
    SL_MESH_AVERAGE,    /* shared vertices, averaged normals (mesh_variants.h) */
    /* Then the same three for every other (solid, subdivision) of
     * mesh_variants.h: sl_mesh_kind_of numbers them. */
    SL_MESH_KIND_COUNT = 3 * SL_SOLID_COUNT * SL_SUBDIV_COUNT
} sl_mesh_kind;

/* The kind of a mesh: its base solid, what its midpoints do and its
 * normals (face, average or sphere; SL_NORMALS_MODE counts as sphere). */
sl_mesh_kind sl_mesh_kind_of(sl_solid solid, sl_subdivision sub, sl_normals normals);

/* Bytes the cache may hold before it drops the least recently used mesh
 * (never the one just asked for): 2 GiB, room for depth 9 of both kinds. */
#define SL_MESH_CACHE_LIMIT ((size_t)2 << 30)

typedef struct sl_mesh_cache {
    sl_mesh meshes[SL_MESH_KIND_COUNT][SL_MESH_MAX_DEPTH + 1];
    bool built[SL_MESH_KIND_COUNT][SL_MESH_MAX_DEPTH + 1];
    uint64_t last_use[SL_MESH_KIND_COUNT][SL_MESH_MAX_DEPTH + 1];
    double build_ms[SL_MESH_KIND_COUNT][SL_MESH_MAX_DEPTH + 1];
    unsigned builds[SL_MESH_KIND_COUNT][SL_MESH_MAX_DEPTH + 1]; /* times each was built */
    uint64_t clock;
    size_t bytes;
    size_t limit;
} sl_mesh_cache;

void sl_mesh_cache_init(sl_mesh_cache *c);
void sl_mesh_cache_free(sl_mesh_cache *c);
/* The mesh of that kind and depth, built on first use; NULL with a reason
 * for a bad depth or no memory.  *built_now (may be NULL) tells whether
 * this call built it. */
const sl_mesh *sl_mesh_cache_get(sl_mesh_cache *c, sl_mesh_kind kind, int depth, bool *built_now,
                                 char *err, size_t errlen);
size_t sl_mesh_bytes(const sl_mesh *m);

/* Milliseconds on a monotonic clock, for build and frame times. */
double sl_now_ms(void);

#endif
