/*
 * shading_bench.c - shading-bench: speed against error.
 *
 * For the icosphere and a UV sphere of matched triangle count, flat and
 * Gouraud, depths 0-8, three image sizes and two scenes it measures the
 * mesh (counts, build time, geometric error), the image against the
 * per-pixel reference (averaged over SL_BENCH rotations) and the frame
 * time (median of repeats, glFinish per frame); then the four draw paths
 * against the slides' immediate-mode recursion, the work the lab leaves
 * out on purpose, the mesh build against a memset, and --depth auto
 * against the measured cheapest depth.  The adaptive mesh (mesh_adaptive.h)
 * is a curve of its own, one point per shading tolerance, its images
 * measured with the mesh rebuilt for every rotation.  The speed targets
 * are each a ratio of drawables timed in turns in the same run, drawn as
 * the lab draws them (sl_frame_for: its draw path and culling), so the
 * figures follow the lab's code as it changes.  Progress goes to stderr,
 * results to stdout and, with --out DIR, to DIR/speed-vs-error.{csv,md,png}.
 *
 * Run it with scripts/bench.sh (a full run takes about 20 minutes on two
 * cores); --quick is a reduced run for checking, under a minute; --targets
 * the targets and the adaptive curve only.
 * Exit: 0 done, 1 runtime failure, 2 bad usage.
 */
#include <GL/gl.h>
#include <errno.h>
#include <malloc.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench_util.h"
#include "shading/depth_auto.h"
#include "shading/golden.h"
#include "shading/headless.h"
#include "shading/lab_frame.h"
#include "shading/mesh.h"
#include "shading/mesh_cache.h"
#include "shading/mesh_adaptive.h"
#include "shading/mesh_draw.h"
#include "shading/readback.h"
#include "shading/render.h"
#include "shading/scene.h"
#include "shading/state.h"
#include "shading/reference.h"

#define MAX_DEPTH 8
#define MAX_ROT 8
#define N_SCENES 2

static const char *const scene_names[N_SCENES] = {"lecture", "highlight"};

typedef struct plan {
    bool quick;
    bool targets_only; /* --targets: the targets and the adaptive curve only */
    int sizes[3];
    int n_sizes;
    int max_depth;
    int rotations;
    int repeats;
    double min_ms;    /* each repeat lasts at least this long */
    int path_size;    /* where draw paths and the left-out work are timed */
} plan;

typedef struct row {
    const char *method;   /* icosphere, uvsphere, adaptive */
    bool faceted;
    int depth;            /* the icosphere depth (the UV sphere's matched one; the
                             adaptive mesh's deepest level) */
    int size;
    const char *scene;
    char path[24];        /* draw path, "+cull" when back faces were culled */
    bool paths;           /* a row of the draw-path comparison, not of the grid */
    uint64_t triangles, vertices;
    int slices, stacks;   /* UV sphere only */
    double build_ms, frame_ms, tris_per_s;
    double radial, normal_deg;
    double rmse, interior_rmse, interior_max, silhouette_px, silhouette_dist;
    double tolerance;     /* adaptive only: the shading tolerance, levels */
    double d0_ms;         /* adaptive only: the depth-0 frame, timed in turns with it */
} row;

typedef struct rows {
    row *v;
    size_t n, cap;
} rows;

typedef struct geometry {
    double build_ms[2];   /* smooth, faceted (including its smooth source) */
    sl_mesh_error err;
    uint64_t vertices[2];
    uint64_t triangles;
    int slices, stacks;
} geometry;

/* The adaptive mesh (mesh_adaptive.h) of a drawable: it depends on the
 * view, so it is rebuilt whenever the drawable's rotation changes (the
 * images are measured at several), and kept while it does not. */
typedef struct adaptive {
    double tol;
    sl_mesh mesh;
    sl_gl_mesh gl;
    bool built;
    float rx, ry;
    sl_adaptive_stats st;
    double build_ms;
} adaptive;

/* What one timed or measured frame draws. */
typedef struct drawable {
    sl_renderer *r;
    sl_frame f;
    const sl_mesh *mesh; /* NULL: the renderer's own icosphere at f.depth */
    sl_gl_mesh *gl;      /* the GL copy of mesh, owned by whoever made mesh */
    int size;
    sl_headless *ctx;
    adaptive *ad;        /* not NULL: draws this adaptive mesh instead */
} drawable;

#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
static void progress(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("bench: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static bool push(rows *rs, const row *r)
{
    if (rs->n == rs->cap) {
        size_t cap = rs->cap ? 2 * rs->cap : 256;
        row *v = realloc(rs->v, cap * sizeof *v);
        if (!v)
            return false;
        rs->v = v;
        rs->cap = cap;
    }
    rs->v[rs->n++] = *r;
    return true;
}

static void adaptive_free(adaptive *a)
{
    sl_gl_mesh_release(&a->gl);
    sl_mesh_free(&a->mesh);
    a->built = false;
}

/* The adaptive mesh for d's frame and size, built when the view changed. */
static bool adaptive_update(drawable *d, char *err, size_t errlen)
{
    adaptive *a = d->ad;
    if (a->built && a->rx == d->f.rot_x && a->ry == d->f.rot_y)
        return true;
    adaptive_free(a);
    sl_adaptive_params prm;
    if (!sl_auto_adaptive_params(&d->f, d->size, d->size, a->tol, &prm, err, errlen))
        return false;
    double t0 = sl_now_ms();
    if (!sl_mesh_adaptive(&prm, &a->mesh, &a->st, err, errlen))
        return false;
    a->build_ms = sl_now_ms() - t0;
    a->built = true;
    a->rx = d->f.rot_x;
    a->ry = d->f.rot_y;
    return true;
}

static bool draw_once(drawable *d, char *err, size_t errlen)
{
    bool ok;
    if (d->ad)
        ok = adaptive_update(d, err, errlen) &&
             sl_render_mesh(&d->f, &d->ad->mesh, &d->ad->gl, 0, 0, d->size, d->size, err, errlen);
    else if (d->mesh)
        ok = sl_render_mesh(&d->f, d->mesh, d->gl, 0, 0, d->size, d->size, err, errlen);
    else if (d->f.view != SL_VIEW_GEOMETRY)
        ok = sl_render_view(d->r, &d->f, 0, 0, d->size, d->size, err, errlen);
    else
        ok = sl_render(d->r, &d->f, 0, 0, d->size, d->size, err, errlen);
    glFinish();
    return ok;
}

/* Frame times of n drawables compared with each other: for each, the
 * median over repeats of the mean frame time of a repeat lasting at least
 * min_ms, after one warm-up frame (it compiles lists and buffers).  The
 * repeats take turns (a, b, c, a, b, c, ...), so a burst of load from
 * elsewhere on a shared machine falls on all of them alike instead of on
 * one, and the ratios between them stay meaningful. */
static bool time_frames_n(drawable *ds, int n, const plan *p, double *out_ms, char *err,
                          size_t errlen)
{
    /* Every draw path, culled and not, in one set. */
    enum { MAX_N = 2 * SL_DRAW_COUNT, MAX_REPS = 16 };
    double t[MAX_N][MAX_REPS];
    int reps = p->repeats < MAX_REPS ? p->repeats : MAX_REPS;
    if (n > MAX_N) {
        snprintf(err, errlen, "%d drawables timed in turns: at most %d", n, (int)MAX_N);
        return false;
    }
    for (int i = 0; i < n; i++)
        if (!draw_once(&ds[i], err, errlen))
            return false;
    for (int k = 0; k < reps; k++) {
        for (int i = 0; i < n; i++) {
            double t0 = sl_now_ms(), t1;
            long frames = 0;
            do {
                if (!draw_once(&ds[i], err, errlen))
                    return false;
                frames++;
                t1 = sl_now_ms();
            } while (t1 - t0 < p->min_ms);
            t[i][k] = (t1 - t0) / (double)frames;
        }
    }
    for (int i = 0; i < n; i++)
        out_ms[i] = sl_bench_median(t[i], reps);
    return true;
}

static bool time_frames(drawable *d, const plan *p, double *out_ms, char *err, size_t errlen)
{
    return time_frames_n(d, 1, p, out_ms, err, errlen);
}

static void rotation(int k, float *rx, float *ry)
{
    /* Irregular steps, so no rotation lines an edge up with the pixel grid
     * more than another. */
    *rx = (float)fmod(11.0 + 37.0 * k, 360.0);
    *ry = (float)fmod(23.0 + 53.0 * k, 360.0);
}

/* --- references ------------------------------------------------------ */

typedef struct refset {
    int n;
    sl_image img[MAX_ROT];
    uint8_t *cov[MAX_ROT];
} refset;

static void refset_free(refset *rs)
{
    for (int k = 0; k < rs->n; k++) {
        sl_image_free(&rs->img[k]);
        free(rs->cov[k]);
    }
    memset(rs, 0, sizeof *rs);
}

static bool refset_make(refset *rs, const sl_scene *s, int size, int n, char *err, size_t errlen)
{
    memset(rs, 0, sizeof *rs);
    for (int k = 0; k < n; k++) {
        float rx, ry;
        rotation(k, &rx, &ry);
        rs->cov[k] = malloc((size_t)size * (size_t)size);
        if (!rs->cov[k]) {
            snprintf(err, errlen, "out of memory for a %dx%d reference", size, size);
            return false;
        }
        rs->n = k + 1;
        if (!sl_reference_image(s, rx, ry, size, size, &rs->img[k], rs->cov[k], err, errlen))
            return false;
    }
    return true;
}

/* Renders d at every rotation and measures it against the references:
 * the image figures are their means over the rotations, the silhouette
 * distance their largest (NaN without a reference module, except the
 * silhouette distance, which needs only the exact outline). */
static bool measure_images(drawable *d, const refset *refs, int n_rot, row *out, char *err,
                           size_t errlen)
{
    size_t px = (size_t)d->size * (size_t)d->size;
    uint8_t *cov = malloc(px);
    if (!cov) {
        snprintf(err, errlen, "out of memory for a coverage mask");
        return false;
    }
    double sum[4] = {0, 0, 0, 0}, worst = 0.0;
    const sl_frame keep = d->f;
    bool ok = true;
    for (int k = 0; k < n_rot && ok; k++) {
        rotation(k, &d->f.rot_x, &d->f.rot_y);
        sl_image img = {0};
        ok = draw_once(d, err, errlen) &&
             sl_bench_capture(d->ctx, d->size, d->size, &img, cov, err, errlen);
        if (!ok)
            break;
        double dist = sl_bench_silhouette_dist(cov, d->size, d->size);
        if (dist > worst)
            worst = dist;
        sl_error_figures fig;
        if (k < refs->n) {
            ok = sl_error_measure(&img, cov, &refs->img[k], refs->cov[k], &fig, err, errlen);
            sum[0] += fig.rmse;
            sum[1] += fig.interior_rmse;
            sum[2] += fig.interior_max;
            sum[3] += (double)fig.silhouette_px;
        }
        sl_image_free(&img);
    }
    d->f = keep;
    free(cov);
    int n = refs->n < n_rot ? refs->n : n_rot;
    out->rmse = n ? sum[0] / n : NAN;
    out->interior_rmse = n ? sum[1] / n : NAN;
    out->interior_max = n ? sum[2] / n : NAN;
    out->silhouette_px = n ? sum[3] / n : NAN;
    out->silhouette_dist = worst;
    return ok;
}

/* --- geometry: counts, build time, geometric error --------------------- */

static double time_build(const char *method, int depth, int slices, int stacks, bool faceted,
                         char *err, size_t errlen)
{
    double t[3];
    for (int k = 0; k < 3; k++) {
        sl_mesh m, f;
        double t0 = sl_now_ms();
        bool ok = strcmp(method, "icosphere") == 0 ? sl_mesh_icosphere(depth, &m, err, errlen)
                                                   : sl_mesh_uv_sphere(slices, stacks, &m, err,
                                                                       errlen);
        if (ok && faceted) {
            ok = sl_mesh_faceted(&m, &f, err, errlen);
            if (ok)
                sl_mesh_free(&f);
        }
        t[k] = sl_now_ms() - t0;
        if (!ok)
            return -1.0;
        sl_mesh_free(&m);
    }
    return sl_bench_median(t, 3);
}

static bool build_uv(int depth, bool faceted, sl_mesh *smooth, sl_mesh *flat, int *slices,
                     int *stacks, char *err, size_t errlen)
{
    sl_bench_uv_match(sl_icosphere_triangles(depth), slices, stacks);
    if (!sl_mesh_uv_sphere(*slices, *stacks, smooth, err, errlen))
        return false;
    if (faceted && !sl_mesh_faceted(smooth, flat, err, errlen)) {
        sl_mesh_free(smooth);
        return false;
    }
    return true;
}

static bool measure_geometry(const plan *p, geometry geo[2][MAX_DEPTH + 1], char *err,
                             size_t errlen)
{
    static const char *const methods[2] = {"icosphere", "uvsphere"};
    for (int mi = 0; mi < 2; mi++) {
        for (int d = 0; d <= p->max_depth; d++) {
            geometry *g = &geo[mi][d];
            sl_mesh m, f;
            if (mi == 0) {
                if (!sl_mesh_icosphere(d, &m, err, errlen))
                    return false;
            } else if (!build_uv(d, false, &m, &f, &g->slices, &g->stacks, err, errlen)) {
                return false;
            }
            g->err = sl_mesh_sphere_error(&m);
            g->triangles = m.triangle_count;
            g->vertices[0] = m.vertex_count;
            g->vertices[1] = 3ull * m.triangle_count;
            sl_mesh_free(&m);
            for (int k = 0; k < 2; k++) {
                g->build_ms[k] = time_build(methods[mi], d, g->slices, g->stacks, k == 1, err,
                                            errlen);
                if (g->build_ms[k] < 0)
                    return false;
            }
            progress("geometry %s d%d: %llu triangles, build %.2f ms, radial %.3g, normal %.3g deg",
                     methods[mi], d, (unsigned long long)g->triangles, g->build_ms[0],
                     g->err.radial, g->err.normal_deg);
        }
    }
    return true;
}

/* --- the grid ---------------------------------------------------------- */

static bool timed_config(const plan *p, int size, int scene)
{
    if (p->quick)
        return scene == 0;
    /* Pruned: the specular scene's frame times only at the draw-path size
     * (lighting cost barely depends on the scene); its errors everywhere. */
    return scene == 0 || size == p->path_size;
}

/* Shading tolerances of the adaptive curve, levels: from coarser than the
 * uniform depth 3 to finer than depth 6 (tests/test_mesh_adaptive.c has
 * the uniform depths' own figures on the same estimate). */
static const double adaptive_tols[] = {64.0, 32.0, 16.0, 12.0, 8.0, 6.0, 4.0, 3.0, 2.0, 1.5, 1.0};
#define N_ADAPTIVE_TOLS (sizeof adaptive_tols / sizeof adaptive_tols[0])

static bool run_adaptive(const plan *p, sl_headless *ctx, sl_renderer *r, int size, int sc,
                         const sl_scene *scene, const refset *refs, rows *out, char *err,
                         size_t errlen)
{
    for (size_t ti = 0; ti < N_ADAPTIVE_TOLS; ti++) {
        row w;
        memset(&w, 0, sizeof w);
        w.method = "adaptive";
        w.size = size;
        w.scene = scene_names[sc];
        snprintf(w.path, sizeof w.path, "%s", sl_draw_name(SL_DRAW_DEFAULT));
        w.tolerance = adaptive_tols[ti];
        adaptive a;
        memset(&a, 0, sizeof a);
        a.tol = w.tolerance;
        drawable d = {r, {0}, NULL, NULL, size, ctx, &a};
        d.f.scene = scene;
        d.f.path = SL_DRAW_DEFAULT;
        /* Build time: the median of three builds at the first rotation. */
        double tb[3];
        bool ok = true;
        rotation(0, &d.f.rot_x, &d.f.rot_y);
        for (int k = 0; k < 3 && ok; k++) {
            adaptive_free(&a);
            ok = adaptive_update(&d, err, errlen);
            tb[k] = a.build_ms;
        }
        if (!ok) {
            /* Finer than the generator's depth cap can meet: not a point of
             * the curve (the reason says which bound). */
            progress("%s adaptive tol %g %d: %s", w.scene, w.tolerance, size, err);
            adaptive_free(&a);
            continue;
        }
        w.build_ms = sl_bench_median(tb, 3);
        w.triangles = a.st.triangles;
        w.vertices = a.st.vertices;
        w.depth = a.st.deepest;
        sl_mesh_error ge = sl_mesh_sphere_error(&a.mesh);
        w.radial = ge.radial;
        w.normal_deg = ge.normal_deg;
        ok = measure_images(&d, refs, p->rotations, &w, err, errlen);
        if (!ok && strstr(err, "adaptive mesh:")) {
            progress("%s adaptive tol %g %d: %s", w.scene, w.tolerance, size, err);
            adaptive_free(&a);
            continue;
        }
        if (ok) {
            rotation(0, &d.f.rot_x, &d.f.rot_y);
            drawable d0 = {r, {0}, NULL, NULL, size, ctx, NULL};
            d0.f.scene = scene;
            d0.f.path = SL_DRAW_DEFAULT;
            rotation(0, &d0.f.rot_x, &d0.f.rot_y);
            drawable pair[2] = {d, d0};
            double ms[2];
            ok = time_frames_n(pair, 2, p, ms, err, errlen);
            w.frame_ms = ms[0];
            w.d0_ms = ms[1];
            w.tris_per_s = (double)w.triangles / (w.frame_ms * 1e-3);
        }
        adaptive_free(&a);
        if (!ok)
            return false;
        if (!push(out, &w)) {
            snprintf(err, errlen, "out of memory for the results");
            return false;
        }
        progress("%s adaptive tol %g %d: %llu tris (deepest %d), build %.2f ms, frame %.3f ms "
                 "(d0 %.3f), rmse %.3f, interior %.3f, silhouette %.2f px",
                 w.scene, w.tolerance, size, (unsigned long long)w.triangles, w.depth, w.build_ms,
                 w.frame_ms, w.d0_ms, w.rmse, w.interior_rmse, w.silhouette_dist);
    }
    return true;
}

static bool run_grid(const plan *p, sl_headless *ctx, sl_renderer *r, int size,
                     geometry geo[2][MAX_DEPTH + 1], rows *out, char *err, size_t errlen)
{
    for (int sc = 0; sc < N_SCENES; sc++) {
        sl_scene scene;
        if (!sl_scene_preset(scene_names[sc], &scene)) {
            snprintf(err, errlen, "preset '%s' is missing", scene_names[sc]);
            return false;
        }
        refset refs;
        progress("reference images: %s %dx%d, %d rotations", scene_names[sc], size, size,
                 p->rotations);
        if (!refset_make(&refs, &scene, size, p->rotations, err, errlen)) {
            refset_free(&refs);
            return false;
        }
        bool ok = true;
        for (int fa = 0; fa < 2 && ok && !p->targets_only; fa++) {
            for (int d = 0; d <= p->max_depth && ok; d++) {
                /* The icosphere and its matched UV sphere side by side:
                 * images first, then their frames timed in turns. */
                row rw[2];
                drawable dr[2];
                sl_mesh smooth = {0}, flat = {0};
                sl_gl_mesh uv_gl = {0};
                for (int mi = 0; mi < 2 && ok; mi++) {
                    const geometry *g = &geo[mi][d];
                    row *w = &rw[mi];
                    memset(w, 0, sizeof *w);
                    w->method = mi == 0 ? "icosphere" : "uvsphere";
                    w->faceted = fa == 1;
                    w->depth = d;
                    w->size = size;
                    w->scene = scene_names[sc];
                    snprintf(w->path, sizeof w->path, "%s", sl_draw_name(SL_DRAW_DEFAULT));
                    w->triangles = g->triangles;
                    w->vertices = g->vertices[fa];
                    w->slices = g->slices;
                    w->stacks = g->stacks;
                    w->build_ms = g->build_ms[fa];
                    w->radial = g->err.radial;
                    w->normal_deg = g->err.normal_deg;
                    w->frame_ms = NAN;

                    drawable one = {r, {0}, NULL, NULL, size, ctx, NULL};
                    one.f.scene = &scene;
                    one.f.faceted = w->faceted;
                    one.f.depth = d;
                    one.f.path = SL_DRAW_DEFAULT;
                    if (mi == 1) {
                        int sl, st;
                        ok = build_uv(d, w->faceted, &smooth, &flat, &sl, &st, err, errlen);
                        one.mesh = w->faceted ? &flat : &smooth;
                        one.gl = &uv_gl;
                    }
                    ok = ok && measure_images(&one, &refs, p->rotations, w, err, errlen);
                    rotation(0, &one.f.rot_x, &one.f.rot_y);
                    dr[mi] = one;
                }
                if (ok && timed_config(p, size, sc)) {
                    double ms[2];
                    ok = time_frames_n(dr, 2, p, ms, err, errlen);
                    rw[0].frame_ms = ms[0];
                    rw[1].frame_ms = ms[1];
                }
                sl_gl_mesh_release(&uv_gl);
                sl_mesh_free(&smooth);
                sl_mesh_free(&flat);
                for (int mi = 0; mi < 2 && ok; mi++) {
                    row *w = &rw[mi];
                    w->tris_per_s = (double)w->triangles / (w->frame_ms * 1e-3);
                    if (!push(out, w)) {
                        snprintf(err, errlen, "out of memory for the results");
                        ok = false;
                        break;
                    }
                    progress("%s %s %s d%d %d: %llu tris, frame %.3f ms, rmse %.3f, interior "
                             "%.3f, silhouette %.2f px",
                             w->scene, w->method, w->faceted ? "flat" : "gouraud", d, size,
                             (unsigned long long)w->triangles, w->frame_ms, w->rmse,
                             w->interior_rmse, w->silhouette_dist);
                }
            }
        }
        /* The adaptive mesh's own curve, where the plot and the targets
         * are: its images at every rotation (the mesh rebuilt for each
         * view), its frame at the first timed in turns with depth 0's. */
        if (ok && size == p->path_size && timed_config(p, size, sc))
            ok = run_adaptive(p, ctx, r, size, sc, &scene, &refs, out, err, errlen);
        refset_free(&refs);
        if (!ok)
            return false;
    }
    return true;
}

/* Rows in reading order: size, scene, grid before paths, path, method,
 * shading, depth. */
static int row_order(const void *pa, const void *pb)
{
    const row *a = pa, *b = pb;
    int c;
    if (a->size != b->size)
        return a->size - b->size;
    if ((c = strcmp(a->scene, b->scene)) != 0)
        return c;
    if (a->paths != b->paths)
        return a->paths - b->paths;
    if ((c = strcmp(a->path, b->path)) != 0)
        return c;
    if ((c = strcmp(a->method, b->method)) != 0)
        return c;
    if (a->faceted != b->faceted)
        return a->faceted - b->faceted;
    return a->depth - b->depth;
}

/* --- draw paths -------------------------------------------------------- */

/* A row of the grid (paths false) or of the draw-path comparison. */
static const row *find_row(const rows *rs, bool paths, const char *method, bool faceted, int depth,
                           int size, const char *scene, const char *path)
{
    for (size_t i = 0; i < rs->n; i++) {
        const row *r = &rs->v[i];
        if (r->paths == paths && strcmp(r->method, method) == 0 && r->faceted == faceted &&
            r->depth == depth &&
            r->size == size && strcmp(r->scene, scene) == 0 && strcmp(r->path, path) == 0)
            return r;
    }
    return NULL;
}

/* The adaptive curve's row at a tolerance. */
static const row *find_adaptive(const rows *rs, const char *scene, int size, double tol)
{
    for (size_t i = 0; i < rs->n; i++) {
        const row *r = &rs->v[i];
        if (strcmp(r->method, "adaptive") == 0 && r->size == size &&
            strcmp(r->scene, scene) == 0 && r->tolerance == tol)
            return r;
    }
    return NULL;
}

static bool run_paths(const plan *p, sl_headless *ctx, sl_renderer *r, rows *out, char *err,
                      size_t errlen)
{
    sl_scene scene;
    sl_scene_preset("lecture", &scene);
    const int size = p->path_size;
    for (int fa = 0; fa < 2; fa++) {
        for (int d = 0; d <= p->max_depth; d++) {
            const row *base = find_row(out, false, "icosphere", fa == 1, d, size, "lecture",
                                       sl_draw_name(SL_DRAW_DEFAULT));
            if (!base) {
                snprintf(err, errlen, "no grid row for the draw paths at d%d", d);
                return false;
            }
            const row proto = *base;
            /* Culling is timed where the targets are (d6, d7), for every path. */
            int culls = (d == 6 || d == 7) ? 2 : 1;
            /* Every path, culled and not, timed in turns (time_frames_n). */
            drawable drs[2 * SL_DRAW_COUNT];
            double ms[2 * SL_DRAW_COUNT];
            int n = 0;
            for (int cull = 0; cull < culls; cull++) {
                for (int pa = 0; pa < SL_DRAW_COUNT; pa++, n++) {
                    drawable dr = {r, {0}, NULL, NULL, size, ctx, NULL};
                    dr.f.scene = &scene;
                    dr.f.faceted = fa == 1;
                    dr.f.depth = d;
                    dr.f.path = (sl_draw_path)pa;
                    dr.f.no_cull = cull == 0;
                    rotation(0, &dr.f.rot_x, &dr.f.rot_y);
                    drs[n] = dr;
                }
            }
            if (!time_frames_n(drs, n, p, ms, err, errlen))
                return false;
            n = 0;
            for (int cull = 0; cull < culls; cull++) {
                for (int pa = 0; pa < SL_DRAW_COUNT; pa++, n++) {
                    row rw = proto;
                    rw.paths = true;
                    snprintf(rw.path, sizeof rw.path, "%s%s", sl_draw_name((sl_draw_path)pa),
                             cull ? "+cull" : "");
                    rw.vertices = pa == SL_DRAW_IMMEDIATE || fa ? 3 * rw.triangles
                                                                : sl_icosphere_vertices(d);
                    if (pa == SL_DRAW_IMMEDIATE)
                        rw.build_ms = 0.0; /* it recurses inside the frame instead */
                    rw.frame_ms = ms[n];
                    rw.tris_per_s = (double)rw.triangles / (rw.frame_ms * 1e-3);
                    if (!push(out, &rw)) {
                        snprintf(err, errlen, "out of memory for the results");
                        return false;
                    }
                    progress("paths %s d%d %s: %.3f ms", fa ? "flat" : "gouraud", d, rw.path,
                             rw.frame_ms);
                }
            }
        }
    }
    return true;
}

/* --- what the lab leaves out on purpose ------------------------------ */

typedef struct saving {
    char what[64];
    int depth;
    double with_ms, without_ms; /* with the work done, and left out */
    char pixels[64];            /* what leaving it out does to the image */
} saving;

static bool same_images(drawable *a, drawable *b, int n_rot, int *max_diff, char *err,
                        size_t errlen)
{
    size_t px = (size_t)a->size * (size_t)a->size;
    uint8_t *cov = malloc(px);
    if (!cov)
        return false;
    bool ok = true;
    *max_diff = 0;
    for (int k = 0; k < n_rot && ok; k++) {
        sl_image ia = {0}, ib = {0};
        rotation(k, &a->f.rot_x, &a->f.rot_y);
        rotation(k, &b->f.rot_x, &b->f.rot_y);
        ok = draw_once(a, err, errlen) && sl_bench_capture(a->ctx, a->size, a->size, &ia, cov, err, errlen) &&
             draw_once(b, err, errlen) && sl_bench_capture(b->ctx, b->size, b->size, &ib, cov, err, errlen);
        if (ok) {
            sl_cmp_result c = sl_image_compare_tol(&ia, &ib, 0, 0);
            if (c.max_diff > *max_diff)
                *max_diff = c.max_diff;
        }
        sl_image_free(&ia);
        sl_image_free(&ib);
    }
    free(cov);
    return ok;
}

static bool time_pair(const plan *p, drawable *with, drawable *without, saving *s, char *err,
                      size_t errlen)
{
    int diff = 0;
    drawable pair[2] = {*with, *without};
    double ms[2];
    if (!time_frames_n(pair, 2, p, ms, err, errlen) ||
        !same_images(with, without, p->rotations, &diff, err, errlen))
        return false;
    s->with_ms = ms[0];
    s->without_ms = ms[1];
    if (diff == 0)
        snprintf(s->pixels, sizeof s->pixels, "identical (%d rotations)", p->rotations);
    else
        snprintf(s->pixels, sizeof s->pixels, "differs by up to %d levels", diff);
    progress("left out: %s d%d: %.3f ms with, %.3f ms without (%s)", s->what, s->depth,
             s->with_ms, s->without_ms, s->pixels);
    return true;
}

/* Times a frame that rebuilds the mesh (and draws it from arrays) against
 * one that draws the cached mesh from arrays. */
static bool time_rebuild(const plan *p, drawable *cached, saving *s, char *err, size_t errlen)
{
    if (!time_frames(cached, p, &s->without_ms, err, errlen))
        return false;
    double t[16];
    int reps = p->repeats < 16 ? p->repeats : 16;
    for (int k = 0; k < reps; k++) {
        double t0 = sl_now_ms(), t1;
        long frames = 0;
        do {
            sl_mesh m;
            if (!sl_mesh_icosphere(cached->f.depth, &m, err, errlen))
                return false;
            sl_gl_mesh gl = {0};
            drawable fresh = *cached;
            fresh.mesh = &m;
            fresh.gl = &gl;
            bool ok = draw_once(&fresh, err, errlen);
            sl_gl_mesh_release(&gl);
            sl_mesh_free(&m);
            if (!ok)
                return false;
            frames++;
            t1 = sl_now_ms();
        } while (t1 - t0 < p->min_ms);
        t[k] = (t1 - t0) / (double)frames;
    }
    s->with_ms = sl_bench_median(t, reps);
    snprintf(s->pixels, sizeof s->pixels, "identical (the same mesh)");
    progress("left out: %s d%d: %.3f ms with, %.3f ms without", s->what, s->depth, s->with_ms,
             s->without_ms);
    return true;
}

static bool run_left_out(const plan *p, sl_headless *ctx, sl_renderer *r, saving *out, int *n,
                         char *err, size_t errlen)
{
    sl_scene plain, black, norm;
    sl_scene_preset("lecture", &plain);
    black = plain;
    /* Seven more lights, enabled but black: what "not enabled" saves. */
    for (int i = 1; i < SL_MAX_LIGHTS; i++) {
        sl_light *l = &black.lights[i];
        l->enabled = true;
        memset(l->ambient, 0, sizeof l->ambient);
        memset(l->diffuse, 0, sizeof l->diffuse);
        memset(l->specular, 0, sizeof l->specular);
    }
    norm = plain;
    norm.normalize = SL_NORMALIZE_ON;
    int depths[2] = {6, 7};
    int nd = p->quick ? 1 : 2;
    if (p->quick)
        depths[0] = 4;
    *n = 0;
    for (int di = 0; di < nd; di++) {
        int d = depths[di];
        drawable base = {r, {0}, NULL, NULL, p->path_size, ctx, NULL};
        base.f.scene = &plain;
        base.f.depth = d;
        base.f.path = SL_DRAW_DEFAULT;
        rotation(0, &base.f.rot_x, &base.f.rot_y);

        saving *s = &out[(*n)++];
        snprintf(s->what, sizeof s->what, "7 lights off, not enabled (vs enabled, black)");
        s->depth = d;
        drawable with = base;
        with.f.scene = &black;
        if (!time_pair(p, &with, &base, s, err, errlen))
            return false;

        s = &out[(*n)++];
        snprintf(s->what, sizeof s->what, "no GL_NORMALIZE (normals are unit)");
        s->depth = d;
        with = base;
        with.f.scene = &norm;
        if (!time_pair(p, &with, &base, s, err, errlen))
            return false;

        for (int fa = 0; fa < 2; fa++) {
            s = &out[(*n)++];
            snprintf(s->what, sizeof s->what, "back faces culled (%s, fill)",
                     fa ? "flat" : "gouraud");
            s->depth = d;
            drawable nocull = base, cull = base;
            nocull.f.faceted = cull.f.faceted = fa == 1;
            nocull.f.no_cull = true;
            if (!time_pair(p, &nocull, &cull, s, err, errlen))
                return false;
        }

        s = &out[(*n)++];
        snprintf(s->what, sizeof s->what, "mesh cached (vs rebuilt every frame; arrays)");
        s->depth = d;
        drawable cached = base;
        cached.f.path = SL_DRAW_ARRAYS;
        if (!time_rebuild(p, &cached, s, err, errlen))
            return false;
    }
    return true;
}

/* --- the mesh build against a memset of its bytes --------------------- */

typedef struct build_vs_memset {
    int depth;
    size_t bytes;
    double build_ms, memset_ms, memset_warm_ms;
} build_vs_memset;

static volatile unsigned char sink;

static bool measure_build(int depth, build_vs_memset *out, char *err, size_t errlen)
{
    enum { N = 7 };
    double tb[N], tm[N], tw[N];
    out->depth = depth;
    for (int k = 0; k < N; k++) {
        sl_mesh m;
        double t0 = sl_now_ms();
        if (!sl_mesh_icosphere(depth, &m, err, errlen))
            return false;
        tb[k] = sl_now_ms() - t0;
        size_t pos = (size_t)m.vertex_count * 3 * sizeof(float);
        size_t idx = (size_t)m.triangle_count * 3 * sizeof(uint32_t);
        out->bytes = pos + idx;
        sl_mesh_free(&m);
        /* The same arrays, allocated the same way and written once: the
         * least any builder must spend (the allocator's state is the one
         * the build just left). */
        t0 = sl_now_ms();
        unsigned char *a = malloc(pos), *b = malloc(idx);
        if (!a || !b) {
            free(a);
            free(b);
            snprintf(err, errlen, "out of memory for the memset reference");
            return false;
        }
        memset(a, k + 1, pos);
        memset(b, k + 2, idx);
        sink = a[pos / 2] ^ b[idx / 2];
        tm[k] = sl_now_ms() - t0;
        t0 = sl_now_ms();
        memset(a, k + 3, pos);
        memset(b, k + 4, idx);
        sink = a[pos / 3] ^ b[idx / 3];
        tw[k] = sl_now_ms() - t0;
        free(a);
        free(b);
    }
    out->build_ms = sl_bench_median(tb, N);
    out->memset_ms = sl_bench_median(tm, N);
    out->memset_warm_ms = sl_bench_median(tw, N);
    progress("build d%d: %.2f ms, memset of its %zu bytes %.2f ms (%.2f ms into touched memory)",
             depth, out->build_ms, out->bytes, out->memset_ms, out->memset_warm_ms);
    return true;
}

/* --- --depth auto against the measurements ---------------------------- */

typedef struct auto_check {
    const char *scene;
    int size;
    int chosen, cheapest;  /* cheapest: measured, -1 if none meets */
    double chosen_ms, cheapest_ms;
    bool chosen_meets;
    char reason[SL_AUTO_REASON_MAX];
} auto_check;

static bool meets_bound(const row *r)
{
    return r->silhouette_dist < SL_AUTO_SILHOUETTE_PX && r->interior_rmse <= SL_AUTO_RMSE_LEVELS;
}

static void check_auto(const plan *p, const rows *rs, auto_check *out, int *n)
{
    *n = 0;
    /* --targets times no uniform grid: there is no cheapest depth to find. */
    if (p->targets_only)
        return;
    for (int si = 0; si < p->n_sizes; si++) {
        for (int sc = 0; sc < N_SCENES; sc++) {
            if (!timed_config(p, p->sizes[si], sc))
                continue;
            auto_check *a = &out[(*n)++];
            sl_scene scene;
            sl_scene_preset(scene_names[sc], &scene);
            sl_depth_choice ch;
            sl_depth_auto(p->sizes[si], p->sizes[si], &scene, p->max_depth, &ch);
            a->scene = scene_names[sc];
            a->size = p->sizes[si];
            a->chosen = ch.depth;
            snprintf(a->reason, sizeof a->reason, "%s", ch.reason);
            a->cheapest = -1;
            a->cheapest_ms = a->chosen_ms = NAN;
            const char *path = sl_draw_name(SL_DRAW_DEFAULT);
            for (int d = 0; d <= p->max_depth; d++) {
                const row *r = find_row(rs, false, "icosphere", false, d, a->size, a->scene,
                                        path);
                if (!r)
                    continue;
                if (d == a->chosen) {
                    a->chosen_ms = r->frame_ms;
                    a->chosen_meets = meets_bound(r);
                }
                if (meets_bound(r) && (a->cheapest < 0 || r->frame_ms < a->cheapest_ms)) {
                    a->cheapest = d;
                    a->cheapest_ms = r->frame_ms;
                }
            }
        }
    }
}

/* --- icosphere against UV sphere at every frame-time budget ----------- */

/* The smallest error among rows of one curve whose frame time fits t. */
static double best_within(const rows *rs, const char *method, int size, const char *scene,
                          double t)
{
    double best = INFINITY;
    const char *path = sl_draw_name(SL_DRAW_DEFAULT);
    for (size_t i = 0; i < rs->n; i++) {
        const row *r = &rs->v[i];
        if (strcmp(r->method, method) || r->faceted || r->size != size ||
            strcmp(r->scene, scene) || strcmp(r->path, path) || r->paths || !(r->frame_ms <= t))
            continue;
        if (r->rmse < best)
            best = r->rmse;
    }
    return best;
}

/* Writes a verdict line for one (size, scene): is the Gouraud icosphere
 * at least as accurate (RMSE) as the Gouraud UV sphere at every budget
 * measured?  Budgets are the frame times of both curves. */
static void budget_verdict(const rows *rs, int size, const char *scene, char *buf, size_t n)
{
    const char *path = sl_draw_name(SL_DRAW_DEFAULT);
    int budgets = 0, losses = 0, no_fit = 0;
    double worst_t = NAN, worst_ico = NAN, worst_uv = NAN, fit_t = NAN;
    for (size_t i = 0; i < rs->n; i++) {
        const row *r = &rs->v[i];
        if (r->faceted || r->paths || r->size != size || strcmp(r->scene, scene) ||
            strcmp(r->path, path) || strcmp(r->method, "adaptive") == 0 ||
            isnan(r->frame_ms) || isnan(r->rmse))
            continue;
        budgets++;
        double ico = best_within(rs, "icosphere", size, scene, r->frame_ms);
        double uv = best_within(rs, "uvsphere", size, scene, r->frame_ms);
        if (isinf(ico) && !isinf(uv)) {
            /* Faster than the cheapest icosphere: only a UV sphere fits. */
            no_fit++;
            fit_t = r->frame_ms;
        } else if (ico > uv) {
            if (!losses || ico / uv > worst_ico / worst_uv) {
                worst_t = r->frame_ms;
                worst_ico = ico;
                worst_uv = uv;
            }
            losses++;
        }
    }
    char extra[128] = "";
    if (no_fit)
        snprintf(extra, sizeof extra, "; under %.3g ms only a UV sphere fits (%d budget%s)",
                 fit_t, no_fit, no_fit > 1 ? "s" : "");
    if (!budgets)
        snprintf(buf, n, "not measured (no image error or frame time)");
    else if (!losses)
        snprintf(buf, n, "yes at %d of %d budgets: the icosphere's RMSE is at most the UV "
                 "sphere's%s", budgets - no_fit, budgets, extra);
    else
        snprintf(buf, n,
                 "no: at %d of %d budgets the UV sphere is more accurate (worst: %.3g ms, "
                 "icosphere %.3g vs UV %.3g levels)%s",
                 losses, budgets, worst_t, worst_ico, worst_uv, extra);
}

/* --- output ------------------------------------------------------------ */

static void csv_num(FILE *f, double v)
{
    if (isnan(v))
        fputs(",nan", f);
    else
        fprintf(f, ",%.6g", v);
}

static bool write_csv(const char *path, const rows *rs)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return false;
    fputs("method,shading,depth,size,triangles,vertices,build_ms,frame_ms,tris_per_s,radial_err,"
          "normal_err_deg,rmse,interior_max,silhouette_px,interior_rmse,silhouette_dist_px,scene,"
          "path,set,slices,stacks,tolerance,d0_frame_ms\n",
          f);
    for (size_t i = 0; i < rs->n; i++) {
        const row *r = &rs->v[i];
        fprintf(f, "%s,%s,%d,%d,%llu,%llu", r->method, r->faceted ? "flat" : "gouraud", r->depth,
                r->size, (unsigned long long)r->triangles, (unsigned long long)r->vertices);
        csv_num(f, r->build_ms);
        csv_num(f, r->frame_ms);
        csv_num(f, r->tris_per_s);
        csv_num(f, r->radial);
        csv_num(f, r->normal_deg);
        csv_num(f, r->rmse);
        csv_num(f, r->interior_max);
        csv_num(f, r->silhouette_px);
        csv_num(f, r->interior_rmse);
        csv_num(f, r->silhouette_dist);
        fprintf(f, ",%s,%s,%s,%d,%d", r->scene, r->path, r->paths ? "paths" : "grid",
                r->slices, r->stacks);
        bool ad = strcmp(r->method, "adaptive") == 0;
        csv_num(f, ad ? r->tolerance : NAN);
        csv_num(f, ad ? r->d0_ms : NAN);
        fputc('\n', f);
    }
    return fclose(f) == 0;
}

/* Writes the data files and script of the Pareto plot and runs gnuplot. */
static bool write_plot(const char *dir, const plan *p, const rows *rs, char *err, size_t errlen)
{
    char path[4096];
    const char *path_name = sl_draw_name(SL_DRAW_DEFAULT);
    snprintf(path, sizeof path, "%s/speed-vs-error.dat", dir);
    FILE *f = fopen(path, "w");
    if (!f) {
        snprintf(err, errlen, "cannot write %.300s: %s", path, strerror(errno));
        return false;
    }
    /* One gnuplot index block per (scene, method, shading) at the plot's
     * size: frame_ms rmse depth interior_rmse. */
    int block = 0;
    for (int sc = 0; sc < N_SCENES; sc++)
        for (int mi = 0; mi < 2; mi++)
            for (int fa = 0; fa < 2; fa++) {
                fprintf(f, "# %s %s %s\n", scene_names[sc], mi ? "uvsphere" : "icosphere",
                        fa ? "flat" : "gouraud");
                for (int d = 0; d <= p->max_depth; d++) {
                    const row *r = find_row(rs, false, mi ? "uvsphere" : "icosphere", fa == 1, d,
                                            p->path_size, scene_names[sc], path_name);
                    if (r && !isnan(r->frame_ms))
                        fprintf(f, "%.6g %.6g %d %.6g\n", r->frame_ms,
                                isnan(r->rmse) ? r->radial : r->rmse, d, r->interior_rmse);
                }
                fputs("\n\n", f);
                block++;
            }
    /* Then one block per scene for the adaptive mesh: frame_ms rmse
     * tolerance interior_rmse label (every other tolerance, the points are
     * close together). */
    for (int sc = 0; sc < N_SCENES; sc++) {
        fprintf(f, "# %s adaptive gouraud\n", scene_names[sc]);
        for (size_t ti = 0; ti < N_ADAPTIVE_TOLS; ti++) {
            const row *r = find_adaptive(rs, scene_names[sc], p->path_size, adaptive_tols[ti]);
            if (!r || isnan(r->frame_ms))
                continue;
            char label[16] = "";
            if (ti % 2 == 0)
                snprintf(label, sizeof label, "t%g", r->tolerance);
            fprintf(f, "%.6g %.6g %g %.6g \"%s\"\n", r->frame_ms,
                    isnan(r->rmse) ? r->radial : r->rmse, r->tolerance, r->interior_rmse, label);
        }
        fputs("\n\n", f);
        block++;
    }
    fclose(f);
    bool have_ref = rs->n && !isnan(rs->v[0].rmse);
    snprintf(path, sizeof path, "%s/speed-vs-error.gp", dir);
    f = fopen(path, "w");
    if (!f) {
        snprintf(err, errlen, "cannot write %.300s: %s", path, strerror(errno));
        return false;
    }
    const int cols = timed_config(p, p->path_size, 1) ? 2 : 1;
    fprintf(f,
            "set terminal pngcairo size 1200,1000 font ',10'\n"
            "set output '%s/speed-vs-error.png'\n"
            "set datafile missing 'nan'\n"
            "set logscale xy\n"
            "set grid\n"
            "set key top right\n"
            "set xlabel 'frame time, ms (median, glFinish per frame, %s path)'\n"
            "set multiplot layout 2,%d\n",
            dir, path_name, cols);
    /* Row 1: RMSE over the whole image (outline pixels included); row 2:
     * the interior RMSE, the figure the bound of --depth auto holds to one
     * level (the dashed line), which the adaptive mesh is refined for. */
    for (int rowi = 0; rowi < 2; rowi++) {
        const int ycol = rowi == 0 ? 2 : 4;
        for (int sc = 0; sc < N_SCENES; sc++) {
            if (!timed_config(p, p->path_size, sc))
                continue;
            fprintf(f, "set ylabel '%s'\n",
                    !have_ref ? "max radial error (no reference module)"
                    : rowi == 0 ? "RMSE against the per-pixel reference, 8-bit levels"
                                : "interior RMSE (2 px inside the outlines), levels");
            fprintf(f,
                    "set title '%s scene, %dx%d: %s against frame time (black labels: depth)'\n"
                    "plot '%s/speed-vs-error.dat' index %d using 1:%d with linespoints lw 2 pt 7 "
                    "title 'icosphere Gouraud', \\\n"
                    "  '' index %d using 1:%d with linespoints lw 2 pt 5 title 'icosphere flat', "
                    "\\\n"
                    "  '' index %d using 1:%d with linespoints lw 2 pt 9 dt 2 title 'UV sphere "
                    "Gouraud', \\\n"
                    "  '' index %d using 1:%d with linespoints lw 2 pt 11 dt 2 title 'UV sphere "
                    "flat', \\\n"
                    "  '' index %d using 1:%d with linespoints lw 2 pt 13 lc rgb '#c00000' title "
                    "'adaptive Gouraud (labels: tolerance, levels)', \\\n"
                    "  '' index %d using 1:%d:3 with labels offset 0,1 notitle, \\\n"
                    "  '' index %d using 1:%d:5 with labels offset 0,-1 tc rgb '#c00000' "
                    "notitle%s\n",
                    scene_names[sc], p->path_size, p->path_size,
                    rowi == 0 ? "error" : "interior error", dir, 4 * sc, ycol, 4 * sc + 1, ycol,
                    4 * sc + 2, ycol, 4 * sc + 3, ycol, 4 * N_SCENES + sc, ycol, 4 * sc, ycol,
                    4 * N_SCENES + sc, ycol,
                    rowi == 1 ? ", \\\n  1 with lines dt 3 lc rgb 'black' title 'the bound'" : "");
        }
    }
    fputs("unset multiplot\n", f);
    fclose(f);
    char cmd[8192];
    snprintf(cmd, sizeof cmd, "gnuplot '%s' 2>&1", path);
    int rc = system(cmd);
    if (rc != 0) {
        snprintf(err, errlen,
                 "gnuplot failed on %.300s (exit %d): install gnuplot-nox (scripts/packages.txt)",
                 path, rc);
        return false;
    }
    return true;
}

/* glibc hands big blocks back to the kernel when they are freed (mmap
 * threshold, heap trimming), so a buffer Mesa allocates every frame is
 * faulted in and zeroed again every frame.  Raising both thresholds keeps
 * the memory: measured last, since the setting is the process's. */
typedef struct malloc_probe {
    int depth;
    double before[3], after[3]; /* immediate, default, default+cull */
} malloc_probe;

static bool run_malloc_probe(const plan *p, malloc_probe *mp, build_vs_memset *build, char *err,
                             size_t errlen)
{
    sl_headless *ctx = sl_headless_create(p->path_size, p->path_size, err, errlen);
    sl_renderer *r = ctx ? sl_renderer_create() : NULL;
    if (!r) {
        if (ctx)
            snprintf(err, errlen, "out of memory");
        sl_headless_destroy(ctx);
        return false;
    }
    sl_scene scene;
    sl_scene_preset("lecture", &scene);
    mp->depth = p->quick ? p->max_depth : 7;
    bool ok = true;
    for (int phase = 0; phase < 2 && ok; phase++) {
        if (phase == 1) {
            mallopt(M_MMAP_THRESHOLD, 1 << 30);
            mallopt(M_TRIM_THRESHOLD, 1 << 30);
            ok = measure_build(MAX_DEPTH, build, err, errlen);
        }
        drawable ds[3];
        for (int k = 0; k < 3; k++) {
            drawable d = {r, {0}, NULL, NULL, p->path_size, ctx, NULL};
            d.f.scene = &scene;
            d.f.depth = mp->depth;
            d.f.path = k == 0 ? SL_DRAW_IMMEDIATE : SL_DRAW_DEFAULT;
            d.f.no_cull = k < 2;
            rotation(0, &d.f.rot_x, &d.f.rot_y);
            ds[k] = d;
        }
        double *t = phase ? mp->after : mp->before;
        ok = ok && time_frames_n(ds, 3, p, t, err, errlen);
        if (ok)
            progress("malloc thresholds %s: d%d immediate %.3f, %s %.3f, +cull %.3f ms",
                     phase ? "raised" : "glibc's", mp->depth, t[0],
                     sl_draw_name(SL_DRAW_DEFAULT), t[1], t[2]);
    }
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    return ok;
}

/* --- the targets, each a ratio measured in one run --------------------- */

/* The faceted copy against the smooth build it is made from, one process
 * per memory regime (glibc's allocator settings are the process's).
 * "fresh": every array from the kernel (M_MMAP_THRESHOLD fixed at 128 KiB,
 * so each build faults its pages in, as the lab's first visit to a depth
 * does: its cache builds each mesh once); "kept": freed memory kept and
 * reused (thresholds at 1 GiB), the build's own work without the kernel's. */
typedef struct facet_build {
    double smooth_ms, faceted_ms; /* medians, built in turns */
    double one_thread_ms;         /* the copy written by one thread */
    int threads;                  /* what sl_mesh_faceted chose */
    bool ok;
} facet_build;

static void measure_facet_child(int depth, bool fresh, int rounds, facet_build *out)
{
    enum { MAX_ROUNDS = 15 };
    double ts[MAX_ROUNDS], tf[MAX_ROUNDS], t1[MAX_ROUNDS];
    if (rounds > MAX_ROUNDS)
        rounds = MAX_ROUNDS;
    if (fresh) {
        mallopt(M_MMAP_THRESHOLD, 128 * 1024);
    } else {
        mallopt(M_MMAP_THRESHOLD, 1 << 30);
        mallopt(M_TRIM_THRESHOLD, 1 << 30);
    }
    out->ok = true;
    for (int k = 0; k < rounds && out->ok; k++) {
        sl_mesh m, f, g;
        double a = sl_now_ms();
        out->ok = sl_mesh_icosphere(depth, &m, NULL, 0);
        double b = sl_now_ms();
        out->ok = out->ok && sl_mesh_faceted(&m, &f, NULL, 0);
        double c = sl_now_ms();
        if (out->ok)
            sl_mesh_free(&f);
        double d = sl_now_ms();
        out->ok = out->ok && sl_mesh_faceted_threads(&m, 1, &g, NULL, 0);
        double e = sl_now_ms();
        ts[k] = b - a;
        tf[k] = c - b;
        t1[k] = e - d;
        if (out->ok)
            sl_mesh_free(&g);
        sl_mesh_free(&m);
    }
    out->smooth_ms = sl_bench_median(ts, rounds);
    out->faceted_ms = sl_bench_median(tf, rounds);
    out->one_thread_ms = sl_bench_median(t1, rounds);
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    out->threads = cpus < 1 ? 1 : cpus > SL_FACETED_MAX_THREADS ? SL_FACETED_MAX_THREADS : (int)cpus;
}

/* Runs fn(arg, result) in a forked child and copies its size-byte result
 * back through a pipe: a measurement in a process of its own (a fresh heap
 * and page tables, nothing the parent's earlier work left mapped).  False
 * with a reason when the child cannot be made or does not answer whole;
 * whether the measurement itself succeeded is the result's to say. */
static bool run_in_child(void (*fn)(void *arg, void *result), void *arg, void *result,
                         size_t size, char *err, size_t errlen)
{
    int fd[2];
    if (pipe(fd) != 0) {
        snprintf(err, errlen, "pipe: %s", strerror(errno));
        return false;
    }
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        snprintf(err, errlen, "fork: %s", strerror(errno));
        close(fd[0]);
        close(fd[1]);
        return false;
    }
    if (pid == 0) {
        close(fd[0]);
        fn(arg, result);
        ssize_t w = write(fd[1], result, size);
        _exit(w == (ssize_t)size ? 0 : 1);
    }
    close(fd[1]);
    ssize_t got = read(fd[0], result, size);
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (got != (ssize_t)size || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        snprintf(err, errlen, "the child process of the measurement did not answer");
        return false;
    }
    return true;
}

typedef struct facet_args {
    int depth, rounds;
    bool fresh;
} facet_args;

static void facet_child(void *arg, void *result)
{
    const facet_args *a = arg;
    measure_facet_child(a->depth, a->fresh, a->rounds, result);
}

static bool measure_facet_build(int depth, bool fresh, int rounds, facet_build *out, char *err,
                                size_t errlen)
{
    memset(out, 0, sizeof *out);
    facet_args a = {depth, rounds, fresh};
    if (!run_in_child(facet_child, &a, out, sizeof *out, err, errlen) || !out->ok) {
        snprintf(err, errlen, "the faceted build measurement (depth %d, %s memory) failed", depth,
                 fresh ? "fresh" : "kept");
        return false;
    }
    progress("faceted copy d%d, %s memory: smooth %.2f ms, faceted %.2f ms (%.2fx), one thread "
             "%.2f ms (%.2fx)",
             depth, fresh ? "fresh" : "kept", out->smooth_ms, out->faceted_ms,
             out->faceted_ms / out->smooth_ms, out->one_thread_ms,
             out->one_thread_ms / out->smooth_ms);
    return true;
}

/* The first frame after a depth change (from depth - 1), median and worst
 * of the repeats, a fresh renderer each; where its time goes; the same
 * first frame along each draw path. */
typedef struct first_frames {
    int depth[2];
    double ms[2], max[2];
    double build_ms[2], steady_ms[2]; /* medians of first_split's */
    int reps;
    double path_ms[SL_DRAW_COUNT][2];
    bool ok;
} first_frames;

typedef struct targets {
    /* The lab's default frame against the slides' immediate recursion
     * (no culling, glBegin every frame), per scene, at d7 and d6. */
    double dflt_ms[N_SCENES][2], imm_ms[N_SCENES][2];
    /* The frame at the depth --depth auto picks against depth 0's, and
     * the adaptive mesh at the cheapest tolerance that met the bound. */
    int auto_depth[N_SCENES];
    double auto_ms[N_SCENES], d0_ms[N_SCENES], adapt_ms[N_SCENES];
    double adapt_tol[N_SCENES];
    uint64_t adapt_tris[N_SCENES], auto_tris[N_SCENES];
    bool adapt_meets[N_SCENES], have_adapt[N_SCENES];
    /* The first frame after a depth change: in a process of its own (the
     * verdict) and in the bench's process after the grid. */
    first_frames first_own, first_here;
    /* The faceted copy's build against the smooth one. */
    int facet_depth;
    facet_build facet_fresh, facet_kept;
    /* Unchanged per-pixel frames against the subdivide frame at the auto
     * depth, and the reference's first (computed) frame. */
    int view_size, view_depth;
    double view_sub_ms, view_ref_ms, view_err_ms, view_ref_first_ms;
} targets;

/* Where a first frame's time goes: the mesh build inside it (the mesh
 * cache's own clock) and the same frame drawn again once the mesh is
 * compiled (median of three), so first - build - steady is the GL copy
 * (list compile or buffer upload). */
typedef struct first_split {
    double build_ms, steady_ms;
} first_split;

/* The first frame after a depth change: a fresh renderer draws `before`
 * (the depth below), then `after`, whose mesh is built and compiled inside
 * the timed frame, as after + in the window.  With split, also the build
 * and the steady frame of the same renderer. */
static bool time_first_frame(const sl_frame *before, const sl_frame *after, int size, double *ms,
                             first_split *split, char *err, size_t errlen)
{
    sl_renderer *fresh = sl_renderer_create();
    if (!fresh) {
        snprintf(err, errlen, "out of memory");
        return false;
    }
    bool ok = sl_render_view(fresh, before, 0, 0, size, size, err, errlen);
    glFinish();
    double t0 = sl_now_ms();
    ok = ok && sl_render_view(fresh, after, 0, 0, size, size, err, errlen);
    glFinish();
    *ms = sl_now_ms() - t0;
    if (ok && split) {
        const sl_mesh_cache *c = sl_renderer_meshes(fresh);
        const int kind = after->faceted ? SL_MESH_FACETED : SL_MESH_SMOOTH;
        split->build_ms = c->build_ms[kind][after->depth];
        double st[3];
        for (int k = 0; k < 3 && ok; k++) {
            double a = sl_now_ms();
            ok = sl_render_view(fresh, after, 0, 0, size, size, err, errlen);
            glFinish();
            st[k] = sl_now_ms() - a;
        }
        split->steady_ms = sl_bench_median(st, 3);
    }
    sl_renderer_destroy(fresh, true);
    return ok;
}

/* A frame as the lab draws it: sl_frame_for on a fresh lab state with the
 * scene, the depth and the first rotation, so the figures follow whatever
 * the lab's defaults are (the draw path for the depth, culling). */
static sl_frame lab_frame(sl_lab *lab, const sl_scene *scene, sl_mode mode, int depth)
{
    sl_lab_init(lab);
    sl_lab_set_scene(lab, scene);
    lab->s.mode = mode;
    lab->s.depth = depth;
    rotation(0, &lab->s.rot_x, &lab->s.rot_y);
    return sl_frame_for(lab, mode);
}

/* The cheapest adaptive row (largest tolerance) meeting the bound as
 * measured; failing that the finest one, with *meets false. */
static const row *adaptive_choice(const rows *rs, const char *scene, int size, bool *meets)
{
    const row *finest = NULL;
    *meets = false;
    for (size_t ti = 0; ti < N_ADAPTIVE_TOLS; ti++) {
        const row *r = find_adaptive(rs, scene, size, adaptive_tols[ti]);
        if (!r)
            continue;
        if (meets_bound(r)) {
            *meets = true;
            return r;
        }
        finest = r;
    }
    return finest;
}

static bool measure_first_frames(const plan *p, int size, first_frames *t, char *err,
                                 size_t errlen);
static void first_frames_progress(const char *where, const first_frames *t);

static bool run_targets(const plan *p, sl_headless *ctx, sl_renderer *r, const rows *rs,
                        targets *t, char *err, size_t errlen)
{
    static sl_lab labs[2];
    const int size = p->path_size;
    for (int sc = 0; sc < N_SCENES; sc++) {
        sl_scene scene;
        sl_scene_preset(scene_names[sc], &scene);
        /* Default against immediate at d7 and d6, all four in turns. */
        drawable ds[4];
        const int depths[2] = {7, 6};
        for (int i = 0; i < 2; i++) {
            drawable d = {r, lab_frame(&labs[i], &scene, SL_MODE_SUBDIVIDE, depths[i]), NULL, NULL,
                          size, ctx, NULL};
            drawable imm = d;
            imm.f.path = SL_DRAW_IMMEDIATE;
            imm.f.no_cull = true;
            ds[2 * i] = d;
            ds[2 * i + 1] = imm;
        }
        double ms[4];
        if (!time_frames_n(ds, 4, p, ms, err, errlen))
            return false;
        for (int i = 0; i < 2; i++) {
            t->dflt_ms[sc][i] = ms[2 * i];
            t->imm_ms[sc][i] = ms[2 * i + 1];
            progress("target %s d%d: default %.3f ms, immediate %.3f ms (%.2fx)", scene_names[sc],
                     depths[i], ms[2 * i], ms[2 * i + 1], ms[2 * i + 1] / ms[2 * i]);
        }

        /* The auto depth against depth 0, with the adaptive mesh. */
        sl_depth_choice ch;
        sl_depth_auto(size, size, &scene, MAX_DEPTH, &ch);
        t->auto_depth[sc] = ch.depth;
        t->auto_tris[sc] = sl_icosphere_triangles(ch.depth);
        drawable da = {r, lab_frame(&labs[0], &scene, SL_MODE_SUBDIVIDE, ch.depth), NULL, NULL,
                       size, ctx, NULL};
        drawable d0 = {r, lab_frame(&labs[1], &scene, SL_MODE_SUBDIVIDE, 0), NULL, NULL, size,
                       ctx, NULL};
        drawable set[3] = {da, d0, da};
        int n = 2;
        adaptive a;
        memset(&a, 0, sizeof a);
        bool meets;
        const row *ar = adaptive_choice(rs, scene_names[sc], size, &meets);
        t->have_adapt[sc] = ar != NULL;
        if (ar) {
            a.tol = ar->tolerance;
            set[2].ad = &a;
            n = 3;
            t->adapt_tol[sc] = ar->tolerance;
            t->adapt_meets[sc] = meets;
        }
        bool ok = time_frames_n(set, n, p, ms, err, errlen);
        if (ar)
            t->adapt_tris[sc] = a.st.triangles;
        adaptive_free(&a);
        if (!ok)
            return false;
        t->auto_ms[sc] = ms[0];
        t->d0_ms[sc] = ms[1];
        t->adapt_ms[sc] = n == 3 ? ms[2] : NAN;
        progress("target %s: auto d%d %.3f ms, d0 %.3f ms (%.2fx); adaptive %.3f ms (%.2fx)",
                 scene_names[sc], ch.depth, ms[0], ms[1], ms[0] / ms[1], t->adapt_ms[sc],
                 t->adapt_ms[sc] / ms[1]);
    }
    if (!measure_first_frames(p, size, &t->first_here, err, errlen))
        return false;
    first_frames_progress("the bench's process", &t->first_here);
    return true;
}

/* The first frames, into the current context (size x size): a fresh
 * renderer draws depth d - 1, then d; the second frame is timed (its mesh
 * build, its GL copy, its drawing), the two depths in turns. */
static bool measure_first_frames(const plan *p, int size, first_frames *t, char *err,
                                 size_t errlen)
{
    static sl_lab labs[2];
    sl_scene lecture;
    sl_scene_preset("lecture", &lecture);
    enum { MAX_FIRST = 8 };
    double first[2][MAX_FIRST], fbuild[2][MAX_FIRST], fsteady[2][MAX_FIRST];
    t->depth[0] = 6;
    t->depth[1] = 8;
    t->reps = p->quick ? 2 : 5;
    for (int k = 0; k < t->reps; k++) {
        for (int i = 0; i < 2; i++) {
            sl_frame before = lab_frame(&labs[0], &lecture, SL_MODE_SUBDIVIDE, t->depth[i] - 1);
            sl_frame after = lab_frame(&labs[1], &lecture, SL_MODE_SUBDIVIDE, t->depth[i]);
            first_split sp;
            if (!time_first_frame(&before, &after, size, &first[i][k], &sp, err, errlen))
                return false;
            fbuild[i][k] = sp.build_ms;
            fsteady[i][k] = sp.steady_ms;
        }
    }
    for (int i = 0; i < 2; i++) {
        t->max[i] = 0.0;
        for (int k = 0; k < t->reps; k++)
            t->max[i] = fmax(t->max[i], first[i][k]);
        t->ms[i] = sl_bench_median(first[i], t->reps);
        t->build_ms[i] = sl_bench_median(fbuild[i], t->reps);
        t->steady_ms[i] = sl_bench_median(fsteady[i], t->reps);
    }
    /* Along each path (the lab's frame with the path forced): the mesh
     * build is the same for all, the GL copy is not. */
    const int path_reps = p->quick ? 1 : 3;
    for (int pa = 0; pa < SL_DRAW_COUNT; pa++) {
        double pt[2][MAX_FIRST];
        for (int k = 0; k < path_reps; k++) {
            for (int i = 0; i < 2; i++) {
                sl_frame before =
                    lab_frame(&labs[0], &lecture, SL_MODE_SUBDIVIDE, t->depth[i] - 1);
                sl_frame after = lab_frame(&labs[1], &lecture, SL_MODE_SUBDIVIDE, t->depth[i]);
                before.path = after.path = (sl_draw_path)pa;
                if (!time_first_frame(&before, &after, size, &pt[i][k], NULL, err, errlen))
                    return false;
            }
        }
        for (int i = 0; i < 2; i++)
            t->path_ms[pa][i] = sl_bench_median(pt[i], path_reps);
    }
    t->ok = true;
    return true;
}

static void first_frames_progress(const char *where, const first_frames *t)
{
    for (int i = 0; i < 2; i++)
        progress("target first frame at d%d, %s: median %.1f ms, worst %.1f ms of %d (mesh "
                 "build %.1f ms, the same frame once compiled %.1f ms)",
                 t->depth[i], where, t->ms[i], t->max[i], t->reps, t->build_ms[i],
                 t->steady_ms[i]);
    for (int pa = 0; pa < SL_DRAW_COUNT; pa++)
        progress("first frame along %s, %s: d6 %.1f ms, d8 %.1f ms",
                 sl_draw_name((sl_draw_path)pa), where, t->path_ms[pa][0], t->path_ms[pa][1]);
}

/* The first frames in a child process of its own, forked before the
 * parent has any GL context (the child makes its own): a process that has
 * done nothing else yet, as the lab is soon after it starts.  The same
 * frames measured in the bench's process after the grid differ from these
 * by up to 1.6x, either way from run to run (d8, load 2-5: 248 ms here
 * against 159 there in one run; steady frames of a small test program
 * 87-115 ms); the cause was not found, so both are reported and the
 * verdict takes the larger. */
static void first_frames_child(void *arg, void *result)
{
    const plan *p = arg;
    first_frames *ff = result;
    memset(ff, 0, sizeof *ff);
    char cerr[256] = "no headless context";
    sl_headless *ctx = sl_headless_create(p->path_size, p->path_size, cerr, sizeof cerr);
    if (ctx) {
        if (!measure_first_frames(p, p->path_size, ff, cerr, sizeof cerr))
            ff->ok = false;
        sl_headless_destroy(ctx);
    }
    if (!ff->ok)
        fprintf(stderr, "shading-bench: first frames: %s\n", cerr);
}

static bool measure_first_frames_own(const plan *p, first_frames *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (!run_in_child(first_frames_child, (void *)p, out, sizeof *out, err, errlen) || !out->ok) {
        snprintf(err, errlen, "the first-frame measurement in a process of its own failed");
        return false;
    }
    first_frames_progress("own process", out);
    return true;
}

/* Unchanged reference and error frames against the subdivide frame at the
 * auto depth, in a context of their own (the target's 600²). */
static bool run_view_targets(const plan *p, targets *t, char *err, size_t errlen)
{
    static sl_lab labs[3];
    const int size = 600;
    sl_headless *ctx = sl_headless_create(size, size, err, errlen);
    sl_renderer *r = ctx ? sl_renderer_create() : NULL;
    if (!r) {
        if (ctx)
            snprintf(err, errlen, "out of memory");
        sl_headless_destroy(ctx);
        return false;
    }
    sl_scene scene;
    sl_scene_preset("lecture", &scene);
    sl_depth_choice ch;
    sl_depth_auto(size, size, &scene, MAX_DEPTH, &ch);
    t->view_size = size;
    t->view_depth = ch.depth;
    drawable ds[3] = {
        {r, lab_frame(&labs[0], &scene, SL_MODE_SUBDIVIDE, ch.depth), NULL, NULL, size, ctx, NULL},
        {r, lab_frame(&labs[1], &scene, SL_MODE_REFERENCE, ch.depth), NULL, NULL, size, ctx, NULL},
        {r, lab_frame(&labs[2], &scene, SL_MODE_ERROR, ch.depth), NULL, NULL, size, ctx, NULL},
    };
    double t0 = sl_now_ms();
    bool ok = draw_once(&ds[1], err, errlen);
    t->view_ref_first_ms = sl_now_ms() - t0;
    double ms[3];
    ok = ok && time_frames_n(ds, 3, p, ms, err, errlen);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    if (!ok)
        return false;
    t->view_sub_ms = ms[0];
    t->view_ref_ms = ms[1];
    t->view_err_ms = ms[2];
    progress("target views %d²: subdivide d%d %.3f ms, reference %.3f ms (first %.1f), error "
             "%.3f ms",
             size, ch.depth, ms[0], ms[1], t->view_ref_first_ms, ms[2]);
    return true;
}

/* /proc/loadavg's three figures, or "unknown". */
static void load_average(char *buf, size_t n)
{
    snprintf(buf, n, "unknown");
    FILE *f = fopen("/proc/loadavg", "r");
    if (!f)
        return;
    double a, b, c;
    if (fscanf(f, "%lf %lf %lf", &a, &b, &c) == 3)
        snprintf(buf, n, "%.2f %.2f %.2f", a, b, c);
    fclose(f);
}

typedef struct results {
    rows rows;
    saving left_out[16];
    int n_left_out;
    build_vs_memset build, build_tuned;
    malloc_probe probe;
    auto_check autos[8];
    int n_autos;
    char cpu[128];
    long cpus;
    char renderer[128], gl_version[128];
    targets t;
    char load_start[64], load_end[64];
    double seconds;
} results;

static double path_ms(const rows *rs, const plan *p, bool faceted, int d, const char *path)
{
    const row *r = find_row(rs, true, "icosphere", faceted, d, p->path_size, "lecture", path);
    return r ? r->frame_ms : NAN;
}

/* "met", or by how much the ratio missed: at_least targets are lower
 * bounds (speed-ups), the others upper bounds (costs). */
static const char *verdict(double v, double target, bool at_least, const char *unit, char *buf,
                           size_t n)
{
    if (isnan(v))
        snprintf(buf, n, "not measured");
    else if (at_least ? v >= target : v <= target)
        snprintf(buf, n, "met");
    else
        snprintf(buf, n, "**missed** by %.2f%s (%.0f%%)", at_least ? target - v : v - target, unit,
                 100.0 * fabs(v - target) / target);
    return buf;
}

static void write_targets(FILE *f, const plan *p, const results *res)
{
    const targets *t = &res->t;
    char v[96];
    fprintf(f, "## Targets\n\nEach a ratio of drawables timed in turns in this run (frames with "
               "glFinish, the lab's own frame for the state: sl_frame_for, so its draw path and "
               "culling are the lab's defaults).\n\n"
               "| target | measured | target | verdict |\n|---|---|---|---|\n");
    const int depths[2] = {7, 6};
    const double need[2] = {1.7, 1.4};
    for (int i = 0; i < 2; i++)
        for (int sc = 0; sc < N_SCENES; sc++) {
            double r = t->imm_ms[sc][i] / t->dflt_ms[sc][i];
            fprintf(f,
                    "| default frame against the slides' immediate recursion, d%d, %s, %d² | "
                    "%.2f ms against %.2f ms: **%.2fx** | >= %.1fx | %s |\n",
                    depths[i], scene_names[sc], p->path_size, t->dflt_ms[sc][i], t->imm_ms[sc][i],
                    r, need[i], verdict(r, need[i], true, "x", v, sizeof v));
        }
    for (int sc = 0; sc < N_SCENES; sc++) {
        double r = t->auto_ms[sc] / t->d0_ms[sc];
        fprintf(f,
                "| frame at the --depth auto depth against depth 0, %s, %d², uniform icosphere | "
                "d%d (%llu triangles) %.3f ms against %.3f ms: **%.2fx** | <= 2.0x | %s |\n",
                scene_names[sc], p->path_size, t->auto_depth[sc],
                (unsigned long long)t->auto_tris[sc], t->auto_ms[sc], t->d0_ms[sc], r,
                verdict(r, 2.0, false, "x", v, sizeof v));
        if (!t->have_adapt[sc])
            continue;
        r = t->adapt_ms[sc] / t->d0_ms[sc];
        fprintf(f,
                "| the same bound with the adaptive mesh, %s, %d² | tolerance %g levels (%llu "
                "triangles, %s the bound as measured) %.3f ms against %.3f ms: **%.2fx** | <= "
                "2.0x | %s |\n",
                scene_names[sc], p->path_size, t->adapt_tol[sc],
                (unsigned long long)t->adapt_tris[sc], t->adapt_meets[sc] ? "meets" : "MISSES",
                t->adapt_ms[sc], t->d0_ms[sc], r,
                t->adapt_meets[sc] ? verdict(r, 2.0, false, "x", v, sizeof v)
                                   : "missed (the bound)");
    }
    const double first_need[2] = {30.0, 150.0};
    for (int i = 1; i >= 0; i--) {
        const first_frames *o = &t->first_own, *h = &t->first_here;
        fprintf(f,
                "| first frame after a depth change to d%d (from d%d, a fresh renderer), lecture, "
                "%d², in a process of its own | median %.1f ms, worst %.1f ms of %d (in it: the "
                "mesh build %.1f ms; the same frame once compiled %.1f ms; the rest, the GL "
                "copy, %.1f ms); in the bench's process after the grid: median %.1f ms (build "
                "%.1f, once compiled %.1f); the verdict takes the larger | <= %.0f ms | %s "
                "|\n",
                o->depth[i], o->depth[i] - 1, p->path_size, o->ms[i], o->max[i], o->reps,
                o->build_ms[i], o->steady_ms[i], o->ms[i] - o->build_ms[i] - o->steady_ms[i],
                h->ms[i], h->build_ms[i], h->steady_ms[i], first_need[i],
                verdict(fmax(o->ms[i], h->ms[i]), first_need[i], false, " ms", v, sizeof v));
    }
    {
        const facet_build *a = &t->facet_fresh, *b = &t->facet_kept;
        double r = a->faceted_ms / a->smooth_ms;
        fprintf(f,
                "| faceted copy d%d built against the smooth mesh | fresh memory (as the lab's "
                "first visit to a depth), %d threads: %.2f ms against %.2f ms: **%.2fx** (one "
                "thread %.2f ms: %.2fx); memory kept and reused: %.2f against %.2f ms: %.2fx "
                "(one thread %.2fx) | <= 2.0x | %s |\n",
                t->facet_depth, a->threads, a->faceted_ms, a->smooth_ms, r, a->one_thread_ms,
                a->one_thread_ms / a->smooth_ms, b->faceted_ms, b->smooth_ms,
                b->faceted_ms / b->smooth_ms, b->one_thread_ms / b->smooth_ms,
                verdict(r, 2.0, false, "x", v, sizeof v));
    }
    {
        double rr = t->view_ref_ms / t->view_sub_ms, re = t->view_err_ms / t->view_sub_ms;
        char v2[96];
        fprintf(f,
                "| unchanged reference frame against the subdivide frame at the auto depth "
                "(d%d), lecture, %d² | %.3f ms against %.3f ms: **%.2fx** (the first, computed: "
                "%.1f ms) | <= 1.5x | %s |\n"
                "| unchanged error frame, the same | %.3f ms against %.3f ms: **%.2fx** | <= 1.5x "
                "| %s |\n",
                t->view_depth, t->view_size, t->view_ref_ms, t->view_sub_ms, rr,
                t->view_ref_first_ms, verdict(rr, 1.5, false, "x", v, sizeof v), t->view_err_ms,
                t->view_sub_ms, re, verdict(re, 1.5, false, "x", v2, sizeof v2));
    }
}

static void write_first_frames(FILE *f, const plan *p, const targets *t)
{
    fprintf(f,
            "\n## The first frame after a depth change, by draw path (lecture, %d², the lab's "
            "frame with the path forced; median of %d)\n\n| depth, process | the lab's "
            "default |",
            p->path_size, p->quick ? 1 : 3);
    for (int pa = 0; pa < SL_DRAW_COUNT; pa++)
        fprintf(f, " %s |", sl_draw_name((sl_draw_path)pa));
    fputs("\n|---|---|", f);
    for (int pa = 0; pa < SL_DRAW_COUNT; pa++)
        fputs("---|", f);
    for (int w = 0; w < 2; w++) {
        const first_frames *ff = w == 0 ? &t->first_own : &t->first_here;
        for (int i = 1; i >= 0; i--) {
            fprintf(f, "\n| d%d, %s | %.1f ms |", ff->depth[i],
                    w == 0 ? "its own" : "the bench's", ff->ms[i]);
            for (int pa = 0; pa < SL_DRAW_COUNT; pa++)
                fprintf(f, " %.1f ms |", ff->path_ms[pa][i]);
        }
    }
    fputc('\n', f);
}

static void write_adaptive(FILE *f, const plan *p, const rows *rs)
{
    for (int sc = 0; sc < N_SCENES; sc++) {
        if (!timed_config(p, p->path_size, sc))
            continue;
        fprintf(f,
                "\n## The adaptive mesh: %s scene, %d² (Gouraud, its frame timed in turns with "
                "depth 0's)\n\n"
                "| tolerance (levels) | triangles | deepest | build ms | frame ms | d0 frame ms | "
                "frame / d0 | RMSE | interior RMSE | interior max | silhouette dist px | bound |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|\n",
                scene_names[sc], p->path_size);
        for (size_t ti = 0; ti < N_ADAPTIVE_TOLS; ti++) {
            const row *r = find_adaptive(rs, scene_names[sc], p->path_size, adaptive_tols[ti]);
            if (!r) {
                fprintf(f, "| %g | (needs more than depth %d) | | | | | | | | | | |\n",
                        adaptive_tols[ti], MAX_DEPTH);
                continue;
            }
            fprintf(f,
                    "| %g | %llu | %d | %.2f | %.3f | %.3f | %.2fx | %.3f | %.3f | %.2f | %.2f | "
                    "%s |\n",
                    r->tolerance, (unsigned long long)r->triangles, r->depth, r->build_ms,
                    r->frame_ms, r->d0_ms, r->frame_ms / r->d0_ms, r->rmse, r->interior_rmse,
                    r->interior_max, r->silhouette_dist, meets_bound(r) ? "meets" : "misses");
        }
    }
}

static void write_md(FILE *f, const plan *p, const results *res)
{
    const rows *rs = &res->rows;
    const char *def = sl_draw_name(SL_DRAW_DEFAULT);
    fprintf(f, "# shading-bench results%s\n\n",
            p->quick          ? " (--quick: a reduced run)"
            : p->targets_only ? " (--targets: the targets and the adaptive curve only)"
                              : "");
    fprintf(f, "Machine: %ld CPUs, %s; renderer %s; GL %s.  ", res->cpus, res->cpu, res->renderer,
            res->gl_version);
    fprintf(f, "Frame time: median of %d repeats of at least %.0f ms each, glFinish per frame; "
               "image error: mean over %d rotations against the per-pixel reference.\n\n",
            p->repeats, p->min_ms, p->rotations);

    fprintf(f, "Load average (1, 5, 15 min, /proc/loadavg): %s at the start, %s at the end; "
               "%.0f s in all.\n\n",
            res->load_start, res->load_end, res->seconds);
    write_targets(f, p, res);
    write_first_frames(f, p, &res->t);
    fprintf(f, "\n## More figures\n\n| what | measured | verdict |\n|---|---|---|\n");
    const build_vs_memset *b = &res->build;
    fprintf(f,
            "| d%d mesh build <= 4x a memset of its %zu bytes | build %.2f ms, memset %.2f ms "
            "(%.2f ms into touched memory): **%.2fx** (%.2fx) | %s |\n",
            b->depth, b->bytes, b->build_ms, b->memset_ms, b->memset_warm_ms,
            b->build_ms / b->memset_ms, b->build_ms / b->memset_warm_ms,
            b->build_ms <= 4.0 * b->memset_ms ? "met" : "missed");
    for (int i = 0; i < res->n_autos; i++) {
        const auto_check *a = &res->autos[i];
        bool ok = a->chosen_meets && a->chosen_ms <= 1.1 * a->cheapest_ms;
        fprintf(f,
                "| --depth auto, %s, %d²: meets the bound, frame time within 10%% of the "
                "cheapest depth that does | auto d%d (%.3f ms, %s), cheapest measured d%d "
                "(%.3f ms): **%.2fx** | %s |\n",
                a->scene, a->size, a->chosen, a->chosen_ms,
                a->chosen_meets ? "meets" : "MISSES", a->cheapest, a->cheapest_ms,
                a->chosen_ms / a->cheapest_ms, ok ? "met" : "missed");
    }
    for (int sc = 0; sc < N_SCENES && !p->targets_only; sc++) {
        if (!timed_config(p, p->path_size, sc))
            continue;
        char v[256];
        budget_verdict(rs, p->path_size, scene_names[sc], v, sizeof v);
        fprintf(f, "| icosphere Gouraud at least as accurate as UV Gouraud at every budget, %s, "
                   "%d² | %s | shown |\n",
                scene_names[sc], p->path_size, v);
    }

    write_adaptive(f, p, rs);
    if (p->targets_only) {
        fprintf(f, "\n--targets: the uniform meshes' grid, the draw paths, the work left out and "
                   "the malloc probe are measured by a full run only.\n");
        return;
    }

    fprintf(f, "\n## --depth auto\n\n| scene | size | chosen | reason |\n|---|---|---|---|\n");
    for (int i = 0; i < res->n_autos; i++)
        fprintf(f, "| %s | %d² | %d | %s |\n", res->autos[i].scene, res->autos[i].size,
                res->autos[i].chosen, res->autos[i].reason);

    fprintf(f, "\n## Draw paths (lecture scene, %d², Gouraud; ms per frame and speed-up over "
               "the slides' immediate-mode recursion)\n\n",
            p->path_size);
    fprintf(f, "| depth | triangles |");
    for (int pa = 0; pa < SL_DRAW_COUNT; pa++)
        fprintf(f, " %s |", sl_draw_name((sl_draw_path)pa));
    fprintf(f, "\n|---|---|");
    for (int pa = 0; pa < SL_DRAW_COUNT; pa++)
        fputs("---|", f);
    fputc('\n', f);
    for (int d = 0; d <= p->max_depth; d++) {
        double imm = path_ms(rs, p, false, d, "immediate");
        fprintf(f, "| %d | %llu | %.3f", d, (unsigned long long)sl_icosphere_triangles(d), imm);
        for (int pa = 1; pa < SL_DRAW_COUNT; pa++) {
            double t = path_ms(rs, p, false, d, sl_draw_name((sl_draw_path)pa));
            fprintf(f, " | %.3f (%.2fx)", t, imm / t);
        }
        fputs(" |\n", f);
        for (int cull = 0; cull < 1; cull++) {
            char nm[32];
            snprintf(nm, sizeof nm, "immediate+cull");
            double ic = path_ms(rs, p, false, d, nm);
            if (isnan(ic))
                continue;
            fprintf(f, "| %d, culled | | %.3f (%.2fx)", d, ic, imm / ic);
            for (int pa = 1; pa < SL_DRAW_COUNT; pa++) {
                snprintf(nm, sizeof nm, "%s+cull", sl_draw_name((sl_draw_path)pa));
                double t = path_ms(rs, p, false, d, nm);
                fprintf(f, " | %.3f (%.2fx)", t, imm / t);
            }
            fputs(" |\n", f);
        }
    }

    const int first = p->max_depth >= 5 ? 5 : 0;
    for (int d = first; d <= p->max_depth; d++) {
        int best = -1;
        double best_ms = INFINITY;
        for (int pa = 0; pa < SL_DRAW_COUNT; pa++) {
            double t = path_ms(rs, p, false, d, sl_draw_name((sl_draw_path)pa));
            if (t < best_ms) {
                best_ms = t;
                best = pa;
            }
        }
        if (best >= 0)
            fprintf(f, "%sd%d: %s %.3f ms", d == first ? "\nFastest path without culling: " : "; ",
                    d, sl_draw_name((sl_draw_path)best), best_ms);
    }
    fprintf(f, " (the default is %s).\n", def);

    fprintf(f, "\n## Left out on purpose (lecture scene, %d², %s path)\n\n"
               "| what is left out | depth | ms with the work | ms without | saving | image |\n"
               "|---|---|---|---|---|---|\n",
            p->path_size, def);
    for (int i = 0; i < res->n_left_out; i++) {
        const saving *s = &res->left_out[i];
        fprintf(f, "| %s | %d | %.3f | %.3f | %.1f%% | %s |\n", s->what, s->depth, s->with_ms,
                s->without_ms, 100.0 * (1.0 - s->without_ms / s->with_ms), s->pixels);
    }

    const malloc_probe *mp = &res->probe;
    const build_vs_memset *bt = &res->build_tuned;
    fprintf(f,
            "\n## glibc's malloc thresholds (measured last, in a fresh %d² context)\n\n"
            "glibc returns large freed blocks to the kernel, so buffers Mesa allocates every "
            "frame are faulted in and zeroed every frame.  With M_MMAP_THRESHOLD and "
            "M_TRIM_THRESHOLD raised to 1 GiB (mallopt; not done by the lab's programs):\n\n"
            "| d%d, lecture | immediate | %s | %s+cull | speed-up of %s over immediate | with cull |\n"
            "|---|---|---|---|---|---|\n"
            "| glibc's thresholds | %.3f | %.3f | %.3f | %.2fx | %.2fx |\n"
            "| raised | %.3f | %.3f | %.3f | %.2fx | %.2fx |\n\n"
            "The d%d build with the thresholds raised: %.2f ms against a memset of %.2f ms "
            "(%.2fx; %.2f ms into touched memory, %.2fx).\n",
            p->path_size, mp->depth, def, def, def, mp->before[0], mp->before[1], mp->before[2],
            mp->before[0] / mp->before[1], mp->before[0] / mp->before[2], mp->after[0],
            mp->after[1], mp->after[2], mp->after[0] / mp->after[1], mp->after[0] / mp->after[2],
            bt->depth, bt->build_ms, bt->memset_ms, bt->build_ms / bt->memset_ms,
            bt->memset_warm_ms, bt->build_ms / bt->memset_warm_ms);

    for (int sc = 0; sc < N_SCENES; sc++) {
        fprintf(f, "\n## Speed against error: %s scene, %d² (%s path)\n\n", scene_names[sc],
                p->path_size, def);
        fprintf(f, "| method | shading | depth | triangles | build ms | frame ms | Mtris/s | "
                   "radial err | normal err deg | RMSE | interior RMSE | interior max | "
                   "silhouette px | silhouette dist px |\n"
                   "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (size_t i = 0; i < rs->n; i++) {
            const row *r = &rs->v[i];
            if (r->size != p->path_size || strcmp(r->scene, scene_names[sc]) ||
                strcmp(r->path, def) || r->paths || strcmp(r->method, "adaptive") == 0)
                continue;
            char m[48];
            if (strcmp(r->method, "uvsphere") == 0)
                snprintf(m, sizeof m, "UV %dx%d", r->slices, r->stacks);
            else
                snprintf(m, sizeof m, "icosphere");
            fprintf(f,
                    "| %s | %s | %d | %llu | %.3f | %.3f | %.1f | %.3g | %.3g | %.3f | %.3f | "
                    "%.2f | %.1f | %.2f |\n",
                    m, r->faceted ? "flat" : "Gouraud", r->depth,
                    (unsigned long long)r->triangles, r->build_ms, r->frame_ms,
                    r->tris_per_s * 1e-6, r->radial, r->normal_deg, r->rmse, r->interior_rmse,
                    r->interior_max, r->silhouette_px, r->silhouette_dist);
        }
    }
    fprintf(f, "\nEvery row (all sizes, both scenes, every path): speed-vs-error.csv.\n");
}

/* --- --measure: short focused runs --------------------------------------
 * A few seconds to a minute each, printed as Markdown on stdout, for the
 * figures a change needs (culling, the per-pixel views' cache, the draw
 * paths' first and steady frames) without the full run.  Drawables are
 * timed in turns as in the full run, so their ratios stay meaningful on a
 * loaded machine; absolute figures are not. */

/* Mean frame time of each of n frames, drawn in turns through the lab's
 * own dispatch (sl_render_view) into a size x size viewport: the median
 * over reps of repeats lasting at least min_ms, after a warm-up frame
 * each (it compiles lists, uploads buffers, fills the views' cache). */
static bool measure_turns(sl_renderer *r, const sl_frame *fs, int n, int size, int reps,
                          double min_ms, double *ms, char *err, size_t errlen)
{
    enum { MAX_N = 2 * SL_DRAW_COUNT, MAX_REPS = 9 };
    double t[MAX_N][MAX_REPS];
    if (n > MAX_N) {
        snprintf(err, errlen, "%d frames timed in turns: at most %d", n, (int)MAX_N);
        return false;
    }
    if (reps > MAX_REPS)
        reps = MAX_REPS;
    for (int i = 0; i < n; i++) {
        if (!sl_render_view(r, &fs[i], 0, 0, size, size, err, errlen))
            return false;
        glFinish();
    }
    for (int k = 0; k < reps; k++)
        for (int i = 0; i < n; i++) {
            double t0 = sl_now_ms(), t1;
            long frames = 0;
            do {
                if (!sl_render_view(r, &fs[i], 0, 0, size, size, err, errlen))
                    return false;
                glFinish();
                frames++;
                t1 = sl_now_ms();
            } while (t1 - t0 < min_ms);
            t[i][k] = (t1 - t0) / (double)frames;
        }
    for (int i = 0; i < n; i++)
        ms[i] = sl_bench_median(t[i], reps);
    return true;
}

static sl_frame measure_frame(const sl_scene *s, int depth, bool faceted, sl_draw_path path)
{
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = s;
    f.depth = depth;
    f.faceted = faceted;
    f.path = path;
    rotation(0, &f.rot_x, &f.rot_y);
    return f;
}

static void measure_header(const char *what, int size)
{
    double load[3] = {0, 0, 0};
    FILE *f = fopen("/proc/loadavg", "r");
    if (f) {
        if (fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3)
            load[0] = load[1] = load[2] = 0;
        fclose(f);
    }
    printf("## %s (%dx%d, lecture scene unless named; load average %.2f %.2f %.2f; %s)\n\n",
           what, size, size, load[0], load[1], load[2], sl_gl_renderer());
}

/* Back faces culled against drawn, d6 and d7, Gouraud and flat, on the
 * display list and the buffer objects. */
static bool measure_cull(sl_renderer *r, const sl_scene *s, int size, char *err, size_t errlen)
{
    measure_header("Culling: ms per frame, culled against unculled", size);
    printf("| depth | shading | dlist culled | dlist unculled | ratio | vbo culled | vbo "
           "unculled | ratio |\n|---|---|---|---|---|---|---|---|\n");
    for (int d = 6; d <= 7; d++)
        for (int fa = 0; fa < 2; fa++) {
            sl_frame fs[4];
            for (int k = 0; k < 4; k++) {
                fs[k] = measure_frame(s, d, fa == 1, k < 2 ? SL_DRAW_DLIST : SL_DRAW_VBO);
                fs[k].no_cull = k % 2 == 1;
            }
            double ms[4];
            if (!measure_turns(r, fs, 4, size, 5, 300.0, ms, err, errlen))
                return false;
            printf("| %d | %s | %.2f | %.2f | %.2fx | %.2f | %.2f | %.2fx |\n", d,
                   fa ? "flat" : "Gouraud", ms[0], ms[1], ms[1] / ms[0], ms[2], ms[3],
                   ms[3] / ms[2]);
            fflush(stdout);
        }
    printf("\n");
    return true;
}

/* An unchanged reference or error frame against a subdivide frame at the
 * depth --depth auto picks, and the reference computed (a new rotation
 * every frame, so the cache never holds it). */
static bool measure_views(sl_renderer *r, int size, char *err, size_t errlen)
{
    measure_header("Per-pixel views: ms per frame", size);
    printf("| scene | auto depth | subdivide | reference, unchanged | ratio | error, unchanged "
           "| ratio | reference, recomputed |\n|---|---|---|---|---|---|---|---|\n");
    for (int sc = 0; sc < N_SCENES; sc++) {
        sl_scene s;
        sl_scene_preset(scene_names[sc], &s);
        sl_depth_choice ch;
        sl_depth_auto(size, size, &s, MAX_DEPTH, &ch);
        sl_frame fs[3];
        for (int k = 0; k < 3; k++)
            fs[k] = measure_frame(&s, ch.depth, false, SL_DRAW_DEFAULT);
        fs[1].view = SL_VIEW_REFERENCE;
        fs[2].view = SL_VIEW_ERROR;
        double ms[3];
        if (!measure_turns(r, fs, 3, size, 5, 300.0, ms, err, errlen))
            return false;
        double cold[5];
        for (int k = 0; k < 5; k++) {
            sl_frame f = fs[1];
            f.rot_y += 0.5f * (float)(k + 1);
            double t0 = sl_now_ms();
            if (!sl_render_view(r, &f, 0, 0, size, size, err, errlen))
                return false;
            glFinish();
            cold[k] = sl_now_ms() - t0;
        }
        printf("| %s | %d | %.2f | %.2f | %.2fx | %.2f | %.2fx | %.2f |\n", scene_names[sc],
               ch.depth, ms[0], ms[1], ms[1] / ms[0], ms[2], ms[2] / ms[0],
               sl_bench_median(cold, 5));
        fflush(stdout);
    }
    printf("\n");
    return true;
}

/* Per depth and path: the first frame after a depth change (a fresh
 * renderer draws depth - 1, then depth: the new depth's mesh is built
 * and compiled inside the timed frame, as after + in the window; median
 * of three) and the steady frame (timed in turns), with the lab's
 * defaults otherwise (culling). */
static bool measure_paths(sl_headless *ctx, const sl_scene *s, int size, char *err,
                          size_t errlen)
{
    (void)ctx;
    measure_header("Draw paths: first frame after a depth change / steady frame, ms", size);
    printf("| depth |");
    for (int pa = 0; pa < SL_DRAW_COUNT; pa++)
        printf(" %s first | %s steady |", sl_draw_name((sl_draw_path)pa),
               sl_draw_name((sl_draw_path)pa));
    printf("\n|---|");
    for (int pa = 0; pa < SL_DRAW_COUNT; pa++)
        printf("---|---|");
    printf("\n");
    for (int d = 0; d <= MAX_DEPTH; d++) {
        double first[SL_DRAW_COUNT], steady[SL_DRAW_COUNT];
        sl_frame fs[SL_DRAW_COUNT];
        for (int pa = 0; pa < SL_DRAW_COUNT; pa++) {
            fs[pa] = measure_frame(s, d, false, (sl_draw_path)pa);
            double t[3];
            for (int k = 0; k < 3; k++) {
                sl_frame before = fs[pa];
                before.depth = d > 0 ? d - 1 : 0;
                if (!time_first_frame(&before, &fs[pa], size, &t[k], NULL, err, errlen))
                    return false;
            }
            first[pa] = sl_bench_median(t, 3);
        }
        sl_renderer *r = sl_renderer_create();
        bool ok = r && measure_turns(r, fs, SL_DRAW_COUNT, size, 3, d >= 7 ? 400.0 : 200.0,
                                     steady, err, errlen);
        sl_renderer_destroy(r, true);
        if (!ok)
            return false;
        printf("| %d |", d);
        for (int pa = 0; pa < SL_DRAW_COUNT; pa++)
            printf(" %.2f | %.2f |", first[pa], steady[pa]);
        printf("\n");
        fflush(stdout);
    }
    printf("\n");
    return true;
}

static int run_measure(const char *what)
{
    char err[512];
    const bool views = strcmp(what, "views") == 0;
    if (!views && strcmp(what, "cull") != 0 && strcmp(what, "paths") != 0) {
        fprintf(stderr, "shading-bench: --measure '%.40s' is unknown: expected cull, views or "
                        "paths\n",
                what);
        return 2;
    }
    /* 600x600 is the window's default size, where the views' target is set. */
    const int size = views ? 600 : 512;
    sl_headless *ctx = sl_headless_create(size, size, err, sizeof err);
    sl_renderer *r = ctx ? sl_renderer_create() : NULL;
    if (!r) {
        fprintf(stderr, "shading-bench: %s\n", ctx ? "out of memory" : err);
        sl_headless_destroy(ctx);
        return 1;
    }
    sl_scene s;
    sl_scene_preset("lecture", &s);
    bool ok = views                      ? measure_views(r, size, err, sizeof err)
              : strcmp(what, "cull") == 0 ? measure_cull(r, &s, size, err, sizeof err)
                                          : measure_paths(ctx, &s, size, err, sizeof err);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    if (!ok) {
        fprintf(stderr, "shading-bench: %s\n", err);
        return 1;
    }
    return 0;
}

/* --- main -------------------------------------------------------------- */

static void usage(FILE *f)
{
    fprintf(f,
            "usage: shading-bench [--out DIR] [--quick | --targets | --measure WHAT]\n"
            "Speed against error: icosphere and UV sphere, flat and Gouraud, depths 0-8,\n"
            "sizes 256, 512 and 1024, the lecture and highlight scenes; draw paths, the\n"
            "work left out on purpose, mesh build against memset, --depth auto.\n\n"
            "  --out DIR   write DIR/speed-vs-error.csv, .md and .png (gnuplot)\n"
            "  --quick     a reduced run (256x256, depths 0-4, short repeats): under a minute\n"
            "  --targets   the targets and the adaptive mesh's curve only (512x512): a few\n"
            "              minutes, no plot\n"
            "  --measure cull|views|paths\n"
            "              one short focused run (seconds to a minute), Markdown on stdout\n"
            "  --help      this text\n\n"
            "Progress on stderr; the Markdown report on stdout.  A full run takes about\n"
            "20 minutes: run it on a quiet machine (scripts/bench.sh).\n"
            "exit status: 0 done, 1 runtime failure, 2 bad usage\n");
}

static void machine(results *res)
{
    res->cpus = sysconf(_SC_NPROCESSORS_ONLN);
    snprintf(res->cpu, sizeof res->cpu, "unknown CPU");
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (f) {
        char line[512];
        while (fgets(line, sizeof line, f)) {
            if (strncmp(line, "model name", 10) == 0) {
                char *c = strchr(line, ':');
                if (c) {
                    c += 1 + (c[1] == ' ');
                    c[strcspn(c, "\n")] = '\0';
                    snprintf(res->cpu, sizeof res->cpu, "%s", c);
                }
                break;
            }
        }
        fclose(f);
    }
}

int main(int argc, char **argv)
{
    const char *out_dir = NULL;
    const char *measure = NULL;
    plan p = {false, false, {256, 512, 1024}, 3, MAX_DEPTH, MAX_ROT, 5, 500.0, 512};
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(argv[i], "--measure") == 0 && i + 1 < argc) {
            measure = argv[++i];
        } else if (strcmp(argv[i], "--quick") == 0) {
            p.quick = true;
        } else if (strcmp(argv[i], "--targets") == 0) {
            p.targets_only = true;
        } else if (strcmp(argv[i], "--out") == 0 || strncmp(argv[i], "--out=", 6) == 0) {
            out_dir = argv[i][5] == '=' ? argv[i] + 6 : (i + 1 < argc ? argv[++i] : NULL);
            if (!out_dir || !*out_dir) {
                fprintf(stderr, "shading-bench: --out needs a directory: see --help\n");
                return 2;
            }
        } else {
            fprintf(stderr, "shading-bench: unknown option '%.60s': expected --out DIR, --quick, "
                            "--targets or --help\n",
                    argv[i]);
            return 2;
        }
    }
    if (measure)
        return run_measure(measure);
    if (p.quick) {
        p.sizes[0] = 256;
        p.n_sizes = 1;
        p.max_depth = 4;
        p.rotations = 2;
        p.repeats = 3;
        p.min_ms = 40.0;
        p.path_size = 256;
    }
    if (p.targets_only) {
        p.sizes[0] = p.path_size;
        p.n_sizes = 1;
    }
    if (out_dir && mkdir(out_dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "shading-bench: cannot create %s: %s\n", out_dir, strerror(errno));
        return 1;
    }

    char err[512];
    static results res;
    machine(&res);
    load_average(res.load_start, sizeof res.load_start);
    geometry geo[2][MAX_DEPTH + 1];
    memset(geo, 0, sizeof geo);
    double t_start = sl_now_ms();
    /* The first frames and the faceted copy first, before any GL context:
     * the children they fork then copy no driver threads. */
    if (!measure_first_frames_own(&p, &res.t.first_own, err, sizeof err)) {
        fprintf(stderr, "shading-bench: %s\n", err);
        return 1;
    }
    res.t.facet_depth = MAX_DEPTH;
    if (!measure_facet_build(MAX_DEPTH, true, p.quick ? 3 : 7, &res.t.facet_fresh, err,
                             sizeof err) ||
        !measure_facet_build(MAX_DEPTH, false, p.quick ? 3 : 7, &res.t.facet_kept, err,
                             sizeof err) ||
        !measure_geometry(&p, geo, err, sizeof err) ||
        !measure_build(MAX_DEPTH, &res.build, err, sizeof err)) {
        fprintf(stderr, "shading-bench: %s\n", err);
        return 1;
    }
    for (int si = 0; si < p.n_sizes; si++) {
        int size = p.sizes[si];
        sl_headless *ctx = sl_headless_create(size, size, err, sizeof err);
        sl_renderer *r = ctx ? sl_renderer_create() : NULL;
        if (!r) {
            fprintf(stderr, "shading-bench: %s\n", ctx ? "out of memory" : err);
            sl_headless_destroy(ctx);
            return 1;
        }
        snprintf(res.renderer, sizeof res.renderer, "%s", sl_gl_renderer());
        snprintf(res.gl_version, sizeof res.gl_version, "%s", sl_gl_version());
        bool ok = run_grid(&p, ctx, r, size, geo, &res.rows, err, sizeof err);
        if (ok && size == p.path_size)
            ok = run_targets(&p, ctx, r, &res.rows, &res.t, err, sizeof err) &&
                 (p.targets_only ||
                  (run_paths(&p, ctx, r, &res.rows, err, sizeof err) &&
                   run_left_out(&p, ctx, r, res.left_out, &res.n_left_out, err, sizeof err)));
        sl_renderer_destroy(r, true);
        sl_headless_destroy(ctx);
        if (!ok) {
            fprintf(stderr, "shading-bench: %s\n", err);
            return 1;
        }
        progress("size %d done, %.0f s so far", size, (sl_now_ms() - t_start) * 1e-3);
    }
    if (!run_view_targets(&p, &res.t, err, sizeof err) ||
        (!p.targets_only && !run_malloc_probe(&p, &res.probe, &res.build_tuned, err, sizeof err))) {
        fprintf(stderr, "shading-bench: %s\n", err);
        return 1;
    }
    qsort(res.rows.v, res.rows.n, sizeof *res.rows.v, row_order);
    load_average(res.load_end, sizeof res.load_end);
    res.seconds = (sl_now_ms() - t_start) * 1e-3;
    check_auto(&p, &res.rows, res.autos, &res.n_autos);

    write_md(stdout, &p, &res);
    if (out_dir) {
        char path[4096];
        snprintf(path, sizeof path, "%s/speed-vs-error.csv", out_dir);
        if (!write_csv(path, &res.rows)) {
            fprintf(stderr, "shading-bench: cannot write %s: %s\n", path, strerror(errno));
            return 1;
        }
        snprintf(path, sizeof path, "%s/speed-vs-error.md", out_dir);
        FILE *f = fopen(path, "w");
        if (!f) {
            fprintf(stderr, "shading-bench: cannot write %s: %s\n", path, strerror(errno));
            return 1;
        }
        write_md(f, &p, &res);
        if (fclose(f) != 0) {
            fprintf(stderr, "shading-bench: cannot write %s\n", path);
            return 1;
        }
        if (!p.targets_only && !write_plot(out_dir, &p, &res.rows, err, sizeof err)) {
            fprintf(stderr, "shading-bench: %s\n", err);
            return 1;
        }
        progress("wrote %s/speed-vs-error.{csv,md,png}", out_dir);
    }
    progress("done in %.0f s", (sl_now_ms() - t_start) * 1e-3);
    free(res.rows.v);
    return 0;
}
