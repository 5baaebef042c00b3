/* state_file.c - the lab's state as a scene file, and back (see
 * state_file.h).  The [view] keys are the picture's fields (fields.h) and
 * three of the file's own; the scene's sections are scene_write.c's. */
#include "core/formats/state_file.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/lab/exercise.h"
#include "core/codegen/glcalls.h"
#include "core/image/image.h"
#include "core/formats/scene_file.h"
#include "core/formats/scene_write.h"
#include "core/formats/ini_lines.h"
#include "core/math/parse.h"
#include "core/state/fields.h"
#include "os/path.h"

/* ---- the [view] keys ------------------------------------------------- */

/* [view] is the picture's fields (fields.h) between three keys of the
 * file itself: the scene's name first, then the image's size and the
 * exercise the state answers. */
typedef struct view_own {
    const char *key;
    bool (*read)(const char *value, sl_view *v, char *why, size_t whylen);
    void (*write)(sl_text_buf *b, const char *key, const sl_view *v);
    const char *expected;
} view_own;

static bool read_name(const char *value, sl_view *v, char *why, size_t whylen);
static void write_name(sl_text_buf *b, const char *key, const sl_view *v);
static bool read_size(const char *value, sl_view *v, char *why, size_t whylen);
static void write_size(sl_text_buf *b, const char *key, const sl_view *v);
static bool read_exercise(const char *value, sl_view *v, char *why, size_t whylen);
static void write_exercise(sl_text_buf *b, const char *key, const sl_view *v);

static const view_own first[] = {
    {"name", read_name, write_name, "the scene's name, 1 to 63 characters"},
};
static const view_own last[] = {
    {"size", read_size, write_size, "W H: the image's width and height in pixels"},
    {"exercise", read_exercise, write_exercise,
     "the id of the exercise the state answers: 1 to 32 of a-z 0-9 - _"},
};
#define FIRST ((int)(sizeof first / sizeof first[0]))
#define LAST ((int)(sizeof last / sizeof last[0]))

/* Key k: first's, then the fields', then last's; NULL where it is a field. */
static const view_own *own(int k)
{
    if (k < FIRST)
        return &first[k];
    k -= FIRST + sl_field_count();
    return k >= 0 && k < LAST ? &last[k] : NULL;
}

static bool read_name(const char *value, sl_view *v, char *why, size_t whylen)
{
    size_t n = strlen(value);
    if (n == 0 || n >= SL_SCENE_NAME_MAX)
        return sl_fail(why, whylen, "expected 1 to %d characters", SL_SCENE_NAME_MAX - 1);
    snprintf(v->scene_name, sizeof v->scene_name, "%s", value);
    return true;
}

static void write_name(sl_text_buf *b, const char *key, const sl_view *v)
{
    /* As the reader will give it back: no control byte or comment
     * character (each becomes '_'), no blank at either end (inih strips
     * them).  A name left empty is not written: the file's base name
     * names the scene then. */
    char name[SL_SCENE_NAME_MAX];
    const char *from = v->scene_name;
    while (*from == ' ' || *from == '\t')
        from++;
    size_t n = 0;
    for (; *from && n < sizeof name - 1; from++) {
        unsigned char c = (unsigned char)*from;
        name[n++] = c < 0x20 || c == 0x7f || c == ';' || c == '#' ? '_' : (char)c;
    }
    while (n && (name[n - 1] == ' ' || name[n - 1] == '\t'))
        n--;
    name[n] = '\0';
    if (n)
        sl_text_buf_printf(b, "%s = %s\n", key, name);
}

static bool read_size(const char *value, sl_view *v, char *why, size_t whylen)
{
    float wh[2];
    if (!sl_parse_numbers(value, wh, 2, "W H in pixels", why, whylen))
        return false;
    /* The range first: a float past int's range must not be converted. */
    if (!(wh[0] >= 1 && wh[1] >= 1 && wh[0] <= SL_IMAGE_MAX_DIM && wh[1] <= SL_IMAGE_MAX_DIM) ||
        wh[0] != (float)(int)wh[0] || wh[1] != (float)(int)wh[1])
        return sl_fail(why, whylen, "expected W H, whole numbers from 1 to %d", SL_IMAGE_MAX_DIM);
    if ((double)wh[0] * (double)wh[1] * 3.0 > (double)SL_IMAGE_MAX_BYTES)
        return sl_fail(why, whylen, "expected at most %u MiB of RGB (for example 8192 8192)",
                       SL_IMAGE_MAX_BYTES >> 20);
    v->width = (int)wh[0];
    v->height = (int)wh[1];
    return true;
}

static void write_size(sl_text_buf *b, const char *key, const sl_view *v)
{
    if (v->width > 0 && v->height > 0)
        sl_text_buf_printf(b, "%s = %d %d\n", key, v->width, v->height);
}

/* An exercise's id as exercise_file.c takes it (exercise.h). */
static bool read_exercise(const char *value, sl_view *v, char *why, size_t whylen)
{
    size_t n = strlen(value);
    bool ok = n >= 1 && n <= SL_EXERCISE_ID_MAX;
    for (size_t i = 0; ok && i < n; i++) {
        char c = value[i];
        ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    }
    if (!ok)
        return sl_fail(why, whylen, "expected %s", last[1].expected);
    snprintf(v->exercise, sizeof v->exercise, "%s", value);
    return true;
}

static void write_exercise(sl_text_buf *b, const char *key, const sl_view *v)
{
    if (v->exercise[0])
        sl_text_buf_printf(b, "%s = %s\n", key, v->exercise);
}

void sl_view_clear(sl_view *v)
{
    memset(v, 0, sizeof *v);
}

int sl_view_key_count(void)
{
    return FIRST + sl_field_count() + LAST;
}

_Static_assert(FIRST + LAST + 32 <= SL_VIEW_MAX_KEYS, "given has a bit per key, and room");

const char *sl_view_key_name(int k)
{
    if (k < 0 || k >= sl_view_key_count())
        return NULL;
    const view_own *o = own(k);
    return o ? o->key : sl_field_at(k - FIRST)->key;
}

const char *sl_view_key_expected(int k)
{
    if (k < 0 || k >= sl_view_key_count())
        return NULL;
    const view_own *o = own(k);
    return o ? o->expected : sl_field_expected(sl_field_at(k - FIRST));
}

bool sl_view_gives(const sl_view *v, const char *key)
{
    for (int k = 0; k < sl_view_key_count(); k++)
        if (strcmp(sl_view_key_name(k), key) == 0)
            return (v->given >> k) & 1u;
    return false;
}

bool sl_view_key_read(int k, const char *value, sl_view *v, char *why, size_t whylen)
{
    if (k < 0 || k >= sl_view_key_count())
        return sl_fail(why, whylen, "no such key");
    sl_view next = *v;
    const view_own *o = own(k);
    if (!(o ? o->read(value, &next, why, whylen)
            : sl_field_read(sl_field_at(k - FIRST), value, &next.s, &next.ov, why, whylen)))
        return false;
    next.given |= 1ull << k;
    *v = next;
    return true;
}

void sl_view_apply(const sl_view *v, sl_lab *lab)
{
    for (int k = 0; k < sl_field_count(); k++)
        if ((v->given >> (k + FIRST)) & 1u)
            sl_field_copy(sl_field_at(k), &v->s, &v->ov, &lab->s, &lab->ov);
    if (sl_view_gives(v, "draw"))
        sl_lab_set_path(lab, v->s.path);
    if (sl_view_gives(v, "depth") && v->s.depth > lab->max_depth)
        lab->max_depth = v->s.depth;
}

static void write_key(int k, sl_text_buf *b, const sl_view *v)
{
    const view_own *o = own(k);
    if (o) {
        o->write(b, o->key, v);
        return;
    }
    const sl_field *f = sl_field_at(k - FIRST);
    char value[128];
    if (*sl_field_write(f, &v->s, &v->ov, value, sizeof value))
        sl_text_buf_printf(b, "%s = %s\n", f->key, value);
}

char *sl_state_text(const sl_lab *lab, int width, int height)
{
    sl_view v;
    sl_view_clear(&v);
    v.s = lab->s;
    v.ov = lab->ov;
    v.width = width;
    v.height = height;
    snprintf(v.scene_name, sizeof v.scene_name, "%s", lab->s.scene.name);
    const sl_exercise *e = sl_exercise_shown(lab);
    if (e)
        snprintf(v.exercise, sizeof v.exercise, "%s", e->id);
    sl_text_buf b = {0};
    sl_text_buf_printf(&b, "; shading-lab state: shading-render --scene FILE -o x.png draws this\n"
                           "; picture again, shading-lab --scene FILE opens it (scene.h's format)\n"
                           "[view]\n");
    for (int k = 0; k < sl_view_key_count(); k++)
        write_key(k, &b, &v);
    sl_scene_write(&b, &lab->s.scene);
    if (b.failed) {
        sl_text_buf_free(&b);
        return NULL;
    }
    return b.s;
}

bool sl_state_save(const char *path, const sl_lab *lab, int width, int height,
                   sl_write_fail *fail, char *err, size_t errlen)
{
    char *text = sl_state_text(lab, width, height);
    if (!text) {
        if (fail)
            *fail = SL_WRITE_RUNTIME;
        snprintf(err, errlen, "out of memory writing the state to '%.200s'", path);
        return false;
    }
    bool ok = sl_write_bytes(path, text, strlen(text), fail, err, errlen);
    free(text);
    return ok;
}

/* [view] for the scene file's reader: the rows of this module's table. */
static bool view_section_read(int k, const char *value, void *ctx, char *why, size_t whylen)
{
    return sl_view_key_read(k, value, ctx, why, whylen);
}

bool sl_scene_load_text(const char *file, const char *text, size_t len, sl_scene *out, char *err,
                        size_t errlen)
{
    return sl_scene_load_text_view(file, text, len, out, NULL, err, errlen);
}

bool sl_scene_load_text_view(const char *file, const char *text, size_t len, sl_scene *out,
                             sl_view *view_out, char *err, size_t errlen)
{
    sl_view view;
    sl_view_clear(&view);
    sl_scene_section section = {"view", sl_view_key_count, sl_view_key_name, view_section_read,
                                &view};
    sl_scene scene;
    if (!sl_scene_file_parse(file, text, len, &section, &scene, err, errlen))
        return false;
    /* Bisecting angles' 6 triangles from each cap its depth (mesh_variants.h). */
    char why[256];
    if (!sl_subdivision_depth_ok(view.s.subdivision, view.s.depth, SL_MESH_MAX_DEPTH, why,
                                 sizeof why))
        return sl_fail(err, errlen, "%s: [view] depth and subdivision: %s", file, why);
    /* A saved state names its scene as the lab did ("point, brass"). */
    if (sl_view_gives(&view, "name"))
        snprintf(scene.name, sizeof scene.name, "%s", view.scene_name);
    *out = scene;
    if (view_out)
        *view_out = view;
    return true;
}

bool sl_scene_load_file(const char *path, sl_scene *out, char *err, size_t errlen)
{
    return sl_scene_load_file_view(path, out, NULL, err, errlen);
}

bool sl_scene_load_file_view(const char *path, sl_scene *out, sl_view *view, char *err,
                             size_t errlen)
{
    char *buf;
    size_t n;
    if (!sl_ini_read_file(path, "scene file", SL_SCENE_FILE_MAX_BYTES, &buf, &n, err, errlen))
        return false;
    bool ok = sl_scene_load_text_view(path, buf, n, out, view, err, errlen);
    free(buf);
    return ok;
}

/* Preset or file: the front ends' --scene and a tour's scene = take
 * either, and the file's [view] comes with it. */
bool sl_scene_resolve(const char *name_or_path, sl_scene *out, char *err, size_t errlen)
{
    return sl_scene_resolve_view(name_or_path, out, NULL, err, errlen);
}

bool sl_scene_resolve_view(const char *name_or_path, sl_scene *out, sl_view *view,
                           char *err, size_t errlen)
{
    if (sl_scene_preset(name_or_path, out)) {
        if (view)
            sl_view_clear(view);
        return true;
    }
    /* A bare word that names no file is a mistyped preset more often
     * than a missing file: say what the presets are. */
    if (!sl_path_has_dir(name_or_path) && !strchr(name_or_path, '.')) {
        FILE *f = fopen(name_or_path, "rb");
        if (!f) {
            char names[1024];
            if (err && errlen)
                snprintf(err, errlen, "unknown scene '%.60s': expected a scene file or one of %s",
                         name_or_path, sl_scene_preset_list(names, sizeof names));
            return false;
        }
        fclose(f);
    }
    char why[512];
    if (!sl_scene_load_file_view(name_or_path, out, view, why, sizeof why)) {
        if (err && errlen)
            snprintf(err, errlen, "%s", why);
        return false;
    }
    return true;
}
