/* mesh_cache.c - build once per (kind, depth), bounded memory (see mesh_cache.h). */
#include "core/geom/mesh_cache.h"

#include <stdio.h>
#include <string.h>

#include "os/sys.h"

double sl_now_ms(void)
{
    return sl_os_now_ms();
}

void sl_mesh_cache_init(sl_mesh_cache *c)
{
    memset(c, 0, sizeof *c);
    c->limit = SL_MESH_CACHE_LIMIT;
}

size_t sl_mesh_bytes(const sl_mesh *m)
{
    size_t b = (size_t)m->vertex_count * 3 * sizeof(float) + (size_t)m->triangle_count * 3 * sizeof(uint32_t);
    if (m->normals != m->positions)
        b += (size_t)m->vertex_count * 3 * sizeof(float);
    return b;
}

static void drop(sl_mesh_cache *c, int k, int d)
{
    c->bytes -= sl_mesh_bytes(&c->meshes[k][d]);
    sl_mesh_free(&c->meshes[k][d]);
    c->built[k][d] = false;
}

void sl_mesh_cache_free(sl_mesh_cache *c)
{
    for (int k = 0; k < SL_MESH_KIND_COUNT; k++)
        for (int d = 0; d <= SL_MESH_MAX_DEPTH; d++)
            if (c->built[k][d])
                drop(c, k, d);
}

/* Drops least recently used meshes, other than (keep_k, keep_d), until
 * the cache is within its limit. */
static void evict(sl_mesh_cache *c, int keep_k, int keep_d)
{
    while (c->bytes > c->limit) {
        int bk = -1, bd = -1;
        for (int k = 0; k < SL_MESH_KIND_COUNT; k++)
            for (int d = 0; d <= SL_MESH_MAX_DEPTH; d++)
                if (c->built[k][d] && !(k == keep_k && d == keep_d) &&
                    (bk < 0 || c->last_use[k][d] < c->last_use[bk][bd])) {
                    bk = k;
                    bd = d;
                }
        if (bk < 0)
            return;
        drop(c, bk, bd);
    }
}

sl_mesh_kind sl_mesh_kind_of(sl_solid solid, sl_subdivision sub, sl_normals normals)
{
    int n = normals == SL_NORMALS_FACE ? SL_MESH_FACETED
            : normals == SL_NORMALS_AVERAGE ? SL_MESH_AVERAGE
                                            : SL_MESH_SMOOTH;
    int shape = (int)solid + SL_SOLID_COUNT * (int)sub;
    return (sl_mesh_kind)(3 * shape + n);
}

const sl_mesh *sl_mesh_cache_get(sl_mesh_cache *c, sl_mesh_kind kind, int depth, bool *built_now,
                                 char *err, size_t errlen)
{
    if (built_now)
        *built_now = false;
    if (depth < 0 || depth > SL_MESH_MAX_DEPTH) {
        snprintf(err, errlen, "depth %d is out of range: expected 0 to %d", depth, SL_MESH_MAX_DEPTH);
        return NULL;
    }
    if (kind < 0 || kind >= SL_MESH_KIND_COUNT) {
        snprintf(err, errlen, "mesh kind %d is unknown", (int)kind);
        return NULL;
    }
    c->last_use[kind][depth] = ++c->clock;
    if (c->built[kind][depth])
        return &c->meshes[kind][depth];

    double t0 = sl_now_ms();
    sl_mesh *m = &c->meshes[kind][depth];
    /* Kinds come in threes, smooth, faceted, average (sl_mesh_kind_of). */
    const int shape = kind / 3, normals = kind % 3;
    if (kind == SL_MESH_SMOOTH) {
        if (!sl_mesh_icosphere(depth, m, err, errlen))
            return NULL;
    } else if (normals == SL_MESH_SMOOTH) {
        if (!sl_mesh_variant((sl_solid)(shape % SL_SOLID_COUNT),
                             (sl_subdivision)(shape / SL_SOLID_COUNT), depth, m, err, errlen))
            return NULL;
    } else {
        /* The faceted and averaged meshes are derived from the smooth one
         * of their shape and depth, which is usually wanted too, so it is
         * cached as well. */
        bool dummy;
        const sl_mesh *smooth =
            sl_mesh_cache_get(c, (sl_mesh_kind)(3 * shape), depth, &dummy, err, errlen);
        if (!smooth || !(normals == SL_MESH_FACETED ? sl_mesh_faceted(smooth, m, err, errlen)
                                                    : sl_mesh_average_normals(smooth, m, err,
                                                                              errlen)))
            return NULL;
        c->last_use[kind][depth] = ++c->clock;
    }
    c->build_ms[kind][depth] = sl_now_ms() - t0;
    c->builds[kind][depth]++;
    c->built[kind][depth] = true;
    c->bytes += sl_mesh_bytes(m);
    evict(c, kind, depth);
    if (built_now)
        *built_now = true;
    return m;
}
