/*
 * bench_plot.c - the Pareto plot, DIR/speed-vs-error.png: its data file and
 * gnuplot script, and gnuplot run on them.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"

/* Writes the data files and script of the Pareto plot and runs gnuplot. */
bool bench_write_plot(const char *dir, const plan *p, const rows *rs, char *err, size_t errlen)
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
                fprintf(f, "# %s %s %s\n", bench_scene_names[sc], mi ? "uvsphere" : "icosphere",
                        fa ? "flat" : "gouraud");
                for (int d = 0; d <= p->max_depth; d++) {
                    const row *r = bench_find_row(rs, false, mi ? "uvsphere" : "icosphere",
                                                  fa == 1, d, p->path_size, bench_scene_names[sc],
                                                  path_name);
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
        fprintf(f, "# %s adaptive gouraud\n", bench_scene_names[sc]);
        for (size_t ti = 0; ti < bench_n_adaptive_tols; ti++) {
            const row *r = bench_find_adaptive(rs, bench_scene_names[sc], p->path_size,
                                               bench_adaptive_tols[ti]);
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
    const int cols = bench_timed_config(p, p->path_size, 1) ? 2 : 1;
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
            if (!bench_timed_config(p, p->path_size, sc))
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
                    bench_scene_names[sc], p->path_size, p->path_size,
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
