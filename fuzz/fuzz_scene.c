/*
 * fuzz_scene.c - libFuzzer target for the scene-file parser
 * (sl_scene_load_text_view, src/core/formats/scene_file.c), [view] included.
 *
 * The input is the file's text.  A scene that loads must pass
 * sl_scene_validate (nothing GL would reject reaches the renderer), and
 * its [view] applied to a lab must give a state inside every range the
 * lab keeps (a mode, a depth, angles in [0, 360), indices of the key
 * cycles).  Saved again (state_file.h) and read back, it must give the
 * same text: a saved state reopens exactly.  A refusal must leave the
 * outputs untouched and give one line that starts with the file's name.
 * Violations abort.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/lab/keys/lab_lights.h"
#include "core/scene/materials.h"
#include "core/geom/mesh.h"
#include "core/scene/scene.h"
#include "core/formats/state_file.h"
#include "core/formats/scene_file.h"

static void require(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "fuzz_scene: property violated: %s\n", what);
        abort();
    }
}

/* The lab --scene makes of a loaded file (cli.c's order). */
static void open_lab(sl_lab *lab, const sl_scene *s, const sl_view *v)
{
    sl_lab_init(lab);
    sl_view_apply(v, lab);
    sl_lab_set_scene(lab, s);
}

static void check_state(const sl_lab *lab)
{
    const sl_state *st = &lab->s;
    require(st->mode >= 0 && st->mode < SL_MODE_COUNT, "the mode is a mode");
    require(sl_mode_is_geometry(st->compared), "the compared mode is a geometry mode");
    require(st->depth >= 0 && st->depth <= SL_MESH_MAX_DEPTH && st->depth <= lab->max_depth,
            "the depth is within the cap");
    require(st->rot_x >= 0.0f && st->rot_x < 360.0f && st->rot_y >= 0.0f && st->rot_y < 360.0f,
            "the angles are in [0, 360)");
    require(st->path >= 0 && st->path < SL_DRAW_COUNT, "the draw path is a path");
    require(st->material >= -1 && st->material < sl_material_count(), "the material index");
    require(st->light_setup == -1 || sl_light_setup_name(st->light_setup),
            "the light set-up index");
    require(st->norm_case >= 0 && st->norm_case < sl_norm_case_count(), "the normalization case");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* An exact-size copy, not NUL-terminated: the parser takes a length
     * and must not read past it (ASan sees it if it does). */
    char *text = malloc(size ? size : 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    sl_scene s, before;
    sl_view v, vbefore;
    memset(&s, 0xA5, sizeof s);
    memset(&v, 0x5A, sizeof v);
    before = s;
    vbefore = v;
    char err[512];
    err[0] = '\0';
    if (sl_scene_load_text_view("fuzz.ini", text, size, &s, &v, err, sizeof err)) {
        char verr[512];
        require(sl_scene_validate(&s, verr, sizeof verr), "a loaded scene validates");
        require(memchr(s.name, '\0', sizeof s.name) != NULL, "the name is terminated");
        require(!v.width == !v.height && v.width >= 0 && v.height >= 0, "the size is W H or none");
        sl_lab lab;
        open_lab(&lab, &s, &v);
        check_state(&lab);
        /* Saved and reopened twice: the second text is the first. */
        char *t1 = sl_state_text(&lab, v.width, v.height);
        require(t1 != NULL, "the state is written");
        sl_scene s2;
        sl_view v2;
        require(sl_scene_load_text_view("fuzz.ini", t1, strlen(t1), &s2, &v2, verr, sizeof verr),
                "a saved state loads");
        sl_lab lab2;
        open_lab(&lab2, &s2, &v2);
        char *t2 = sl_state_text(&lab2, v2.width, v2.height);
        require(t2 != NULL && strcmp(t1, t2) == 0, "a saved state reopens exactly");
        free(t1);
        free(t2);
    } else {
        require(memcmp(&s, &before, sizeof s) == 0, "a refusal leaves the scene untouched");
        require(memcmp(&v, &vbefore, sizeof v) == 0, "a refusal leaves the view untouched");
        require(err[0] != '\0', "a refusal has a reason");
        require(strchr(err, '\n') == NULL, "the reason is one line");
        require(strncmp(err, "fuzz.ini", 8) == 0, "the reason names the file");
    }
    free(text);
    return 0;
}
