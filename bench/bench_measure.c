/*
 * bench_measure.c - --measure cull|views|paths: short focused runs (pixel:
 * bench_pixel.c).
 */
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

#include "bench.h"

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
    bench_rotation(0, &f.rot_x, &f.rot_y);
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
        sl_scene_preset(bench_scene_names[sc], &s);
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
        printf("| %s | %d | %.2f | %.2f | %.2fx | %.2f | %.2fx | %.2f |\n", bench_scene_names[sc],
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
                if (!bench_time_first_frame(&before, &fs[pa], size, &t[k], NULL, err, errlen))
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

int bench_run_measure(const char *what)
{
    char err[512];
    const bool views = strcmp(what, "views") == 0;
    if (strchr(what, '@')) {
        if (!bench_measure_pixel_alone(what, err, sizeof err)) {
            fprintf(stderr, "shading-bench: %s\n", err);
            return 2;
        }
        return 0;
    }
    if (!views && strcmp(what, "cull") != 0 && strcmp(what, "paths") != 0 &&
        strcmp(what, "pixel") != 0) {
        fprintf(stderr, "shading-bench: --measure '%.40s' is unknown: expected cull, views, "
                        "paths or pixel\n",
                what);
        return 2;
    }
    if (strcmp(what, "pixel") == 0) {
        /* Contexts of its own, one per size. */
        if (!bench_measure_pixel(err, sizeof err)) {
            fprintf(stderr, "shading-bench: %s\n", err);
            return 1;
        }
        return 0;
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
