/* mesh.c - icosahedron, shared-midpoint subdivision, faceted copies, UV
 * sphere and geometric error (see mesh.h).  Just over 500 lines: the
 * subdivision, its faceted copy and the error measures share the edge table
 * and the slides' vertex order, and are tested as one. */
#include "core/geom/mesh.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/math/parse.h"
#include "core/math/vec.h"
#include "os/sys.h"

#define X ((float)SL_ICO_X)
#define Z ((float)SL_ICO_Z)

/* Slide 52.  Two transcription slips are fixed here:
 *  - the slide prints X as .52573112119133606: a digit is lost ("1" after
 *    "52573"); X = sqrt((5 - sqrt 5) / 10) = 0.525731112119133606, which
 *    puts every vertex on the unit sphere (X^2 + Z^2 = 1);
 *  - the slide's OCR writes the zeros as "o.o". */
const float sl_ico_vertices[12][3] = {
    {-X, 0.0f, Z}, {X, 0.0f, Z},   {-X, 0.0f, -Z}, {X, 0.0f, -Z},
    {0.0f, Z, X},  {0.0f, Z, -X},  {0.0f, -Z, X},  {0.0f, -Z, -X},
    {Z, X, 0.0f},  {-Z, X, 0.0f},  {Z, -X, 0.0f},  {-Z, -X, 0.0f},
};

/* Slide 53, counter-clockwise from outside.  The slide lists the third face
 * as {4,9,5}, the only face wound clockwise (its normal points into the
 * sphere, so with back-face culling it would vanish and flat shading
 * lights it from inside); {9,4,5} is the same triangle wound like the
 * other nineteen.  test_mesh.ico_faces_wound_outward guards this. */
const uint32_t sl_ico_faces[20][3] = {
    {1, 4, 0},  {4, 9, 0},  {9, 4, 5},  {8, 5, 4},  {1, 8, 4},
    {1, 10, 8}, {10, 3, 8}, {8, 3, 5},  {3, 2, 5},  {3, 7, 2},
    {3, 10, 7}, {10, 6, 7}, {6, 11, 7}, {6, 0, 11}, {6, 1, 0},
    {10, 1, 6}, {11, 0, 9}, {2, 11, 9}, {5, 2, 9},  {11, 2, 7},
};

#undef X
#undef Z

/* malloc for the builders' big arrays, with the kernel asked for 2 MiB
 * pages (transparent huge pages) over the block's aligned interior.  A
 * mesh's arrays are written once, straight after they are allocated, and
 * the first touch of each page is what a deep build costs: on this VM a
 * 4 KiB page costs about 0.5 ms per MB to fault in (malloc + memset of
 * 110 MB, the depth-8 faceted copy: 57 ms, into pages already mapped:
 * 16 ms), a 2 MiB one about 0.2 ms per MB (24 ms).  Measured with every
 * array fresh from the kernel, in turns, median of 9, load average 6: the
 * depth-8 faceted copy 61-63 ms with the advice against 102-108 ms
 * without, the smooth build 30-35 ms either way.  Advice only: where the
 * kernel has no such pages (or they are off) it changes nothing, and the
 * block is freed with free() as any other.  Below 8 MiB the aligned
 * interior is too small a share to matter.  Aligning the block itself
 * (posix_memalign to 2 MiB, all of it advised) was measured and dropped:
 * with freed memory kept by glibc, as the smaller arrays are once its
 * mmap threshold has risen, the depth-8 faceted copy took 28-164 ms
 * against 20-22 ms (one thread, median of 9 builds; with every array
 * fresh, no gain beyond the noise). */
static void *big_alloc(size_t n)
{
    void *p = malloc(n);
    if (p && n >= ((size_t)8 << 20))
        sl_os_advise_huge_pages(p, n);
    return p;
}

uint64_t sl_icosphere_triangles(int depth)
{
    return 20ull << (2 * depth);
}

uint64_t sl_icosphere_vertices(int depth)
{
    return (10ull << (2 * depth)) + 2;
}

void sl_mesh_free(sl_mesh *m)
{
    if (!m)
        return;
    if (m->normals != m->positions)
        free(m->normals);
    free(m->positions);
    free(m->indices);
    memset(m, 0, sizeof *m);
}

/* Midpoint pushed onto the unit sphere, written exactly as slides 62-63
 * compute it ((a+b)/2.0 rounded to float, then normalize) so the shared
 * mesh matches the slides' recursion bit for bit. */
void sl_sphere_midpoint(const float a[3], const float b[3], float out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = (float)((a[i] + b[i]) / 2.0);
    sl_vec3_normalize(out);
}

/* sl_sphere_midpoint for the build's hot loop: the same float operations
 * in the same order, so the same bits, with sl_vec3_normalize_to's fast
 * path inlined (a call per vertex was a fifth of the depth-8 build).  A
 * squared length outside [FLT_MIN, FLT_MAX] (never, on the unit sphere)
 * takes the guarded path. */
static inline void midpoint_fast(const float a[3], const float b[3], float out[3])
{
    float x = (float)((a[0] + b[0]) / 2.0);
    float y = (float)((a[1] + b[1]) / 2.0);
    float z = (float)((a[2] + b[2]) / 2.0);
    float s = x * x + y * y + z * z;
    if (s >= FLT_MIN && s <= FLT_MAX) {
        float d = sqrtf(s);
        out[0] = x / d;
        out[1] = y / d;
        out[2] = z / d;
        return;
    }
    sl_sphere_midpoint(a, b, out);
}

/* An edge of the mesh being subdivided.  Splitting edge e at level k makes
 * vertex (old vertex count + e) and child edges 2e (touching a) and 2e+1
 * (touching b); the interior edges of triangle t are 2E + 3t + {0,1,2}.
 * Every index is computed, none looked up, so the build is linear and
 * needs no hash table. */
typedef struct edge {
    uint32_t a, b;
} edge;

/* The half of edge e that touches vertex v. */
static uint32_t half(const edge *edges, uint32_t e, uint32_t v)
{
    return edges[e].a == v ? 2 * e : 2 * e + 1;
}

bool sl_mesh_icosphere(int depth, sl_mesh *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (depth < 0 || depth > SL_MESH_MAX_DEPTH)
        return sl_fail(err, errlen, "depth %d is out of range: expected 0 to %d", depth,
                    SL_MESH_MAX_DEPTH);

    const size_t nv = (size_t)sl_icosphere_vertices(depth);
    const size_t nt = (size_t)sl_icosphere_triangles(depth);
    float *pos = big_alloc(nv * 3 * sizeof *pos);
    uint32_t *tri = big_alloc(nt * 3 * sizeof *tri);
    /* Edge bookkeeping is needed only up to the last split. */
    size_t max_edges = depth > 0 ? (size_t)30 << (2 * (depth - 1)) : 30;
    size_t max_tris_prev = depth > 0 ? (size_t)20 << (2 * (depth - 1)) : 20;
    /* Level k reads E_k edges and writes E_{k+1}; the two buffers swap, so
     * both hold the largest, E_{depth-1} (likewise for triangle edges). */
    edge *edges = big_alloc(max_edges * sizeof *edges);
    edge *next_edges = big_alloc(max_edges * sizeof *next_edges);
    uint32_t *tedge = big_alloc(max_tris_prev * 3 * sizeof *tedge);
    uint32_t *next_tedge = big_alloc(max_tris_prev * 3 * sizeof *next_tedge);
    if (!pos || !tri || !edges || !next_edges || !tedge || !next_tedge) {
        free(pos); free(tri); free(edges); free(next_edges); free(tedge); free(next_tedge);
        return sl_fail(err, errlen, "out of memory building the depth %d mesh", depth);
    }

    memcpy(pos, sl_ico_vertices, sizeof sl_ico_vertices);
    memcpy(tri, sl_ico_faces, sizeof sl_ico_faces);
    uint32_t cur_v = 12, cur_t = 20, cur_e = 0;

    if (depth > 0) {
        /* Number the icosahedron's 30 edges.  Each edge is met twice, once
         * per face; 12 vertices make a 12x12 table enough. */
        int32_t id[12][12];
        memset(id, -1, sizeof id);
        for (uint32_t t = 0; t < 20; t++) {
            for (int k = 0; k < 3; k++) {
                uint32_t a = tri[3 * t + k], b = tri[3 * t + (k + 1) % 3];
                if (id[a][b] < 0) {
                    edges[cur_e] = (edge){a, b};
                    id[a][b] = id[b][a] = (int32_t)cur_e++;
                }
                tedge[3 * t + k] = (uint32_t)id[a][b];
            }
        }
    }

    for (int level = 0; level < depth; level++) {
        const uint32_t E = cur_e, V = cur_v, T = cur_t;
        const bool last = level == depth - 1;
        for (uint32_t e = 0; e < E; e++) {
            uint32_t m = V + e;
            midpoint_fast(&pos[3 * edges[e].a], &pos[3 * edges[e].b], &pos[3 * m]);
            if (last)
                continue;
            next_edges[2 * e] = (edge){edges[e].a, m};
            next_edges[2 * e + 1] = (edge){m, edges[e].b};
        }
        /* Triangles are rewritten from the back so that child 4t+k never
         * overwrites a parent still to be read (4t+k >= t). */
        for (uint32_t t = T; t-- > 0;) {
            uint32_t v1 = tri[3 * t], v2 = tri[3 * t + 1], v3 = tri[3 * t + 2];
            uint32_t e12 = tedge[3 * t], e23 = tedge[3 * t + 1], e31 = tedge[3 * t + 2];
            uint32_t m12 = V + e12, m23 = V + e23, m31 = V + e31;
            /* Slide 63's order: (v1,v12,v31) (v2,v23,v12) (v3,v31,v23) (v12,v23,v31). */
            uint32_t child[4][3] = {
                {v1, m12, m31}, {v2, m23, m12}, {v3, m31, m23}, {m12, m23, m31}};
            memcpy(&tri[12 * (size_t)t], child, sizeof child);
            if (last)
                continue;
            uint32_t i0 = 2 * E + 3 * t, i1 = i0 + 1, i2 = i0 + 2;
            next_edges[i0] = (edge){m12, m31};
            next_edges[i1] = (edge){m23, m12};
            next_edges[i2] = (edge){m31, m23};
            uint32_t ce[4][3] = {
                {half(edges, e12, v1), i0, half(edges, e31, v1)},
                {half(edges, e23, v2), i1, half(edges, e12, v2)},
                {half(edges, e31, v3), i2, half(edges, e23, v3)},
                {i1, i2, i0}};
            memcpy(&next_tedge[12 * (size_t)t], ce, sizeof ce);
        }
        cur_v = V + E;
        cur_t = 4 * T;
        cur_e = 2 * E + 3 * T;
        if (!last) {
            edge *te = edges; edges = next_edges; next_edges = te;
            uint32_t *tt = tedge; tedge = next_tedge; next_tedge = tt;
        }
    }
    free(edges); free(next_edges); free(tedge); free(next_tedge);

    out->positions = pos;
    out->normals = pos;
    out->indices = tri;
    out->vertex_count = cur_v;
    out->triangle_count = cur_t;
    out->depth = depth;
    return true;
}

void sl_triangle_normal(const float a[3], const float b[3], const float c[3], float out[3])
{
    if (sl_face_normal(a, b, c, out))
        return;
    /* A zero-area triangle has no plane; the direction of its centroid is
     * the normal a sphere would give it. */
    for (int i = 0; i < 3; i++)
        out[i] = a[i] + b[i] + c[i];
    if (!sl_vec3_normalize(out))
        out[2] = 1.0f;
}

/* One triangle range of a faceted copy: what one thread writes. */
typedef struct facet_job {
    const float *src_pos;
    const uint32_t *src_idx;
    float *pos, *nrm;
    uint32_t *idx;
    size_t t0, t1;
} facet_job;

/* The faceted copy's loop.  The copy is bound by memory, not arithmetic:
 * at depth 8 it writes 110 MB (four times the smooth mesh's 24 MB), and
 * the call per triangle to sl_triangle_normal plus three memcpy per
 * corner made it 9x the smooth build.  Here the face normal is computed
 * inline with sl_face_normal's float operations in the same order
 * ((a - b) x (b - c), the sum of squares left to right, sqrtf, three
 * divisions), so the bits are the same; a squared length outside
 * [FLT_MIN, FLT_MAX] (a degenerate or non-finite triangle; also NaN,
 * which fails both comparisons) takes sl_triangle_normal's guarded path. */
static int facet_range(void *arg)
{
    const facet_job *j = arg;
    const float *P = j->src_pos;
    const uint32_t *I = j->src_idx;
    for (size_t t = j->t0; t < j->t1; t++) {
        const float *a = &P[3 * (size_t)I[3 * t]];
        const float *b = &P[3 * (size_t)I[3 * t + 1]];
        const float *c = &P[3 * (size_t)I[3 * t + 2]];
        const float ax = a[0], ay = a[1], az = a[2];
        const float bx = b[0], by = b[1], bz = b[2];
        const float cx = c[0], cy = c[1], cz = c[2];
        float *p = &j->pos[9 * t];
        p[0] = ax; p[1] = ay; p[2] = az;
        p[3] = bx; p[4] = by; p[5] = bz;
        p[6] = cx; p[7] = cy; p[8] = cz;
        const float d1x = ax - bx, d1y = ay - by, d1z = az - bz;
        const float d2x = bx - cx, d2y = by - cy, d2z = bz - cz;
        const float nx = d1y * d2z - d1z * d2y;
        const float ny = d1z * d2x - d1x * d2z;
        const float nz = d1x * d2y - d1y * d2x;
        const float s = nx * nx + ny * ny + nz * nz;
        float n[3];
        if (s >= FLT_MIN && s <= FLT_MAX) {
            const float d = sqrtf(s);
            n[0] = nx / d;
            n[1] = ny / d;
            n[2] = nz / d;
        } else {
            sl_triangle_normal(a, b, c, n);
        }
        float *q = &j->nrm[9 * t];
        q[0] = n[0]; q[1] = n[1]; q[2] = n[2];
        q[3] = n[0]; q[4] = n[1]; q[5] = n[2];
        q[6] = n[0]; q[7] = n[1]; q[8] = n[2];
        uint32_t *ix = &j->idx[3 * t];
        ix[0] = (uint32_t)(3 * t);
        ix[1] = (uint32_t)(3 * t + 1);
        ix[2] = (uint32_t)(3 * t + 2);
    }
    return 0;
}

/* Threads for a copy of nt triangles.  A fresh page costs this machine
 * about 0.5 ms per MB to fault in (the kernel zeroes and maps it), so the
 * copy's 110 MB at depth 8 take 55 ms on one core whatever the loop does,
 * against 20 ms for the smooth build (measured, docs/bench.md); each
 * thread faults in the pages of its own range, so the cores share that
 * work.  Below SL_FACETED_THREAD_MIN triangles one thread is faster than
 * starting another. */
static int facet_threads(size_t nt, int asked)
{
    if (asked > 0)
        return asked < SL_FACETED_MAX_THREADS ? asked : SL_FACETED_MAX_THREADS;
    if (nt < SL_FACETED_THREAD_MIN)
        return 1;
    int cpus = sl_os_cpu_count();
    return cpus < SL_FACETED_MAX_THREADS ? cpus : SL_FACETED_MAX_THREADS;
}

bool sl_mesh_faceted(const sl_mesh *src, sl_mesh *out, char *err, size_t errlen)
{
    return sl_mesh_faceted_threads(src, 0, out, err, errlen);
}

bool sl_mesh_faceted_threads(const sl_mesh *src, int threads, sl_mesh *out, char *err,
                             size_t errlen)
{
    memset(out, 0, sizeof *out);
    const size_t nt = src->triangle_count;
    if ((uint64_t)nt * 3 > UINT32_MAX)
        return sl_fail(err, errlen, "faceted mesh of %u triangles is too large", src->triangle_count);
    float *pos = big_alloc(nt * 9 * sizeof *pos);
    float *nrm = big_alloc(nt * 9 * sizeof *nrm);
    uint32_t *idx = big_alloc(nt * 3 * sizeof *idx);
    if (!pos || !nrm || !idx) {
        free(pos); free(nrm); free(idx);
        return sl_fail(err, errlen, "out of memory building a faceted mesh of %u triangles",
                    src->triangle_count);
    }
    /* Every thread writes a range of its own with the same arithmetic, so
     * the copy is the same bits whatever the number of threads; a thread
     * that cannot be started leaves its range to this one. */
    facet_job jobs[SL_FACETED_MAX_THREADS];
    const int n = facet_threads(nt, threads);
    for (int i = 0; i < n; i++)
        jobs[i] = (facet_job){src->positions, src->indices, pos, nrm, idx,
                              nt * (size_t)i / (size_t)n, nt * (size_t)(i + 1) / (size_t)n};
    sl_os_run_parallel(facet_range, jobs, sizeof jobs[0], n);
    out->positions = pos;
    out->normals = nrm;
    out->indices = idx;
    out->vertex_count = (uint32_t)(nt * 3);
    out->triangle_count = (uint32_t)nt;
    out->depth = src->depth;
    return true;
}

bool sl_mesh_uv_sphere(int slices, int stacks, sl_mesh *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (slices < 3 || slices > 65536)
        return sl_fail(err, errlen, "slices %d is out of range: expected 3 to 65536", slices);
    if (stacks < 2 || stacks > 65536)
        return sl_fail(err, errlen, "stacks %d is out of range: expected 2 to 65536", stacks);
    const uint64_t nv64 = (uint64_t)slices * (uint64_t)(stacks - 1) + 2;
    const uint64_t nt64 = 2ull * (uint64_t)slices * (uint64_t)(stacks - 1);
    if (nt64 * 3 > UINT32_MAX)
        return sl_fail(err, errlen, "UV sphere with %d slices is too large", slices);
    const size_t nv = (size_t)nv64, nt = (size_t)nt64;
    float *pos = big_alloc(nv * 3 * sizeof *pos);
    uint32_t *idx = big_alloc(nt * 3 * sizeof *idx);
    if (!pos || !idx) {
        free(pos); free(idx);
        return sl_fail(err, errlen, "out of memory building a UV sphere of %d slices", slices);
    }
    /* Vertex 0 is the +z pole, then rings 1..stacks-1 from +z to -z, each
     * of `slices` vertices at increasing longitude, then the -z pole. */
    const double pi = 3.14159265358979323846;
    pos[0] = 0.0f; pos[1] = 0.0f; pos[2] = 1.0f;
    size_t v = 1;
    for (int i = 1; i < stacks; i++) {
        double phi = pi * i / stacks;
        for (int j = 0; j < slices; j++, v++) {
            double theta = 2.0 * pi * j / slices;
            pos[3 * v] = (float)(sin(phi) * cos(theta));
            pos[3 * v + 1] = (float)(sin(phi) * sin(theta));
            pos[3 * v + 2] = (float)cos(phi);
        }
    }
    pos[3 * v] = 0.0f; pos[3 * v + 1] = 0.0f; pos[3 * v + 2] = -1.0f;
    const uint32_t south = (uint32_t)v;
    size_t t = 0;
#define RING(i, j) ((uint32_t)(1 + (size_t)((i) - 1) * slices + (size_t)((j) % slices)))
#define TRI(a, b, c) (idx[3 * t] = (a), idx[3 * t + 1] = (b), idx[3 * t + 2] = (c), t++)
    for (int j = 0; j < slices; j++)
        TRI(0, RING(1, j), RING(1, j + 1));
    for (int i = 1; i < stacks - 1; i++) {
        for (int j = 0; j < slices; j++) {
            uint32_t a = RING(i, j), b = RING(i, j + 1), c = RING(i + 1, j), d = RING(i + 1, j + 1);
            TRI(a, c, d);
            TRI(a, d, b);
        }
    }
    for (int j = 0; j < slices; j++)
        TRI(RING(stacks - 1, j), south, RING(stacks - 1, j + 1));
#undef RING
#undef TRI
    out->positions = pos;
    out->normals = pos;
    out->indices = idx;
    out->vertex_count = (uint32_t)nv;
    out->triangle_count = (uint32_t)nt;
    out->depth = -1;
    return true;
}

/* Closest point of triangle abc to the origin (Ericson, Real-Time Collision
 * Detection 5.1.5), in double; returns its distance. */
static double origin_distance(const double a[3], const double b[3], const double c[3])
{
    double ab[3], ac[3], ap[3], q[3];
    for (int i = 0; i < 3; i++) {
        ab[i] = b[i] - a[i];
        ac[i] = c[i] - a[i];
        ap[i] = -a[i];
    }
#define DOT(u, w) ((u)[0] * (w)[0] + (u)[1] * (w)[1] + (u)[2] * (w)[2])
#define AT(p, s, u, t, w) for (int i = 0; i < 3; i++) q[i] = (p)[i] + (s) * (u)[i] + (t) * (w)[i]
    double d1 = DOT(ab, ap), d2 = DOT(ac, ap);
    if (d1 <= 0 && d2 <= 0)
        return sqrt(DOT(a, a));
    double bp[3] = {-b[0], -b[1], -b[2]};
    double d3 = DOT(ab, bp), d4 = DOT(ac, bp);
    if (d3 >= 0 && d4 <= d3)
        return sqrt(DOT(b, b));
    double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        AT(a, d1 / (d1 - d3), ab, 0.0, ac);
        return sqrt(DOT(q, q));
    }
    double cp[3] = {-c[0], -c[1], -c[2]};
    double d5 = DOT(ab, cp), d6 = DOT(ac, cp);
    if (d6 >= 0 && d5 <= d6)
        return sqrt(DOT(c, c));
    double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        AT(a, 0.0, ab, d2 / (d2 - d6), ac);
        return sqrt(DOT(q, q));
    }
    double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        for (int i = 0; i < 3; i++)
            q[i] = b[i] + w * (c[i] - b[i]);
        return sqrt(DOT(q, q));
    }
    double denom = 1.0 / (va + vb + vc);
    AT(a, vb * denom, ab, vc * denom, ac);
    return sqrt(DOT(q, q));
#undef AT
#undef DOT
}

sl_mesh_error sl_mesh_sphere_error(const sl_mesh *m)
{
    sl_mesh_error e = {0.0, 0.0};
    for (size_t t = 0; t < m->triangle_count; t++) {
        double v[3][3];
        for (int k = 0; k < 3; k++)
            for (int i = 0; i < 3; i++)
                v[k][i] = m->positions[3 * (size_t)m->indices[3 * t + k] + i];
        double gap = 1.0 - origin_distance(v[0], v[1], v[2]);
        if (gap > e.radial)
            e.radial = gap;
        double n[3];
        if (!sl_dface_normal(v[0], v[1], v[2], n))
            continue;
        for (int k = 0; k < 3; k++) {
            double deg = sl_dangle(n, v[k]) * (180.0 / 3.14159265358979323846);
            if (deg > e.normal_deg)
                e.normal_deg = deg;
        }
    }
    return e;
}
