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
static const char *const sub_names[SL_SUBDIV_ALL] = {"push", "bisect", "centre", "angles",
                                                     "adaptive"};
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

sl_subdivision sl_subdivision_uniform(sl_subdivision sub)
{
    return sub >= 0 && sub < SL_SUBDIV_COUNT ? sub : SL_SUBDIV_PUSH;
}

int sl_subdivision_fanout(sl_subdivision sub)
{
    sub = sl_subdivision_uniform(sub);
    return sub == SL_SUBDIV_CENTRE ? 3 : sub == SL_SUBDIV_ANGLES ? 6 : 4;
}

uint64_t sl_subdiv_triangles(sl_solid s, sl_subdivision sub, int depth)
{
    uint64_t t = solid_faces(s);
    for (int i = 0; i < depth; i++)
        t *= (uint64_t)sl_subdivision_fanout(sub);
    return t;
}

uint64_t sl_subdiv_vertices(sl_solid s, sl_subdivision sub, int depth)
{
    const int shared = SL_ANGLES_SHARED_DEPTH;
    if (sl_subdivision_uniform(sub) != SL_SUBDIV_ANGLES || depth <= shared)
        return sl_subdiv_triangles(s, sub, depth) / 2 + 2;
    /* Below the shared depths, three feet and an incentre per triangle
     * split: 4 F (6^shared + ... + 6^(d-1)) = 4 F (6^d - 6^shared) / 5. */
    return sl_subdiv_vertices(s, sub, shared) +
           4 * (sl_subdiv_triangles(s, sub, depth) - sl_subdiv_triangles(s, sub, shared)) / 5;
}

int sl_subdivision_max_depth(sl_subdivision sub, int push_depth)
{
    if (sl_subdivision_fanout(sub) <= 4)
        return push_depth;
    /* 6^d <= 4^push_depth, counted in whole numbers. */
    uint64_t cap = 1ull << (2 * push_depth), t = 1;
    int d = 0;
    while (t * 6 <= cap) {
        t *= 6;
        d++;
    }
    return d;
}

bool sl_subdivision_depth_ok(sl_subdivision sub, int depth, int push_depth, char *err,
                             size_t errlen)
{
    const int cap = sl_subdivision_max_depth(sub, push_depth);
    if (depth <= cap)
        return true;
    snprintf(err, errlen,
             "depth %d is too deep for subdivision %s: expected 0 to %d (%d triangles from "
             "each: %llu at depth %d, push's %llu at %d)",
             depth, sl_subdivision_name(sub), cap, sl_subdivision_fanout(sub),
             (unsigned long long)sl_subdiv_triangles(SL_SOLID_ICOSAHEDRON, sub, cap), cap,
             (unsigned long long)sl_solid_triangles(SL_SOLID_ICOSAHEDRON, push_depth), push_depth);
    return false;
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

/* One level's build: the mesh so far (pos holds v vertices, tri f
 * triangles) and the next level's triangles. */
typedef struct level {
    float *pos;
    uint32_t *tri, *next;
    size_t v, f;
    edge_map map;
    sl_subdivision sub;
    bool shared; /* angles: whether this level shares a side's feet */
    size_t room; /* vertices pos holds: the count mesh_variants.h states */
    bool over;   /* a vertex past room was asked for (never: the count is exact) */
} level;

static uint32_t new_vertex(level *L)
{
    if (L->v >= L->room) {
        L->over = true;
        return (uint32_t)(L->room - 1);
    }
    return (uint32_t)L->v++;
}

/* Slides 61-63: each side bisected once (shared), four children in
 * slide 63's order, each CCW as its parent. */
static bool split_sides(level *L, size_t t)
{
    const uint32_t *c = &L->tri[3 * t];
    uint32_t m[3]; /* v12, v23, v31 */
    for (int e = 0; e < 3; e++) {
        uint32_t a = c[e], b = c[(e + 1) % 3];
        bool found;
        size_t slot = map_slot(&L->map, a, b, &found);
        if (!found) {
            uint32_t k = new_vertex(L);
            midpoint(&L->pos[3 * a], &L->pos[3 * b], L->sub, &L->pos[3 * k]);
            L->map.vals[slot] = k;
        }
        m[e] = L->map.vals[slot];
    }
    const uint32_t kids[4][3] = {{c[0], m[0], m[2]}, {c[1], m[1], m[0]},
                                 {c[2], m[2], m[1]}, {m[0], m[1], m[2]}};
    memcpy(&L->next[12 * t], kids, sizeof kids);
    return true;
}

/* Slide 61's "computing center": the centroid (v1+v2+v3)/3.0, the
 * slides' (v1+v2)/2.0 with a third vertex, pushed onto the sphere as
 * slide 62 pushes a midpoint; three children (v1,v2,c) (v2,v3,c)
 * (v3,v1,c), each CCW as its parent since c is inside.  The sides are not
 * split: nothing to share but the corners, and the base solid's edges stay
 * chords at every depth. */
static bool split_centre(level *L, size_t t)
{
    const uint32_t *c = &L->tri[3 * t];
    const float *a = &L->pos[3 * c[0]], *b = &L->pos[3 * c[1]], *d = &L->pos[3 * c[2]];
    uint32_t k = new_vertex(L);
    float *o = &L->pos[3 * k];
    for (int i = 0; i < 3; i++)
        o[i] = (float)((a[i] + b[i] + d[i]) / 3.0);
    const uint32_t kids[3][3] = {{c[0], c[1], k}, {c[1], c[2], k}, {c[2], c[0], k}};
    memcpy(&L->next[9 * t], kids, sizeof kids);
    return sl_vec3_normalize(o);
}

/* |u - v| in float, as the slides compute. */
static float side_length(const float u[3], const float v[3])
{
    float x = u[0] - v[0], y = u[1] - v[1], z = u[2] - v[2];
    return sqrtf(x * x + y * y + z * z);
}

/* The point dividing u v as s : t from u's end, (s u + t v) / (s + t),
 * pushed onto the sphere. */
static bool divide(const float u[3], float s, const float v[3], float t, float out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = (s * u[i] + t * v[i]) / (s + t);
    return sl_vec3_normalize(out);
}

bool sl_angles_points(const float v1[3], const float v2[3], const float v3[3], float feet[3][3],
                      float incentre[3])
{
    const float a = side_length(v2, v3), b = side_length(v3, v1), c = side_length(v1, v2);
    bool ok = a > 0.0f && b > 0.0f && c > 0.0f && divide(v1, a, v2, b, feet[0]) &&
              divide(v2, b, v3, c, feet[1]) && divide(v3, c, v1, a, feet[2]);
    if (ok) {
        for (int i = 0; i < 3; i++)
            incentre[i] = (a * v1[i] + b * v2[i] + c * v3[i]) / (a + b + c);
        ok = sl_vec3_normalize(incentre);
    }
    if (!ok) {
        memset(feet, 0, 9 * sizeof **feet);
        memset(incentre, 0, 3 * sizeof *incentre);
    }
    return ok;
}

/* The foot on side (a, b) at position p: to SL_ANGLES_SHARED_DEPTH the
 * one the side's other triangle made, if it made one (the two are mirror
 * images); deeper a vertex of its own, the side a T-junction. */
static uint32_t foot(level *L, uint32_t a, uint32_t b, const float p[3])
{
    bool found = false;
    size_t slot = 0;
    if (L->shared)
        slot = map_slot(&L->map, a, b, &found);
    if (found)
        return L->map.vals[slot];
    uint32_t k = new_vertex(L);
    memcpy(&L->pos[3 * k], p, 3 * sizeof *p);
    if (L->shared)
        L->map.vals[slot] = k;
    return k;
}

/* Slide 61's "bisecting angles" (sl_angles_points).  Six children, two
 * per corner, (v1,f12,i) (f12,v2,i) (v2,f23,i) (f23,v3,i) (v3,f31,i)
 * (f31,v1,i): each CCW as its parent, the incentre inside.  A triangle
 * with no bisector fails the build (the mesh has none: the smallest area
 * at depth 7 is in tests/core/geom/test_mesh_slide61.c). */
static bool split_angles(level *L, size_t t)
{
    const uint32_t *c = &L->tri[3 * t];
    const uint32_t c0 = c[0], c1 = c[1], c2 = c[2];
    float feet[3][3], in[3];
    if (!sl_angles_points(&L->pos[3 * c0], &L->pos[3 * c1], &L->pos[3 * c2], feet, in))
        return false;
    const uint32_t f12 = foot(L, c0, c1, feet[0]), f23 = foot(L, c1, c2, feet[1]),
                   f31 = foot(L, c2, c0, feet[2]);
    const uint32_t k = new_vertex(L);
    memcpy(&L->pos[3 * k], in, sizeof in);
    const uint32_t kids[6][3] = {{c0, f12, k}, {f12, c1, k}, {c1, f23, k},
                                 {f23, c2, k}, {c2, f31, k}, {f31, c0, k}};
    memcpy(&L->next[18 * t], kids, sizeof kids);
    return true;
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
    if (!sl_subdivision_depth_ok(sub, depth, SL_MESH_MAX_DEPTH, err, errlen))
        return false;
    if (solid == SL_SOLID_ICOSAHEDRON && sub == SL_SUBDIV_PUSH)
        return sl_mesh_icosphere(depth, out, err, errlen);

    const int n = sl_subdivision_fanout(sub);
    const size_t nt = (size_t)sl_subdiv_triangles(solid, sub, depth);
    const size_t nv = (size_t)sl_subdiv_vertices(solid, sub, depth);
    level L = {malloc(nv * 3 * sizeof(float)), malloc(nt * 3 * sizeof(uint32_t)),
               malloc(nt * 3 * sizeof(uint32_t)), nv0, nf0, {0}, sub, true, nv, false};
    /* The last level splits nt / n triangles: at most 3 sides each. */
    if (!L.pos || !L.tri || !L.next || !map_init(&L.map, nt / (size_t)n * 3 + 16)) {
        free(L.pos);
        free(L.tri);
        free(L.next);
        map_free(&L.map);
        snprintf(err, errlen, "out of memory for the %s at depth %d", sl_solid_name(solid), depth);
        return false;
    }
    memcpy(L.pos, v0, (size_t)nv0 * 3 * sizeof *L.pos);
    memcpy(L.tri, f0, (size_t)nf0 * 3 * sizeof *L.tri);
    bool (*split)(level *, size_t) = sub == SL_SUBDIV_CENTRE   ? split_centre
                                     : sub == SL_SUBDIV_ANGLES ? split_angles
                                                               : split_sides;
    bool ok = true;
    for (int d = 0; d < depth && ok; d++) {
        memset(L.map.keys, 0, (L.map.mask + 1) * sizeof *L.map.keys);
        L.shared = sub != SL_SUBDIV_ANGLES || d < SL_ANGLES_SHARED_DEPTH;
        for (size_t t = 0; t < L.f && ok; t++)
            ok = split(&L, t);
        L.f *= (size_t)n;
        uint32_t *swap = L.tri;
        L.tri = L.next;
        L.next = swap;
    }
    free(L.next);
    map_free(&L.map);
    if (!ok || L.over || L.v != nv) {
        /* Never for the base solids (a failed split is a zero-area
         * triangle; L.v is the count mesh_variants.h states). */
        free(L.pos);
        free(L.tri);
        snprintf(err, errlen, "%s %s depth %d: a degenerate triangle, or %zu vertices where %zu "
                              "were expected", sl_solid_name(solid), sl_subdivision_name(sub),
                 depth, L.v, nv);
        return false;
    }

    out->positions = L.pos;
    out->indices = L.tri;
    out->vertex_count = (uint32_t)L.v;
    out->triangle_count = (uint32_t)L.f;
    out->depth = depth;
    if (sub != SL_SUBDIV_BISECT || depth == 0) {
        out->normals = L.pos; /* every vertex is on the unit sphere */
        return true;
    }
    float *nrm = malloc(L.v * 3 * sizeof *nrm);
    if (!nrm) {
        sl_mesh_free(out);
        snprintf(err, errlen, "out of memory for the %s's normals at depth %d",
                 sl_solid_name(solid), depth);
        return false;
    }
    /* The sphere's normal at a point off it: its direction from the
     * centre, what the lecture's glNormal3fv(v) means once v is unit. */
    memcpy(nrm, L.pos, L.v * 3 * sizeof *nrm);
    for (size_t i = 0; i < L.v; i++)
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
