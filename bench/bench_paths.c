/*
 * bench_paths.c - where frame time goes: the four draw paths (culled and not)
 * against the slides' immediate-mode recursion, the work the lab leaves
 * out on purpose (each with the image it leaves), the mesh build against a
 * memset of its bytes, and glibc's malloc thresholds (measured last: the
 * setting is the process's).
 */
#include <GL/gl.h>
#include <malloc.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"

/* --- draw paths -------------------------------------------------------- */

bool bench_run_paths(const plan *p, sl_headless *ctx, sl_renderer *r, rows *out, char *err,
                     size_t errlen)
{
    sl_scene scene;
    sl_scene_preset("lecture", &scene);
    const int size = p->path_size;
    for (int fa = 0; fa < 2; fa++) {
        for (int d = 0; d <= p->max_depth; d++) {
            const row *base = bench_find_row(out, false, "icosphere", fa == 1, d, size, "lecture",
                                             sl_draw_name(SL_DRAW_DEFAULT));
            if (!base) {
                snprintf(err, errlen, "no grid row for the draw paths at d%d", d);
                return false;
            }
            const row proto = *base;
            /* Culling is timed where the targets are (d6, d7), for every path. */
            int culls = (d == 6 || d == 7) ? 2 : 1;
            /* Every path, culled and not, timed in turns (bench_time_frames_n). */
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
                    bench_rotation(0, &dr.f.rot_x, &dr.f.rot_y);
                    drs[n] = dr;
                }
            }
            if (!bench_time_frames_n(drs, n, p, ms, err, errlen))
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
                    if (!bench_push(out, &rw)) {
                        snprintf(err, errlen, "out of memory for the results");
                        return false;
                    }
                    bench_progress("paths %s d%d %s: %.3f ms", fa ? "flat" : "gouraud", d, rw.path,
                                   rw.frame_ms);
                }
            }
        }
    }
    return true;
}

/* --- what the lab leaves out on purpose ------------------------------ */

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
        bench_rotation(k, &a->f.rot_x, &a->f.rot_y);
        bench_rotation(k, &b->f.rot_x, &b->f.rot_y);
        ok = bench_draw_once(a, err, errlen) &&
             sl_bench_capture(a->ctx, a->size, a->size, &ia, cov, err, errlen) &&
             bench_draw_once(b, err, errlen) &&
             sl_bench_capture(b->ctx, b->size, b->size, &ib, cov, err, errlen);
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
    if (!bench_time_frames_n(pair, 2, p, ms, err, errlen) ||
        !same_images(with, without, p->rotations, &diff, err, errlen))
        return false;
    s->with_ms = ms[0];
    s->without_ms = ms[1];
    if (diff == 0)
        snprintf(s->pixels, sizeof s->pixels, "identical (%d rotations)", p->rotations);
    else
        snprintf(s->pixels, sizeof s->pixels, "differs by up to %d levels", diff);
    bench_progress("left out: %s d%d: %.3f ms with, %.3f ms without (%s)", s->what, s->depth,
                   s->with_ms, s->without_ms, s->pixels);
    return true;
}

/* Times a frame that rebuilds the mesh (and draws it from arrays) against
 * one that draws the cached mesh from arrays. */
static bool time_rebuild(const plan *p, drawable *cached, saving *s, char *err, size_t errlen)
{
    if (!bench_time_frames(cached, p, &s->without_ms, err, errlen))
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
            bool ok = bench_draw_once(&fresh, err, errlen);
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
    bench_progress("left out: %s d%d: %.3f ms with, %.3f ms without", s->what, s->depth, s->with_ms,
                   s->without_ms);
    return true;
}

bool bench_run_left_out(const plan *p, sl_headless *ctx, sl_renderer *r, saving *out, int *n,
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
        bench_rotation(0, &base.f.rot_x, &base.f.rot_y);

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

static volatile unsigned char sink;

bool bench_measure_build(int depth, build_vs_memset *out, char *err, size_t errlen)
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
    bench_progress("build d%d: %.2f ms, memset of its %zu bytes %.2f ms (%.2f ms into touched "
                   "memory)",
                   depth, out->build_ms, out->bytes, out->memset_ms, out->memset_warm_ms);
    return true;
}

bool bench_run_malloc_probe(const plan *p, malloc_probe *mp, build_vs_memset *build, char *err,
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
            ok = bench_measure_build(MAX_DEPTH, build, err, errlen);
        }
        drawable ds[3];
        for (int k = 0; k < 3; k++) {
            drawable d = {r, {0}, NULL, NULL, p->path_size, ctx, NULL};
            d.f.scene = &scene;
            d.f.depth = mp->depth;
            d.f.path = k == 0 ? SL_DRAW_IMMEDIATE : SL_DRAW_DEFAULT;
            d.f.no_cull = k < 2;
            bench_rotation(0, &d.f.rot_x, &d.f.rot_y);
            ds[k] = d;
        }
        double *t = phase ? mp->after : mp->before;
        ok = ok && bench_time_frames_n(ds, 3, p, t, err, errlen);
        if (ok)
            bench_progress("malloc thresholds %s: d%d immediate %.3f, %s %.3f, +cull %.3f ms",
                           phase ? "raised" : "glibc's", mp->depth, t[0],
                           sl_draw_name(SL_DRAW_DEFAULT), t[1], t[2]);
    }
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    return ok;
}
