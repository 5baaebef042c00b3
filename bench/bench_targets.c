/*
 * bench_targets.c - the targets, each a ratio of drawables timed in turns in
 * one run and drawn as the lab draws them (sl_frame_for); the first frame
 * after a depth change and the faceted copy's build, measured in child
 * processes of their own (fork, a pipe back) as well as in the bench's.
 */
#include <GL/gl.h>
#include <errno.h>
#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench.h"

/* --- the targets, each a ratio measured in one run --------------------- */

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

bool bench_measure_facet_build(int depth, bool fresh, int rounds, facet_build *out, char *err,
                               size_t errlen)
{
    memset(out, 0, sizeof *out);
    facet_args a = {depth, rounds, fresh};
    if (!run_in_child(facet_child, &a, out, sizeof *out, err, errlen) || !out->ok) {
        snprintf(err, errlen, "the faceted build measurement (depth %d, %s memory) failed", depth,
                 fresh ? "fresh" : "kept");
        return false;
    }
    bench_progress("faceted copy d%d, %s memory: smooth %.2f ms, faceted %.2f ms (%.2fx), one "
                   "thread %.2f ms (%.2fx)",
                   depth, fresh ? "fresh" : "kept", out->smooth_ms, out->faceted_ms,
                   out->faceted_ms / out->smooth_ms, out->one_thread_ms,
                   out->one_thread_ms / out->smooth_ms);
    return true;
}

/* The first frame after a depth change: a fresh renderer draws `before`
 * (the depth below), then `after`, whose mesh is built and compiled inside
 * the timed frame, as after + in the window.  With split, also the build
 * and the steady frame of the same renderer. */
bool bench_time_first_frame(const sl_frame *before, const sl_frame *after, int size, double *ms,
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
    bench_rotation(0, &lab->s.rot_x, &lab->s.rot_y);
    return sl_frame_for(lab, mode);
}

/* The cheapest adaptive row (largest tolerance) meeting the bound as
 * measured; failing that the finest one, with *meets false. */
static const row *adaptive_choice(const rows *rs, const char *scene, int size, bool *meets)
{
    const row *finest = NULL;
    *meets = false;
    for (size_t ti = 0; ti < bench_n_adaptive_tols; ti++) {
        const row *r = bench_find_adaptive(rs, scene, size, bench_adaptive_tols[ti]);
        if (!r)
            continue;
        if (bench_meets_bound(r)) {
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

bool bench_run_targets(const plan *p, sl_headless *ctx, sl_renderer *r, const rows *rs,
                       targets *t, char *err, size_t errlen)
{
    static sl_lab labs[3];
    const int size = p->path_size;
    for (int sc = 0; sc < N_SCENES; sc++) {
        sl_scene scene;
        sl_scene_preset(bench_scene_names[sc], &scene);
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
        if (!bench_time_frames_n(ds, 4, p, ms, err, errlen))
            return false;
        for (int i = 0; i < 2; i++) {
            t->dflt_ms[sc][i] = ms[2 * i];
            t->imm_ms[sc][i] = ms[2 * i + 1];
            bench_progress("target %s d%d: default %.3f ms, immediate %.3f ms (%.2fx)",
                           bench_scene_names[sc], depths[i], ms[2 * i], ms[2 * i + 1],
                           ms[2 * i + 1] / ms[2 * i]);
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
        /* The lab's adaptive frame, drawn as the lab draws it (its view's
         * tolerance picked on the warm-up frame, then kept). */
        drawable dl = {r, lab_frame(&labs[2], &scene, SL_MODE_SUBDIVIDE, ch.depth), NULL, NULL,
                       size, ctx, NULL};
        labs[2].s.subdivision = SL_SUBDIV_ADAPTIVE;
        dl.f = sl_frame_for(&labs[2], SL_MODE_SUBDIVIDE);
        drawable set[4] = {da, d0, dl, da};
        int n = 3;
        adaptive a;
        memset(&a, 0, sizeof a);
        bool meets;
        const row *ar = adaptive_choice(rs, bench_scene_names[sc], size, &meets);
        t->have_adapt[sc] = ar != NULL;
        if (ar) {
            a.tol = ar->tolerance;
            set[3].ad = &a;
            n = 4;
            t->adapt_tol[sc] = ar->tolerance;
            t->adapt_meets[sc] = meets;
        }
        bool ok = bench_time_frames_n(set, n, p, ms, err, errlen);
        if (ar)
            t->adapt_tris[sc] = a.st.triangles;
        bench_adaptive_free(&a);
        if (!ok)
            return false;
        t->auto_ms[sc] = ms[0];
        t->d0_ms[sc] = ms[1];
        t->lab_adapt_ms[sc] = ms[2];
        t->adapt_ms[sc] = n == 4 ? ms[3] : NAN;
        sl_adaptive_info ai = sl_render_adaptive_info(r);
        t->lab_adapt_tris[sc] = ai.triangles;
        t->lab_adapt_tol[sc] = ai.tolerance;
        t->lab_adapt_rmse[sc] = ai.interior_rmse;
        bench_progress("target %s: auto d%d %.3f ms, d0 %.3f ms (%.2fx); the lab's adaptive "
                       "%.3f ms (%.2fx, tolerance %g, %llu triangles); adaptive %.3f ms (%.2fx)",
                       bench_scene_names[sc], ch.depth, ms[0], ms[1], ms[0] / ms[1], ms[2],
                       ms[2] / ms[1], ai.tolerance, (unsigned long long)ai.triangles,
                       t->adapt_ms[sc], t->adapt_ms[sc] / ms[1]);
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
            if (!bench_time_first_frame(&before, &after, size, &first[i][k], &sp, err, errlen))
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
                if (!bench_time_first_frame(&before, &after, size, &pt[i][k], NULL, err, errlen))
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
        bench_progress("target first frame at d%d, %s: median %.1f ms, worst %.1f ms of %d (mesh "
                       "build %.1f ms, the same frame once compiled %.1f ms)",
                       t->depth[i], where, t->ms[i], t->max[i], t->reps, t->build_ms[i],
                       t->steady_ms[i]);
    for (int pa = 0; pa < SL_DRAW_COUNT; pa++)
        bench_progress("first frame along %s, %s: d6 %.1f ms, d8 %.1f ms",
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

bool bench_measure_first_frames_own(const plan *p, first_frames *out, char *err, size_t errlen)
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
bool bench_run_view_targets(const plan *p, targets *t, char *err, size_t errlen)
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
    bool ok = bench_draw_once(&ds[1], err, errlen);
    t->view_ref_first_ms = sl_now_ms() - t0;
    double ms[3];
    ok = ok && bench_time_frames_n(ds, 3, p, ms, err, errlen);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    if (!ok)
        return false;
    t->view_sub_ms = ms[0];
    t->view_ref_ms = ms[1];
    t->view_err_ms = ms[2];
    bench_progress("target views %d²: subdivide d%d %.3f ms, reference %.3f ms (first %.1f), "
                   "error %.3f ms",
                   size, ch.depth, ms[0], ms[1], t->view_ref_first_ms, ms[2]);
    return true;
}
