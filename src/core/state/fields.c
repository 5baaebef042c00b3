/* fields.c - the picture's state, one row per field (see fields.h). */
#include "core/state/fields.h"

#include <stdio.h>
#include <string.h>

#include "core/geom/mesh.h"
#include "core/lab/keys/lab_lights.h"
#include "core/math/decimal.h"
#include "core/math/parse.h"
#include "core/scene/materials.h"
#include "core/state/compare_cells.h"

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

#define STATE(m)                                                                             \
    .part = SL_FIELD_STATE, .offset = offsetof(sl_state, m), .size = sizeof(((sl_state *)0)->m)
#define OVERLAY(m)                                                                           \
    .part = SL_FIELD_OVERLAYS, .offset = offsetof(sl_overlays, m),                           \
    .size = sizeof(((sl_overlays *)0)->m)

/* One row per field, in the order the state file writes them and --help
 * lists their flags. */
static const sl_field fields[] = {
    {.key = "mode", .flag = "--mode", .tour = "mode", .arg = "M", .type = SL_FIELD_NAMED,
     STATE(mode), .name = mode_name, .help = "{names} (default flat)"},
    {.key = "compared", .flag = "--compared", .tour = "compared", .arg = "M",
     .type = SL_FIELD_NAMED, STATE(compared), .name = mode_name, .allowed = mode_is_geometry,
     .help = "the mode error mode measures: {names} (default: the mode left by keys 4/5/m, "
             "else subdivide)"},
    {.key = "depth", .flag = "--depth", .tour = "depth", .arg = "D", .type = SL_FIELD_INT,
     STATE(depth), .lo = 0, .hi = SL_MESH_MAX_DEPTH,
     .help = "subdivision depth {range} (default 2), or auto: the cheapest depth whose "
             "silhouette is within half a pixel and shading within 1 level RMSE of the "
             "reference"},
    {.key = "rotate", .flag = "--rotate", .tour = "rotate", .arg = "X,Y", .type = SL_FIELD_ANGLES,
     STATE(rot_x), .hi = 2, .expected = "X Y: degrees about x, then about y",
     .help = "degrees about x, then about y (default 0,0)"},
    {.key = "polygon", .flag = "--polygon", .tour = "polygon", .arg = "P", .type = SL_FIELD_NAMED,
     STATE(line), .name = polygon_name, .help = "{names} (default fill)"},
    {.key = "normals", .flag = "--normals", .arg = "N", .type = SL_FIELD_NAMED, STATE(normals),
     .name = normals_name,
     .help = "the geometry modes' vertex normals: {names}; mode (the default) is flat's face "
             "normals and the others' sphere normals, average the normalized sum of the "
             "adjacent faces' (slides 46-47)"},
    {.key = "solid", .flag = "--solid", .arg = "S", .type = SL_FIELD_NAMED, STATE(solid),
     .name = solid_name, .help = "the solid subdivided (the S key): {names} (default icosahedron)"},
    {.key = "subdivision", .flag = "--subdivision", .arg = "S", .type = SL_FIELD_NAMED,
     STATE(subdivision), .name = subdivision_name,
     .help = "{names}: push (the default) moves the midpoints onto the sphere (slides 62-63), "
             "bisect leaves them on the solid's faces (slides 60-61), centre and angles are "
             "slide 61's computing center and bisecting angles (3 triangles from each at its "
             "centroid, 6 by its angle bisectors, pushed; angles to depth 7), adaptive pushes "
             "but splits only where the picture's error is, for the view (subdivide mode)"},
    {.key = "draw", .flag = "--draw", .arg = "P", .type = SL_FIELD_NAMED, STATE(path),
     .name = draw_name,
     .help = "{names} (default auto: the renderer picks per depth, by measurement)"},
    {.key = "camera", .flag = "--camera", .arg = "C", .type = SL_FIELD_NAMED,
     STATE(camera.projection), .name = projection_name,
     .help = "{names} (default ortho; the v key)"},
    {.key = "orbit", .flag = "--orbit", .arg = "YAW,PITCH", .type = SL_FIELD_ANGLES,
     STATE(camera.yaw), .hi = 2, .expected = "YAW PITCH: degrees the camera orbits the origin",
     .help = "the camera's orbit about the origin in degrees (default 0,0)"},
    {.key = "light_setup", .type = SL_FIELD_NAMED, STATE(light_setup), .name = sl_light_setup_name,
     .none = true},
    {.key = "material", .type = SL_FIELD_NAMED, STATE(material), .name = material_name,
     .none = true},
    {.key = "norm_case", .type = SL_FIELD_INT, STATE(norm_case), .lo = 0, .hi = -1},
    {.key = "light_sel", .type = SL_FIELD_INT, STATE(light_sel), .lo = 0, .hi = SL_MAX_LIGHTS - 1},
    {.key = "compare", .flag = "--compare", .tour = "compare", .type = SL_FIELD_BOOL,
     OVERLAY(compare), .help = "every mode side by side (the c key), for slides"},
    {.key = "compare_set", .flag = "--compare-set", .arg = "S", .type = SL_FIELD_NAMED,
     OVERLAY(compare_set), .name = compare_set_name,
     .help = "the compare view on, with these cells (the C key): {names}; viewer is the local "
             "viewer off and on, normalize slides 43-45, shading slide 49's flat, Gouraud and "
             "Phong on one sphere"},
    {.key = "gizmo", .type = SL_FIELD_BOOL, OVERLAY(gizmo)},
    {.key = "plate", .flag = "--materials", .tour = "plate", .type = SL_FIELD_BOOL,
     OVERLAY(plate),
     .help = "every material preset as a labelled sphere (the P key)"},
};
#define FIELDS ((int)(sizeof fields / sizeof fields[0]))

/* The angles of ANGLES rows are consecutive floats; named and int fields
 * are stored as ints (or a bool: polygon). */
_Static_assert(offsetof(sl_state, rot_y) == offsetof(sl_state, rot_x) + sizeof(float),
               "rot_x and rot_y are adjacent");
_Static_assert(offsetof(sl_camera, pitch) == offsetof(sl_camera, yaw) + sizeof(float),
               "yaw and pitch are adjacent");
_Static_assert(sizeof(sl_mode) == sizeof(int) && sizeof(sl_draw_path) == sizeof(int) &&
                   sizeof(sl_projection) == sizeof(int) && sizeof(sl_compare_set) == sizeof(int),
               "enums are stored as ints");
_Static_assert(sizeof(sl_normals) == sizeof(int) && sizeof(sl_solid) == sizeof(int) &&
                   sizeof(sl_subdivision) == sizeof(int),
               "enums are stored as ints");

int sl_field_count(void)
{
    return FIELDS;
}

const sl_field *sl_field_at(int k)
{
    return k >= 0 && k < FIELDS ? &fields[k] : NULL;
}

int sl_field_index(const sl_field *f)
{
    return (int)(f - fields);
}

const sl_field *sl_field_by_key(const char *key)
{
    for (int k = 0; k < FIELDS; k++)
        if (strcmp(fields[k].key, key) == 0)
            return &fields[k];
    return NULL;
}

const sl_field *sl_field_by_tour(const char *key)
{
    for (int k = 0; k < FIELDS; k++)
        if (fields[k].tour && strcmp(fields[k].tour, key) == 0)
            return &fields[k];
    return NULL;
}

const sl_field *sl_field_by_flag(const char *arg)
{
    for (int k = 0; k < FIELDS; k++) {
        const char *flag = fields[k].flag;
        if (!flag)
            continue;
        size_t n = strlen(flag);
        /* A switch has no "=value" form. */
        if (strncmp(arg, flag, n) == 0 && (arg[n] == '\0' || (arg[n] == '=' && fields[k].arg)))
            return &fields[k];
    }
    return NULL;
}

static int row_hi(const sl_field *f)
{
    /* norm_case's last case is lab_lights.c's. */
    return f->hi < 0 ? sl_norm_case_count() - 1 : f->hi;
}

static char *place(const sl_field *f, sl_state *s, sl_overlays *ov)
{
    return (f->part == SL_FIELD_STATE ? (char *)s : (char *)ov) + f->offset;
}

static const char *cplace(const sl_field *f, const sl_state *s, const sl_overlays *ov)
{
    return place(f, (sl_state *)s, (sl_overlays *)ov);
}

static int get_int(const sl_field *f, const sl_state *s, const sl_overlays *ov)
{
    if (f->size == sizeof(bool)) {
        bool b;
        memcpy(&b, cplace(f, s, ov), sizeof b);
        return b;
    }
    int i;
    memcpy(&i, cplace(f, s, ov), sizeof i);
    return i;
}

static void set_int(const sl_field *f, sl_state *s, sl_overlays *ov, int i)
{
    if (f->size == sizeof(bool)) {
        bool b = i != 0;
        memcpy(place(f, s, ov), &b, sizeof b);
    } else {
        memcpy(place(f, s, ov), &i, sizeof i);
    }
}

static size_t field_bytes(const sl_field *f)
{
    return f->type == SL_FIELD_ANGLES ? (size_t)f->hi * sizeof(float) : f->size;
}

const char *sl_field_names(const sl_field *f, char *buf, size_t size)
{
    int count = 0;
    for (int i = 0; f->name && f->name(i); i++)
        count += !f->allowed || f->allowed(i);
    size_t n = 0;
    int k = 0;
    buf[0] = '\0';
    if (f->none) {
        n += (size_t)snprintf(buf, size, "none");
        k++;
        count++;
    }
    for (int i = 0; f->name && f->name(i) && n < size; i++) {
        if (f->allowed && !f->allowed(i))
            continue;
        const char *sep = k == 0 ? "" : k == count - 1 ? " or " : ", ";
        n += (size_t)snprintf(buf + n, size - n, "%s%s", sep, f->name(i));
        k++;
    }
    return buf;
}

const char *sl_field_expected(const sl_field *f)
{
    static char buf[64][512];
    int k = sl_field_index(f);
    if (f->expected)
        return f->expected;
    /* Built from the table once; the lists (modes, materials) are fixed
     * for the life of the program. */
    if (!buf[k][0]) {
        switch (f->type) {
        case SL_FIELD_INT:
            snprintf(buf[k], sizeof buf[k], "an integer from %d to %d", f->lo, row_hi(f));
            break;
        case SL_FIELD_BOOL: snprintf(buf[k], sizeof buf[k], "true or false"); break;
        case SL_FIELD_NAMED: {
            /* "one of a, b, c": the messages' form, a list to pick from. */
            size_t n = (size_t)snprintf(buf[k], sizeof buf[k], "one of ");
            if (f->none)
                n += (size_t)snprintf(buf[k] + n, sizeof buf[k] - n, "none");
            for (int i = 0; f->name(i) && n < sizeof buf[k]; i++)
                if (!f->allowed || f->allowed(i))
                    n += (size_t)snprintf(buf[k] + n, sizeof buf[k] - n, "%s%s",
                                          n > 7 ? ", " : "", f->name(i));
            break;
        }
        case SL_FIELD_ANGLES: snprintf(buf[k], sizeof buf[k], "%d angles", f->hi); break;
        }
    }
    return buf[k];
}
_Static_assert(sizeof fields / sizeof fields[0] <= 64, "sl_field_expected has a line per row");

bool sl_field_read(const sl_field *f, const char *value, sl_state *s, sl_overlays *ov, char *why,
                   size_t whylen)
{
    switch (f->type) {
    case SL_FIELD_INT: {
        long i;
        if (!sl_whole_long(value, f->lo, row_hi(f), &i))
            return sl_fail(why, whylen, "expected %s", sl_field_expected(f));
        set_int(f, s, ov, (int)i);
        return true;
    }
    case SL_FIELD_BOOL: {
        bool b;
        if (!sl_parse_bool(value, &b))
            return sl_fail(why, whylen, "expected true or false");
        set_int(f, s, ov, b);
        return true;
    }
    case SL_FIELD_ANGLES: {
        float a[4];
        if (!sl_parse_numbers(value, a, f->hi, f->expected, why, whylen))
            return false;
        for (int i = 0; i < f->hi; i++)
            if (a[i] < -1e6f || a[i] > 1e6f)
                return sl_fail(why, whylen, "expected %s, each within +-1e6", f->expected);
        for (int i = 0; i < f->hi; i++) {
            /* The state keeps [0, 360), as the arrow keys do. */
            a[i] = sl_wrap_degrees(a[i]);
            memcpy(place(f, s, ov) + i * sizeof(float), &a[i], sizeof(float));
        }
        return true;
    }
    case SL_FIELD_NAMED:
        if (f->none && strcmp(value, "none") == 0) {
            set_int(f, s, ov, -1);
            return true;
        }
        for (int i = 0; f->name(i); i++) {
            if (strcmp(value, f->name(i)) == 0 && (!f->allowed || f->allowed(i))) {
                set_int(f, s, ov, i);
                return true;
            }
        }
        return sl_fail(why, whylen, "expected %s", sl_field_expected(f));
    }
    return false;
}

const char *sl_field_write(const sl_field *f, const sl_state *s, const sl_overlays *ov, char *buf,
                           size_t size)
{
    buf[0] = '\0';
    switch (f->type) {
    case SL_FIELD_INT: snprintf(buf, size, "%d", get_int(f, s, ov)); break;
    case SL_FIELD_BOOL: snprintf(buf, size, "%s", get_int(f, s, ov) ? "true" : "false"); break;
    case SL_FIELD_ANGLES: {
        size_t n = 0;
        for (int i = 0; i < f->hi && n < size; i++) {
            float a;
            char d[SL_DECIMAL_MAX];
            memcpy(&a, cplace(f, s, ov) + i * sizeof(float), sizeof a);
            n += (size_t)snprintf(buf + n, size - n, "%s%s", i ? " " : "", sl_decimal_float(a, d));
        }
        break;
    }
    case SL_FIELD_NAMED: {
        int i = get_int(f, s, ov);
        const char *name = i < 0 && f->none ? "none" : f->name(i);
        if (name)
            snprintf(buf, size, "%s", name);
        break;
    }
    }
    return buf;
}

void sl_field_copy(const sl_field *f, const sl_state *from_s, const sl_overlays *from_ov,
                   sl_state *s, sl_overlays *ov)
{
    memcpy(place(f, s, ov), cplace(f, from_s, from_ov), field_bytes(f));
}

const char *sl_field_help(const sl_field *f, char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (const char *h = f->help ? f->help : ""; *h && n + 1 < size;) {
        char part[512];
        const char *put = NULL;
        size_t skip = 1;
        if (strncmp(h, "{names}", 7) == 0) {
            put = sl_field_names(f, part, sizeof part);
            skip = 7;
        } else if (strncmp(h, "{range}", 7) == 0) {
            snprintf(part, sizeof part, "%d-%d", f->lo, row_hi(f));
            put = part;
            skip = 7;
        }
        if (put) {
            n += (size_t)snprintf(buf + n, size - n, "%s", put);
        } else {
            buf[n++] = *h;
            buf[n] = '\0';
        }
        h += skip;
    }
    return buf;
}
