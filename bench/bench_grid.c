/*
 * bench_grid.c - the speed-against-error grid: for each size and scene, the
 * icosphere and its matched UV sphere, flat and Gouraud, at every depth,
 * measured against the per-pixel reference (mean over the rotations) and
 * timed in turns; the adaptive mesh's curve beside it; the mesh figures
 * (counts, build time, geometric error); the rows, their order and lookup;
 * --depth auto checked against the cheapest depth measured.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"

const char *const bench_scene_names[N_SCENES] = {"lecture", "highlight"};

bool bench_push(rows *rs, const row *r)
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
        bench_rotation(k, &rx, &ry);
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
        bench_rotation(k, &d->f.rot_x, &d->f.rot_y);
        sl_image img = {0};
        ok = bench_draw_once(d, err, errlen) &&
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

bool bench_measure_geometry(const plan *p, geometry geo[2][MAX_DEPTH + 1], char *err,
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
            bench_progress("geometry %s d%d: %llu triangles, build %.2f ms, radial %.3g, normal "
                           "%.3g deg",
                           methods[mi], d, (unsigned long long)g->triangles, g->build_ms[0],
                           g->err.radial, g->err.normal_deg);
        }
    }
    return true;
}

/* --- the grid ---------------------------------------------------------- */

bool bench_timed_config(const plan *p, int size, int scene)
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
const double bench_adaptive_tols[] = {64.0, 32.0, 16.0, 12.0, 8.0, 6.0, 4.0, 3.0, 2.0, 1.5, 1.0};
const size_t bench_n_adaptive_tols = sizeof bench_adaptive_tols / sizeof bench_adaptive_tols[0];

static bool run_adaptive(const plan *p, sl_headless *ctx, sl_renderer *r, int size, int sc,
                         const sl_scene *scene, const refset *refs, rows *out, char *err,
                         size_t errlen)
{
    for (size_t ti = 0; ti < bench_n_adaptive_tols; ti++) {
        row w;
        memset(&w, 0, sizeof w);
        w.method = "adaptive";
        w.size = size;
        w.scene = bench_scene_names[sc];
        snprintf(w.path, sizeof w.path, "%s", sl_draw_name(SL_DRAW_DEFAULT));
        w.tolerance = bench_adaptive_tols[ti];
        adaptive a;
        memset(&a, 0, sizeof a);
        a.tol = w.tolerance;
        drawable d = {r, {0}, NULL, NULL, size, ctx, &a};
        d.f.scene = scene;
        d.f.path = SL_DRAW_DEFAULT;
        /* Build time: the median of three builds at the first rotation. */
        double tb[3];
        bool ok = true;
        bench_rotation(0, &d.f.rot_x, &d.f.rot_y);
        for (int k = 0; k < 3 && ok; k++) {
            bench_adaptive_free(&a);
            ok = bench_adaptive_update(&d, err, errlen);
            tb[k] = a.build_ms;
        }
        if (!ok) {
            /* Finer than the generator's depth cap can meet: not a point of
             * the curve (the reason says which bound). */
            bench_progress("%s adaptive tol %g %d: %s", w.scene, w.tolerance, size, err);
            bench_adaptive_free(&a);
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
            bench_progress("%s adaptive tol %g %d: %s", w.scene, w.tolerance, size, err);
            bench_adaptive_free(&a);
            continue;
        }
        if (ok) {
            bench_rotation(0, &d.f.rot_x, &d.f.rot_y);
            drawable d0 = {r, {0}, NULL, NULL, size, ctx, NULL};
            d0.f.scene = scene;
            d0.f.path = SL_DRAW_DEFAULT;
            bench_rotation(0, &d0.f.rot_x, &d0.f.rot_y);
            drawable pair[2] = {d, d0};
            double ms[2];
            ok = bench_time_frames_n(pair, 2, p, ms, err, errlen);
            w.frame_ms = ms[0];
            w.d0_ms = ms[1];
            w.tris_per_s = (double)w.triangles / (w.frame_ms * 1e-3);
        }
        bench_adaptive_free(&a);
        if (!ok)
            return false;
        if (!bench_push(out, &w)) {
            snprintf(err, errlen, "out of memory for the results");
            return false;
        }
        bench_progress("%s adaptive tol %g %d: %llu tris (deepest %d), build %.2f ms, frame "
                       "%.3f ms (d0 %.3f), rmse %.3f, interior %.3f, silhouette %.2f px",
                       w.scene, w.tolerance, size, (unsigned long long)w.triangles, w.depth,
                       w.build_ms, w.frame_ms, w.d0_ms, w.rmse, w.interior_rmse,
                       w.silhouette_dist);
    }
    return true;
}

bool bench_run_grid(const plan *p, sl_headless *ctx, sl_renderer *r, int size,
                    geometry geo[2][MAX_DEPTH + 1], rows *out, char *err, size_t errlen)
{
    for (int sc = 0; sc < N_SCENES; sc++) {
        sl_scene scene;
        if (!sl_scene_preset(bench_scene_names[sc], &scene)) {
            snprintf(err, errlen, "preset '%s' is missing", bench_scene_names[sc]);
            return false;
        }
        refset refs;
        bench_progress("reference images: %s %dx%d, %d rotations", bench_scene_names[sc], size,
                       size, p->rotations);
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
                    w->scene = bench_scene_names[sc];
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
                    bench_rotation(0, &one.f.rot_x, &one.f.rot_y);
                    dr[mi] = one;
                }
                if (ok && bench_timed_config(p, size, sc)) {
                    double ms[2];
                    ok = bench_time_frames_n(dr, 2, p, ms, err, errlen);
                    rw[0].frame_ms = ms[0];
                    rw[1].frame_ms = ms[1];
                }
                sl_gl_mesh_release(&uv_gl);
                sl_mesh_free(&smooth);
                sl_mesh_free(&flat);
                for (int mi = 0; mi < 2 && ok; mi++) {
                    row *w = &rw[mi];
                    w->tris_per_s = (double)w->triangles / (w->frame_ms * 1e-3);
                    if (!bench_push(out, w)) {
                        snprintf(err, errlen, "out of memory for the results");
                        ok = false;
                        break;
                    }
                    bench_progress("%s %s %s d%d %d: %llu tris, frame %.3f ms, rmse %.3f, interior "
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
        if (ok && size == p->path_size && bench_timed_config(p, size, sc))
            ok = run_adaptive(p, ctx, r, size, sc, &scene, &refs, out, err, errlen);
        refset_free(&refs);
        if (!ok)
            return false;
    }
    return true;
}

/* Rows in reading order: size, scene, grid before paths, path, method,
 * shading, depth. */
int bench_row_order(const void *pa, const void *pb)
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

/* A row of the grid (paths false) or of the draw-path comparison. */
const row *bench_find_row(const rows *rs, bool paths, const char *method, bool faceted, int depth,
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
const row *bench_find_adaptive(const rows *rs, const char *scene, int size, double tol)
{
    for (size_t i = 0; i < rs->n; i++) {
        const row *r = &rs->v[i];
        if (strcmp(r->method, "adaptive") == 0 && r->size == size &&
            strcmp(r->scene, scene) == 0 && r->tolerance == tol)
            return r;
    }
    return NULL;
}

/* --- --depth auto against the measurements ---------------------------- */

bool bench_meets_bound(const row *r)
{
    return r->silhouette_dist < SL_AUTO_SILHOUETTE_PX && r->interior_rmse <= SL_AUTO_RMSE_LEVELS;
}

void bench_check_auto(const plan *p, const rows *rs, auto_check *out, int *n)
{
    *n = 0;
    /* --targets times no uniform grid: there is no cheapest depth to find. */
    if (p->targets_only)
        return;
    for (int si = 0; si < p->n_sizes; si++) {
        for (int sc = 0; sc < N_SCENES; sc++) {
            if (!bench_timed_config(p, p->sizes[si], sc))
                continue;
            auto_check *a = &out[(*n)++];
            sl_scene scene;
            sl_scene_preset(bench_scene_names[sc], &scene);
            sl_depth_choice ch;
            sl_depth_auto(p->sizes[si], p->sizes[si], &scene, p->max_depth, &ch);
            a->scene = bench_scene_names[sc];
            a->size = p->sizes[si];
            a->chosen = ch.depth;
            snprintf(a->reason, sizeof a->reason, "%s", ch.reason);
            a->cheapest = -1;
            a->cheapest_ms = a->chosen_ms = NAN;
            const char *path = sl_draw_name(SL_DRAW_DEFAULT);
            for (int d = 0; d <= p->max_depth; d++) {
                const row *r = bench_find_row(rs, false, "icosphere", false, d, a->size, a->scene,
                                              path);
                if (!r)
                    continue;
                if (d == a->chosen) {
                    a->chosen_ms = r->frame_ms;
                    a->chosen_meets = bench_meets_bound(r);
                }
                if (bench_meets_bound(r) && (a->cheapest < 0 || r->frame_ms < a->cheapest_ms)) {
                    a->cheapest = d;
                    a->cheapest_ms = r->frame_ms;
                }
            }
        }
    }
}
