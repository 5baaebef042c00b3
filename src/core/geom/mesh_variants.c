/* mesh_variants.c - other solids, bisection alone, averaged normals (see
 * mesh_variants.h).  A teaching path, built once per (kind, depth) by the
 * mesh cache: plain loops, no speed tricks (mesh.c has those for the
 * lecture's own mesh). */
#include "core/geom/mesh_variants.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/math/vec.h"

/* The octahedron: the six unit axes, one face per octant, wound so the
 * cross product points out of its octant (tests/test_mesh_variants.c). */
static const float octa_v[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                   {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
static const uint32_t octa_f[8][3] = {{0, 2, 4}, {1, 4, 2}, {0, 4, 3}, {1, 3, 4},
                                      {0, 5, 2}, {1, 2, 5}, {0, 3, 5}, {1, 5, 3}};

/* The tetrahedron: alternate corners of the cube, (+-1, +-1, +-1) / sqrt 3
 * with an even number of minus signs; face i is the one opposite vertex
 * i. */
#define T 0.577350269189625764f
static const float tetra_v[4][3] = {{T, T, T}, {T, -T, -T}, {-T, T, -T}, {-T, -T, T}};
#undef T
static const uint32_t tetra_f[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};

static const char *const solid_names[SL_SOLID_COUNT] = {"icosahedron", "octahedron",
                                                        "tetrahedron"};
static const char *const sub_names[SL_SUBDIV_ALL] = {"push", "bisect", "adaptive"};
static const char *const normals_names[SL_NORMALS_COUNT] = {"mode", "face", "average", "sphere"};

static bool parse_name(const char *const *names, int n, const char *name, int *out)
{
    for (int i = 0; i < n; i++)
        if (name && strcmp(name, names[i]) == 0) {
            *out = i;
            return true;
        }
    return false;
}

const char *sl_solid_name(sl_solid s)
{
    return s >= 0 && s < SL_SOLID_COUNT ? solid_names[s] : NULL;
}

bool sl_solid_parse(const char *name, sl_solid *out)
{
    int i;
    if (!parse_name(solid_names, SL_SOLID_COUNT, name, &i))
        return false;
    *out = (sl_solid)i;
    return true;
}

const char *sl_subdivision_name(sl_subdivision s)
{
    return s >= 0 && s < SL_SUBDIV_ALL ? sub_names[s] : NULL;
}

bool sl_subdivision_parse(const char *name, sl_subdivision *out)
{
    int i;
    if (!parse_name(sub_names, SL_SUBDIV_ALL, name, &i))
        return false;
    *out = (sl_subdivision)i;
    return true;
}

const char *sl_normals_name(sl_normals n)
{
    return n >= 0 && n < SL_NORMALS_COUNT ? normals_names[n] : NULL;
}

bool sl_normals_parse(const char *name, sl_normals *out)
{
    int i;
    if (!parse_name(normals_names, SL_NORMALS_COUNT, name, &i))
        return false;
    *out = (sl_normals)i;
    return true;
}

bool sl_solid_table(sl_solid s, const float (**vertices)[3], const uint32_t (**faces)[3],
                    uint32_t *vertex_count, uint32_t *face_count)
{
    switch (s) {
    case SL_SOLID_ICOSAHEDRON:
        *vertices = sl_ico_vertices;
        *faces = sl_ico_faces;
        *vertex_count = 12;
        *face_count = 20;
        return true;
    case SL_SOLID_OCTAHEDRON:
        *vertices = octa_v;
        *faces = octa_f;
        *vertex_count = 6;
        *face_count = 8;
        return true;
    case SL_SOLID_TETRAHEDRON:
        *vertices = tetra_v;
        *faces = tetra_f;
        *vertex_count = 4;
        *face_count = 4;
        return true;
    default:
        return false;
    }
}

static uint64_t solid_faces(sl_solid s)
{
    return s == SL_SOLID_OCTAHEDRON ? 8 : s == SL_SOLID_TETRAHEDRON ? 4 : 20;
}

uint64_t sl_solid_triangles(sl_solid s, int depth)
{
    return solid_faces(s) << (2 * depth);
}

uint64_t sl_solid_vertices(sl_solid s, int depth)
{
    return sl_solid_triangles(s, depth) / 2 + 2;
}

/* Edge -> midpoint index, open addressing over the packed pair (lo, hi). */
typedef struct edge_map {
    uint64_t *keys; /* 0 is empty: a real key has hi > lo >= 0, so hi >= 1 */
    uint32_t *vals;
    size_t mask;
} edge_map;

static bool map_init(edge_map *m, size_t edges)
{
    size_t cap = 16;
    while (cap < 2 * edges)
        cap <<= 1;
    m->keys = calloc(cap, sizeof *m->keys);
    m->vals = malloc(cap * sizeof *m->vals);
    m->mask = cap - 1;
    return m->keys && m->vals;
}

static void map_free(edge_map *m)
{
    free(m->keys);
    free(m->vals);
}

/* The slot of edge (a, b): found (*found) or where it goes. */
static size_t map_slot(const edge_map *m, uint32_t a, uint32_t b, bool *found)
{
    uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
    uint64_t key = ((uint64_t)hi << 32) | lo;
    size_t h = (size_t)((key * 0x9E3779B97F4A7C15ull) >> 20) & m->mask;
    while (m->keys[h] && m->keys[h] != key)
        h = (h + 1) & m->mask;
    *found = m->keys[h] == key;
    m->keys[h] = key;
    return h;
}

static void midpoint(const float *a, const float *b, sl_subdivision sub, float *out)
{
    if (sub == SL_SUBDIV_PUSH) {
        sl_sphere_midpoint(a, b, out);
        return;
    }
    /* Slide 61's bisection alone: the same (a+b)/2.0 as the pushed
     * midpoint, without the normalize, so it stays in the face's plane. */
    for (int i = 0; i < 3; i++)
        out[i] = (float)((a[i] + b[i]) / 2.0);
}

bool sl_mesh_variant(sl_solid solid, sl_subdivision sub, int depth, sl_mesh *out, char *err,
                     size_t errlen)
{
    memset(out, 0, sizeof *out);
    const float(*v0)[3];
    const uint32_t(*f0)[3];
    uint32_t nv0, nf0;
    if (!sl_solid_table(solid, &v0, &f0, &nv0, &nf0) || sub < 0 || sub >= SL_SUBDIV_COUNT) {
        snprintf(err, errlen, "solid %d or subdivision %d is unknown", (int)solid, (int)sub);
        return false;
    }
    if (depth < 0 || depth > SL_MESH_MAX_DEPTH) {
        snprintf(err, errlen, "depth %d is out of range: expected 0 to %d", depth,
                 SL_MESH_MAX_DEPTH);
        return false;
    }
    if (solid == SL_SOLID_ICOSAHEDRON && sub == SL_SUBDIV_PUSH)
        return sl_mesh_icosphere(depth, out, err, errlen);

    const size_t nt = (size_t)sl_solid_triangles(solid, depth);
    const size_t nv = (size_t)sl_solid_vertices(solid, depth);
    float *pos = malloc(nv * 3 * sizeof *pos);
    uint32_t *tri = malloc(nt * 3 * sizeof *tri);
    uint32_t *next = malloc(nt * 3 * sizeof *next);
    edge_map map = {0};
    /* The last level has 3 * (nt / 4) / 2 edges: the biggest map. */
    if (!pos || !tri || !next || !map_init(&map, nt / 4 * 3 / 2 + 16)) {
        free(pos);
        free(tri);
        free(next);
        map_free(&map);
        snprintf(err, errlen, "out of memory for the %s at depth %d", sl_solid_name(solid), depth);
        return false;
    }
    memcpy(pos, v0, (size_t)nv0 * 3 * sizeof *pos);
    memcpy(tri, f0, (size_t)nf0 * 3 * sizeof *tri);
    size_t v = nv0, f = nf0;
    for (int level = 0; level < depth; level++) {
        memset(map.keys, 0, (map.mask + 1) * sizeof *map.keys);
        for (size_t t = 0; t < f; t++) {
            const uint32_t *c = &tri[3 * t];
            uint32_t m[3]; /* v12, v23, v31 */
            for (int e = 0; e < 3; e++) {
                uint32_t a = c[e], b = c[(e + 1) % 3];
                bool found;
                size_t slot = map_slot(&map, a, b, &found);
                if (!found) {
                    midpoint(&pos[3 * a], &pos[3 * b], sub, &pos[3 * v]);
                    map.vals[slot] = (uint32_t)v++;
                }
                m[e] = map.vals[slot];
            }
            /* Slide 63's children in its order, each CCW as its parent. */
            const uint32_t kids[4][3] = {{c[0], m[0], m[2]}, {c[1], m[1], m[0]},
                                         {c[2], m[2], m[1]}, {m[0], m[1], m[2]}};
            memcpy(&next[12 * t], kids, sizeof kids);
        }
        f *= 4;
        uint32_t *swap = tri;
        tri = next;
        next = swap;
    }
    free(next);
    map_free(&map);

    out->positions = pos;
    out->indices = tri;
    out->vertex_count = (uint32_t)v;
    out->triangle_count = (uint32_t)f;
    out->depth = depth;
    if (sub == SL_SUBDIV_PUSH || depth == 0) {
        out->normals = pos; /* every vertex is on the unit sphere */
        return true;
    }
    float *nrm = malloc(nv * 3 * sizeof *nrm);
    if (!nrm) {
        sl_mesh_free(out);
        snprintf(err, errlen, "out of memory for the %s's normals at depth %d",
                 sl_solid_name(solid), depth);
        return false;
    }
    /* The sphere's normal at a point off it: its direction from the
     * centre, what the lecture's glNormal3fv(v) means once v is unit. */
    memcpy(nrm, pos, nv * 3 * sizeof *nrm);
    for (size_t i = 0; i < nv; i++)
        sl_vec3_normalize(&nrm[3 * i]);
    out->normals = nrm;
    return true;
}

bool sl_mesh_average_normals(const sl_mesh *src, sl_mesh *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    const size_t nv = src->vertex_count, nt = src->triangle_count;
    float *pos = malloc(nv * 3 * sizeof *pos);
    float *nrm = malloc(nv * 3 * sizeof *nrm);
    uint32_t *idx = malloc(nt * 3 * sizeof *idx);
    double *sum = calloc(nv * 3, sizeof *sum);
    if (!pos || !nrm || !idx || !sum) {
        free(pos);
        free(nrm);
        free(idx);
        free(sum);
        snprintf(err, errlen, "out of memory for averaged normals of %zu vertices", nv);
        return false;
    }
    memcpy(pos, src->positions, nv * 3 * sizeof *pos);
    memcpy(idx, src->indices, nt * 3 * sizeof *idx);
    /* Slide 46: n = (n1 + n2 + ... + nk) / |n1 + n2 + ... + nk|, the n_i
     * the unit normals of the faces that meet at the vertex. */
    for (size_t t = 0; t < nt; t++) {
        const uint32_t *c = &idx[3 * t];
        float n[3];
        sl_triangle_normal(&pos[3 * c[0]], &pos[3 * c[1]], &pos[3 * c[2]], n);
        for (int k = 0; k < 3; k++)
            for (int i = 0; i < 3; i++)
                sum[3 * c[k] + i] += n[i];
    }
    for (size_t i = 0; i < nv; i++) {
        const double *s = &sum[3 * i];
        double len = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        for (int k = 0; k < 3; k++)
            /* An unused or cancelled vertex keeps its direction from the
             * centre rather than a NaN. */
            nrm[3 * i + k] = len > 0.0 ? (float)(s[k] / len) : pos[3 * i + k];
        if (!(len > 0.0))
            sl_vec3_normalize(&nrm[3 * i]);
    }
    free(sum);
    out->positions = pos;
    out->normals = nrm;
    out->indices = idx;
    out->vertex_count = src->vertex_count;
    out->triangle_count = src->triangle_count;
    out->depth = src->depth;
    return true;
}
