/*
 * bench_report.c - the results as Markdown (stdout and DIR/speed-vs-error.md):
 * the targets' verdicts, the first frames by path, the adaptive curve, the
 * further figures and tables; the budget verdict of icosphere against UV
 * sphere; and every row as DIR/speed-vs-error.csv.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bench.h"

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

bool bench_write_csv(const char *path, const rows *rs)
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

static double path_ms(const rows *rs, const plan *p, bool faceted, int d, const char *path)
{
    const row *r = bench_find_row(rs, true, "icosphere", faceted, d, p->path_size, "lecture", path);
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
                    depths[i], bench_scene_names[sc], p->path_size, t->dflt_ms[sc][i],
                    t->imm_ms[sc][i], r, need[i], verdict(r, need[i], true, "x", v, sizeof v));
        }
    for (int sc = 0; sc < N_SCENES; sc++) {
        double r = t->auto_ms[sc] / t->d0_ms[sc];
        fprintf(f,
                "| frame at the --depth auto depth against depth 0, %s, %d², uniform icosphere | "
                "d%d (%llu triangles) %.3f ms against %.3f ms: **%.2fx** | <= 2.0x | %s |\n",
                bench_scene_names[sc], p->path_size, t->auto_depth[sc],
                (unsigned long long)t->auto_tris[sc], t->auto_ms[sc], t->d0_ms[sc], r,
                verdict(r, 2.0, false, "x", v, sizeof v));
        r = t->lab_adapt_ms[sc] / t->d0_ms[sc];
        bool lab_meets =
            t->lab_adapt_rmse[sc] >= 0.0 && t->lab_adapt_rmse[sc] <= SL_AUTO_RMSE_LEVELS;
        fprintf(f,
                "| the same bound, the lab's frame with --subdivision adaptive, %s, %d² | "
                "tolerance %g levels picked for the view (%llu triangles, interior RMSE %.3f: %s "
                "the bound) %.3f ms against %.3f ms: **%.2fx** | <= 2.0x | %s |\n",
                bench_scene_names[sc], p->path_size, t->lab_adapt_tol[sc],
                (unsigned long long)t->lab_adapt_tris[sc], t->lab_adapt_rmse[sc],
                lab_meets ? "meets" : "MISSES", t->lab_adapt_ms[sc], t->d0_ms[sc], r,
                lab_meets ? verdict(r, 2.0, false, "x", v, sizeof v) : "missed (the bound)");
        if (!t->have_adapt[sc])
            continue;
        r = t->adapt_ms[sc] / t->d0_ms[sc];
        fprintf(f,
                "| the same bound with the adaptive mesh, %s, %d² | tolerance %g levels (%llu "
                "triangles, %s the bound as measured) %.3f ms against %.3f ms: **%.2fx** | <= "
                "2.0x | %s |\n",
                bench_scene_names[sc], p->path_size, t->adapt_tol[sc],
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
        if (!bench_timed_config(p, p->path_size, sc))
            continue;
        fprintf(f,
                "\n## The adaptive mesh: %s scene, %d² (Gouraud, its frame timed in turns with "
                "depth 0's)\n\n"
                "| tolerance (levels) | triangles | deepest | build ms | frame ms | d0 frame ms | "
                "frame / d0 | RMSE | interior RMSE | interior max | silhouette dist px | bound |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|\n",
                bench_scene_names[sc], p->path_size);
        for (size_t ti = 0; ti < bench_n_adaptive_tols; ti++) {
            const row *r = bench_find_adaptive(rs, bench_scene_names[sc], p->path_size,
                                               bench_adaptive_tols[ti]);
            if (!r) {
                fprintf(f, "| %g | (needs more than depth %d) | | | | | | | | | | |\n",
                        bench_adaptive_tols[ti], MAX_DEPTH);
                continue;
            }
            fprintf(f,
                    "| %g | %llu | %d | %.2f | %.3f | %.3f | %.2fx | %.3f | %.3f | %.2f | %.2f | "
                    "%s |\n",
                    r->tolerance, (unsigned long long)r->triangles, r->depth, r->build_ms,
                    r->frame_ms, r->d0_ms, r->frame_ms / r->d0_ms, r->rmse, r->interior_rmse,
                    r->interior_max, r->silhouette_dist, bench_meets_bound(r) ? "meets" : "misses");
        }
    }
}

void bench_write_md(FILE *f, const plan *p, const results *res)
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
        if (!bench_timed_config(p, p->path_size, sc))
            continue;
        char v[256];
        budget_verdict(rs, p->path_size, bench_scene_names[sc], v, sizeof v);
        fprintf(f, "| icosphere Gouraud at least as accurate as UV Gouraud at every budget, %s, "
                   "%d² | %s | shown |\n",
                bench_scene_names[sc], p->path_size, v);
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
        fprintf(f, "\n## Speed against error: %s scene, %d² (%s path)\n\n", bench_scene_names[sc],
                p->path_size, def);
        fprintf(f, "| method | shading | depth | triangles | build ms | frame ms | Mtris/s | "
                   "radial err | normal err deg | RMSE | interior RMSE | interior max | "
                   "silhouette px | silhouette dist px |\n"
                   "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (size_t i = 0; i < rs->n; i++) {
            const row *r = &rs->v[i];
            if (r->size != p->path_size || strcmp(r->scene, bench_scene_names[sc]) ||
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
