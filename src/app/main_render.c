/*
 * main_render.c - shading-render: the lab's state, headless, into a PNG.
 *
 * Init (flags, context) / Render / Output / De-init.  The GL frame itself
 * is render.c's; this file only sets up OSMesa, times, reads back and
 * writes.  Exit: 0 done, 1 runtime failure, 2 bad usage or input.
 */
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "core/formats/cli.h"
#include "core/formats/cli_usage.h"
#include "gl/exercise_view.h"
#include "core/image/file_write.h"
#include "core/codegen/glcalls.h"
#include "core/image/golden.h"
#include "platform/headless.h"
#include "core/image/image.h"
#include "gl/lab_frame.h"
#include "core/geom/mesh.h"
#include "gl/pixel_views.h"
#include "gl/plate_draw.h"
#include "core/scene/materials.h"
#include "core/image/png.h"
#include "gl/readback.h"
#include "core/light/reference.h"
#include "gl/render.h"
#include "gl/text.h"
#include "core/lab/tour.h"
#include "core/formats/state_file.h"
#include "core/codegen/export_c.h"

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* --tour FILE --all --out DIR: every step as a figure for slides, its
 * caption in a strip above the picture (--size), so that the caption
 * covers none of it.  The strip is as tall as the longest caption needs,
 * the same for every figure.  Each picture must be exactly --step N's
 * image, so strips and pictures are drawn apart and stacked here, and each
 * picture in a fresh context of its own size: with llvmpipe a viewport at
 * the foot of a taller drawable, and a context that had drawn a step with
 * a non-uniform glScalef, each moved one pixel by one level (the spot
 * step; the compare step).  Fresh contexts cost about a second: the 40
 * steps of tours/lecture10.ini at 512x512 took 3.2-3.5 s against 2.4-3.0 s
 * reusing one (two runs each, shared 2-core machine).  Then
 * DIR/captions.txt, a line per figure: "NAME<TAB>caption". */
static int render_tour_figures(sl_cli *cli)
{
    enum { PAD = 6, MAX_LINES = 32 };
    static const float backing[4] = {0.12f, 0.12f, 0.14f, 1.0f};
    static const float ink[3] = {0.95f, 0.95f, 0.9f};
    const sl_tour *t = cli->tour;
    const int w = cli->width, h = cli->height, count = sl_tour_count(t);
    char err[512];
    size_t cols = (size_t)(w > 2 * PAD + SL_HUD_CHAR_W ? (w - 2 * PAD) / SL_HUD_CHAR_W : 1);
    size_t starts[MAX_LINES], lens[MAX_LINES], lines = 1;
    for (int n = 1; n <= count; n++) {
        size_t k = sl_tour_wrap(sl_tour_step_caption(t, n), cols, starts, lens, MAX_LINES);
        lines = k > lines ? k : lines;
    }
    lines = lines < MAX_LINES ? lines : MAX_LINES;
    const int strip = 2 * PAD + (int)lines * SL_TEXT_LINE_H;
    if (!sl_image_size_ok(w, h + strip, err, sizeof err)) {
        fprintf(stderr, "shading-render: --size %dx%d and a %d-pixel caption strip: %s\n", w, h,
                strip, err);
        return 2;
    }
    struct stat st;
    if (stat(cli->out_dir, &st) == 0 ? !S_ISDIR(st.st_mode) : mkdir(cli->out_dir, 0777) != 0) {
        bool exists = stat(cli->out_dir, &st) == 0;
        fprintf(stderr, "shading-render: --out '%.200s' %s: expected a directory for the "
                        "figures\n",
                cli->out_dir, exists ? "is not a directory" : "cannot be made");
        return exists ? 2 : 1;
    }
    const size_t strip_bytes = (size_t)w * (size_t)strip * 3;
    const size_t pic_bytes = (size_t)w * (size_t)h * 3;
    uint8_t *strips = malloc((size_t)count * strip_bytes);
    char *captions = malloc((size_t)count * (SL_TOUR_LINE_MAX + 64));
    sl_image fig = {w, h + strip, malloc(strip_bytes + pic_bytes)}, img = {0};
    sl_headless *ctx = NULL;
    sl_renderer *r = NULL;
    int status = 1;
    if (!strips || !captions || !fig.pixels) {
        snprintf(err, sizeof err, "out of memory");
        goto done;
    }
    /* The captions. */
    if (!(ctx = sl_headless_create(w, strip, err, sizeof err)))
        goto done;
    size_t used = 0;
    for (int n = 1; n <= count; n++) {
        const char *caption = sl_tour_step_caption(t, n);
        sl_text_begin(w, strip);
        sl_text_panel(0, 0, w, strip, backing);
        size_t k = sl_tour_wrap(caption, cols, starts, lens, MAX_LINES);
        for (size_t i = 0; i < k && i < lines; i++) {
            char line[SL_TOUR_LINE_MAX];
            snprintf(line, sizeof line, "%.*s", (int)lens[i], caption + starts[i]);
            sl_text_draw(PAD, strip - PAD - (int)(i + 1) * SL_TEXT_LINE_H + SL_TEXT_DESCENT, line,
                         ink);
        }
        if (!sl_headless_read(ctx, &img, err, sizeof err))
            goto done;
        memcpy(strips + (size_t)(n - 1) * strip_bytes, img.pixels, strip_bytes);
        sl_image_free(&img);
        char name[64];
        sl_tour_figure_name(t, n, name, sizeof name);
        used += (size_t)snprintf(captions + used, SL_TOUR_LINE_MAX + 64, "%s\t%s\n", name, caption);
    }
    sl_headless_destroy(ctx);
    ctx = NULL;
    /* The pictures, each as --step N draws it, under its strip. */
    for (int n = 1; n <= count; n++) {
        char name[64], path[4096];
        sl_tour_figure_name(t, n, name, sizeof name);
        snprintf(path, sizeof path, "%s/%s", cli->out_dir, name);
        sl_tour_apply(t, n, &cli->lab);
        if (!(ctx = sl_headless_create(w, h, err, sizeof err)))
            goto done;
        if (!(r = sl_renderer_create())) {
            snprintf(err, sizeof err, "out of memory");
            goto done;
        }
        /* A step may show the material plate (tour.h's plate = true). */
        if (!(cli->lab.ov.plate ? sl_plate_draw(r, &cli->lab, w, h, 0, 1.0f, 0, NULL, err, sizeof err)
                                : sl_render_lab(r, &cli->lab, w, h, err, sizeof err)) ||
            !sl_headless_read(ctx, &img, err, sizeof err))
            goto done;
        sl_renderer_destroy(r, true);
        sl_headless_destroy(ctx);
        r = NULL;
        ctx = NULL;
        memcpy(fig.pixels, strips + (size_t)(n - 1) * strip_bytes, strip_bytes);
        memcpy(fig.pixels + strip_bytes, img.pixels, pic_bytes);
        sl_image_free(&img);
        if (!sl_png_write(path, &fig, err, sizeof err))
            goto done;
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/captions.txt", cli->out_dir);
    if (sl_write_bytes(path, captions, used, NULL, err, sizeof err))
        status = 0;
done:
    if (status)
        fprintf(stderr, "shading-render: %s\n", err);
    sl_image_free(&img);
    sl_image_free(&fig);
    free(strips);
    free(captions);
    sl_renderer_destroy(r, ctx != NULL);
    sl_headless_destroy(ctx);
    return status;
}

/* --exercise FILE --check STATE.ini: the saved state against each
 * exercise's target, both drawn at the exercise's size whatever size the
 * state names (exercise_view.h), a line each ending in the reason when it
 * does not pass.  0 when the state passes exercise --step N, or without
 * --step the one the state names (its line says "named_by=state"), or any
 * when it names none; 1 when it does not (or drawing failed). */
static int grade_exercises(sl_cli *cli)
{
    const int count = sl_exercises_count(cli->exercises);
    const int one = cli->exercise_step ? cli->exercise_step : cli->check_named;
    const bool named = !cli->exercise_step && cli->check_named;
    const int first = one ? one : 1;
    const int last = one ? one : count;
    int w = 1, h = 1;
    for (int n = first; n <= last; n++) {
        const sl_exercise *e = sl_exercise_at(cli->exercises, n);
        w = e->width > w ? e->width : w;
        h = e->height > h ? e->height : h;
    }
    char err[512], line[256];
    sl_headless *ctx = sl_headless_create(w, h, err, sizeof err);
    sl_renderer *r = ctx ? sl_renderer_create() : NULL;
    bool passed = false, ok = r != NULL;
    if (ctx && !r)
        snprintf(err, sizeof err, "out of memory");
    for (int n = first; ok && n <= last; n++) {
        const sl_exercise *e = sl_exercise_at(cli->exercises, n);
        sl_exercise_match m;
        ok = sl_exercise_grade(r, e, &cli->check, e->width, e->height, &m, err, sizeof err);
        if (ok)
            printf("%s%s%s%s\n", sl_exercise_check_line(e, &m, line, sizeof line),
                   named ? " named_by=state" : "", m.pass ? "" : " reason=", m.reason);
        passed = passed || (ok && m.pass);
    }
    if (!ok)
        fprintf(stderr, "shading-render: %s\n", err);
    sl_renderer_destroy(r, ctx != NULL);
    sl_headless_destroy(ctx);
    return ok && passed ? 0 : 1;
}

/* Every path out of run returns to main, which frees what the command
 * line loaded (a tour, exercises): an early exit leaked them (LeakSanitizer
 * on --exercise --save-state). */
static int run(int argc, char **argv, sl_cli *c)
{
    char err[512];

    /* --- Init --- */
    if (!sl_cli_parse(argc, argv, SL_FRONT_RENDER, c, err, sizeof err)) {
        fprintf(stderr, "shading-render: %s\n", err);
        return 2;
    }
    if (c->help) {
        sl_cli_usage(stdout, SL_FRONT_RENDER);
        return 0;
    }
    if (c->version) {
        printf("shading-render %s\n", SHADING_VERSION);
        return 0;
    }
    if (c->tour_all) {
        int st = render_tour_figures(c);
        return st;
    }
    if (c->check_arg) {
        int st = grade_exercises(c);
        return st;
    }
    if (!c->output && !c->stats && !c->export_c && !c->save_state) {
        fprintf(stderr, "shading-render: nothing to do: expected -o FILE.png, --stats, --export-c "
                        "FILE.c or --save-state FILE.ini (see --help)\n");
        return 2;
    }
    /* "-" is standard output; two outputs there would interleave a PNG
     * with text. */
    const bool out_stdout = c->output && strcmp(c->output, "-") == 0;
    const bool export_stdout = c->export_c && strcmp(c->export_c, "-") == 0;
    if (out_stdout + export_stdout + c->stats > 1) {
        fprintf(stderr, "shading-render: %s and %s both write to standard output: expected at "
                        "most one of them there (write the other to a file)\n",
                out_stdout ? "-o -" : "--export-c -", c->stats ? "--stats" : "--export-c -");
        return 2;
    }
    /* An output that can never be written (a directory: exit 2) or not
     * here (a missing directory, a read-only file: exit 1) is refused
     * before the work, not after it (file_write.h). */
    const char *outputs[] = {c->output, c->export_c, c->save_state};
    for (size_t k = 0; k < sizeof outputs / sizeof outputs[0]; k++) {
        sl_write_fail wf;
        if (outputs[k] && !sl_write_check(outputs[k], &wf, err, sizeof err)) {
            fprintf(stderr, "shading-render: %s\n", err);
            return sl_write_exit_status(wf);
        }
    }
    /* --save-state needs no context either: the state as a scene file
     * (state_file.h), after the flags and --keys. */
    if (c->save_state) {
        sl_write_fail wf;
        if (!sl_state_save(c->save_state, &c->lab, c->width, c->height, &wf, err, sizeof err)) {
            fprintf(stderr, "shading-render: %s\n", err);
            return sl_write_exit_status(wf);
        }
        if (!c->output && !c->stats && !c->export_c)
            return 0;
    }
    /* --export-c needs no context: the program is text (export_c.c),
     * drawn the way the immediate path draws. */
    if (c->export_c) {
        char origin[400];
        size_t n = 0;
        origin[0] = '\0';
        for (int i = 0; i < argc && n < sizeof origin; i++)
            n += (size_t)snprintf(origin + n, sizeof origin - n, "%s%s", i ? " " : "", argv[i]);
        sl_frame ef = sl_frame_for(&c->lab, c->lab.s.mode);
        ef.path = SL_DRAW_IMMEDIATE;
        if (ef.view != SL_VIEW_GEOMETRY) {
            /* Those views are computed per pixel (reference.c), not by GL's
             * lighting: no legacy GL program draws them. */
            fprintf(stderr, "shading-render: --export-c with --mode %s: expected --mode flat, "
                            "interpolate or subdivide (the %s view is computed per pixel, not "
                            "with GL calls)\n",
                    sl_mode_name(c->lab.s.mode), sl_mode_name(c->lab.s.mode));
            return 2;
        }
        /* The exported program is the slides' recursion on the icosahedron,
         * with the mode's normals: it has no other solid, no bisection
         * alone, no centres or angle bisectors (slide 61) and no averaged
         * normals (mesh_variants.h). */
        if (ef.adaptive ||
            sl_frame_mesh_kind(&ef) != (ef.faceted ? SL_MESH_FACETED : SL_MESH_SMOOTH)) {
            fprintf(stderr, "shading-render: --export-c with --normals %s --solid %s "
                            "--subdivision %s: expected the lecture's mesh (--normals mode, "
                            "--solid icosahedron, --subdivision push), the one the exported "
                            "recursion draws\n",
                    sl_normals_name(c->lab.s.normals), sl_solid_name(c->lab.s.solid),
                    sl_subdivision_name(c->lab.s.subdivision));
            return 2;
        }
        if (!sl_export_c_write(c->export_c, &ef, c->width, c->height, origin, err, sizeof err)) {
            fprintf(stderr, "shading-render: %s\n", err);
            return 1;
        }
        if (!c->output && !c->stats)
            return 0;
    }

    sl_headless *ctx = sl_headless_create(c->width, c->height, err, sizeof err);
    if (!ctx) {
        fprintf(stderr, "shading-render: %s\n", err);
        return 1;
    }
    sl_renderer *r = sl_renderer_create();
    if (!r) {
        fprintf(stderr, "shading-render: out of memory\n");
        sl_headless_destroy(ctx);
        return 1;
    }
    int status = 0;
    sl_image img = {0};
    double *times = NULL;
    sl_frame frame = sl_frame_for(&c->lab, c->lab.s.mode);

    /* Build the mesh before timing frames, so build_ms and render_ms
     * measure one thing each (the immediate path recurses instead). */
    sl_mesh_kind kind = sl_frame_mesh_kind(&frame);
    double build_ms = 0.0;
    if (!frame.adaptive && (frame.path != SL_DRAW_IMMEDIATE || !sl_frame_is_lecture_mesh(&frame))) {
        sl_mesh_cache *mc = sl_renderer_meshes(r);
        if (!sl_mesh_cache_get(mc, kind, frame.depth, NULL, err, sizeof err)) {
            fprintf(stderr, "shading-render: %s\n", err);
            status = 1;
            goto done;
        }
        /* A faceted or averaged mesh is derived from its smooth one (kinds
         * come in threes: mesh_cache.h), built in the same call. */
        int smooth = (int)kind / 3 * 3;
        build_ms = mc->build_ms[kind][frame.depth] +
                   ((int)kind != smooth ? mc->build_ms[smooth][frame.depth] : 0.0);
    }

    /* --- Render --- */
    times = malloc((size_t)c->frames * sizeof *times);
    if (!times) {
        fprintf(stderr, "shading-render: out of memory\n");
        status = 1;
        goto done;
    }
    double first_ms = 0.0;
    sl_plate_layout plate = {0};
    for (int i = 0; i < c->frames; i++) {
        double t0 = sl_now_ms();
        /* The lab's picture: one frame, or the compare view (--compare, c),
         * or the material plate (--materials, P). */
        if (!(c->lab.ov.plate ? sl_plate_draw(r, &c->lab, c->width, c->height, 0, 1.0f, 0, &plate, err,
                                               sizeof err)
                               : sl_render_lab(r, &c->lab, c->width, c->height, err, sizeof err))) {
            fprintf(stderr, "shading-render: %s\n", err);
            status = 1;
            goto done;
        }
        glFinish();
        times[i] = sl_now_ms() - t0;
        if (i == 0)
            first_ms = times[0];
    }
    /* The window turns the plate's pages with P; a picture is page 1. */
    if (plate.pages > 1)
        fprintf(stderr,
                "shading-render: note: at %dx%d the plate takes %d pages for whole names; "
                "this is page 1, %d of the %d materials (a larger --size holds them all)\n",
                c->width, c->height, plate.pages, plate.count, sl_material_count());

    qsort(times, (size_t)c->frames, sizeof *times, cmp_double);

    /* --- Output --- */
    if (!sl_headless_read(ctx, &img, err, sizeof err)) {
        fprintf(stderr, "shading-render: %s\n", err);
        status = 1;
        goto done;
    }
    if (c->output && !sl_png_write(c->output, &img, err, sizeof err)) {
        fprintf(stderr, "shading-render: %s\n", err);
        status = 1;
        goto done;
    }
    if (c->stats) {
        sl_frame_counts n = sl_frame_count(&frame);
        printf("mode=%s\n", sl_mode_name(c->lab.s.mode));
        /* The state's depth is what + and - change; the drawn depth is the
         * mesh this mode draws (0 in flat and interpolate, the fan has none). */
        printf("depth=%d\n", c->lab.s.depth);
        printf("depth_drawn=%d\n",
               c->lab.s.scene.object == SL_OBJECT_FAN ? 0 : frame.depth);
        printf("depth_reason=%s\n", c->depth_reason);
        if (frame.view != SL_VIEW_GEOMETRY)
            printf("compared=%s\n", sl_mode_name(sl_frame_compared(&c->lab)));
        if (frame.view != SL_VIEW_GEOMETRY && c->lab.s.line)
            printf("note=the %s view measures the filled geometry: polygon line applies to "
                   "geometry modes only\n",
                   sl_mode_name(c->lab.s.mode));
        printf("object=%s\n", c->lab.s.scene.object == SL_OBJECT_FAN ? "fan" : "sphere");
        /* The mesh: the state's choices, and the normals drawn (normals=
         * mode resolves to the mode's face or sphere). */
        printf("normals=%s\n", sl_normals_name(c->lab.s.normals));
        printf("normals_drawn=%s\n", sl_normals_name(sl_frame_normals(&frame)));
        printf("solid=%s\n", sl_solid_name(c->lab.s.solid));
        printf("subdivision=%s\n", sl_subdivision_name(c->lab.s.subdivision));
        /* The adaptive mesh is the view's: its counts are what was drawn. */
        sl_adaptive_info ai = sl_render_adaptive_info(r);
        if (frame.adaptive && ai.drawn) {
            n.triangles = ai.triangles;
            n.vertices = ai.vertices;
            n.gl_vertices = frame.path == SL_DRAW_IMMEDIATE ? 3 * n.triangles : n.vertices;
        }
        printf("triangles=%llu\n", (unsigned long long)n.triangles);
        printf("vertices=%llu\n", (unsigned long long)n.vertices);
        printf("gl_vertices=%llu\n", (unsigned long long)n.gl_vertices);
        if (frame.adaptive && ai.drawn) {
            printf("adaptive_tolerance=%g\n", ai.tolerance);
            printf("adaptive_interior_rmse=%.4f\n", ai.interior_rmse);
            printf("adaptive_deepest=%d\n", ai.deepest);
        }
        printf("polygon=%s\n", c->lab.s.line ? "line" : "fill");
        printf("rotate=%g,%g\n", (double)c->lab.s.rot_x, (double)c->lab.s.rot_y);
        printf("scene=%s\n", c->lab.s.scene.name);
        printf("size=%dx%d\n", c->width, c->height);
        printf("draw=%s\n", sl_draw_name(frame.path));
        printf("frames=%d\n", c->frames);
        printf("build_ms=%.3f\n", build_ms);
        printf("first_frame_ms=%.3f\n", first_ms);
        printf("render_ms=%.3f\n", times[c->frames / 2]);
        printf("frame_ms=%.3f\n", times[c->frames / 2]);
        printf("hash=%016llx\n", (unsigned long long)sl_image_hash(&img));
        printf("backend=%s\n", sl_headless_backend());
        printf("renderer=%s\n", sl_gl_renderer());
        printf("gl_version=%s\n", sl_gl_version());
    }
    if (c->error_stats) {
        /* The image (for error mode, the compared mode's image)
         * against the per-pixel reference, in 8-bit levels. */
        sl_error_figures ef;
        /* Pixels against the reference's disc: line mode would count the
         * background between the edges as error, so the filled geometry is
         * measured and the output says so. */
        sl_frame measured = frame;
        if (measured.line) {
            measured.line = false;
            printf("error_polygon=fill (polygon line is measured filled)\n");
        }
        if (!sl_render_error_figures(r, &measured, c->width, c->height, &ef, err, sizeof err)) {
            fprintf(stderr, "shading-render: %s\n", err);
            status = 1;
            goto done;
        }
        sl_mode of = c->lab.s.mode == SL_MODE_ERROR ? c->lab.s.compared : c->lab.s.mode;
        printf("error_of=%s\n", sl_mode_name(of));
        printf("rmse=%.4f\n", ef.rmse);
        printf("max=%d\n", ef.max);
        printf("psnr=%.2f\n", ef.psnr);
        printf("interior_rmse=%.4f\n", ef.interior_rmse);
        printf("interior_max=%d\n", ef.interior_max);
        printf("interior_px=%ld\n", ef.interior_px);
        printf("silhouette_px=%ld\n", ef.silhouette_px);
        printf("covered_px=%ld\n", ef.covered_px);
        /* Where Mesa departs from the specification the reference follows
         * (reference.h), the figures hold the driver's error as well as
         * the shading's: name it. */
        unsigned departures = sl_reference_departures(frame.scene);
        char names[128] = "";
        for (unsigned bit = 1u; bit <= SL_DEPARTURE_ALL; bit <<= 1)
            if (departures & bit)
                snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s",
                         names[0] ? "," : "", sl_departure_name(bit));
        if (names[0])
            printf("driver_departure=%s\n", names);
    }

done:
    /* --- De-init --- */
    free(times);
    sl_image_free(&img);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
    return status;
}

int main(int argc, char **argv)
{
    sl_cli cli;
    memset(&cli, 0, sizeof cli);
    int status = run(argc, argv, &cli);
    sl_cli_free(&cli);
    return status;
}
