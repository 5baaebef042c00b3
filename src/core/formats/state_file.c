/* state_file.c - the lab's state as a scene file, and back (see
 * state_file.h).  The [view] keys are the rows of view_keys below; the
 * scene's own sections are written here and read by scene_file.c.  Over
 * 500 lines because it writes every section of the format: one format's
 * writer stays in one place. */
#include "core/formats/state_file.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/scene/camera.h"
#include "core/state/compare_cells.h"
#include "core/math/decimal.h"
#include "core/lab/exercise.h"
#include "core/codegen/glcalls.h"
#include "core/image/image.h"
#include "core/lab/keys/lab_lights.h"
#include "core/scene/materials.h"
#include "core/geom/mesh.h"
#include "core/formats/scene_file.h"
#include "core/formats/ini_lines.h"

/* ---- the [view] table ------------------------------------------------ */

typedef enum vk_type {
    VK_INT,     /* an int field within [lo, hi] */
    VK_BOOL,    /* a bool field: true / false */
    VK_ANGLES,  /* n float fields in a row, degrees, any finite value, kept in [0, 360) */
    VK_NAMED,   /* an int (or enum) field holding an index into a list of names */
    VK_CUSTOM,  /* read and write functions of its own */
} vk_type;

/* Where a field lives: the state, the overlays or the view itself. */
typedef enum vk_part { VK_STATE, VK_OVERLAYS, VK_VIEW } vk_part;

typedef struct view_row view_row;
struct view_row {
    const char *key;
    vk_type type;
    vk_part part;
    size_t offset, size;
    int lo, hi;                           /* VK_INT; VK_ANGLES: hi is the count */
    const char *(*name)(int i);           /* VK_NAMED: the name of index i, NULL past the end */
    bool none;                            /* VK_NAMED: "none" stands for -1 */
    bool (*allowed)(int i);               /* VK_NAMED: NULL for every index */
    bool (*read)(const view_row *r, const char *value, sl_view *v, char *why, size_t whylen);
    void (*write)(const view_row *r, sl_text_buf *b, const sl_view *v);
    const char *expected;                 /* for messages and docs */
};

#define STATE(m) .part = VK_STATE, .offset = offsetof(sl_state, m), .size = sizeof(((sl_state *)0)->m)
#define OVERLAY(m)                                                                           \
    .part = VK_OVERLAYS, .offset = offsetof(sl_overlays, m), .size = sizeof(((sl_overlays *)0)->m)

static const char *mode_name(int i)
{
    return i >= 0 && i < SL_MODE_COUNT ? sl_mode_name((sl_mode)i) : NULL;
}

static bool mode_is_geometry(int i)
{
    return sl_mode_is_geometry((sl_mode)i);
}

static const char *draw_name(int i)
{
    return i >= 0 && i < SL_DRAW_COUNT ? sl_draw_name((sl_draw_path)i) : NULL;
}

static const char *material_name(int i)
{
    const sl_material_preset *m = sl_material_at(i);
    return m ? m->name : NULL;
}

static const char *polygon_name(int i)
{
    return i == 0 ? "fill" : i == 1 ? "line" : NULL;
}

static const char *projection_name(int i)
{
    return i == SL_PROJ_ORTHO || i == SL_PROJ_PERSPECTIVE ? sl_projection_name((sl_projection)i)
                                                          : NULL;
}

static const char *normals_name(int i)
{
    return sl_normals_name((sl_normals)i);
}

static const char *solid_name(int i)
{
    return sl_solid_name((sl_solid)i);
}

static const char *subdivision_name(int i)
{
    return sl_subdivision_name((sl_subdivision)i);
}

static const char *compare_set_name(int i)
{
    return i >= 0 && i < SL_COMPARE_SET_COUNT ? sl_compare_set_name((sl_compare_set)i) : NULL;
}

static bool read_name(const view_row *r, const char *value, sl_view *v, char *why, size_t whylen);
static void write_name(const view_row *r, sl_text_buf *b, const sl_view *v);
static bool read_size(const view_row *r, const char *value, sl_view *v, char *why, size_t whylen);
static void write_size(const view_row *r, sl_text_buf *b, const sl_view *v);
static bool read_exercise(const view_row *r, const char *value, sl_view *v, char *why,
                          size_t whylen);
static void write_exercise(const view_row *r, sl_text_buf *b, const sl_view *v);

/* One row per key, in the order the writer writes them.  A new piece of
 * picture state is a row here: the parser, the writer, the messages and
 * the round-trip tests read this table. */
static const view_row view_keys[] = {
    {.key = "name", .type = VK_CUSTOM, .part = VK_VIEW, .read = read_name, .write = write_name,
     .expected = "the scene's name, 1 to 63 characters"},
    {.key = "mode", .type = VK_NAMED, STATE(mode), .name = mode_name},
    {.key = "compared", .type = VK_NAMED, STATE(compared), .name = mode_name,
     .allowed = mode_is_geometry},
    {.key = "depth", .type = VK_INT, STATE(depth), .lo = 0, .hi = SL_MESH_MAX_DEPTH},
    {.key = "rotate", .type = VK_ANGLES, STATE(rot_x), .hi = 2,
     .expected = "X Y: degrees about x, then about y"},
    {.key = "polygon", .type = VK_NAMED, STATE(line), .name = polygon_name},
    {.key = "normals", .type = VK_NAMED, STATE(normals), .name = normals_name},
    {.key = "solid", .type = VK_NAMED, STATE(solid), .name = solid_name},
    {.key = "subdivision", .type = VK_NAMED, STATE(subdivision), .name = subdivision_name},
    {.key = "draw", .type = VK_NAMED, STATE(path), .name = draw_name},
    {.key = "camera", .type = VK_NAMED, STATE(camera.projection), .name = projection_name},
    {.key = "orbit", .type = VK_ANGLES, STATE(camera.yaw), .hi = 2,
     .expected = "YAW PITCH: degrees the camera orbits the origin"},
    {.key = "light_setup", .type = VK_NAMED, STATE(light_setup), .name = sl_light_setup_name,
     .none = true},
    {.key = "material", .type = VK_NAMED, STATE(material), .name = material_name, .none = true},
    {.key = "norm_case", .type = VK_INT, STATE(norm_case), .lo = 0, .hi = -1},
    {.key = "light_sel", .type = VK_INT, STATE(light_sel), .lo = 0, .hi = SL_MAX_LIGHTS - 1},
    {.key = "compare", .type = VK_BOOL, OVERLAY(compare)},
    {.key = "compare_set", .type = VK_NAMED, OVERLAY(compare_set), .name = compare_set_name},
    {.key = "gizmo", .type = VK_BOOL, OVERLAY(gizmo)},
    {.key = "plate", .type = VK_BOOL, OVERLAY(plate)},
    {.key = "size", .type = VK_CUSTOM, .part = VK_VIEW, .read = read_size, .write = write_size,
     .expected = "W H: the image's width and height in pixels"},
    {.key = "exercise", .type = VK_CUSTOM, .part = VK_VIEW, .read = read_exercise,
     .write = write_exercise,
     .expected = "the id of the exercise the state answers: 1 to 32 of a-z 0-9 - _"},
};
#define VIEW_KEYS ((int)(sizeof view_keys / sizeof view_keys[0]))

/* The angles of VK_ANGLES rows are consecutive floats of the state. */
_Static_assert(offsetof(sl_state, rot_y) == offsetof(sl_state, rot_x) + sizeof(float),
               "rot_x and rot_y are adjacent");
_Static_assert(offsetof(sl_camera, pitch) == offsetof(sl_camera, yaw) + sizeof(float),
               "yaw and pitch are adjacent");
_Static_assert(sizeof(sl_projection) == sizeof(int) && sizeof(sl_compare_set) == sizeof(int),
               "enums are stored as ints");
_Static_assert(VIEW_KEYS <= SL_VIEW_MAX_KEYS, "given has a bit per key");
_Static_assert(sizeof(sl_mode) == sizeof(int) && sizeof(sl_draw_path) == sizeof(int),
               "enums are stored as ints");
_Static_assert(sizeof(sl_normals) == sizeof(int) && sizeof(sl_solid) == sizeof(int) &&
                   sizeof(sl_subdivision) == sizeof(int),
               "enums are stored as ints");

static int row_hi(const view_row *r)
{
    /* norm_case's last case is lab_lights.c's. */
    return r->hi < 0 ? sl_norm_case_count() - 1 : r->hi;
}

static char *field(const view_row *r, sl_view *v)
{
    char *base = r->part == VK_STATE ? (char *)&v->s : r->part == VK_OVERLAYS ? (char *)&v->ov
                                                                              : (char *)v;
    return base + r->offset;
}

static const char *cfield(const view_row *r, const sl_view *v)
{
    return field(r, (sl_view *)v);
}

static int get_int(const view_row *r, const sl_view *v)
{
    if (r->size == sizeof(bool)) {
        bool b;
        memcpy(&b, cfield(r, v), sizeof b);
        return b;
    }
    int i;
    memcpy(&i, cfield(r, v), sizeof i);
    return i;
}

static void set_int(const view_row *r, sl_view *v, int i)
{
    if (r->size == sizeof(bool)) {
        bool b = i != 0;
        memcpy(field(r, v), &b, sizeof b);
    } else {
        memcpy(field(r, v), &i, sizeof i);
    }
}

/* "one of a, b, c" (with none first when it stands for -1). */
static void names_list(const view_row *r, char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    if (r->none)
        n += (size_t)snprintf(buf, size, "none");
    for (int i = 0; r->name(i) && n < size; i++)
        if (!r->allowed || r->allowed(i))
            n += (size_t)snprintf(buf + n, size - n, "%s%s", n ? ", " : "", r->name(i));
}

static bool read_name(const view_row *r, const char *value, sl_view *v, char *why, size_t whylen)
{
    (void)r;
    size_t n = strlen(value);
    if (n == 0 || n >= SL_SCENE_NAME_MAX) {
        snprintf(why, whylen, "expected 1 to %d characters", SL_SCENE_NAME_MAX - 1);
        return false;
    }
    snprintf(v->scene_name, sizeof v->scene_name, "%s", value);
    return true;
}

static void write_name(const view_row *r, sl_text_buf *b, const sl_view *v)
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
        sl_text_buf_printf(b, "%s = %s\n", r->key, name);
}

static bool read_size(const view_row *r, const char *value, sl_view *v, char *why, size_t whylen)
{
    (void)r;
    float wh[2];
    if (!sl_scene_parse_numbers(value, wh, 2, "W H in pixels", why, whylen))
        return false;
    /* The range first: a float past int's range must not be converted. */
    if (!(wh[0] >= 1 && wh[1] >= 1 && wh[0] <= SL_IMAGE_MAX_DIM && wh[1] <= SL_IMAGE_MAX_DIM) ||
        wh[0] != (float)(int)wh[0] || wh[1] != (float)(int)wh[1]) {
        snprintf(why, whylen, "expected W H, whole numbers from 1 to %d", SL_IMAGE_MAX_DIM);
        return false;
    }
    if ((double)wh[0] * (double)wh[1] * 3.0 > (double)SL_IMAGE_MAX_BYTES) {
        snprintf(why, whylen, "expected at most %u MiB of RGB (for example 8192 8192)",
                 SL_IMAGE_MAX_BYTES >> 20);
        return false;
    }
    v->width = (int)wh[0];
    v->height = (int)wh[1];
    return true;
}

static void write_size(const view_row *r, sl_text_buf *b, const sl_view *v)
{
    if (v->width > 0 && v->height > 0)
        sl_text_buf_printf(b, "%s = %d %d\n", r->key, v->width, v->height);
}

/* An exercise's id as exercise_file.c takes it (exercise.h). */
static bool read_exercise(const view_row *r, const char *value, sl_view *v, char *why,
                          size_t whylen)
{
    size_t n = strlen(value);
    bool ok = n >= 1 && n <= SL_EXERCISE_ID_MAX;
    for (size_t i = 0; ok && i < n; i++) {
        char c = value[i];
        ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    }
    if (!ok) {
        snprintf(why, whylen, "expected %s", r->expected);
        return false;
    }
    snprintf(v->exercise, sizeof v->exercise, "%s", value);
    return true;
}

static void write_exercise(const view_row *r, sl_text_buf *b, const sl_view *v)
{
    if (v->exercise[0])
        sl_text_buf_printf(b, "%s = %s\n", r->key, v->exercise);
}

void sl_view_clear(sl_view *v)
{
    memset(v, 0, sizeof *v);
}

int sl_view_key_count(void)
{
    return VIEW_KEYS;
}

const char *sl_view_key_name(int k)
{
    return k >= 0 && k < VIEW_KEYS ? view_keys[k].key : NULL;
}

const char *sl_view_key_expected(int k)
{
    static char buf[SL_VIEW_MAX_KEYS][512];
    if (k < 0 || k >= VIEW_KEYS)
        return NULL;
    const view_row *r = &view_keys[k];
    if (r->expected)
        return r->expected;
    /* Built from the table once; the lists (modes, materials) are fixed
     * for the life of the program. */
    if (!buf[k][0]) {
        switch (r->type) {
        case VK_INT: snprintf(buf[k], sizeof buf[k], "an integer from %d to %d", r->lo, row_hi(r)); break;
        case VK_BOOL: snprintf(buf[k], sizeof buf[k], "true or false"); break;
        case VK_NAMED: {
            char list[480];
            names_list(r, list, sizeof list);
            snprintf(buf[k], sizeof buf[k], "one of %s", list);
            break;
        }
        default: snprintf(buf[k], sizeof buf[k], "a value"); break;
        }
    }
    return buf[k];
}

bool sl_view_gives(const sl_view *v, const char *key)
{
    for (int k = 0; k < VIEW_KEYS; k++)
        if (strcmp(view_keys[k].key, key) == 0)
            return (v->given >> k) & 1u;
    return false;
}

bool sl_view_key_read(int k, const char *value, sl_view *v, char *why, size_t whylen)
{
    if (k < 0 || k >= VIEW_KEYS) {
        snprintf(why, whylen, "no such key");
        return false;
    }
    const view_row *r = &view_keys[k];
    sl_view next = *v;
    bool ok = false;
    switch (r->type) {
    case VK_INT: {
        char *end;
        errno = 0;
        long i = strtol(value, &end, 10);
        ok = *value && !*end && errno != ERANGE && i >= r->lo && i <= row_hi(r);
        if (ok)
            set_int(r, &next, (int)i);
        else
            snprintf(why, whylen, "expected an integer from %d to %d", r->lo, row_hi(r));
        break;
    }
    case VK_BOOL: {
        static const char *const yes[] = {"true", "on", "yes", "1"}, *const no[] = {"false", "off",
                                                                                    "no", "0"};
        for (int i = 0; i < 4 && !ok; i++) {
            if (strcmp(value, yes[i]) == 0 || strcmp(value, no[i]) == 0) {
                set_int(r, &next, strcmp(value, yes[i]) == 0);
                ok = true;
            }
        }
        if (!ok)
            snprintf(why, whylen, "expected true or false");
        break;
    }
    case VK_ANGLES: {
        float a[4];
        ok = sl_scene_parse_numbers(value, a, r->hi, r->expected, why, whylen);
        for (int i = 0; ok && i < r->hi; i++) {
            /* Wrapped as --rotate wraps: the state keeps [0, 360). */
            a[i] = sl_wrap_degrees(a[i]);
            memcpy(field(r, &next) + i * sizeof(float), &a[i], sizeof(float));
        }
        break;
    }
    case VK_NAMED: {
        if (r->none && strcmp(value, "none") == 0) {
            set_int(r, &next, -1);
            ok = true;
        }
        for (int i = 0; !ok && r->name(i); i++) {
            if (strcmp(value, r->name(i)) == 0 && (!r->allowed || r->allowed(i))) {
                set_int(r, &next, i);
                ok = true;
            }
        }
        if (!ok)
            snprintf(why, whylen, "expected %s", sl_view_key_expected(k));
        break;
    }
    case VK_CUSTOM: ok = r->read(r, value, &next, why, whylen); break;
    }
    if (!ok)
        return false;
    next.given |= 1ull << k;
    *v = next;
    return true;
}

void sl_view_apply(const sl_view *v, sl_lab *lab)
{
    for (int k = 0; k < VIEW_KEYS; k++) {
        const view_row *r = &view_keys[k];
        if (!((v->given >> k) & 1u) || r->part == VK_VIEW)
            continue;
        char *to = r->part == VK_STATE ? (char *)&lab->s : (char *)&lab->ov;
        size_t n = r->type == VK_ANGLES ? (size_t)r->hi * sizeof(float) : r->size;
        memcpy(to + r->offset, cfield(r, v), n);
    }
    if (sl_view_gives(v, "draw"))
        sl_lab_set_path(lab, v->s.path);
    if (sl_view_gives(v, "depth") && v->s.depth > lab->max_depth)
        lab->max_depth = v->s.depth;
}

static void write_row(const view_row *r, sl_text_buf *b, const sl_view *v)
{
    char f[SL_DECIMAL_MAX];
    switch (r->type) {
    case VK_INT: sl_text_buf_printf(b, "%s = %d\n", r->key, get_int(r, v)); break;
    case VK_BOOL: sl_text_buf_printf(b, "%s = %s\n", r->key, get_int(r, v) ? "true" : "false"); break;
    case VK_ANGLES:
        sl_text_buf_printf(b, "%s =", r->key);
        for (int i = 0; i < r->hi; i++) {
            float a;
            memcpy(&a, cfield(r, v) + i * sizeof(float), sizeof a);
            sl_text_buf_printf(b, " %s", sl_decimal_float(a, f));
        }
        sl_text_buf_printf(b, "\n");
        break;
    case VK_NAMED: {
        int i = get_int(r, v);
        const char *name = i < 0 && r->none ? "none" : r->name(i);
        if (name)
            sl_text_buf_printf(b, "%s = %s\n", r->key, name);
        break;
    }
    case VK_CUSTOM: r->write(r, b, v); break;
    }
}

/* ---- the scene's sections -------------------------------------------- */

static void vec(sl_text_buf *b, const char *key, const float *v, int n)
{
    char f[SL_DECIMAL_MAX];
    sl_text_buf_printf(b, "%s =", key);
    for (int i = 0; i < n; i++)
        sl_text_buf_printf(b, " %s", sl_decimal_float(v[i], f));
    sl_text_buf_printf(b, "\n");
}

static void one(sl_text_buf *b, const char *key, float v)
{
    vec(b, key, &v, 1);
}

static void write_scene(sl_text_buf *b, const sl_scene *s)
{
    static const char *const cm[] = {"off", "ambient", "diffuse", "ambient_and_diffuse",
                                     "specular", "emission"};
    static const char *const objects[] = {"sphere", "fan"};
    static const char *const norm[] = {"off", "normalize", "rescale"};
    static const char *const shades[] = {"mode", "flat", "smooth"};
    /* Every key is written, GL's defaults too: the file says the whole
     * state, and a reader need not know GL's tables. */
    sl_text_buf_printf(b, "\n[model]\n");
    vec(b, "ambient", s->model_ambient, 4);
    sl_text_buf_printf(b, "local_viewer = %s\n", s->local_viewer ? "true" : "false");
    sl_text_buf_printf(b, "two_side = %s\n", s->two_side ? "true" : "false");
    sl_text_buf_printf(b, "color_material = %s\n", cm[s->color_material]);
    vec(b, "color", s->color, 4);
    sl_text_buf_printf(b, "lighting = %s\n", s->lighting ? "true" : "false");
    sl_text_buf_printf(b, "object = %s\n", objects[s->object]);
    vec(b, "scale", s->scale, 3);
    sl_text_buf_printf(b, "normalize = %s\n", norm[s->normalize]);
    sl_text_buf_printf(b, "shade = %s\n", shades[s->shade]);
    sl_text_buf_printf(b, "clip = %s\n", s->clip ? "true" : "false");

    const sl_material *m = &s->material;
    sl_text_buf_printf(b, "\n[material]\n");
    vec(b, "ambient", m->ambient, 4);
    vec(b, "diffuse", m->diffuse, 4);
    vec(b, "specular", m->specular, 4);
    vec(b, "emission", m->emission, 4);
    one(b, "shininess", m->shininess);

    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &s->lights[i];
        sl_light gl;
        sl_light_gl_defaults(&gl, i);
        gl.enabled = l->enabled;
        /* A section turns its light on; a light that is off is written
         * only when it holds values of its own (a preset's, kept for when
         * it is turned on), marked so. */
        if (!l->enabled && memcmp(&gl, l, sizeof gl) == 0)
            continue;
        sl_text_buf_printf(b, "\n[light%d]\n", i);
        if (!l->enabled)
            sl_text_buf_printf(b, "enabled = false\n");
        vec(b, "position", l->position, 4);
        vec(b, "ambient", l->ambient, 4);
        vec(b, "diffuse", l->diffuse, 4);
        vec(b, "specular", l->specular, 4);
        vec(b, "spot_direction", l->spot_direction, 3);
        one(b, "spot_cutoff", l->spot_cutoff);
        one(b, "spot_exponent", l->spot_exponent);
        vec(b, "attenuation", l->attenuation, 3);
        sl_text_buf_printf(b, "light_frame = %s\n", sl_light_frame_name(l->frame));
    }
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
    for (int k = 0; k < VIEW_KEYS; k++)
        write_row(&view_keys[k], &b, &v);
    write_scene(&b, &lab->s.scene);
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
    if (!strchr(name_or_path, '/') && !strchr(name_or_path, '.')) {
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
