/* cli.c - the shared command line (see cli.h).  Over 500 lines: every
 * flag of both front ends is parsed here, so that they take the same state. */
#include "core/formats/cli.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/state/compare_cells.h"
#include "core/geom/draw_path.h"
#include "core/lab/keys/lab_lessons.h"
#include "core/lab/keys/lab_view.h"
#include "core/image/file_write.h"
#include "core/image/image.h"
#include "core/geom/mesh.h"
#include "core/light/reference.h"
#include "core/lab/tour.h"
#include "core/lab/exercise.h"
#include "core/formats/state_file.h"
#include "core/formats/scene_file.h"
#include "core/formats/exercise_file.h"
#include "core/formats/tour_file.h"
#include "core/lab/keys.h"

#define FAIL(...)                                   \
    do {                                            \
        snprintf(err, errlen, __VA_ARGS__);         \
        return false;                               \
    } while (0)

bool sl_parse_int(const char *flag, const char *s, long lo, long hi, long *out, char *err,
                  size_t errlen)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (!*s || *end || errno == ERANGE || v < lo || v > hi)
        FAIL("%s '%.40s' is not valid: expected an integer from %ld to %ld", flag, s, lo, hi);
    *out = v;
    return true;
}

bool sl_parse_float(const char *flag, const char *s, double lo, double hi, double *out, char *err,
                    size_t errlen)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (!*s || *end || errno == ERANGE || !isfinite(v) || v < lo || v > hi)
        FAIL("%s '%.40s' is not valid: expected a number from %g to %g", flag, s, lo, hi);
    *out = v;
    return true;
}

bool sl_parse_size(const char *flag, const char *s, int *w, int *h, char *err, size_t errlen)
{
    const char *x = strchr(s, 'x');
    char wbuf[32];
    size_t wl = x ? (size_t)(x - s) : 0;
    long lw, lh;
    char dummy[256]; /* the caller words its own message */
    if (!x || wl == 0 || wl >= sizeof wbuf)
        FAIL("%s '%.40s' is not valid: expected WIDTHxHEIGHT, for example 512x512", flag, s);
    memcpy(wbuf, s, wl);
    wbuf[wl] = '\0';
    if (!sl_parse_int(flag, wbuf, 1, SL_IMAGE_MAX_DIM, &lw, dummy, sizeof dummy) ||
        !sl_parse_int(flag, x + 1, 1, SL_IMAGE_MAX_DIM, &lh, dummy, sizeof dummy))
        FAIL("%s '%.40s' is not valid: expected WIDTHxHEIGHT, each from 1 to %d", flag, s,
             SL_IMAGE_MAX_DIM);
    if ((unsigned long long)lw * (unsigned long long)lh * 3ull > SL_IMAGE_MAX_BYTES)
        FAIL("%s '%.40s' is too large: expected at most %u MiB of RGB (for example 8192x8192)",
             flag, s, SL_IMAGE_MAX_BYTES >> 20);
    *w = (int)lw;
    *h = (int)lh;
    return true;
}

void sl_cli_usage(FILE *f, sl_front front)
{
    const bool lab = front == SL_FRONT_LAB;
    char names[1024]; /* every preset name, comma-separated */
    char modes[SL_MODE_LIST_MAX];
    fprintf(f,
            "usage: %s [options]\n"
            "%s\n\n"
            "state (the same in shading-render and shading-lab):\n"
            "  --mode M            %s (default flat)\n"
            "  --compared M        the mode error mode measures: flat, interpolate, subdivide\n"
            "                      or faceted (default: the mode left by keys 4/5/m, else subdivide)\n"
            "  --depth D           subdivision depth 0-%d (default %d; + and - reach %d), or\n"
            "                      auto: the cheapest depth whose silhouette is within half a\n"
            "                      pixel and shading within 1 level RMSE of the reference\n"
            "  --rotate X,Y        degrees about x, then about y (default 0,0)\n"
            "  --polygon P         fill or line (default fill)\n"
            "  --normals N         the geometry modes' vertex normals: face, average (the\n"
            "                      normalized sum of the adjacent faces', slides 46-47) or\n"
            "                      sphere; mode (the default): flat face, the others sphere\n"
            "  --solid S           icosahedron (default), octahedron or tetrahedron: the\n"
            "                      solid subdivided (the S key)\n"
            "  --subdivision S     push (default: midpoints onto the sphere, slides 62-63),\n"
            "                      bisect (midpoints left on the solid's faces, slides 60-61)\n"
            "                      or adaptive (pushed, split only where the picture's error\n"
            "                      is, for the view: subdivide mode)\n"
            "  --scene S           a preset (%s) or a scene file; a saved state's [view]\n"
            "                      applies where --scene stands: later flags override it\n"
            "  --keys SEQ          keys applied in order after the flags, as in the window;\n"
            "                      <left> <right> <up> <down> <esc> <space> <lt> <gt> name the\n"
            "                      others, <s-left> <s-right> <s-up> <s-down> the Shift+arrows\n"
            "  --size WxH          %s (default %s)\n"
            "  --draw P            immediate, dlist, arrays, vbo, or auto (the default:\n"
            "                      the renderer picks per depth, by measurement)\n"
            "  --compare           every mode side by side (the c key), for slides\n"
            "  --compare-set S     the compare view's cells (the C key): modes, viewer (the\n"
            "                      local viewer off and on), normalize (slides 43-45) or\n"
            "                      shading (slide 49: flat, Gouraud, Phong on one sphere)\n"
            "  --materials         every material preset as a labelled sphere (the P key)\n"
            "  --camera C          ortho or perspective (default ortho; the v key)\n"
            "  --orbit YAW,PITCH   the camera's orbit about the origin in degrees (default 0,0)\n"
            "  --light-frame F     where every light is set: world (default), eye or model\n"
            "  --light-angle A     light 0 turned A degrees about the y axis (the O key's motion)\n",
            lab ? "shading-lab" : "shading-render",
            lab ? "The lighting and shading lab in a window (keys: press h)."
                : "Renders the lab's state headless (OSMesa) into a PNG.",
            sl_mode_list(modes, sizeof modes), SL_MESH_MAX_DEPTH, SL_LAB_DEFAULT_DEPTH, SL_LAB_MAX_DEPTH,
            sl_scene_preset_list(names, sizeof names), lab ? "window size" : "image size", lab ? "600x600" : "512x512");
    if (lab)
        fprintf(f,
                "  --no-hud            start without the overlay (h still shows the keys)\n"
                "  --text-scale N      HUD, help and panel text 1-4 times the font (default: by\n"
                "                      the window's size; the > key)\n"
                "  --bench-frames N    draw N frames as fast as possible, print fps, exit\n"
                "  --trace             print a line per key and per frame drawn (for tests)\n");
    else
        fprintf(f,
                "\noutput:\n"
                "  -o FILE.png         write the image (atomically: a failed run leaves FILE as it was;\n"
                "                      through a symlink to its target; a FIFO or device in place);\n"
                "                      -o - writes it to standard output\n"
                "  --stats             print key=value lines (mode, depth, triangles, vertices, times)\n"
                "  --error             --stats plus rmse= max= psnr= interior_rmse= interior_max=\n"
                "                      silhouette_px= of the image against the reference (8-bit levels)\n"
                "  --frames N          render N frames; --stats reports their median frame_ms\n"
                "  --save-state F.ini  write the state after the flags and --keys as a scene file\n"
                "                      with a [view] section: --scene F.ini draws the same image\n"
                "  --export-c FILE.c   write the state as a standalone C program in the lecture's\n"
                "                      style (GLUT; -DSHADING_EXPORT_HEADLESS -lOSMesa: writes a PPM)\n");
    fprintf(f,
            "\nthe guided tour (tours/lecture10.ini, docs/tour.md):\n"
            "  --tour FILE         load a tour: PgDn and PgUp (<pgdn> <pgup>) walk its steps\n"
            "  --step N            show step N of the tour: its state replaces the state flags,\n"
            "                      --keys apply after it\n");
    if (!lab)
        fprintf(f,
                "  --all --out DIR     every step into DIR/step-NN-slide-SS.png, its caption in a\n"
                "                      strip above the picture (--size is the picture's), and\n"
                "                      DIR/captions.txt\n");
    fprintf(f,
            "\nexercises (exercises/lecture10.ini, docs/exercises.md):\n"
            "  --exercise FILE     load exercises: . and , walk them, H shows a hint; the\n"
            "                      first is shown (--step N: exercise N when there is no --tour)\n");
    if (!lab)
        fprintf(f,
                "  --check STATE.ini   grade a saved state against each exercise's target:\n"
                "                      exercise=ID rmse= max= pass= lines; exit 0 when it passes\n"
                "                      (exercise --step N, else the one the state names, else\n"
                "                      any), 1 when not\n");
    fprintf(f,
            "  --help              this text\n"
            "  --version           the version\n\n"
            "exit status: 0 done, 1 runtime failure, 2 bad usage or bad input\n");
    /* The window's keys, from the key and mode tables (the help overlay's
     * lines): --keys takes them, and the README's table is checked
     * against this list. */
    sl_help_row rows[160];
    size_t n = sl_lab_help(rows, sizeof rows / sizeof rows[0]);
    fprintf(f, "\nkeys (the window's, and --keys; named keys: %s):\n", sl_keys_named_list());
    for (size_t i = 0; i < n; i++)
        fprintf(f, "  %-20s  %s\n", rows[i].keys, rows[i].what);
}

/* Takes the value of a flag given as "--flag value" or "--flag=value". */
static bool value_of(int argc, char **argv, int *i, const char *name, const char **val, char *err,
                     size_t errlen)
{
    const char *arg = argv[*i];
    size_t n = strlen(name);
    if (arg[n] == '=') {
        *val = arg + n + 1;
        return true;
    }
    if (*i + 1 >= argc)
        FAIL("%s needs a value: see --help", name);
    *val = argv[++*i];
    return true;
}

static bool is_flag(const char *arg, const char *name)
{
    size_t n = strlen(name);
    return strncmp(arg, name, n) == 0 && (arg[n] == '\0' || arg[n] == '=');
}

static bool parse_rotate(const char *s, float *rx, float *ry, char *err, size_t errlen)
{
    const char *comma = strchr(s, ',');
    char xb[64];
    double x, y;
    char dummy[256]; /* the caller words its own message */
    size_t xl = comma ? (size_t)(comma - s) : 0;
    if (!comma || xl == 0 || xl >= sizeof xb)
        FAIL("--rotate '%.40s' is not valid: expected X,Y in degrees, for example 30,45", s);
    memcpy(xb, s, xl);
    xb[xl] = '\0';
    if (!sl_parse_float("--rotate", xb, -1e6, 1e6, &x, dummy, sizeof dummy) ||
        !sl_parse_float("--rotate", comma + 1, -1e6, 1e6, &y, dummy, sizeof dummy))
        FAIL("--rotate '%.40s' is not valid: expected X,Y, two numbers of degrees within +-1e6", s);
    *rx = sl_wrap_degrees((float)x);
    *ry = sl_wrap_degrees((float)y);
    return true;
}

/* --exercise FILE: loaded once; the exercise shown (--step N, else the
 * first) before --keys, as a tour step.  --check STATE.ini: the saved
 * state loaded as --scene loads it, into a lab of its own, graded by
 * shading-render alone. */
static bool load_exercises(sl_cli *out, const char *step_arg, const char *keys, char *err,
                           size_t errlen)
{
    out->exercises = sl_exercises_load_file(out->exercise_arg, err, errlen);
    if (!out->exercises)
        return false;
    out->lab.exercises = out->exercises;
    int count = sl_exercises_count(out->exercises);
    long v = 1;
    if (step_arg && !sl_parse_int("--step", step_arg, 1, count, &v, err, errlen))
        FAIL("--step '%.40s' is not an exercise of '%.200s': expected an integer from 1 to %d",
             step_arg, out->exercise_arg, count);
    out->exercise_step = step_arg ? (int)v : 0;
    if (!out->tour_arg || step_arg) {
        sl_exercise_apply(out->exercises, (int)v, &out->lab);
        snprintf(out->depth_reason, sizeof out->depth_reason, "depth %d: exercise %ld",
                 out->lab.s.depth, v);
    }
    if (!out->check_arg)
        return true;
    if (out->output || out->stats || out->export_c || out->save_state || keys || out->tour_all)
        FAIL("--check grades a saved state: expected no %s with it",
             out->output ? "-o" : out->stats ? "--stats" : out->export_c ? "--export-c"
             : out->save_state ? "--save-state" : keys ? "--keys" : "--all");
    sl_scene scene;
    sl_view view;
    if (!sl_scene_resolve_view(out->check_arg, &scene, &view, err, errlen) ||
        !sl_scene_validate(&scene, err, errlen))
        return false;
    /* The exercise the state names must be one of the file's: another
     * file's state graded against this one would fail for no fault of
     * the student's. */
    if (view.exercise[0] && !(out->check_named = sl_exercise_find(out->exercises,
                                                                   view.exercise))) {
        char ids[400];
        FAIL("--check '%.200s': [view] exercise = '%s' is not an exercise of '%.200s': expected "
             "one of %s",
             out->check_arg, view.exercise, out->exercise_arg,
             sl_exercises_ids(out->exercises, ids, sizeof ids));
    }
    sl_lab_init(&out->check);
    sl_lab_set_scene(&out->check, &scene);
    sl_view_apply(&view, &out->check);
    out->check.exercises = out->exercises;
    out->check_width = view.width > 0 ? view.width : out->width;
    out->check_height = view.width > 0 ? view.height : out->height;
    char geo[SL_MODE_LIST_MAX];
    if (!sl_mode_is_geometry(out->check.s.mode) && !sl_reference_supports(&out->check.s.scene))
        FAIL("--check '%.200s': mode %s needs the sphere: the state's scene has no per-pixel "
             "reference (expected %s)",
             out->check_arg, sl_mode_name(out->check.s.mode),
             sl_mode_geometry_list(geo, sizeof geo));
    return true;
}

static bool parse_args(int argc, char **argv, sl_front front, sl_cli *out, char *err,
                       size_t errlen)
{
    memset(out, 0, sizeof *out);
    sl_lab_init(&out->lab);
    out->width = out->height = front == SL_FRONT_LAB ? 600 : 512;
    out->frames = 1;
    out->scene_arg = "lecture";
    const char *keys = NULL;
    const char *step_arg = NULL; /* --step, read once the tour is loaded */
    bool depth_given = false;
    sl_scene scene;              /* --scene's, resolved where it stands */
    bool scene_resolved = false;
    sl_light_frame light_frame = SL_LIGHT_FRAME_WORLD;
    bool light_frame_given = false;
    double light_angle = 0.0;
    long v;
    char names[1024]; /* every preset name, comma-separated */
    char modes[SL_MODE_LIST_MAX];

    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *val = NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            out->help = true;
        } else if (strcmp(a, "--version") == 0) {
            out->version = true;
        } else if (is_flag(a, "--mode")) {
            if (!value_of(argc, argv, &i, "--mode", &val, err, errlen))
                return false;
            if (!sl_mode_parse(val, &out->lab.s.mode))
                FAIL("--mode '%.40s' is unknown: expected one of %s", val,
                     sl_mode_list(modes, sizeof modes));
        } else if (is_flag(a, "--compared")) {
            if (!value_of(argc, argv, &i, "--compared", &val, err, errlen))
                return false;
            sl_mode cm;
            if (!sl_mode_parse(val, &cm) || !sl_mode_is_geometry(cm))
                FAIL("--compared '%.40s' is not valid: expected flat, interpolate, subdivide or "
                     "faceted", val);
            out->lab.s.compared = cm;
        } else if (front == SL_FRONT_RENDER && strcmp(a, "--error") == 0) {
            out->error_stats = true;
            out->stats = true;
        } else if (is_flag(a, "--depth")) {
            if (!value_of(argc, argv, &i, "--depth", &val, err, errlen))
                return false;
            out->depth_auto = strcmp(val, "auto") == 0;
            if (out->depth_auto)
                continue; /* resolved below, once the size and scene are known */
            if (!sl_parse_int("--depth", val, 0, SL_MESH_MAX_DEPTH, &v, err, errlen))
                FAIL("--depth '%.40s' is not valid: expected an integer from 0 to %d, or auto", val,
                     SL_MESH_MAX_DEPTH);
            out->lab.s.depth = (int)v;
            depth_given = true;
            if (out->lab.s.depth > out->lab.max_depth)
                out->lab.max_depth = out->lab.s.depth;
        } else if (is_flag(a, "--rotate")) {
            if (!value_of(argc, argv, &i, "--rotate", &val, err, errlen) ||
                !parse_rotate(val, &out->lab.s.rot_x, &out->lab.s.rot_y, err, errlen))
                return false;
        } else if (is_flag(a, "--camera")) {
            if (!value_of(argc, argv, &i, "--camera", &val, err, errlen))
                return false;
            if (!sl_projection_parse(val, &out->lab.s.camera.projection))
                FAIL("--camera '%.40s' is unknown: expected ortho or perspective", val);
        } else if (is_flag(a, "--orbit")) {
            if (!value_of(argc, argv, &i, "--orbit", &val, err, errlen))
                return false;
            float yaw, pitch;
            if (!parse_rotate(val, &yaw, &pitch, err, errlen))
                FAIL("--orbit '%.40s' is not valid: expected YAW,PITCH, two numbers of degrees "
                     "within +-1e6", val);
            out->lab.s.camera.yaw = yaw;
            out->lab.s.camera.pitch = pitch;
        } else if (is_flag(a, "--light-angle")) {
            if (!value_of(argc, argv, &i, "--light-angle", &val, err, errlen) ||
                !sl_parse_float("--light-angle", val, -1e6, 1e6, &light_angle, err, errlen))
                return false;
        } else if (is_flag(a, "--light-frame")) {
            if (!value_of(argc, argv, &i, "--light-frame", &val, err, errlen))
                return false;
            if (!sl_light_frame_parse(val, &light_frame))
                FAIL("--light-frame '%.40s' is unknown: expected world, eye or model", val);
            light_frame_given = true;
        } else if (is_flag(a, "--normals")) {
            if (!value_of(argc, argv, &i, "--normals", &val, err, errlen))
                return false;
            if (!sl_normals_parse(val, &out->lab.s.normals))
                FAIL("--normals '%.40s' is unknown: expected face, average, sphere or mode", val);
        } else if (is_flag(a, "--solid")) {
            if (!value_of(argc, argv, &i, "--solid", &val, err, errlen))
                return false;
            if (!sl_solid_parse(val, &out->lab.s.solid))
                FAIL("--solid '%.40s' is unknown: expected icosahedron, octahedron or tetrahedron",
                     val);
        } else if (is_flag(a, "--subdivision")) {
            if (!value_of(argc, argv, &i, "--subdivision", &val, err, errlen))
                return false;
            if (!sl_subdivision_parse(val, &out->lab.s.subdivision))
                FAIL("--subdivision '%.40s' is unknown: expected push, bisect or adaptive", val);
        } else if (is_flag(a, "--polygon")) {
            if (!value_of(argc, argv, &i, "--polygon", &val, err, errlen))
                return false;
            if (strcmp(val, "fill") == 0)
                out->lab.s.line = false;
            else if (strcmp(val, "line") == 0)
                out->lab.s.line = true;
            else
                FAIL("--polygon '%.40s' is unknown: expected fill or line", val);
        } else if (is_flag(a, "--size")) {
            if (!value_of(argc, argv, &i, "--size", &val, err, errlen) ||
                !sl_parse_size("--size", val, &out->width, &out->height, err, errlen))
                return false;
        } else if (is_flag(a, "--scene")) {
            if (!value_of(argc, argv, &i, "--scene", &val, err, errlen))
                return false;
            if (!*val)
                FAIL("--scene '' is empty: expected a preset (%s) or a scene file",
                     sl_scene_preset_list(names, sizeof names));
            out->scene_arg = val;
            /* A saved state's [view] (state_file.h) applies here, in the
             * flags' order: flags after --scene override the file. */
            sl_view view;
            if (!sl_scene_resolve_view(val, &scene, &view, err, errlen))
                return false;
            scene_resolved = true;
            sl_view_apply(&view, &out->lab);
            if (view.width > 0) {
                out->width = view.width;
                out->height = view.height;
            }
            if (sl_view_gives(&view, "depth")) {
                depth_given = true;
                out->depth_auto = false;
            }
        } else if (is_flag(a, "--keys")) {
            if (!value_of(argc, argv, &i, "--keys", &val, err, errlen))
                return false;
            keys = val;
        } else if (is_flag(a, "--draw")) {
            if (!value_of(argc, argv, &i, "--draw", &val, err, errlen))
                return false;
            sl_draw_path path;
            if (!sl_draw_parse(val, &path))
                FAIL("--draw '%.40s' is unknown: expected immediate, dlist, arrays, vbo or auto", val);
            sl_lab_set_path(&out->lab, path);
        } else if (front == SL_FRONT_RENDER && (strcmp(a, "-o") == 0 || is_flag(a, "--output"))) {
            if (!value_of(argc, argv, &i, a[1] == 'o' ? "-o" : "--output", &val, err, errlen))
                return false;
            if (!*val)
                FAIL("-o '' is empty: expected a path ending in .png");
            /* The file is PNG whatever its name: a name that says
             * otherwise is a mistake (-o out.jpg).  "-" (standard output),
             * a FIFO or a device (/dev/stdout) has no such name. */
            size_t vn = strlen(val);
            if (!sl_write_in_place(val) &&
                (vn < 4 || val[vn - 4] != '.' || (val[vn - 3] | 0x20) != 'p' ||
                 (val[vn - 2] | 0x20) != 'n' || (val[vn - 1] | 0x20) != 'g'))
                FAIL("-o '%.200s' is not valid: expected a path ending in .png, or - for "
                     "standard output",
                     val);
            out->output = val;
        } else if (front == SL_FRONT_RENDER && strcmp(a, "--stats") == 0) {
            out->stats = true;
        } else if (front == SL_FRONT_RENDER && is_flag(a, "--export-c")) {
            if (!value_of(argc, argv, &i, "--export-c", &val, err, errlen))
                return false;
            if (!*val)
                FAIL("--export-c '' is empty: expected a path ending in .c");
            out->export_c = val;
        } else if (front == SL_FRONT_RENDER && is_flag(a, "--save-state")) {
            if (!value_of(argc, argv, &i, "--save-state", &val, err, errlen))
                return false;
            size_t vn = strlen(val);
            if (strcmp(val, "-") != 0 && (vn < 5 || strcmp(val + vn - 4, ".ini") != 0))
                FAIL("--save-state '%.200s' is not valid: expected a path ending in .ini, or - "
                     "for standard output", val);
            out->save_state = val;
        } else if (front == SL_FRONT_RENDER && is_flag(a, "--frames")) {
            if (!value_of(argc, argv, &i, "--frames", &val, err, errlen) ||
                !sl_parse_int("--frames", val, 1, 100000, &v, err, errlen))
                return false;
            out->frames = (int)v;
        } else if (strcmp(a, "--compare") == 0) {
            out->lab.ov.compare = true;
        } else if (is_flag(a, "--compare-set")) {
            if (!value_of(argc, argv, &i, "--compare-set", &val, err, errlen))
                return false;
            if (!sl_compare_set_parse(val, &out->lab.ov.compare_set))
                FAIL("--compare-set '%.40s' is unknown: expected %s", val,
                     sl_compare_set_list());
            out->lab.ov.compare = true;
        } else if (strcmp(a, "--materials") == 0) {
            out->lab.ov.plate = true;
        } else if (is_flag(a, "--tour")) {
            if (!value_of(argc, argv, &i, "--tour", &val, err, errlen))
                return false;
            if (!*val)
                FAIL("--tour '' is empty: expected a tour file (tours/lecture10.ini)");
            out->tour_arg = val;
        } else if (is_flag(a, "--step")) {
            if (!value_of(argc, argv, &i, "--step", &val, err, errlen))
                return false;
            step_arg = val;
        } else if (is_flag(a, "--exercise")) {
            if (!value_of(argc, argv, &i, "--exercise", &val, err, errlen))
                return false;
            if (!*val)
                FAIL("--exercise '' is empty: expected an exercise file (exercises/lecture10.ini)");
            out->exercise_arg = val;
        } else if (front == SL_FRONT_RENDER && is_flag(a, "--check")) {
            if (!value_of(argc, argv, &i, "--check", &val, err, errlen))
                return false;
            if (!*val)
                FAIL("--check '' is empty: expected a saved state (a scene file with [view])");
            out->check_arg = val;
        } else if (front == SL_FRONT_RENDER && strcmp(a, "--all") == 0) {
            out->tour_all = true;
        } else if (front == SL_FRONT_RENDER && is_flag(a, "--out")) {
            if (!value_of(argc, argv, &i, "--out", &val, err, errlen))
                return false;
            if (!*val)
                FAIL("--out '' is empty: expected a directory for the figures");
            out->out_dir = val;
        } else if (front == SL_FRONT_LAB && is_flag(a, "--bench-frames")) {
            if (!value_of(argc, argv, &i, "--bench-frames", &val, err, errlen) ||
                !sl_parse_int("--bench-frames", val, 2, 100000, &v, err, errlen))
                return false;
            out->bench_frames = (int)v;
        } else if (front == SL_FRONT_LAB && is_flag(a, "--text-scale")) {
            if (!value_of(argc, argv, &i, "--text-scale", &val, err, errlen) ||
                !sl_parse_int("--text-scale", val, 1, SL_TEXT_SCALE_MAX, &v, err, errlen))
                return false;
            out->lab.ov.text_scale = (int)v;
        } else if (front == SL_FRONT_LAB && strcmp(a, "--trace") == 0) {
            out->trace = true;
        } else if (front == SL_FRONT_LAB && strcmp(a, "--no-hud") == 0) {
            out->no_hud = true;
            out->lab.ov.hud = false;
        } else {
            FAIL("unknown option '%.60s': expected one of the options in --help", a);
        }
    }

    if (!scene_resolved && !sl_scene_resolve(out->scene_arg, &scene, err, errlen))
        return false;
    if (!sl_scene_validate(&scene, err, errlen))
        return false;
    if (light_frame_given)
        for (int l = 0; l < SL_MAX_LIGHTS; l++)
            scene.lights[l].frame = light_frame;
    if (out->error_stats && !sl_reference_supports(&scene))
        FAIL("--error needs the sphere: scene '%.60s' has no reference (expected a scene that "
             "shows the sphere, every scale factor non-zero)",
             scene.name);
    sl_lab_set_scene(&out->lab, &scene);
    /* Light 0 where the O key's motion would have it: the scene r returns
     * to is turned too, as a scene file's light would be. */
    if (light_angle != 0.0) {
        sl_lab_turn_light(&out->lab, light_angle);
        out->lab.start.scene = out->lab.s.scene;
    }
    if (out->depth_auto) {
        sl_depth_choice dc;
        sl_depth_auto(out->width, out->height, &scene, SL_MESH_MAX_DEPTH, &dc);
        out->lab.s.depth = dc.depth;
        if (dc.depth > out->lab.max_depth)
            out->lab.max_depth = dc.depth;
        snprintf(out->depth_reason, sizeof out->depth_reason, "%s", dc.reason);
    } else {
        snprintf(out->depth_reason, sizeof out->depth_reason, "depth %d: %s", out->lab.s.depth,
                 depth_given ? "--depth" : "the default");
    }
    /* r returns to the state the lab was opened in: every flag and a saved
     * state's [view] (--mode subdivide --depth 3 --rotate 20,30 reset to
     * the built-in flat, depth 2, 0,0), not to sl_lab_init's.  A tour step
     * or an exercise below sets its own. */
    out->lab.start = out->lab.s;
    /* The tour, loaded once; --step shows a step before --keys, so keys
     * (<pgdn> too) go on from there as in the window. */
    if (!out->tour_arg && ((step_arg && !out->exercise_arg) || out->tour_all))
        FAIL("%s needs --tour FILE%s: expected a tour to take the step%s from",
             step_arg ? "--step" : "--all", step_arg ? " or --exercise FILE" : "",
             step_arg ? "" : "s");
    if (out->check_arg && !out->exercise_arg)
        FAIL("--check needs --exercise FILE: expected the exercises to grade the state against");
    if (step_arg && out->tour_arg && out->exercise_arg)
        FAIL("--step with both --tour and --exercise: expected one of them (--step N is a step "
             "of the tour or an exercise)");
    if (out->tour_all && (step_arg || keys || out->output || out->export_c || out->stats))
        FAIL("--all renders every step as the tour gives it: expected no %s (--step N renders "
             "one)", step_arg ? "--step" : keys ? "--keys" : out->output ? "-o"
                     : out->export_c ? "--export-c" : "--stats");
    if (out->tour_all != (out->out_dir != NULL))
        FAIL("%s: expected --all and --out DIR together",
             out->tour_all ? "--all needs --out DIR" : "--out DIR needs --all");
    if (out->tour_arg) {
        out->tour = sl_tour_load_file(out->tour_arg, err, errlen);
        if (!out->tour)
            return false;
        out->lab.tour = out->tour;
    }
    if (out->exercise_arg && !load_exercises(out, out->tour_arg ? NULL : step_arg, keys, err,
                                             errlen))
        return false;
    if (step_arg && out->tour_arg) {
        int count = sl_tour_count(out->tour);
        if (!sl_parse_int("--step", step_arg, 1, count, &v, err, errlen))
            FAIL("--step '%.40s' is not a step of '%.200s': expected an integer from 1 to %d",
                 step_arg, out->tour_arg, count);
        out->tour_step = (int)v;
        sl_tour_apply(out->tour, out->tour_step, &out->lab);
        snprintf(out->depth_reason, sizeof out->depth_reason, "depth %d: tour step %d",
                 out->lab.s.depth, out->tour_step);
    }
    const int depth_before_keys = out->lab.s.depth;

    if (keys) {
        int *codes = malloc(SL_CLI_MAX_KEYS * sizeof *codes);
        if (!codes)
            FAIL("out of memory parsing --keys");
        int n = sl_keys_parse(keys, codes, SL_CLI_MAX_KEYS, err, errlen);
        /* Keys change the picture only; save and quit are the window's.
         * --depth auto picks again after each key, as the window does. */
        sl_depth_follow follow = {out->depth_auto, out->depth_auto, ""};
        for (int k = 0; k < n; k++) {
            (void)sl_lab_key(&out->lab, codes[k]);
            sl_depth_follow_update(&follow, &out->lab, codes[k], out->width, out->height);
        }
        free(codes);
        if (n < 0)
            return false;
    }
    /* The reference and error views are per-pixel Phong of the sphere: a
     * scene without one (the fan, a zero scale) has nothing to compare, so
     * asking for them is refused like --error, not drawn as something else. */
    char geo[SL_MODE_LIST_MAX];
    if (!sl_mode_is_geometry(out->lab.s.mode) && !sl_reference_supports(&out->lab.s.scene))
        FAIL("--mode %s needs the sphere: scene '%.60s' has no per-pixel reference (expected "
             "%s, or a scene that shows the sphere)",
             sl_mode_name(out->lab.s.mode), out->lab.s.scene.name,
             sl_mode_geometry_list(geo, sizeof geo));
    if (out->lab.s.depth != depth_before_keys) {
        size_t len = strlen(out->depth_reason);
        snprintf(out->depth_reason + len, sizeof out->depth_reason - len, "; keys: d%d",
                 out->lab.s.depth);
    }
    return true;
}

/* Every message quotes what the user typed; a value holding a newline or
 * another control byte must not break the one-line contract (found by
 * fuzz/fuzz_cli.c), so they are shown as '?'. */
bool sl_cli_parse(int argc, char **argv, sl_front front, sl_cli *out, char *err, size_t errlen)
{
    if (parse_args(argc, argv, front, out, err, errlen))
        return true;
    sl_cli_free(out);
    for (char *c = err; errlen && *c; c++)
        if ((unsigned char)*c < 0x20 || (unsigned char)*c == 0x7f)
            *c = '?';
    return false;
}

void sl_cli_free(sl_cli *cli)
{
    sl_exercises_free(cli->exercises);
    cli->exercises = NULL;
    cli->lab.exercises = NULL;
    cli->check.exercises = NULL;
    sl_tour_free(cli->tour);
    cli->tour = NULL;
    cli->lab.tour = NULL;
}
