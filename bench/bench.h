/*
 * bench.h - what the modules of shading-bench share (private to bench/):
 * the plan of a run, the rows of results and the figures of the targets,
 * the drawable a timed frame draws, and each module's entry points.
 *
 *   bench_main.c     the command line and the run, in its order
 *   bench_draw.c     drawing a drawable, timing drawables in turns, the rotations
 *   bench_grid.c     the speed-against-error grid, the adaptive curve, the rows
 *   bench_paths.c    the draw paths, the work left out, build against memset,
 *                    glibc's malloc thresholds
 *   bench_targets.c  the targets, the first frames and faceted copy in child processes
 *   bench_report.c   the Markdown report and the CSV
 *   bench_plot.c     the Pareto plot (gnuplot)
 *   bench_measure.c  --measure: short focused runs
 *   bench_pixel.c    --measure pixel: the per-pixel views computed every frame
 */
#ifndef SHADING_BENCH_H
#define SHADING_BENCH_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "bench_util.h"
#include "core/state/depth_auto.h"
#include "core/image/golden.h"
#include "platform/headless.h"
#include "gl/lab_frame.h"
#include "core/geom/mesh.h"
#include "core/geom/mesh_cache.h"
#include "core/geom/mesh_adaptive.h"
#include "gl/mesh_draw.h"
#include "gl/readback.h"
#include "gl/render.h"
#include "core/scene/scene.h"
#include "core/state/state.h"
#include "core/light/reference.h"

#define MAX_DEPTH 8
#define MAX_ROT 8
#define N_SCENES 2

/* bench_grid.c: the scenes of the grid, the adaptive curve's tolerances. */
extern const char *const bench_scene_names[N_SCENES];
extern const double bench_adaptive_tols[];
extern const size_t bench_n_adaptive_tols;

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

/* One piece of work the lab leaves out, timed with it and without (bench_paths.c). */
typedef struct saving {
    char what[64];
    int depth;
    double with_ms, without_ms; /* with the work done, and left out */
    char pixels[64];            /* what leaving it out does to the image */
} saving;

/* The mesh build against a memset of its bytes (bench_paths.c). */
typedef struct build_vs_memset {
    int depth;
    size_t bytes;
    double build_ms, memset_ms, memset_warm_ms;
} build_vs_memset;

/* --depth auto against the measured cheapest depth (bench_grid.c). */
typedef struct auto_check {
    const char *scene;
    int size;
    int chosen, cheapest;  /* cheapest: measured, -1 if none meets */
    double chosen_ms, cheapest_ms;
    bool chosen_meets;
    char reason[SL_AUTO_REASON_MAX];
} auto_check;

/* glibc hands big blocks back to the kernel when they are freed (mmap
 * threshold, heap trimming), so a buffer Mesa allocates every frame is
 * faulted in and zeroed again every frame.  Raising both thresholds keeps
 * the memory: measured last, since the setting is the process's. */
typedef struct malloc_probe {
    int depth;
    double before[3], after[3]; /* immediate, default, default+cull */
} malloc_probe;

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
    /* The lab's own adaptive frame (--subdivision adaptive: render.h picks
     * its tolerance per view), timed in turns with the two above. */
    double lab_adapt_ms[N_SCENES], lab_adapt_tol[N_SCENES], lab_adapt_rmse[N_SCENES];
    uint64_t lab_adapt_tris[N_SCENES];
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

/* Everything one run measured, for the report. */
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

/* --- bench_draw.c -------------------------------------------------------- */

#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
void bench_progress(const char *fmt, ...);
void bench_adaptive_free(adaptive *a);
bool bench_adaptive_update(drawable *d, char *err, size_t errlen);
bool bench_draw_once(drawable *d, char *err, size_t errlen);
bool bench_time_frames_n(drawable *ds, int n, const plan *p, double *out_ms, char *err,
                         size_t errlen);
bool bench_time_frames(drawable *d, const plan *p, double *out_ms, char *err, size_t errlen);
void bench_rotation(int k, float *rx, float *ry);

/* --- bench_grid.c -------------------------------------------------------- */

bool bench_push(rows *rs, const row *r);
bool bench_measure_geometry(const plan *p, geometry geo[2][MAX_DEPTH + 1], char *err,
                            size_t errlen);
bool bench_timed_config(const plan *p, int size, int scene);
bool bench_run_grid(const plan *p, sl_headless *ctx, sl_renderer *r, int size,
                    geometry geo[2][MAX_DEPTH + 1], rows *out, char *err, size_t errlen);
int bench_row_order(const void *pa, const void *pb);
const row *bench_find_row(const rows *rs, bool paths, const char *method, bool faceted, int depth,
                          int size, const char *scene, const char *path);
const row *bench_find_adaptive(const rows *rs, const char *scene, int size, double tol);
bool bench_meets_bound(const row *r);
void bench_check_auto(const plan *p, const rows *rs, auto_check *out, int *n);

/* --- bench_paths.c ------------------------------------------------------- */

bool bench_run_paths(const plan *p, sl_headless *ctx, sl_renderer *r, rows *out, char *err,
                     size_t errlen);
bool bench_run_left_out(const plan *p, sl_headless *ctx, sl_renderer *r, saving *out, int *n,
                        char *err, size_t errlen);
bool bench_measure_build(int depth, build_vs_memset *out, char *err, size_t errlen);
bool bench_run_malloc_probe(const plan *p, malloc_probe *mp, build_vs_memset *build, char *err,
                            size_t errlen);

/* --- bench_targets.c ----------------------------------------------------- */

bool bench_measure_facet_build(int depth, bool fresh, int rounds, facet_build *out, char *err,
                               size_t errlen);
bool bench_time_first_frame(const sl_frame *before, const sl_frame *after, int size, double *ms,
                            first_split *split, char *err, size_t errlen);
bool bench_run_targets(const plan *p, sl_headless *ctx, sl_renderer *r, const rows *rs,
                       targets *t, char *err, size_t errlen);
bool bench_measure_first_frames_own(const plan *p, first_frames *out, char *err, size_t errlen);
bool bench_run_view_targets(const plan *p, targets *t, char *err, size_t errlen);

/* --- bench_report.c, bench_plot.c ---------------------------------------- */

bool bench_write_csv(const char *path, const rows *rs);
void bench_write_md(FILE *f, const plan *p, const results *res);
bool bench_write_plot(const char *dir, const plan *p, const rows *rs, char *err, size_t errlen);

/* --- bench_measure.c ----------------------------------------------------- */

/* --measure WHAT: the exit status (2: WHAT is unknown). */
int bench_run_measure(const char *what);
/* bench_pixel.c: --measure pixel, Markdown on stdout. */
bool bench_measure_pixel(char *err, size_t errlen);
/* --measure reference@WxH or error@WxH: that view alone, for perf. */
bool bench_measure_pixel_alone(const char *what, char *err, size_t errlen);

#endif
