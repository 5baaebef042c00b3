/* exercise_fields.c - the graded fields of the state: names, values,
 * the locked field that differs and the feedback on the allowed ones
 * (see exercise_fields.h). */
#include "core/lab/exercise_fields.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/lab/lab_ranges.h"


typedef enum { T_NUMBER, T_SWITCH, T_CHOICE } field_type;

typedef struct field_row {
    const char *name;     /* after "lightN." for a light's */
    bool light;
    const char *channels; /* space-separated names of channels 0.., NULL: a scalar */
    field_type type;
    const char *const *choices; /* T_CHOICE's names, by value, NULL-ended; NULL: a name function */
    const char *(*choice_name)(int v);
} field_row;

static const char *const normalize_names[] = {"off", "on", "rescale", NULL};
static const char *const shade_names[] = {"mode", "flat", "smooth", NULL};
static const char *const object_names[] = {"sphere", "fan", NULL};
static const char *const polygon_names[] = {"fill", "line", NULL};
static const char *const color_material_names[] = {
    "off", "ambient", "diffuse", "ambient_and_diffuse", "specular", "emission", NULL};

static const char *mode_choice(int v) { return sl_mode_name((sl_mode)v); }
static const char *frame_choice(int v) { return sl_light_frame_name((sl_light_frame)v); }
static const char *projection_choice(int v) { return sl_projection_name((sl_projection)v); }
static const char *normals_choice(int v) { return sl_normals_name((sl_normals)v); }
static const char *solid_choice(int v) { return sl_solid_name((sl_solid)v); }
static const char *subdivision_choice(int v) { return sl_subdivision_name((sl_subdivision)v); }

static const field_row rows[SL_XF_COUNT] = {
    [SL_PK_LIGHT_AMBIENT] = {"ambient", true, "r g b a", T_NUMBER, NULL, NULL},
    [SL_PK_LIGHT_DIFFUSE] = {"diffuse", true, "r g b a", T_NUMBER, NULL, NULL},
    [SL_PK_LIGHT_SPECULAR] = {"specular", true, "r g b a", T_NUMBER, NULL, NULL},
    [SL_PK_LIGHT_POSITION] = {"position", true, "x y z w", T_NUMBER, NULL, NULL},
    [SL_PK_SPOT_DIRECTION] = {"spot_direction", true, "x y z", T_NUMBER, NULL, NULL},
    [SL_PK_SPOT_CUTOFF] = {"spot_cutoff", true, NULL, T_NUMBER, NULL, NULL},
    [SL_PK_SPOT_EXPONENT] = {"spot_exponent", true, NULL, T_NUMBER, NULL, NULL},
    [SL_PK_ATTENUATION] = {"attenuation", true, "constant linear quadratic", T_NUMBER, NULL, NULL},
    [SL_PK_MODEL_AMBIENT] = {"model.ambient", false, "r g b a", T_NUMBER, NULL, NULL},
    [SL_PK_COLOR] = {"color", false, "r g b a", T_NUMBER, NULL, NULL},
    [SL_PK_MAT_AMBIENT] = {"material.ambient", false, "r g b a", T_NUMBER, NULL, NULL},
    [SL_PK_MAT_DIFFUSE] = {"material.diffuse", false, "r g b a", T_NUMBER, NULL, NULL},
    [SL_PK_MAT_SPECULAR] = {"material.specular", false, "r g b a", T_NUMBER, NULL, NULL},
    [SL_PK_MAT_EMISSION] = {"material.emission", false, "r g b a", T_NUMBER, NULL, NULL},
    [SL_PK_SHININESS] = {"material.shininess", false, NULL, T_NUMBER, NULL, NULL},
    [SL_PK_ROT_X] = {"rotate.x", false, NULL, T_NUMBER, NULL, NULL},
    [SL_PK_ROT_Y] = {"rotate.y", false, NULL, T_NUMBER, NULL, NULL},
    [SL_PK_DEPTH] = {"depth", false, NULL, T_NUMBER, NULL, NULL},
    [SL_PK_CAM_PITCH] = {"orbit.pitch", false, NULL, T_NUMBER, NULL, NULL},
    [SL_PK_CAM_YAW] = {"orbit.yaw", false, NULL, T_NUMBER, NULL, NULL},
    [SL_XF_LIGHT_ENABLED] = {"enabled", true, NULL, T_SWITCH, NULL, NULL},
    [SL_XF_LIGHT_FRAME] = {"frame", true, NULL, T_CHOICE, NULL, frame_choice},
    [SL_XF_LIGHTING] = {"lighting", false, NULL, T_SWITCH, NULL, NULL},
    [SL_XF_LOCAL_VIEWER] = {"model.local_viewer", false, NULL, T_SWITCH, NULL, NULL},
    [SL_XF_TWO_SIDE] = {"model.two_side", false, NULL, T_SWITCH, NULL, NULL},
    [SL_XF_CLIP] = {"clip", false, NULL, T_SWITCH, NULL, NULL},
    [SL_XF_COLOR_MATERIAL] = {"color_material", false, NULL, T_CHOICE, color_material_names, NULL},
    [SL_XF_SCALE] = {"scale", false, "x y z", T_NUMBER, NULL, NULL},
    [SL_XF_NORMALIZE] = {"normalize", false, NULL, T_CHOICE, normalize_names, NULL},
    [SL_XF_SHADE] = {"shade", false, NULL, T_CHOICE, shade_names, NULL},
    [SL_XF_OBJECT] = {"object", false, NULL, T_CHOICE, object_names, NULL},
    [SL_XF_MODE] = {"mode", false, NULL, T_CHOICE, NULL, mode_choice},
    [SL_XF_POLYGON] = {"polygon", false, NULL, T_CHOICE, polygon_names, NULL},
    [SL_XF_PROJECTION] = {"camera", false, NULL, T_CHOICE, NULL, projection_choice},
    [SL_XF_NORMALS] = {"normals", false, NULL, T_CHOICE, NULL, normals_choice},
    [SL_XF_SOLID] = {"solid", false, NULL, T_CHOICE, NULL, solid_choice},
    [SL_XF_SUBDIVISION] = {"subdivision", false, NULL, T_CHOICE, NULL, subdivision_choice},
    [SL_XF_BACK_MATERIAL] = {"back_material", false, NULL, T_SWITCH, NULL, NULL},
    [SL_XF_BACK_AMBIENT] = {"back_material.ambient", false, "r g b a", T_NUMBER, NULL, NULL},
    [SL_XF_BACK_DIFFUSE] = {"back_material.diffuse", false, "r g b a", T_NUMBER, NULL, NULL},
    [SL_XF_BACK_SPECULAR] = {"back_material.specular", false, "r g b a", T_NUMBER, NULL, NULL},
    [SL_XF_BACK_EMISSION] = {"back_material.emission", false, "r g b a", T_NUMBER, NULL, NULL},
    [SL_XF_BACK_SHININESS] = {"back_material.shininess", false, NULL, T_NUMBER, NULL, NULL},
};

static int channel_count(const field_row *r)
{
    if (!r->channels)
        return 1;
    int n = 1;
    for (const char *c = r->channels; *c; c++)
        n += *c == ' ';
    return n;
}

/* The name of channel i of a space-separated list, into buf. */
static const char *channel_name(const char *channels, int i, char *buf, size_t size)
{
    const char *s = channels;
    for (; i > 0 && *s; i--)
        s += strcspn(s, " ") + (s[strcspn(s, " ")] == ' ');
    snprintf(buf, size, "%.*s", (int)strcspn(s, " "), s);
    return buf;
}

/* The value of a field of s, as a double (switches and choices as 0, 1, ...). */
static double value_of(const sl_state *s, int kind, int light, int channel)
{
    const sl_scene *sc = &s->scene;
    const sl_light *l = &sc->lights[light >= 0 && light < SL_MAX_LIGHTS ? light : 0];
    const sl_material *m = &sc->material, *bk = &sc->back;
    switch (kind) {
    case SL_PK_LIGHT_AMBIENT: return l->ambient[channel];
    case SL_PK_LIGHT_DIFFUSE: return l->diffuse[channel];
    case SL_PK_LIGHT_SPECULAR: return l->specular[channel];
    case SL_PK_LIGHT_POSITION: return l->position[channel];
    case SL_PK_SPOT_DIRECTION: return l->spot_direction[channel];
    case SL_PK_SPOT_CUTOFF: return l->spot_cutoff;
    case SL_PK_SPOT_EXPONENT: return l->spot_exponent;
    case SL_PK_ATTENUATION: return l->attenuation[channel];
    case SL_PK_MODEL_AMBIENT: return sc->model_ambient[channel];
    case SL_PK_COLOR: return sc->color[channel];
    case SL_PK_MAT_AMBIENT: return m->ambient[channel];
    case SL_PK_MAT_DIFFUSE: return m->diffuse[channel];
    case SL_PK_MAT_SPECULAR: return m->specular[channel];
    case SL_PK_MAT_EMISSION: return m->emission[channel];
    case SL_PK_SHININESS: return m->shininess;
    case SL_PK_ROT_X: return s->rot_x;
    case SL_PK_ROT_Y: return s->rot_y;
    case SL_PK_DEPTH: return s->depth;
    case SL_PK_CAM_PITCH: return s->camera.pitch;
    case SL_PK_CAM_YAW: return s->camera.yaw;
    case SL_XF_LIGHT_ENABLED: return l->enabled;
    case SL_XF_LIGHT_FRAME: return l->frame;
    case SL_XF_LIGHTING: return sc->lighting;
    case SL_XF_LOCAL_VIEWER: return sc->local_viewer;
    case SL_XF_TWO_SIDE: return sc->two_side;
    case SL_XF_CLIP: return sc->clip;
    case SL_XF_COLOR_MATERIAL: return sc->color_material;
    case SL_XF_SCALE: return sc->scale[channel];
    case SL_XF_NORMALIZE: return sc->normalize;
    case SL_XF_SHADE: return sc->shade;
    case SL_XF_OBJECT: return sc->object;
    case SL_XF_MODE: return s->mode;
    case SL_XF_POLYGON: return s->line;
    case SL_XF_PROJECTION: return s->camera.projection;
    case SL_XF_NORMALS: return s->normals;
    case SL_XF_SOLID: return s->solid;
    case SL_XF_SUBDIVISION: return s->subdivision;
    case SL_XF_BACK_MATERIAL: return sc->back_own;
    case SL_XF_BACK_AMBIENT: return bk->ambient[channel];
    case SL_XF_BACK_DIFFUSE: return bk->diffuse[channel];
    case SL_XF_BACK_SPECULAR: return bk->specular[channel];
    case SL_XF_BACK_EMISSION: return bk->emission[channel];
    case SL_XF_BACK_SHININESS: return bk->shininess;
    default: return 0.0;
    }
}

/* The reference and error views draw the `compared` mode: there it is
 * part of the mode (the `mode` row), elsewhere it shows nowhere. */
static bool shows_compared(const sl_state *s)
{
    return !sl_mode_is_geometry(s->mode);
}

/* The back material's numbers light nothing while neither state has a
 * back of its own (both faces take the front's): K pressed twice leaves
 * them turquoise, and that is no change. */
static bool is_back_number(int kind)
{
    return kind >= SL_XF_BACK_AMBIENT && kind <= SL_XF_BACK_SHININESS;
}

static bool differs(const sl_state *a, const sl_state *b, int kind, int light, int channel)
{
    if (is_back_number(kind) && !a->scene.back_own && !b->scene.back_own)
        return false;
    double x = value_of(a, kind, light, channel), y = value_of(b, kind, light, channel);
    /* Exact: a saved state reads back bit for bit (state_file.h); NaN
     * differs from everything, as it should. */
    if (!(x == y))
        return true;
    return kind == SL_XF_MODE && (shows_compared(a) || shows_compared(b)) &&
           a->compared != b->compared;
}

bool sl_exercise_field_parse(const char *name, int *kind, int *light, int *channel)
{
    const char *rest = name;
    int li = -2; /* not given */
    if (strncmp(rest, "light", 5) == 0 && rest[5] != 'i') {
        if (rest[5] == '.') {
            li = -1;
            rest += 6;
        } else if (rest[5] >= '0' && rest[5] <= '7' && rest[6] == '.') {
            li = rest[5] - '0';
            rest += 7;
        } else {
            return false;
        }
    }
    for (int k = 1; k < SL_XF_COUNT; k++) {
        const field_row *r = &rows[k];
        size_t n = strlen(r->name);
        if (strncmp(rest, r->name, n) != 0 || (rest[n] != '\0' && rest[n] != '.'))
            continue;
        if (r->light != (li != -2))
            continue;
        int ch = -1;
        if (rest[n] == '.') {
            if (!r->channels)
                continue;
            char buf[32];
            for (int i = 0; i < channel_count(r); i++)
                if (strcmp(channel_name(r->channels, i, buf, sizeof buf), rest + n + 1) == 0)
                    ch = i;
            if (ch < 0)
                return false;
        }
        *kind = k;
        *light = r->light ? li : -1;
        *channel = ch;
        return true;
    }
    return false;
}

const char *sl_exercise_field_name(int kind, int light, int channel, char *buf, size_t size)
{
    if (kind < 1 || kind >= SL_XF_COUNT) {
        snprintf(buf, size, "field %d", kind);
        return buf;
    }
    const field_row *r = &rows[kind];
    char lpart[16] = "", cpart[32] = "";
    if (r->light)
        snprintf(lpart, sizeof lpart, light >= 0 ? "light%d." : "light.", light);
    if (r->channels && channel >= 0) {
        cpart[0] = '.';
        channel_name(r->channels, channel, cpart + 1, sizeof cpart - 1);
    }
    snprintf(buf, size, "%s%s%s", lpart, r->name, cpart);
    return buf;
}

bool sl_exercise_fields_allow(const sl_exercise_allow *allow, int count, int kind, int light,
                              int channel)
{
    for (int i = 0; i < count; i++) {
        const sl_exercise_allow *a = &allow[i];
        if (a->kind == kind && (a->light < 0 || a->light == light) &&
            (a->channel < 0 || a->channel == channel))
            return true;
    }
    return false;
}

/* A value as a person reads it: a number as %g, a switch on / off, a
 * choice by its name. */
static const char *say_value(const sl_state *s, int kind, int light, int channel, char *buf,
                             size_t size)
{
    const field_row *r = &rows[kind];
    double v = value_of(s, kind, light, channel);
    int iv = (int)v;
    const char *name = NULL;
    if (r->type == T_SWITCH)
        name = v != 0.0 ? "on" : "off";
    else if (r->type == T_CHOICE && r->choice_name)
        name = r->choice_name(iv);
    else if (r->type == T_CHOICE) {
        int n = 0;
        while (r->choices[n])
            n++;
        name = iv >= 0 && iv < n ? r->choices[iv] : NULL;
    }
    if (name)
        snprintf(buf, size, "%s", name);
    else
        snprintf(buf, size, "%g", v);
    if (kind == SL_XF_MODE && shows_compared(s)) {
        size_t n = strlen(buf);
        snprintf(buf + n, size - n, " of %s", sl_mode_name(s->compared));
    }
    return buf;
}

/* Calls fn for every field (kind, light, channel) in the table's order;
 * stops when fn returns false. */
typedef bool (*field_fn)(void *ctx, int kind, int light, int channel);
static void each_field(field_fn fn, void *ctx)
{
    for (int k = 1; k < SL_XF_COUNT; k++) {
        const field_row *r = &rows[k];
        int lights = r->light ? SL_MAX_LIGHTS : 1, channels = channel_count(r);
        for (int l = 0; l < lights; l++)
            for (int c = 0; c < channels; c++)
                if (!fn(ctx, k, r->light ? l : -1, r->channels ? c : -1))
                    return;
    }
}

typedef struct locked_ctx {
    const sl_exercise_allow *allow;
    int count;
    const sl_state *start, *s;
    char *msg;
    size_t size;
    bool found;
} locked_ctx;

static bool locked_one(void *p, int kind, int light, int channel)
{
    locked_ctx *c = p;
    int ch = channel < 0 ? 0 : channel;
    if (sl_exercise_fields_allow(c->allow, c->count, kind, light, channel) ||
        !differs(c->start, c->s, kind, light < 0 ? 0 : light, ch))
        return true;
    char name[64], is[48], was[48];
    snprintf(c->msg, c->size, "locked in this exercise: %s is %s, the start has %s",
             sl_exercise_field_name(kind, light, channel, name, sizeof name),
             say_value(c->s, kind, light, ch, is, sizeof is),
             say_value(c->start, kind, light, ch, was, sizeof was));
    c->found = true;
    return false;
}

bool sl_exercise_fields_locked(const sl_exercise_allow *allow, int count, const sl_state *start,
                               const sl_state *s, char *msg, size_t size)
{
    locked_ctx c = {allow, count, start, s, msg, size, false};
    if (size)
        msg[0] = '\0';
    each_field(locked_one, &c);
    return c.found;
}

/* The lab's range of a number GL takes any value of, where its keys and
 * panel stop (lab_ranges.h); the back material's colours, which
 * only the K key's presets set, are 0 to 1 as theirs are.  False for a
 * field whose range is GL's own (the state file refuses it outside) or
 * has none. */
static bool lab_range(int kind, int channel, double *lo, double *hi)
{
    if (kind >= SL_XF_BACK_AMBIENT && kind <= SL_XF_BACK_EMISSION) {
        *lo = 0.0, *hi = 1.0;
        return true;
    }
    return sl_lab_number_bounds(kind, channel, lo, hi);
}

/* For the range check, locked_ctx's fields without a start. */
static bool range_one(void *p, int kind, int light, int channel)
{
    locked_ctx *c = p;
    double lo, hi;
    if (!sl_exercise_fields_allow(c->allow, c->count, kind, light, channel) ||
        !lab_range(kind, channel, &lo, &hi))
        return true;
    int ch = channel < 0 ? 0 : channel;
    double v = value_of(c->s, kind, light < 0 ? 0 : light, ch);
    if (v >= lo && v <= hi)
        return true;
    char name[64], is[48];
    snprintf(c->msg, c->size,
             "%s is %s: outside the lab's range %g to %g, where its keys and panel stop (a "
             "state edited by hand)",
             sl_exercise_field_name(kind, light, channel, name, sizeof name),
             say_value(c->s, kind, light, ch, is, sizeof is), lo, hi);
    c->found = true;
    return false;
}

bool sl_exercise_fields_out_of_range(const sl_exercise_allow *allow, int count, const sl_state *s,
                                     char *msg, size_t size)
{
    locked_ctx c = {allow, count, NULL, s, msg, size, false};
    if (size)
        msg[0] = '\0';
    each_field(range_one, &c);
    return c.found;
}

typedef struct feedback_ctx {
    const sl_exercise_allow *allow;
    int count;
    const sl_state *start, *target, *s;
    char *msg;
    size_t size, used;
    int named, last_kind, last_light;
} feedback_ctx;

/* How a channel of s stands against the target's, from the start. */
static const char *verdict(const feedback_ctx *c, int kind, int light, int ch)
{
    if (rows[kind].type != T_NUMBER || kind == SL_PK_ROT_X || kind == SL_PK_ROT_Y ||
        kind == SL_PK_CAM_PITCH || kind == SL_PK_CAM_YAW) {
        /* A switch, a choice, or an angle (which wraps: no "more"). */
        if (!differs(c->start, c->s, kind, light, ch) &&
            differs(c->start, c->target, kind, light, ch))
            return "not yet";
        return "not as in the target";
    }
    double st = value_of(c->start, kind, light, ch), t = value_of(c->target, kind, light, ch),
           v = value_of(c->s, kind, light, ch);
    double want = t - st, got = v - st;
    if (want == 0.0)
        return "not as in the target";
    if (got == 0.0 || (got > 0.0) == (want > 0.0))
        return fabs(got) > fabs(want) ? "more than needed" : "not yet";
    return "the other way";
}

static bool feedback_one(void *p, int kind, int light, int channel)
{
    feedback_ctx *c = p;
    int li = light < 0 ? 0 : light, ch = channel < 0 ? 0 : channel;
    if (!sl_exercise_fields_allow(c->allow, c->count, kind, light, channel) ||
        !differs(c->target, c->s, kind, li, ch))
        return true;
    /* One phrase per field: the first channel that differs speaks for it. */
    if (kind == c->last_kind && light == c->last_light)
        return true;
    c->last_kind = kind;
    c->last_light = light;
    char name[64];
    int n = snprintf(c->msg + c->used, c->size - c->used, "%s%s: %s", c->named ? ", " : "",
                     sl_exercise_field_name(kind, light, -1, name, sizeof name),
                     verdict(c, kind, li, ch));
    if (n > 0 && (size_t)n < c->size - c->used)
        c->used += (size_t)n;
    c->named++;
    return true;
}

int sl_exercise_fields_feedback(const sl_exercise_allow *allow, int count, const sl_state *start,
                                const sl_state *target, const sl_state *s, char *msg, size_t size)
{
    if (!size)
        return 0;
    msg[0] = '\0';
    feedback_ctx c = {allow, count, start, target, s, msg, size, 0, 0, -1, -2};
    each_field(feedback_one, &c);
    return c.named;
}
