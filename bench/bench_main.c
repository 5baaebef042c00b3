/*
 * bench_main.c - shading-bench: speed against error.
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
 *
 * This file is the command line and the run, in its order; the
 * measurements and the report are in the modules bench.h lists.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "bench.h"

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
            "  --measure cull|views|paths|pixel\n"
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
        return bench_run_measure(measure);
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
    if (!bench_measure_first_frames_own(&p, &res.t.first_own, err, sizeof err)) {
        fprintf(stderr, "shading-bench: %s\n", err);
        return 1;
    }
    res.t.facet_depth = MAX_DEPTH;
    if (!bench_measure_facet_build(MAX_DEPTH, true, p.quick ? 3 : 7, &res.t.facet_fresh, err,
                                   sizeof err) ||
        !bench_measure_facet_build(MAX_DEPTH, false, p.quick ? 3 : 7, &res.t.facet_kept, err,
                                   sizeof err) ||
        !bench_measure_geometry(&p, geo, err, sizeof err) ||
        !bench_measure_build(MAX_DEPTH, &res.build, err, sizeof err)) {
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
        bool ok = bench_run_grid(&p, ctx, r, size, geo, &res.rows, err, sizeof err);
        if (ok && size == p.path_size)
            ok = bench_run_targets(&p, ctx, r, &res.rows, &res.t, err, sizeof err) &&
                 (p.targets_only ||
                  (bench_run_paths(&p, ctx, r, &res.rows, err, sizeof err) &&
                   bench_run_left_out(&p, ctx, r, res.left_out, &res.n_left_out, err, sizeof err)));
        sl_renderer_destroy(r, true);
        sl_headless_destroy(ctx);
        if (!ok) {
            fprintf(stderr, "shading-bench: %s\n", err);
            return 1;
        }
        bench_progress("size %d done, %.0f s so far", size, (sl_now_ms() - t_start) * 1e-3);
    }
    if (!bench_run_view_targets(&p, &res.t, err, sizeof err) ||
        (!p.targets_only &&
         !bench_run_malloc_probe(&p, &res.probe, &res.build_tuned, err, sizeof err))) {
        fprintf(stderr, "shading-bench: %s\n", err);
        return 1;
    }
    qsort(res.rows.v, res.rows.n, sizeof *res.rows.v, bench_row_order);
    load_average(res.load_end, sizeof res.load_end);
    res.seconds = (sl_now_ms() - t_start) * 1e-3;
    bench_check_auto(&p, &res.rows, res.autos, &res.n_autos);

    bench_write_md(stdout, &p, &res);
    if (out_dir) {
        char path[4096];
        snprintf(path, sizeof path, "%s/speed-vs-error.csv", out_dir);
        if (!bench_write_csv(path, &res.rows)) {
            fprintf(stderr, "shading-bench: cannot write %s: %s\n", path, strerror(errno));
            return 1;
        }
        snprintf(path, sizeof path, "%s/speed-vs-error.md", out_dir);
        FILE *f = fopen(path, "w");
        if (!f) {
            fprintf(stderr, "shading-bench: cannot write %s: %s\n", path, strerror(errno));
            return 1;
        }
        bench_write_md(f, &p, &res);
        if (fclose(f) != 0) {
            fprintf(stderr, "shading-bench: cannot write %s\n", path);
            return 1;
        }
        if (!p.targets_only && !bench_write_plot(out_dir, &p, &res.rows, err, sizeof err)) {
            fprintf(stderr, "shading-bench: %s\n", err);
            return 1;
        }
        bench_progress("wrote %s/speed-vs-error.{csv,md,png}", out_dir);
    }
    bench_progress("done in %.0f s", (sl_now_ms() - t_start) * 1e-3);
    free(res.rows.v);
    return 0;
}
