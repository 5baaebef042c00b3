/*
 * bench_pixel.c - --measure pixel: the per-pixel views computed anew in
 * every frame (a new rotation each time, so the views' cache never holds
 * one) against the depth-4 Gouraud frame, at the window's 600x600 and a
 * projector's 1280x960, the three timed in turns (docs/bench.md).
 */
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench.h"
#include "gl/gl_entry.h"
#include "gl/pixel_views.h"

enum { PIXEL_VIEWS = 3, PIXEL_REPS = 7 };
#define PIXEL_MIN_MS 300.0

static const char *const pixel_view_names[PIXEL_VIEWS] = {"subdivide d4", "reference", "error"};

/* A rotation no frame of the run has had: the step is a quarter degree
 * and the count never repeats. */
static void next_rotation(sl_frame *f, long *turn)
{
    f->rot_y += 0.25f * (float)(++*turn % 1400);
    f->rot_x += 0.25f * (float)(*turn / 1400);
}

/* One frame of view f at the next rotation. */
static bool pixel_frame(sl_renderer *r, sl_frame f, long *turn, int w, int h, char *err,
                        size_t errlen)
{
    next_rotation(&f, turn);
    bool ok = sl_render_view(r, &f, 0, 0, w, h, err, errlen);
    glFinish();
    return ok;
}

/* The GL work of an error frame and none of the lab's arithmetic: the
 * geometry frame, the read-back of the rectangle it can cover (colour and
 * depth, as pixel_views.c reads them) and one glDrawPixels of that
 * rectangle over it, as the heat map is drawn.  No speed of the
 * reference, the pass or the copies can take the error frame below this
 * on the same GL. */
typedef struct gl_floor {
    sl_view_part q;
    uint8_t *rgb, *cov, *rgba;
} gl_floor;

static bool gl_floor_init(gl_floor *fl, const sl_frame *f, int w, int h, char *err,
                          size_t errlen)
{
    memset(fl, 0, sizeof *fl);
    uint8_t *ref_cov = malloc((size_t)w * (size_t)h);
    sl_image ref = {0};
    bool ok = ref_cov && sl_reference_image_rows(f->scene, &f->camera, f->rot_x, f->rot_y, w, h,
                                                 NULL, true, &ref, ref_cov, err, errlen);
    if (ok) {
        fl->q = sl_pixel_view_coverable(ref_cov, w, h);
        const size_t n = (size_t)(fl->q.w > 0 ? fl->q.w : 1) * (size_t)(fl->q.h > 0 ? fl->q.h : 1);
        fl->rgb = malloc(3 * n);
        fl->cov = malloc(n);
        fl->rgba = calloc(4 * n, 1);
        ok = fl->rgb && fl->cov && fl->rgba;
        if (!ok)
            snprintf(err, errlen, "out of memory");
    } else if (!ref_cov) {
        snprintf(err, errlen, "out of memory");
    }
    sl_image_free(&ref);
    free(ref_cov);
    return ok;
}

static void gl_floor_free(gl_floor *fl)
{
    free(fl->rgb);
    free(fl->cov);
    free(fl->rgba);
}

static bool gl_floor_frame(sl_renderer *r, sl_frame f, long *turn, int w, int h,
                           const gl_floor *fl, char *err, size_t errlen)
{
    next_rotation(&f, turn);
    sl_frame g = f;
    g.view = SL_VIEW_GEOMETRY;
    g.gizmo = false;
    const sl_view_part q = fl->q;
    bool ok = sl_render(r, &g, 0, 0, w, h, err, errlen);
    glFlush();
    ok = ok && (q.w < 1 || q.h < 1 ||
                (sl_read_rgb_gl_rows(q.x, q.y, q.w, q.h, fl->rgb, (size_t)q.w, err, errlen) &&
                 sl_read_coverage_gl_rows(q.x, q.y, q.w, q.h, fl->cov, (size_t)q.w, err,
                                          errlen)));
    if (ok && q.w > 0 && q.h > 0) {
        sl_render_begin_over(&f, 0, 0, w, h);
        glDisable(GL_LIGHTING);
        glDisable(GL_DEPTH_TEST);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        sl_gl_window_pos(q.x, q.y);
        glDrawPixels(q.w, q.h, GL_RGBA, GL_UNSIGNED_BYTE, fl->rgba);
        sl_render_end();
    }
    glFinish();
    return ok;
}

/* The threads the renderer's reference runs on (view_cache.h's pool). */
static int pixel_threads(void)
{
    sl_row_pool *p = sl_row_pool_create(0);
    int n = sl_row_pool_threads(p);
    sl_row_pool_destroy(p);
    return n;
}

static void load_average(double load[3])
{
    load[0] = load[1] = load[2] = 0.0;
    FILE *f = fopen("/proc/loadavg", "r");
    if (!f)
        return;
    if (fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3)
        load[0] = load[1] = load[2] = 0.0;
    fclose(f);
}

/* The three frames of one scene at w x h and the error frame's GL alone
 * (ms[PIXEL_VIEWS]): the median over PIXEL_REPS repeats (each at least
 * PIXEL_MIN_MS, the four in turns) of the mean frame time, into ms. */
static bool pixel_row(const char *scene_name, int w, int h, double ms[PIXEL_VIEWS + 1],
                      char *renderer, size_t renderer_len, char *err, size_t errlen)
{
    static sl_lab labs[PIXEL_VIEWS];
    static const sl_mode modes[PIXEL_VIEWS] = {SL_MODE_SUBDIVIDE, SL_MODE_REFERENCE,
                                               SL_MODE_ERROR};
    sl_headless *ctx = sl_headless_create(w, h, err, errlen);
    sl_renderer *r = ctx ? sl_renderer_create() : NULL;
    if (!r) {
        if (ctx)
            snprintf(err, errlen, "out of memory");
        sl_headless_destroy(ctx);
        return false;
    }
    sl_scene scene;
    sl_scene_preset(scene_name, &scene);
    sl_frame fs[PIXEL_VIEWS];
    for (int i = 0; i < PIXEL_VIEWS; i++) {
        sl_lab_init(&labs[i]);
        sl_lab_set_scene(&labs[i], &scene);
        labs[i].s.mode = modes[i];
        labs[i].s.depth = 4;
        bench_rotation(0, &labs[i].s.rot_x, &labs[i].s.rot_y);
        fs[i] = sl_frame_for(&labs[i], modes[i]);
    }
    double t[PIXEL_VIEWS + 1][PIXEL_REPS];
    long turn = 0;
    gl_floor fl;
    bool ok = gl_floor_init(&fl, &fs[2], w, h, err, errlen);
    /* warm-up: lists, buffers, the pool */
    for (int i = 0; i <= PIXEL_VIEWS && ok; i++)
        ok = i < PIXEL_VIEWS ? pixel_frame(r, fs[i], &turn, w, h, err, errlen)
                             : gl_floor_frame(r, fs[2], &turn, w, h, &fl, err, errlen);
    for (int k = 0; k < PIXEL_REPS && ok; k++)
        for (int i = 0; i <= PIXEL_VIEWS && ok; i++) {
            double t0 = sl_now_ms(), t1;
            long frames = 0;
            do {
                ok = i < PIXEL_VIEWS ? pixel_frame(r, fs[i], &turn, w, h, err, errlen)
                                     : gl_floor_frame(r, fs[2], &turn, w, h, &fl, err, errlen);
                frames++;
                t1 = sl_now_ms();
            } while (ok && t1 - t0 < PIXEL_MIN_MS);
            t[i][k] = (t1 - t0) / (double)frames;
        }
    gl_floor_free(&fl);
    snprintf(renderer, renderer_len, "%s", sl_gl_renderer());
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    for (int i = 0; i <= PIXEL_VIEWS && ok; i++)
        ms[i] = sl_bench_median(t[i], PIXEL_REPS);
    return ok;
}

/* One view alone for perf (--measure VIEW@WxH[:SCENE]): frames at new
 * rotations for about five seconds, the mean printed. */
static bool pixel_alone(int view, int w, int h, const char *scene_name, char *err, size_t errlen)
{
    static sl_lab lab;
    static const sl_mode modes[PIXEL_VIEWS] = {SL_MODE_SUBDIVIDE, SL_MODE_REFERENCE,
                                               SL_MODE_ERROR};
    sl_headless *ctx = sl_headless_create(w, h, err, errlen);
    sl_renderer *r = ctx ? sl_renderer_create() : NULL;
    if (!r) {
        if (ctx)
            snprintf(err, errlen, "out of memory");
        sl_headless_destroy(ctx);
        return false;
    }
    sl_scene scene;
    sl_scene_preset(scene_name, &scene);
    sl_lab_init(&lab);
    sl_lab_set_scene(&lab, &scene);
    lab.s.mode = modes[view];
    lab.s.depth = 4;
    bench_rotation(0, &lab.s.rot_x, &lab.s.rot_y);
    sl_frame f = sl_frame_for(&lab, modes[view]);
    long turn = 0, frames = 0;
    bool ok = pixel_frame(r, f, &turn, w, h, err, errlen);
    struct timespec c0, c1;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
    double t0 = sl_now_ms(), t1 = t0;
    while (ok && t1 - t0 < 5000.0) {
        ok = pixel_frame(r, f, &turn, w, h, err, errlen);
        frames++;
        t1 = sl_now_ms();
    }
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    double cpu = (double)(c1.tv_sec - c0.tv_sec) * 1e3 + (double)(c1.tv_nsec - c0.tv_nsec) / 1e6;
    /* The process's CPU time (every thread, Mesa's too) says what the
     * frame costs when the machine is shared; the wall time what it took. */
    if (ok)
        printf("%s %s %dx%d: %.2f ms per frame, %.2f ms of CPU (%ld frames, %s)\n",
               scene_name, pixel_view_names[view], w, h, (t1 - t0) / (double)frames, cpu / (double)frames,
               frames, sl_gl_renderer());
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    return ok;
}

bool bench_measure_pixel_alone(const char *what, char *err, size_t errlen)
{
    int w = 0, h = 0, view = strncmp(what, "reference@", 10) == 0 ? 1
                             : strncmp(what, "error@", 6) == 0    ? 2
                             : strncmp(what, "d4@", 3) == 0       ? 0
                                                                  : -1;
    const char *at = strchr(what, '@');
    const char *colon = at ? strchr(at, ':') : NULL;
    char end = 0, scene_name[64] = "lecture";
    sl_scene probe;
    bool scene_ok = !colon || (strlen(colon + 1) < sizeof scene_name &&
                               sl_scene_preset(colon + 1, &probe));
    if (colon && scene_ok)
        snprintf(scene_name, sizeof scene_name, "%s", colon + 1);
    if (view < 0 || !at || !scene_ok ||
        sscanf(at + 1, colon ? "%dx%d:" : "%dx%d%c", &w, &h, &end) != 2 || w < 1 || h < 1 ||
        w > 4096 || h > 4096) {
        snprintf(err, errlen, "--measure '%.40s': expected d4@WxH, reference@WxH or error@WxH, "
                              "sizes 1 to 4096, then :SCENE for a preset other than lecture",
                 what);
        return false;
    }
    return pixel_alone(view, w, h, scene_name, err, errlen);
}

bool bench_measure_pixel(char *err, size_t errlen)
{
    static const int sizes[][2] = {{600, 600}, {1280, 960}};
    char renderer[128] = "unknown";
    double load[3];
    load_average(load);
    printf("## Per-pixel views computed every frame against the depth-4 frame (ms per frame; "
           "load average %.2f %.2f %.2f at the start)\n\n",
           load[0], load[1], load[2]);
    printf("| scene | size | %s | %s | ratio | %s | ratio | error frame's GL alone | ratio "
           "|\n|---|---|---|---|---|---|---|---|---|\n",
           pixel_view_names[0], pixel_view_names[1], pixel_view_names[2]);
    for (int sc = 0; sc < N_SCENES; sc++)
        for (size_t si = 0; si < sizeof sizes / sizeof sizes[0]; si++) {
            double ms[PIXEL_VIEWS + 1];
            if (!pixel_row(bench_scene_names[sc], sizes[si][0], sizes[si][1], ms, renderer,
                           sizeof renderer, err, errlen))
                return false;
            printf("| %s | %dx%d | %.2f | %.2f | %.2fx | %.2f | %.2fx | %.2f | %.2fx |\n",
                   bench_scene_names[sc], sizes[si][0], sizes[si][1], ms[0], ms[1], ms[1] / ms[0],
                   ms[2], ms[2] / ms[0], ms[3], ms[3] / ms[0]);
            fflush(stdout);
        }
    load_average(load);
    printf("\nLoad average at the end: %.2f %.2f %.2f; %s; the reference on %d threads.  "
           "Each view drawn at a new rotation in every frame; the four timed in turns, %d "
           "repeats of at least %.0f ms each, the median.  The error frame's GL alone: its "
           "geometry frame, the read-back of the rectangle the geometry can cover (colour and "
           "depth) and one glDrawPixels of that rectangle, with none of the lab's own work "
           "(the reference, the pass, the copies): the least any speed of that work could "
           "bring the error frame to.\n\n",
           load[0], load[1], load[2], renderer, pixel_threads(), (int)PIXEL_REPS, PIXEL_MIN_MS);
    return true;
}
