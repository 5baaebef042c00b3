/* cli.c - the shared command line (see cli.h): the picture's flags through
 * the field table (fields.h), and the flags of the front ends' own. */
#include "core/formats/cli.h"

#include <stdio.h>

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
#include "core/scene/materials.h"
#include "core/lab/tour.h"
#include "core/lab/exercise.h"
#include "core/formats/state_file.h"
#include "core/formats/scene_file.h"
#include "core/formats/exercise_file.h"
#include "core/formats/tour_file.h"
#include "core/lab/keys.h"
#include "core/state/fields.h"
#include "core/math/parse.h"

#define FAIL(...) return sl_fail(err, errlen, __VA_ARGS__)

/* A flag of the picture's fields (fields.h): its value read by the table;
 * --depth also takes auto, --draw sets the path r returns to, and
 * --compare-set shows the compare view. */
static bool field_flag(int argc, char **argv, int *i, const sl_field *f, sl_cli *out,
                       bool *depth_given, char *err, size_t errlen)
{
    const char *val = "true";
    if (f->arg && !sl_flag_value(argc, argv, i, f->flag, &val, err, errlen))
        return false;
    const bool depth = strcmp(f->key, "depth") == 0;
    out->depth_auto = depth ? strcmp(val, "auto") == 0 : out->depth_auto;
    if (depth && out->depth_auto)
        return true; /* resolved once the size and scene are known */
    char why[512];
    if (!sl_field_read(f, val, &out->lab.s, &out->lab.ov, why, sizeof why))
        FAIL("%s '%.40s' is %s: %s%s", f->flag, val,
             f->type == SL_FIELD_NAMED ? "unknown" : "not valid", why, depth ? ", or auto" : "");
    if (depth) {
        *depth_given = true;
        if (out->lab.s.depth > out->lab.max_depth)
            out->lab.max_depth = out->lab.s.depth;
    } else if (strcmp(f->key, "draw") == 0) {
        sl_lab_set_path(&out->lab, out->lab.s.path);
    } else if (strcmp(f->key, "compare_set") == 0) {
        out->lab.ov.compare = true;
    }
    return true;
}

/* --exercise FILE: loaded once; the exercise shown (--step N, else the
 * first) before --keys, as a tour step.  --check STATE.ini: the saved
 * state loaded as --scene loads it, into a lab of its own, graded by
 * shading-render alone. */
static bool load_exercises(sl_cli *out, const char *step_arg, char *err,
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
    /* Every flag but these three is a state's or an output's, and the
     * saved state is graded as it is, at each exercise's size: -o, --stats,
     * --error, --keys, --mode, --size, a second --check ... would be
     * ignored, and a grader would not know. */
    if (out->not_with_check[0])
        FAIL("--check grades a saved state as it is: expected no %s with it (only --exercise "
             "and --step go with --check)",
             out->not_with_check);
    /* A file: --scene would take a preset's name too, and grade the
     * built-in scene rather than anything a student saved. */
    FILE *probe = fopen(out->check_arg, "rb");
    if (!probe)
        FAIL("--check '%.200s' cannot be opened (%s): expected a saved state (a scene file "
             "with [view])",
             out->check_arg, strerror(errno));
    fclose(probe);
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
    const char *back_material = NULL; /* --back-material: a preset, or front */
    double light_angle = 0.0;
    long v;
    char names[1024]; /* every preset name, comma-separated */
    const sl_field *field;

    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *val = NULL;
        if (!out->not_with_check[0] && !sl_flag_is(a, "--exercise") && !sl_flag_is(a, "--step") &&
            !sl_flag_is(a, "--check"))
            snprintf(out->not_with_check, sizeof out->not_with_check, "%.*s",
                     (int)strcspn(a, "="), a);
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            out->help = true;
        } else if (strcmp(a, "--version") == 0) {
            out->version = true;
        } else if ((field = sl_field_by_flag(a))) {
            if (!field_flag(argc, argv, &i, field, out, &depth_given, err, errlen))
                return false;
        } else if (front == SL_FRONT_RENDER && strcmp(a, "--error") == 0) {
            out->error_stats = true;
            out->stats = true;
        } else if (sl_flag_is(a, "--light-angle")) {
            if (!sl_flag_value(argc, argv, &i, "--light-angle", &val, err, errlen) ||
                !sl_parse_float("--light-angle", val, -1e6, 1e6, &light_angle, err, errlen))
                return false;
        } else if (sl_flag_is(a, "--light-frame")) {
            if (!sl_flag_value(argc, argv, &i, "--light-frame", &val, err, errlen))
                return false;
            if (!sl_light_frame_parse(val, &light_frame))
                FAIL("--light-frame '%.40s' is unknown: expected world, eye or model", val);
            light_frame_given = true;
        } else if (sl_flag_is(a, "--back-material")) {
            if (!sl_flag_value(argc, argv, &i, "--back-material", &val, err, errlen))
                return false;
            if (strcmp(val, "front") != 0 && sl_material_find(val) < 0)
                FAIL("--back-material '%.40s' is unknown: expected front or a material preset "
                     "(the t key's table: brass, chrome, turquoise, ...; --materials shows them)",
                     val);
            back_material = val;
        } else if (sl_flag_is(a, "--size")) {
            if (!sl_flag_value(argc, argv, &i, "--size", &val, err, errlen) ||
                !sl_parse_size("--size", val, &out->width, &out->height, err, errlen))
                return false;
        } else if (sl_flag_is(a, "--scene")) {
            if (!sl_flag_value(argc, argv, &i, "--scene", &val, err, errlen))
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
        } else if (sl_flag_is(a, "--keys")) {
            if (!sl_flag_value(argc, argv, &i, "--keys", &val, err, errlen))
                return false;
            keys = val;
        } else if (front == SL_FRONT_RENDER && (strcmp(a, "-o") == 0 || sl_flag_is(a, "--output"))) {
            if (!sl_flag_value(argc, argv, &i, a[1] == 'o' ? "-o" : "--output", &val, err, errlen))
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
        } else if (front == SL_FRONT_RENDER && sl_flag_is(a, "--export-c")) {
            if (!sl_flag_value(argc, argv, &i, "--export-c", &val, err, errlen))
                return false;
            if (!*val)
                FAIL("--export-c '' is empty: expected a path ending in .c");
            out->export_c = val;
        } else if (front == SL_FRONT_RENDER && sl_flag_is(a, "--save-state")) {
            if (!sl_flag_value(argc, argv, &i, "--save-state", &val, err, errlen))
                return false;
            size_t vn = strlen(val);
            if (strcmp(val, "-") != 0 && (vn < 5 || strcmp(val + vn - 4, ".ini") != 0))
                FAIL("--save-state '%.200s' is not valid: expected a path ending in .ini, or - "
                     "for standard output", val);
            out->save_state = val;
        } else if (front == SL_FRONT_RENDER && sl_flag_is(a, "--frames")) {
            if (!sl_flag_value(argc, argv, &i, "--frames", &val, err, errlen) ||
                !sl_parse_int("--frames", val, 1, 100000, &v, err, errlen))
                return false;
            out->frames = (int)v;
        } else if (sl_flag_is(a, "--tour")) {
            if (!sl_flag_value(argc, argv, &i, "--tour", &val, err, errlen))
                return false;
            if (!*val)
                FAIL("--tour '' is empty: expected a tour file (tours/lecture10.ini)");
            out->tour_arg = val;
        } else if (sl_flag_is(a, "--step")) {
            if (!sl_flag_value(argc, argv, &i, "--step", &val, err, errlen))
                return false;
            step_arg = val;
        } else if (sl_flag_is(a, "--exercise")) {
            if (!sl_flag_value(argc, argv, &i, "--exercise", &val, err, errlen))
                return false;
            if (!*val)
                FAIL("--exercise '' is empty: expected an exercise file (exercises/lecture10.ini)");
            out->exercise_arg = val;
        } else if (front == SL_FRONT_RENDER && sl_flag_is(a, "--check")) {
            if (!sl_flag_value(argc, argv, &i, "--check", &val, err, errlen))
                return false;
            if (!*val)
                FAIL("--check '' is empty: expected a saved state (a scene file with [view])");
            if (out->check_arg)
                FAIL("--check '%.200s' after --check '%.200s': expected one saved state a run",
                     val, out->check_arg);
            out->check_arg = val;
        } else if (front == SL_FRONT_RENDER && strcmp(a, "--all") == 0) {
            out->tour_all = true;
        } else if (front == SL_FRONT_RENDER && sl_flag_is(a, "--out")) {
            if (!sl_flag_value(argc, argv, &i, "--out", &val, err, errlen))
                return false;
            if (!*val)
                FAIL("--out '' is empty: expected a directory for the figures");
            out->out_dir = val;
        } else if (front == SL_FRONT_LAB && sl_flag_is(a, "--bench-frames")) {
            if (!sl_flag_value(argc, argv, &i, "--bench-frames", &val, err, errlen) ||
                !sl_parse_int("--bench-frames", val, 2, 100000, &v, err, errlen))
                return false;
            out->bench_frames = (int)v;
        } else if (front == SL_FRONT_LAB && sl_flag_is(a, "--text-scale")) {
            if (!sl_flag_value(argc, argv, &i, "--text-scale", &val, err, errlen) ||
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
    if (back_material) {
        scene.back_own = strcmp(back_material, "front") != 0;
        if (scene.back_own)
            scene.back = sl_material_at(sl_material_find(back_material))->material;
    }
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
    /* Bisecting angles makes 6 triangles from each: its depths stop where
     * push's triangle count does (mesh_variants.h). */
    const sl_subdivision sub = out->lab.s.subdivision;
    if (out->depth_auto) {
        sl_depth_choice dc;
        sl_depth_auto(out->width, out->height, &scene,
                      sl_subdivision_max_depth(sub, SL_MESH_MAX_DEPTH), &dc);
        out->lab.s.depth = dc.depth;
        if (dc.depth > out->lab.max_depth)
            out->lab.max_depth = dc.depth;
        snprintf(out->depth_reason, sizeof out->depth_reason, "%s", dc.reason);
    } else {
        char why[256];
        if (!sl_subdivision_depth_ok(sub, out->lab.s.depth, SL_MESH_MAX_DEPTH, why, sizeof why))
            FAIL("--depth and --subdivision: %s", why);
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
    if (out->exercise_arg && !load_exercises(out, out->tour_arg ? NULL : step_arg, err,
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
