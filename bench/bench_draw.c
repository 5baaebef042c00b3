/*
 * bench_draw.c - what a timed or measured frame draws and how frames are timed:
 * drawables (the renderer's icosphere, a mesh of the bench's own or the
 * adaptive mesh, rebuilt when the view changes), timed in turns so a
 * burst of load falls on all alike; the rotations the images are measured
 * at; the progress lines on stderr.
 */
#include <GL/gl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#include "bench.h"

#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
void bench_progress(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("bench: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

void bench_adaptive_free(adaptive *a)
{
    sl_gl_mesh_release(&a->gl);
    sl_mesh_free(&a->mesh);
    a->built = false;
}

/* The adaptive mesh for d's frame and size, built when the view changed. */
bool bench_adaptive_update(drawable *d, char *err, size_t errlen)
{
    adaptive *a = d->ad;
    if (a->built && a->rx == d->f.rot_x && a->ry == d->f.rot_y)
        return true;
    bench_adaptive_free(a);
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

bool bench_draw_once(drawable *d, char *err, size_t errlen)
{
    bool ok;
    if (d->ad)
        ok = bench_adaptive_update(d, err, errlen) &&
             sl_render_mesh(&d->f, &d->ad->mesh, &d->ad->gl, 0, 0, d->size, d->size, err, errlen);
    else if (d->mesh)
        ok = sl_render_mesh(&d->f, d->mesh, d->gl, 0, 0, d->size, d->size, err, errlen);
    else if (d->f.view != SL_VIEW_GEOMETRY || d->f.adaptive)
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
bool bench_time_frames_n(drawable *ds, int n, const plan *p, double *out_ms, char *err,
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
        if (!bench_draw_once(&ds[i], err, errlen))
            return false;
    for (int k = 0; k < reps; k++) {
        for (int i = 0; i < n; i++) {
            double t0 = sl_now_ms(), t1;
            long frames = 0;
            do {
                if (!bench_draw_once(&ds[i], err, errlen))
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

bool bench_time_frames(drawable *d, const plan *p, double *out_ms, char *err, size_t errlen)
{
    return bench_time_frames_n(d, 1, p, out_ms, err, errlen);
}

void bench_rotation(int k, float *rx, float *ry)
{
    /* Irregular steps, so no rotation lines an edge up with the pixel grid
     * more than another. */
    *rx = (float)fmod(11.0 + 37.0 * k, 360.0);
    *ry = (float)fmod(23.0 + 53.0 * k, 360.0);
}
