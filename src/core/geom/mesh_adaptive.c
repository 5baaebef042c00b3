/* mesh_adaptive.c - conforming red-green refinement of the icosphere where
 * the estimated error is (see mesh_adaptive.h).  Over 500 lines: the error
 * estimates, the red refinement and the green closure that keeps it
 * crack-free are one algorithm. */
#include "core/geom/mesh_adaptive.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/math/parse.h"

void sl_adaptive_params_init(sl_adaptive_params *p)
{
    memset(p, 0, sizeof *p);
    p->view[2] = 1.0;
    p->radius_px = 1.0;
    p->silhouette_px = 0.5;
    p->tolerance = 1.0;
    p->margin_px = 2.0;
    p->max_depth = 8;
    p->max_triangles = SL_ADAPTIVE_MAX_TRIANGLES;
}

/* --- parameters -------------------------------------------------------- */

static bool finite3(const double v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

/* A direction from any nonzero finite vector (scaled first, so 1e-300
 * and 1e300 normalize as well as 1). */
static bool unit(const double v[3], double out[3])
{
    if (!finite3(v))
        return false;
    double m = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2])));
    if (m == 0.0)
        return false;
    double x = v[0] / m, y = v[1] / m, z = v[2] / m, d = sqrt(x * x + y * y + z * z);
    out[0] = x / d;
    out[1] = y / d;
    out[2] = z / d;
    return true;
}

static bool positive_finite(double x)
{
    return isfinite(x) && x > 0.0;
}

bool sl_adaptive_params_check(const sl_adaptive_params *p, char *err, size_t errlen)
{
    double u[3];
    if (!p)
        return sl_fail(err, errlen, "adaptive mesh: no parameters");
    if (!unit(p->view, u))
        return sl_fail(err, errlen,
                    "adaptive mesh: view direction (%g, %g, %g) has no direction: expected a "
                    "nonzero finite vector towards the viewer",
                    p->view[0], p->view[1], p->view[2]);
    if (p->n_lights < 0 || p->n_lights > SL_ADAPTIVE_MAX_LIGHTS)
        return sl_fail(err, errlen, "adaptive mesh: %d lights: expected 0 to %d", p->n_lights,
                    SL_ADAPTIVE_MAX_LIGHTS);
    if (!finite3(p->base))
        return sl_fail(err, errlen, "adaptive mesh: base colour (%g, %g, %g) is not finite",
                    p->base[0], p->base[1], p->base[2]);
    for (int i = 0; i < p->n_lights; i++) {
        const sl_adaptive_light *l = &p->lights[i];
        if (!unit(l->dir, u))
            return sl_fail(err, errlen,
                        "adaptive mesh: light %d direction (%g, %g, %g) has no direction: "
                        "expected a nonzero finite vector towards the light",
                        i, l->dir[0], l->dir[1], l->dir[2]);
        if (!finite3(l->diffuse) || !finite3(l->specular))
            return sl_fail(err, errlen, "adaptive mesh: light %d colour is not finite", i);
        if (!(l->shininess >= 0.0 && l->shininess <= 128.0))
            return sl_fail(err, errlen, "adaptive mesh: light %d shininess %g: expected 0 to 128", i,
                        l->shininess);
    }
    if (!positive_finite(p->radius_px))
        return sl_fail(err, errlen,
                    "adaptive mesh: radius %g px: expected a positive finite number of pixels",
                    p->radius_px);
    if (!positive_finite(p->silhouette_px))
        return sl_fail(err, errlen,
                    "adaptive mesh: silhouette tolerance %g px: expected a positive finite "
                    "number of pixels",
                    p->silhouette_px);
    if (!positive_finite(p->tolerance))
        return sl_fail(err, errlen,
                    "adaptive mesh: tolerance %g levels: expected a positive finite number of "
                    "8-bit levels (0 would refine for ever)",
                    p->tolerance);
    if (p->tolerance > 255.0)
        return sl_fail(err, errlen,
                    "adaptive mesh: tolerance %g levels is above 255, the whole range of an "
                    "8-bit channel: nothing would be refined for shading",
                    p->tolerance);
    if (!(p->small_px2 >= 0.0) || !isfinite(p->small_px2))
        return sl_fail(err, errlen, "adaptive mesh: small-triangle area %g px²: expected 0 or more",
                    p->small_px2);
    if (!(p->margin_px >= 0.0) || !isfinite(p->margin_px))
        return sl_fail(err, errlen, "adaptive mesh: margin %g px: expected 0 or more pixels",
                    p->margin_px);
    if (p->max_depth < 0 || p->max_depth > SL_MESH_MAX_DEPTH)
        return sl_fail(err, errlen, "adaptive mesh: max depth %d: expected 0 to %d", p->max_depth,
                    SL_MESH_MAX_DEPTH);
    if (p->max_triangles < 20)
        return sl_fail(err, errlen,
                    "adaptive mesh: budget of %u triangles: expected at least the icosahedron's 20",
                    p->max_triangles);
    return true;
}

/* --- the lit colour and the error estimate ----------------------------- */

typedef struct lightc {
    double l[3], h[3];
    double kd[3], ks[3];
    double shin;
    bool spec;
} lightc;

typedef struct ctx {
    double v[3];
    double base[3];
    lightc lights[SL_ADAPTIVE_MAX_LIGHTS];
    int n;
    double radius_px, sil_px, tol, small_px2;
    double rho2_max; /* squared screen radius (sphere units) where shading stops */
    bool shade;      /* false: the colour is constant, nothing to estimate */
} ctx;

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static void ctx_init(ctx *c, const sl_adaptive_params *p)
{
    memset(c, 0, sizeof *c);
    unit(p->view, c->v);
    memcpy(c->base, p->base, sizeof c->base);
    c->n = p->n_lights;
    for (int i = 0; i < c->n; i++) {
        const sl_adaptive_light *in = &p->lights[i];
        lightc *l = &c->lights[i];
        unit(in->dir, l->l);
        /* GL's half vector for a distant viewer: normalize(l + v) (spec
         * 2.14.1); l = -v has none, and no front point is lit then. */
        double s[3] = {l->l[0] + c->v[0], l->l[1] + c->v[1], l->l[2] + c->v[2]};
        if (!unit(s, l->h))
            memcpy(l->h, c->v, sizeof l->h);
        memcpy(l->kd, in->diffuse, sizeof l->kd);
        memcpy(l->ks, in->specular, sizeof l->ks);
        l->shin = in->shininess;
        l->spec = in->specular[0] != 0.0 || in->specular[1] != 0.0 || in->specular[2] != 0.0;
        if (in->diffuse[0] != 0.0 || in->diffuse[1] != 0.0 || in->diffuse[2] != 0.0 || l->spec)
            c->shade = true;
    }
    c->radius_px = p->radius_px;
    c->sil_px = p->silhouette_px;
    c->tol = p->tolerance;
    c->small_px2 = p->small_px2;
    double rho = 1.0 - p->margin_px / p->radius_px;
    c->rho2_max = rho > 0.0 ? rho * rho : -1.0;
}

static double clamp255(double x)
{
    return x < 0.0 ? 0.0 : x > 255.0 ? 255.0 : x;
}

/* GL's colour at unit normal n (= the point on the unit sphere), clamped
 * per channel as GL clamps vertex colours. */
static void lit(const ctx *c, const double n[3], double out[3])
{
    double r[3] = {c->base[0], c->base[1], c->base[2]};
    for (int i = 0; i < c->n; i++) {
        const lightc *l = &c->lights[i];
        double nl = dot3(n, l->l);
        if (nl <= 0.0)
            continue;
        double f = 0.0;
        if (l->spec) {
            double nh = dot3(n, l->h);
            f = l->shin == 0.0 ? 1.0 : nh > 0.0 ? pow(nh, l->shin) : 0.0;
        }
        for (int k = 0; k < 3; k++)
            r[k] += l->kd[k] * nl + l->ks[k] * f;
    }
    for (int k = 0; k < 3; k++)
        out[k] = clamp255(r[k]);
}

typedef struct estimate {
    double sil;   /* pixels */
    double shade; /* levels */
} estimate;

/* The shading error at facet point f whose Gouraud colour is g: against
 * the exact sphere point under the same pixel.  0 within the margin of
 * the outline or outside the disc. */
static double sample_error(const ctx *c, const double f[3], const double g[3])
{
    double fv = dot3(f, c->v);
    double s[3] = {f[0] - fv * c->v[0], f[1] - fv * c->v[1], f[2] - fv * c->v[2]};
    double rho2 = dot3(s, s);
    if (rho2 > c->rho2_max)
        return 0.0;
    double z = sqrt(1.0 - rho2);
    double p[3] = {s[0] + z * c->v[0], s[1] + z * c->v[1], s[2] + z * c->v[2]};
    double e[3];
    lit(c, p, e);
    double worst = 0.0;
    for (int k = 0; k < 3; k++) {
        double d = fabs(g[k] - e[k]);
        if (d > worst)
            worst = d;
    }
    return worst;
}

/* Barycentric sample points: the edge midpoints, the centroid, three
 * points towards the corners and three between the centroid and the edge
 * midpoints.  At a corner the facet and the sphere meet and Gouraud is
 * exact, so none is sampled there. */
static const double samples[10][3] = {
    {0.5, 0.5, 0.0},
    {0.0, 0.5, 0.5},
    {0.5, 0.0, 0.5},
    {1.0 / 3, 1.0 / 3, 1.0 / 3},
    {4.0 / 6, 1.0 / 6, 1.0 / 6},
    {1.0 / 6, 4.0 / 6, 1.0 / 6},
    {1.0 / 6, 1.0 / 6, 4.0 / 6},
    {5.0 / 12, 5.0 / 12, 1.0 / 6},
    {1.0 / 6, 5.0 / 12, 5.0 / 12},
    {5.0 / 12, 1.0 / 6, 5.0 / 12},
};

/* One triangle being estimated: its corners, plane and vertex colours. */
typedef struct facet {
    const double *P[3];
    const double *C[3];
    double nf[3];  /* unit, outward for a CCW triangle */
    double d;      /* the plane's distance from the centre */
    double area2;  /* twice the area */
    double facing; /* nf . view */
} facet;

/* The error at the pixel whose screen position (the component across the
 * view) is s, when that pixel shows this facet: the facet point under it,
 * its barycentrics, its Gouraud colour.  0 when the pixel is not on it. */
static double pixel_error(const ctx *c, const facet *F, const double s[3])
{
    double t = (F->d - dot3(F->nf, s)) / F->facing;
    double f[3] = {s[0] + t * c->v[0], s[1] + t * c->v[1], s[2] + t * c->v[2]};
    double w[3], q[3], u1[3], u2[3];
    for (int k = 0; k < 3; k++) {
        const double *p1 = F->P[(k + 1) % 3], *p2 = F->P[(k + 2) % 3];
        for (int j = 0; j < 3; j++) {
            u1[j] = p1[j] - f[j];
            u2[j] = p2[j] - f[j];
        }
        cross3(u1, u2, q);
        w[k] = dot3(q, F->nf) / F->area2;
    }
    if (w[0] < -1e-12 || w[1] < -1e-12 || w[2] < -1e-12)
        return 0.0;
    double g[3];
    for (int k = 0; k < 3; k++)
        g[k] = w[0] * F->C[0][k] + w[1] * F->C[1][k] + w[2] * F->C[2][k];
    return sample_error(c, f, g);
}

static estimate estimate_tri(const ctx *c, const float *fa, const float *fb, const float *fc,
                             const double *ca, const double *cb, const double *cc)
{
    estimate e = {0.0, 0.0};
    const double a[3] = {fa[0], fa[1], fa[2]}, b[3] = {fb[0], fb[1], fb[2]},
                 cv[3] = {fc[0], fc[1], fc[2]};
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double e2[3] = {cv[0] - a[0], cv[1] - a[1], cv[2] - a[2]};
    facet F = {{a, b, cv}, {ca, cb, cc}, {0, 0, 0}, 0, 0, 0};
    cross3(e1, e2, F.nf);
    F.area2 = sqrt(dot3(F.nf, F.nf));
    if (!(F.area2 > 0.0))
        return e; /* no area: covers no pixel */
    for (int k = 0; k < 3; k++)
        F.nf[k] /= F.area2;
    F.d = dot3(F.nf, a);

    /* The outline: where the sphere's outline (the great circle view.p = 0)
     * crosses this triangle, the mesh's outline lies inside it by the
     * facet's radial gap along that rim direction u, 1 - d / (nf.u): the
     * facet point on the ray u projects onto itself, and the drawn outline
     * (the hull of the projected mesh) reaches at least that far.  Along
     * the rim's arc across the triangle the gap is largest where u is
     * nearest the facet's normal, at u* = nf without its view component,
     * when u* is on the triangle; otherwise at an end of the arc, where it
     * crosses an edge and the facet is the edge's chord.  Checked against
     * the hull itself in tests/test_mesh_adaptive.c. */
    const double *P[3] = {a, b, cv};
    double vd[3] = {dot3(a, c->v), dot3(b, c->v), dot3(cv, c->v)};
    bool crossed = false;
    for (int k = 0; k < 3; k++) {
        double v0 = vd[k], v1 = vd[(k + 1) % 3];
        if ((v0 > 0.0 && v1 > 0.0) || (v0 < 0.0 && v1 < 0.0) || v0 == v1)
            continue;
        crossed = true;
        double t = v0 / (v0 - v1);
        const double *p0 = P[k], *p1 = P[(k + 1) % 3];
        double q[3] = {p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1]),
                       p0[2] + t * (p1[2] - p0[2])};
        double g = 1.0 - sqrt(dot3(q, q));
        if (g * c->radius_px > e.sil)
            e.sil = g * c->radius_px;
    }
    if (crossed) {
        double nv = dot3(F.nf, c->v);
        double us[3] = {F.nf[0] - nv * c->v[0], F.nf[1] - nv * c->v[1], F.nf[2] - nv * c->v[2]};
        double len = sqrt(dot3(us, us));
        bool inside = len > 0.0;
        for (int k = 0; k < 3 && inside; k++) {
            double ek[3];
            cross3(P[k], P[(k + 1) % 3], ek);
            inside = dot3(ek, us) >= 0.0;
        }
        if (inside) {
            double g = 1.0 - F.d / len;
            if (g * c->radius_px > e.sil)
                e.sil = g * c->radius_px;
        }
    }

    F.facing = dot3(F.nf, c->v);
    if (!c->shade || !(F.facing > 0.0) || c->rho2_max < 0.0)
        return e;
    double worst = 0.0;
    for (int i = 0; i < 10; i++) {
        const double *w = samples[i];
        double f[3], g[3];
        for (int k = 0; k < 3; k++) {
            f[k] = w[0] * a[k] + w[1] * b[k] + w[2] * cv[k];
            g[k] = w[0] * ca[k] + w[1] * cb[k] + w[2] * cc[k];
        }
        double fv = dot3(f, c->v);
        double s[3] = {f[0] - fv * c->v[0], f[1] - fv * c->v[1], f[2] - fv * c->v[2]};
        double rho2 = dot3(s, s), err;
        if (rho2 <= c->rho2_max) {
            err = sample_error(c, f, g);
        } else {
            /* Beyond the margin: the same direction at the margin instead,
             * where the rim error of a triangle across it is largest. */
            double k = sqrt(c->rho2_max / rho2);
            double sm[3] = {s[0] * k, s[1] * k, s[2] * k};
            err = pixel_error(c, &F, sm);
        }
        if (err > worst)
            worst = err;
    }
    /* Each highlight's own pixel, if it falls on this facet: the peak of
     * (n.h)^s is where Gouraud, which only sees the vertices, misses most,
     * and a coarse triangle's ten points can all miss it. */
    for (int i = 0; i < c->n; i++) {
        const lightc *l = &c->lights[i];
        if (!l->spec)
            continue;
        double hv = dot3(l->h, c->v);
        double sh[3] = {l->h[0] - hv * c->v[0], l->h[1] - hv * c->v[1], l->h[2] - hv * c->v[2]};
        double err = pixel_error(c, &F, sh);
        if (err > worst)
            worst = err;
    }
    /* A triangle covering fewer than small_px2 pixels is held to the
     * tolerance scaled by sqrt(small_px2 / area): its share of the squared
     * error summed over the image is then no more than a small_px2 triangle
     * at the tolerance would add, which is what an RMSE bound asks (the
     * thin bands along the outline and along a clamped highlight's edge,
     * where the error is large on few pixels). */
    if (c->small_px2 > 0.0) {
        double area = 0.5 * F.area2 * F.facing * c->radius_px * c->radius_px;
        if (area < c->small_px2)
            worst *= sqrt(area / c->small_px2);
    }
    e.shade = worst;
    return e;
}

static bool exceeds(const ctx *c, estimate e)
{
    return e.sil > c->sil_px || e.shade > c->tol;
}

/* --- the refinement ---------------------------------------------------- */

typedef struct tri {
    uint32_t v[3];
    uint8_t level;
    bool leaf;
    bool checked; /* its own estimate was made */
} tri;

typedef struct build {
    ctx c;
    int max_depth;
    uint32_t budget;
    float *pos;
    double *col;
    uint32_t nv, cap_v;
    tri *t;
    uint32_t nt, cap_t, leaves;
    /* Edge (lo, hi) -> its midpoint: open addressing, linear probing. */
    uint64_t *keys;
    uint32_t *vals;
    size_t hcap, hcount;
    bool oom;
} build;

#define NO_VERTEX UINT32_MAX
#define EMPTY_KEY UINT64_MAX

static uint64_t edge_key(uint32_t a, uint32_t b)
{
    return a < b ? ((uint64_t)a << 32) | b : ((uint64_t)b << 32) | a;
}

static size_t slot_of(const build *B, uint64_t key)
{
    /* Fibonacci hashing: the top bits of key * 2^64/phi. */
    uint64_t h = key * 0x9E3779B97F4A7C15ull;
    return (size_t)(h >> 20) & (B->hcap - 1);
}

static uint32_t find_mid(const build *B, uint32_t a, uint32_t b)
{
    uint64_t key = edge_key(a, b);
    for (size_t i = slot_of(B, key);; i = (i + 1) & (B->hcap - 1)) {
        if (B->keys[i] == key)
            return B->vals[i];
        if (B->keys[i] == EMPTY_KEY)
            return NO_VERTEX;
    }
}

static bool map_grow(build *B)
{
    size_t cap = B->hcap ? 2 * B->hcap : 1024;
    uint64_t *keys = malloc(cap * sizeof *keys);
    uint32_t *vals = malloc(cap * sizeof *vals);
    if (!keys || !vals) {
        free(keys);
        free(vals);
        return false;
    }
    for (size_t i = 0; i < cap; i++)
        keys[i] = EMPTY_KEY;
    uint64_t *ok = B->keys;
    uint32_t *ov = B->vals;
    size_t ocap = B->hcap;
    B->keys = keys;
    B->vals = vals;
    B->hcap = cap;
    for (size_t i = 0; i < ocap; i++) {
        if (ok[i] == EMPTY_KEY)
            continue;
        size_t s = slot_of(B, ok[i]);
        while (B->keys[s] != EMPTY_KEY)
            s = (s + 1) & (cap - 1);
        B->keys[s] = ok[i];
        B->vals[s] = ov[i];
    }
    free(ok);
    free(ov);
    return true;
}

static uint32_t add_vertex(build *B, const float p[3])
{
    if (B->nv == B->cap_v) {
        uint32_t cap = B->cap_v ? 2 * B->cap_v : 256;
        float *pos = realloc(B->pos, (size_t)cap * 3 * sizeof *pos);
        if (pos)
            B->pos = pos;
        double *col = pos ? realloc(B->col, (size_t)cap * 3 * sizeof *col) : NULL;
        if (!col) {
            B->oom = true;
            return NO_VERTEX;
        }
        B->col = col;
        B->cap_v = cap;
    }
    uint32_t i = B->nv++;
    memcpy(&B->pos[3 * (size_t)i], p, 3 * sizeof(float));
    double n[3] = {p[0], p[1], p[2]};
    lit(&B->c, n, &B->col[3 * (size_t)i]);
    return i;
}

/* The midpoint of edge (a, b) on the sphere, made once and shared. */
static uint32_t midpoint(build *B, uint32_t a, uint32_t b)
{
    uint32_t m = find_mid(B, a, b);
    if (m != NO_VERTEX)
        return m;
    if (2 * (B->hcount + 1) > B->hcap && !map_grow(B)) {
        B->oom = true;
        return NO_VERTEX;
    }
    float p[3];
    /* The same float operations as the icosphere's, and (a+b)/2 is the
     * same bits as (b+a)/2, so a refined region is the icosphere's. */
    sl_sphere_midpoint(&B->pos[3 * (size_t)a], &B->pos[3 * (size_t)b], p);
    m = add_vertex(B, p);
    if (m == NO_VERTEX)
        return NO_VERTEX;
    uint64_t key = edge_key(a, b);
    size_t s = slot_of(B, key);
    while (B->keys[s] != EMPTY_KEY)
        s = (s + 1) & (B->hcap - 1);
    B->keys[s] = key;
    B->vals[s] = m;
    B->hcount++;
    return m;
}

static bool add_tri(build *B, uint32_t a, uint32_t b, uint32_t c, int level)
{
    if (B->nt == B->cap_t) {
        uint32_t cap = B->cap_t ? 2 * B->cap_t : 256;
        tri *t = realloc(B->t, (size_t)cap * sizeof *t);
        if (!t) {
            B->oom = true;
            return false;
        }
        B->t = t;
        B->cap_t = cap;
    }
    B->t[B->nt++] = (tri){{a, b, c}, (uint8_t)level, true, false};
    B->leaves++;
    return true;
}

/* Splits leaf i into slide 63's four. False when memory or the budget
 * runs out (B->oom tells which). */
static bool refine(build *B, uint32_t i)
{
    /* Each split adds three leaves, and a green pair adds one triangle
     * per leaf at most: stop before the output could pass the budget. */
    if ((uint64_t)B->leaves + 3 > B->budget)
        return false;
    const uint32_t v1 = B->t[i].v[0], v2 = B->t[i].v[1], v3 = B->t[i].v[2];
    const int level = B->t[i].level + 1;
    uint32_t m12 = midpoint(B, v1, v2), m23 = midpoint(B, v2, v3), m31 = midpoint(B, v3, v1);
    if (B->oom)
        return false;
    B->t[i].leaf = false;
    B->leaves--;
    return add_tri(B, v1, m12, m31, level) && add_tri(B, v2, m23, m12, level) &&
           add_tri(B, v3, m31, m23, level) && add_tri(B, m12, m23, m31, level);
}

/* Which edges of leaf i its neighbours have split: bit k for edge
 * (v[k], v[k+1]), its midpoint in mid[k]; *deep when a neighbour is two
 * levels finer along one of them. */
static unsigned hanging(const build *B, uint32_t i, uint32_t mid[3], bool *deep)
{
    unsigned bits = 0;
    *deep = false;
    for (int k = 0; k < 3; k++) {
        uint32_t a = B->t[i].v[k], b = B->t[i].v[(k + 1) % 3];
        mid[k] = find_mid(B, a, b);
        if (mid[k] == NO_VERTEX)
            continue;
        bits |= 1u << k;
        if (find_mid(B, a, mid[k]) != NO_VERTEX || find_mid(B, mid[k], b) != NO_VERTEX)
            *deep = true;
    }
    return bits;
}

static int popcount3(unsigned bits)
{
    return (int)(bits & 1u) + (int)((bits >> 1) & 1u) + (int)((bits >> 2) & 1u);
}

static estimate estimate_ids(const build *B, uint32_t a, uint32_t b, uint32_t c)
{
    return estimate_tri(&B->c, &B->pos[3 * (size_t)a], &B->pos[3 * (size_t)b],
                        &B->pos[3 * (size_t)c], &B->col[3 * (size_t)a], &B->col[3 * (size_t)b],
                        &B->col[3 * (size_t)c]);
}

/* The green pair of leaf i split at the midpoint m of its edge k. */
static void green_pair(const build *B, uint32_t i, int k, uint32_t m, uint32_t out[2][3])
{
    uint32_t a = B->t[i].v[k], b = B->t[i].v[(k + 1) % 3], c = B->t[i].v[(k + 2) % 3];
    out[0][0] = a; out[0][1] = m; out[0][2] = c;
    out[1][0] = m; out[1][1] = b; out[1][2] = c;
}

static void build_free(build *B)
{
    free(B->pos);
    free(B->col);
    free(B->t);
    free(B->keys);
    free(B->vals);
    memset(B, 0, sizeof *B);
}

static bool stop(build *B, char *err, size_t errlen)
{
    bool oom = B->oom;
    uint32_t budget = B->budget;
    double tol = B->c.tol, sil = B->c.sil_px;
    build_free(B);
    if (oom)
        return sl_fail(err, errlen, "adaptive mesh: out of memory");
    return sl_fail(err, errlen,
                "adaptive mesh: tolerance %g levels and %g px needs more than the budget of %u "
                "triangles",
                tol, sil, budget);
}

bool sl_adaptive_params_equal(const sl_adaptive_params *a, const sl_adaptive_params *b)
{
    if (memcmp(a->view, b->view, sizeof a->view) || memcmp(a->base, b->base, sizeof a->base) ||
        a->n_lights != b->n_lights || a->radius_px != b->radius_px ||
        a->silhouette_px != b->silhouette_px || a->tolerance != b->tolerance ||
        a->margin_px != b->margin_px || a->small_px2 != b->small_px2 ||
        a->max_depth != b->max_depth || a->max_triangles != b->max_triangles)
        return false;
    for (int i = 0; i < a->n_lights; i++)
        if (memcmp(&a->lights[i], &b->lights[i], sizeof a->lights[i]))
            return false;
    return true;
}

bool sl_mesh_adaptive(const sl_adaptive_params *p, sl_mesh *out, sl_adaptive_stats *stats,
                      char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (stats)
        memset(stats, 0, sizeof *stats);
    if (!sl_adaptive_params_check(p, err, errlen))
        return false;
    build B;
    memset(&B, 0, sizeof B);
    ctx_init(&B.c, p);
    B.max_depth = p->max_depth;
    B.budget = p->max_triangles;
    if (!map_grow(&B)) {
        B.oom = true;
        return stop(&B, err, errlen);
    }
    for (int i = 0; i < 12; i++)
        add_vertex(&B, sl_ico_vertices[i]);
    for (int f = 0; f < 20; f++)
        add_tri(&B, sl_ico_faces[f][0], sl_ico_faces[f][1], sl_ico_faces[f][2], 0);
    if (B.oom)
        return stop(&B, err, errlen);

    for (bool again = true; again;) {
        again = false;
        /* Refine by the estimate, parents before children (the array
         * grows as it is walked). */
        for (uint32_t i = 0; i < B.nt; i++) {
            if (!B.t[i].leaf || B.t[i].checked)
                continue;
            B.t[i].checked = true;
            if (B.t[i].level >= B.max_depth)
                continue;
            const uint32_t *v = B.t[i].v;
            if (exceeds(&B.c, estimate_ids(&B, v[0], v[1], v[2])) && !refine(&B, i))
                return stop(&B, err, errlen);
        }
        /* Closure: no leaf with two or three split edges, none next to
         * one two levels finer. */
        for (bool changed = true; changed;) {
            changed = false;
            for (uint32_t i = 0; i < B.nt; i++) {
                if (!B.t[i].leaf)
                    continue;
                uint32_t mid[3];
                bool deep;
                unsigned bits = hanging(&B, i, mid, &deep);
                if (popcount3(bits) >= 2 || deep) {
                    if (!refine(&B, i))
                        return stop(&B, err, errlen);
                    changed = true;
                }
            }
        }
        /* The triangles the closure made and the green pairs are held to
         * the tolerance too. */
        for (uint32_t i = 0; i < B.nt; i++) {
            if (!B.t[i].leaf)
                continue;
            if (!B.t[i].checked) {
                again = true;
                continue;
            }
            uint32_t mid[3];
            bool deep;
            unsigned bits = hanging(&B, i, mid, &deep);
            if (popcount3(bits) >= 2 || deep) {
                again = true; /* a split in this pass needs the closure again */
                continue;
            }
            if (!bits || B.t[i].level >= B.max_depth)
                continue;
            int k = bits == 1u ? 0 : bits == 2u ? 1 : 2;
            uint32_t g[2][3];
            green_pair(&B, i, k, mid[k], g);
            if (exceeds(&B.c, estimate_ids(&B, g[0][0], g[0][1], g[0][2])) ||
                exceeds(&B.c, estimate_ids(&B, g[1][0], g[1][1], g[1][2]))) {
                if (!refine(&B, i))
                    return stop(&B, err, errlen);
                again = true;
            }
        }
    }

    /* The output: each leaf, or its green pair. */
    uint32_t n_out = 0;
    for (uint32_t i = 0; i < B.nt; i++) {
        if (!B.t[i].leaf)
            continue;
        uint32_t mid[3];
        bool deep;
        n_out += hanging(&B, i, mid, &deep) ? 2 : 1;
    }
    if (n_out > B.budget)
        return stop(&B, err, errlen);
    uint32_t *idx = malloc((size_t)n_out * 3 * sizeof *idx);
    if (!idx) {
        B.oom = true;
        return stop(&B, err, errlen);
    }
    sl_adaptive_stats st;
    memset(&st, 0, sizeof st);
    uint32_t o = 0;
    for (uint32_t i = 0; i < B.nt; i++) {
        if (!B.t[i].leaf)
            continue;
        uint32_t mid[3];
        bool deep;
        unsigned bits = hanging(&B, i, mid, &deep);
        uint32_t g[2][3];
        int n = 1;
        if (bits) {
            int k = bits == 1u ? 0 : bits == 2u ? 1 : 2;
            green_pair(&B, i, k, mid[k], g);
            n = 2;
            st.green++;
        } else {
            memcpy(g[0], B.t[i].v, sizeof g[0]);
        }
        for (int j = 0; j < n; j++) {
            memcpy(&idx[3 * (size_t)o++], g[j], sizeof g[j]);
            estimate e = estimate_ids(&B, g[j][0], g[j][1], g[j][2]);
            if (e.sil > st.silhouette_px)
                st.silhouette_px = e.sil;
            if (e.shade > st.shading_levels)
                st.shading_levels = e.shade;
        }
        st.per_level[B.t[i].level] += (uint32_t)n;
        if (B.t[i].level > st.deepest)
            st.deepest = B.t[i].level;
    }
    st.triangles = n_out;
    st.vertices = B.nv;

    if (st.silhouette_px > B.c.sil_px || st.shading_levels > B.c.tol) {
        free(idx);
        int deepest = B.max_depth;
        build_free(&B);
        if (st.silhouette_px > p->silhouette_px)
            return sl_fail(err, errlen,
                        "adaptive mesh: the outline needs triangles finer than depth %d: still "
                        "%.3g px there (radius %g px) against a tolerance of %g px",
                        deepest, st.silhouette_px, p->radius_px, p->silhouette_px);
        return sl_fail(err, errlen,
                    "adaptive mesh: the shading needs triangles finer than depth %d: still %.3g "
                    "levels there against a tolerance of %g",
                    deepest, st.shading_levels, p->tolerance);
    }

    float *pos = realloc(B.pos, (size_t)B.nv * 3 * sizeof *pos);
    if (!pos)
        pos = B.pos;
    B.pos = NULL;
    uint32_t nv = B.nv;
    build_free(&B);
    out->positions = pos;
    out->normals = pos;
    out->indices = idx;
    out->vertex_count = nv;
    out->triangle_count = n_out;
    out->depth = -1;
    if (stats)
        *stats = st;
    return true;
}

bool sl_mesh_adaptive_error(const sl_mesh *m, const sl_adaptive_params *p, double *silhouette_px,
                            double *shading_levels, char *err, size_t errlen)
{
    *silhouette_px = *shading_levels = 0.0;
    if (!sl_adaptive_params_check(p, err, errlen))
        return false;
    ctx c;
    ctx_init(&c, p);
    double *col = malloc(((size_t)m->vertex_count + 1) * 3 * sizeof *col);
    if (!col)
        return sl_fail(err, errlen, "adaptive mesh: out of memory for %u vertex colours",
                    m->vertex_count);
    for (size_t i = 0; i < m->vertex_count; i++) {
        const float *q = &m->positions[3 * i];
        double n[3] = {q[0], q[1], q[2]};
        lit(&c, n, &col[3 * i]);
    }
    for (size_t t = 0; t < m->triangle_count; t++) {
        const uint32_t *v = &m->indices[3 * t];
        estimate e = estimate_tri(&c, &m->positions[3 * (size_t)v[0]],
                                  &m->positions[3 * (size_t)v[1]], &m->positions[3 * (size_t)v[2]],
                                  &col[3 * (size_t)v[0]], &col[3 * (size_t)v[1]],
                                  &col[3 * (size_t)v[2]]);
        if (e.sil > *silhouette_px)
            *silhouette_px = e.sil;
        if (e.shade > *shading_levels)
            *shading_levels = e.shade;
    }
    free(col);
    return true;
}
