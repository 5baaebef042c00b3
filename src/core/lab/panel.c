/* panel.c - the live code panel's numbers: what each one is, its step and
 * range, the keys that select and change it, the mouse's hit test and
 * drag (see panel.h).  The text itself is glcalls.c's.  Over 500 lines:
 * one row per editable number of the lecture (field, step, range, words). */
#include "core/lab/panel.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/math/decimal.h"
#include "core/lab/exercise.h"
#include "core/lab/lab_ranges.h"
#include "core/state/frame.h"
#include "core/codegen/glcalls.h"
#include "os/printf.h"

/* Where a field stops, and why (the messages quote `why`). */
typedef enum range_kind {
    R_COLOUR,   /* [0, 1]: the lab's habit, as the a/d/x keys keep it */
    R_POSITION, /* [-10, 10]: the lab's, as Shift+arrows keep it */
    R_W,        /* 0 or 1 */
    R_DIRECTION,
    R_CUTOFF,   /* [0, 90] or 180: GL's */
    R_EXPONENT, /* [0, 128]: GL's */
    R_ATTENUATION,
    R_ANGLE,    /* wraps in [0, 360) */
    R_DEPTH,    /* [0, the lab's cap] */
} range_kind;

typedef struct kind_info {
    const char *name;     /* GL's name of the parameter */
    const char *owner;    /* "light" (with its index), "the material" or NULL */
    const char *channels; /* one letter per channel: "rgba", "xyzw", "xyz", or NULL */
    range_kind range;
    double step, fine;
} kind_info;

static const kind_info kinds[SL_PK_COUNT] = {
    [SL_PK_LIGHT_AMBIENT] = {"GL_AMBIENT", "light", "rgba", R_COLOUR, 0.05, 0.01},
    [SL_PK_LIGHT_DIFFUSE] = {"GL_DIFFUSE", "light", "rgba", R_COLOUR, 0.05, 0.01},
    [SL_PK_LIGHT_SPECULAR] = {"GL_SPECULAR", "light", "rgba", R_COLOUR, 0.05, 0.01},
    [SL_PK_LIGHT_POSITION] = {"GL_POSITION", "light", "xyzw", R_POSITION, 0.25, 0.05},
    [SL_PK_SPOT_DIRECTION] = {"GL_SPOT_DIRECTION", "light", "xyz", R_DIRECTION, 0.1, 0.01},
    [SL_PK_SPOT_CUTOFF] = {"GL_SPOT_CUTOFF", "light", NULL, R_CUTOFF, 5.0, 1.0},
    [SL_PK_SPOT_EXPONENT] = {"GL_SPOT_EXPONENT", "light", NULL, R_EXPONENT, 4.0, 1.0},
    [SL_PK_ATTENUATION] = {"GL_CONSTANT_ATTENUATION", "light", NULL, R_ATTENUATION, 0.1, 0.01},
    [SL_PK_MODEL_AMBIENT] = {"GL_LIGHT_MODEL_AMBIENT", NULL, "rgba", R_COLOUR, 0.05, 0.01},
    [SL_PK_COLOR] = {"glColor", NULL, "rgba", R_COLOUR, 0.05, 0.01},
    [SL_PK_MAT_AMBIENT] = {"GL_AMBIENT", "the material", "rgba", R_COLOUR, 0.05, 0.01},
    [SL_PK_MAT_DIFFUSE] = {"GL_DIFFUSE", "the material", "rgba", R_COLOUR, 0.05, 0.01},
    [SL_PK_MAT_SPECULAR] = {"GL_SPECULAR", "the material", "rgba", R_COLOUR, 0.05, 0.01},
    [SL_PK_MAT_EMISSION] = {"GL_EMISSION", "the material", "rgba", R_COLOUR, 0.05, 0.01},
    [SL_PK_SHININESS] = {"GL_SHININESS", NULL, NULL, R_EXPONENT, 4.0, 1.0},
    [SL_PK_ROT_X] = {"glRotatef's angle about x", NULL, NULL, R_ANGLE, 5.0, 1.0},
    [SL_PK_ROT_Y] = {"glRotatef's angle about y", NULL, NULL, R_ANGLE, 5.0, 1.0},
    [SL_PK_DEPTH] = {"the subdivision depth", NULL, NULL, R_DEPTH, 1.0, 1.0},
    [SL_PK_CAM_PITCH] = {"the camera's pitch (glRotatef about x)", NULL, NULL, R_ANGLE, 5.0, 1.0},
    [SL_PK_CAM_YAW] = {"the camera's yaw (glRotatef about -y)", NULL, NULL, R_ANGLE, 5.0, 1.0},
};

static const char *const attenuation_names[3] = {"GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION",
                                                 "GL_QUADRATIC_ATTENUATION"};

static bool valid(sl_panel_sel f)
{
    if (f.kind <= SL_PK_NONE || f.kind >= SL_PK_COUNT || f.light < 0 || f.light >= SL_MAX_LIGHTS)
        return false;
    const kind_info *k = &kinds[f.kind];
    int channels = k->channels ? (int)strlen(k->channels) : f.kind == SL_PK_ATTENUATION ? 3 : 1;
    return f.channel >= 0 && f.channel < channels;
}

/* The float behind a field (NULL for the depth, an int). */
static float *float_of(sl_lab *lab, sl_panel_sel f)
{
    sl_scene *s = &lab->s.scene;
    sl_light *l = &s->lights[f.light];
    switch ((sl_panel_kind)f.kind) {
    case SL_PK_LIGHT_AMBIENT: return &l->ambient[f.channel];
    case SL_PK_LIGHT_DIFFUSE: return &l->diffuse[f.channel];
    case SL_PK_LIGHT_SPECULAR: return &l->specular[f.channel];
    case SL_PK_LIGHT_POSITION: return &l->position[f.channel];
    case SL_PK_SPOT_DIRECTION: return &l->spot_direction[f.channel];
    case SL_PK_SPOT_CUTOFF: return &l->spot_cutoff;
    case SL_PK_SPOT_EXPONENT: return &l->spot_exponent;
    case SL_PK_ATTENUATION: return &l->attenuation[f.channel];
    case SL_PK_MODEL_AMBIENT: return &s->model_ambient[f.channel];
    case SL_PK_COLOR: return &s->color[f.channel];
    case SL_PK_MAT_AMBIENT: return &s->material.ambient[f.channel];
    case SL_PK_MAT_DIFFUSE: return &s->material.diffuse[f.channel];
    case SL_PK_MAT_SPECULAR: return &s->material.specular[f.channel];
    case SL_PK_MAT_EMISSION: return &s->material.emission[f.channel];
    case SL_PK_SHININESS: return &s->material.shininess;
    case SL_PK_ROT_X: return &lab->s.rot_x;
    case SL_PK_ROT_Y: return &lab->s.rot_y;
    case SL_PK_CAM_PITCH: return &lab->s.camera.pitch;
    case SL_PK_CAM_YAW: return &lab->s.camera.yaw;
    default: return NULL;
    }
}

static range_kind range_of(sl_panel_sel f)
{
    if (f.kind == SL_PK_LIGHT_POSITION && f.channel == 3)
        return R_W;
    return kinds[f.kind].range;
}

/* + and -'s cap, for bisecting angles the lower one of mesh_variants.h. */
static int depth_cap(const sl_lab *lab)
{
    return sl_subdivision_max_depth(lab->s.subdivision, lab->max_depth);
}

static void bounds(const sl_lab *lab, sl_panel_sel f, double *lo, double *hi)
{
    /* GL takes any colour, position, direction or attenuation: the lab's
     * own range (lab_ranges.h, the grader's too). */
    if (sl_lab_number_bounds(f.kind, f.channel, lo, hi))
        return;
    switch (range_of(f)) {
    case R_CUTOFF: *lo = 0.0, *hi = 180.0; break;
    case R_EXPONENT: *lo = 0.0, *hi = 128.0; break;
    case R_ANGLE: *lo = 0.0, *hi = 360.0; break;
    case R_DEPTH: *lo = 0.0, *hi = depth_cap(lab); break;
    default: *lo = 0.0, *hi = 0.0; break;
    }
}

/* What a field's range is ("0 to 128"), and whose it is: GL's, or the
 * lab's where GL takes any value. */
static const char *range_text(const sl_lab *lab, sl_panel_sel f, char *buf, size_t size)
{
    switch (range_of(f)) {
    case R_COLOUR: return "0 to 1";
    case R_POSITION: return "-10 to 10";
    case R_W: return "0 (directional) or 1 (positional)";
    case R_DIRECTION: return "-10 to 10, not all three 0";
    case R_CUTOFF: return "0 to 90, or 180 (no spotlight)";
    case R_EXPONENT: return "0 to 128";
    case R_ATTENUATION: return "0 or more, not all three 0";
    case R_ANGLE: return "any angle, kept in 0 to 360";
    case R_DEPTH:
        snprintf(buf, size, "0 to %d", depth_cap(lab));
        return buf;
    }
    return "";
}

static const char *range_note(sl_panel_sel f)
{
    switch (range_of(f)) {
    case R_COLOUR: return " (the lab's range: GL takes any value)";
    case R_POSITION: return " (the lab's range: GL takes any value)";
    case R_DIRECTION: return " (the lab's range: GL takes any direction)";
    case R_ATTENUATION: return " (the lab stops at 10)";
    case R_DEPTH: return " (+ and -'s cap)";
    default: return "";
    }
}

/* "GL_DIFFUSE of light 0, green" */
static const char *field_name(sl_panel_sel f, char *buf, size_t size)
{
    static const char *const rgba[] = {"red", "green", "blue", "alpha"};
    const kind_info *k = &kinds[f.kind];
    const char *name = f.kind == SL_PK_ATTENUATION ? attenuation_names[f.channel] : k->name;
    size_t n = (size_t)snprintf(buf, size, "%s", name);
    if (k->owner && strcmp(k->owner, "light") == 0)
        n += (size_t)snprintf(buf + n, n < size ? size - n : 0, " of light %d", f.light);
    else if (k->owner)
        n += (size_t)snprintf(buf + n, n < size ? size - n : 0, " of %s", k->owner);
    if (k->channels && n < size) {
        if (k->channels[0] == 'r')
            snprintf(buf + n, size - n, ", %s", rgba[f.channel]);
        else
            snprintf(buf + n, size - n, ", %c", k->channels[f.channel]);
    }
    return buf;
}

const char *sl_panel_describe(sl_panel_sel f, const sl_lab *lab, char *buf, size_t size)
{
    if (!valid(f)) {
        snprintf(buf, size, "no number selected");
        return buf;
    }
    char name[96], range[64];
    snprintf(buf, size, "%s: %s%s", field_name(f, name, sizeof name),
             range_text(lab, f, range, sizeof range), range_note(f));
    return buf;
}

double sl_panel_get(const sl_lab *lab, sl_panel_sel f)
{
    if (!valid(f))
        return 0.0;
    if (f.kind == SL_PK_DEPTH)
        return lab->s.depth;
    return *float_of((sl_lab *)lab, f);
}

static void set(sl_lab *lab, sl_panel_sel f, double v)
{
    if (f.kind == SL_PK_DEPTH)
        lab->s.depth = (int)v;
    else
        *float_of(lab, f) = (float)v;
}

/* ---- changing a number ----------------------------------------------- */

static char message[256];

SL_PRINTF(1, 2)
static const char *say(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(message, sizeof message, fmt, ap);
    va_end(ap);
    return message;
}

/* "GL_SHININESS stops at 128: GL's range is 0 to 128" */
static const char *stops(const sl_lab *lab, sl_panel_sel f, double at, bool high)
{
    char name[96], range[64], v[SL_DECIMAL_MAX];
    range_kind r = range_of(f);
    /* The ends are whole or short numbers: "128", "-10", "0.5". */
    snprintf(v, sizeof v, "%g", at);
    field_name(f, name, sizeof name);
    if (r == R_ATTENUATION && high)
        return say("%s stops at %s: the lab's limit (GL takes any factor >= 0)", name, v);
    if (r == R_DEPTH)
        return say("%s stops at %s: + and - reach %s", name, v, range_text(lab, f, range, sizeof range));
    bool gl = r == R_CUTOFF || r == R_EXPONENT || r == R_W || r == R_ATTENUATION;
    return say("%s stops at %s: %s range is %s%s", name, v, gl ? "GL's" : "the lab's",
               range_text(lab, f, range, sizeof range), gl ? "" : " (GL takes any value)");
}

/* Rounds to the fine step: the value stays on its grid, so it prints as
 * "0.85" (ten float additions of 0.05 make 0.50000006). */
static double snap(double v, double fine)
{
    double r = round(v / fine) * fine;
    return r == 0.0 ? 0.0 : r; /* no "-0.0" in the panel */
}

/* Whether the n floats of v would all be 0 with v[channel] set to value:
 * the vectors GL or the lab refuse to have all zero. */
static bool zero_with(const float *v, int n, int channel, float value)
{
    for (int k = 0; k < n; k++)
        if ((k == channel ? value : v[k]) != 0.0f)
            return false;
    return true;
}

static const char *step_once(sl_lab *lab, sl_panel_sel f, int dir, bool fine)
{
    const kind_info *k = &kinds[f.kind];
    range_kind r = range_of(f);
    double step = r == R_W ? 1.0 : fine ? k->fine : k->step;
    double grid = r == R_W ? 1.0 : k->fine;
    double v = sl_panel_get(lab, f), lo = 0.0, hi = 0.0;
    bounds(lab, f, &lo, &hi);
    double nv = v + dir * step;
    const char *msg = NULL;
    char name[96];
    if (r == R_ANGLE) {
        nv = sl_wrap_degrees((float)snap(nv, grid));
        set(lab, f, nv);
        return NULL;
    }
    if (r == R_CUTOFF) {
        /* GL takes 0 to 90 or exactly 180: the step over the gap is one
         * jump, and the message says why. */
        if (v > 90.0 && dir > 0) {
            if (v >= 180.0)
                return stops(lab, f, 180.0, true);
            nv = 180.0;
        } else if (v > 90.0 && dir < 0) {
            set(lab, f, 90.0);
            return say("%s jumps from 180 to 90: GL takes 0 to 90, or 180 (no spotlight)",
                       field_name(f, name, sizeof name));
        } else if (v >= 90.0 && dir > 0) {
            set(lab, f, 180.0);
            return say("%s jumps from 90 to 180 (no spotlight): GL takes 0 to 90, or 180",
                       field_name(f, name, sizeof name));
        } else if (nv > 90.0) {
            nv = 90.0;
        }
    }
    nv = snap(nv, grid);
    /* A value outside the range (from a scene file) may come back into
     * it, never go further out. */
    if (nv > hi) {
        nv = v > hi ? v : hi;
        msg = stops(lab, f, hi, true);
    } else if (nv < lo) {
        nv = v < lo ? v : lo;
        msg = stops(lab, f, lo, false);
    }
    /* The combinations GL or the lab refuse. */
    const sl_light *l = &lab->s.scene.lights[f.light];
    if (f.kind == SL_PK_ATTENUATION && nv == 0.0 &&
        zero_with(l->attenuation, 3, f.channel, 0.0f))
        return say("the attenuation of light %d cannot be all 0: 1/(0 + 0 d + 0 d^2) is "
                   "infinite (GL's factors must not all be 0)", f.light);
    /* w = 0 as well: a directional light with no direction. */
    if (f.kind == SL_PK_LIGHT_POSITION && zero_with(l->position, 4, f.channel, (float)nv))
        return say("light %d is directional (w = 0): x, y and z cannot all be 0, it needs a "
                   "direction", f.light);
    if (f.kind == SL_PK_SPOT_DIRECTION && zero_with(l->spot_direction, 3, f.channel, (float)nv))
        return say("GL_SPOT_DIRECTION of light %d cannot be 0 0 0: a spotlight needs a "
                   "direction", f.light);
    set(lab, f, nv);
    return msg;
}

const char *sl_panel_nudge(sl_lab *lab, sl_panel_sel f, int steps, bool fine)
{
    if (!valid(f))
        return "no number selected: Tab picks one";
    /* An exercise names the numbers the student may change; the rest are
     * locked, by keys and by the mouse alike (both come here). */
    if (!sl_exercise_allows(lab, f))
        return "locked in this exercise: Tab picks the numbers it lets you change";
    /* More steps than any range holds change nothing more. */
    if (steps > 100000)
        steps = 100000;
    if (steps < -100000)
        steps = -100000;
    const char *msg = NULL;
    int dir = steps > 0 ? 1 : -1;
    for (int i = 0; i < abs(steps); i++) {
        double before = sl_panel_get(lab, f);
        msg = step_once(lab, f, dir, fine);
        if (msg && sl_panel_get(lab, f) == before)
            break;
    }
    return msg;
}

const char *sl_panel_drag(sl_lab *lab, sl_panel_sel f, double start, int dy_up, bool fine)
{
    if (!valid(f))
        return "no number selected: Tab picks one";
    if (!sl_exercise_allows(lab, f))
        return sl_panel_nudge(lab, f, 1, fine); /* says it is locked, changes nothing */
    set(lab, f, start);
    int steps = dy_up / SL_PANEL_DRAG_PX;
    return steps ? sl_panel_nudge(lab, f, steps, fine) : NULL;
}

/* ---- the text and its numbers ---------------------------------------- */

bool sl_panel_build(const sl_lab *lab, int w, int h, sl_panel *out)
{
    memset(out, 0, sizeof *out);
    sl_frame f = sl_frame_for(lab, lab->s.mode);
    sl_mode gm = sl_mode_is_geometry(lab->s.mode) ? lab->s.mode : sl_frame_compared(lab);
    const sl_mode_info *mi = sl_mode_at(gm);
    sl_glcalls_spans sp = {0};
    char *text = sl_glcalls_panel_live(&f, w, h, mi && mi->subdivided, &sp);
    if (!text) {
        free(sp.v);
        return false;
    }
    out->text = text;
    out->spans = calloc(sp.n ? sp.n : 1, sizeof *out->spans);
    if (!out->spans) {
        free(sp.v);
        free(text);
        out->text = NULL;
        return false;
    }
    /* Byte offsets to lines and columns, in one pass. */
    int line = 0, col = 0;
    size_t k = 0;
    for (size_t i = 0;; i++) {
        while (k < sp.n && sp.v[k].start == i) {
            sl_panel_span *s = &out->spans[k];
            s->line = line;
            s->col0 = col;
            s->col1 = col + (int)(sp.v[k].end - sp.v[k].start);
            s->field = sp.v[k].field;
            k++;
        }
        if (!text[i])
            break;
        if (text[i] == '\n') {
            out->widest = col > out->widest ? col : out->widest;
            line++;
            col = 0;
        } else {
            col++;
        }
    }
    out->lines = line + (col > 0);
    out->count = (int)sp.n;
    free(sp.v);
    return true;
}

void sl_panel_free(sl_panel *p)
{
    free(p->text);
    free(p->spans);
    memset(p, 0, sizeof *p);
}

int sl_panel_find(const sl_panel *p, sl_panel_sel f)
{
    for (int i = 0; i < p->count; i++) {
        const sl_panel_sel *s = &p->spans[i].field;
        if (s->kind == f.kind && s->light == f.light && s->channel == f.channel)
            return i;
    }
    return -1;
}

/* Breaks text into at most SL_PANEL_INFO_LINES lines of cols characters
 * at blanks (a word longer than a line where the line ends); returns the
 * lines it needs, which may be more. */
static int wrap_info(const char *text, int cols, char out[SL_PANEL_INFO_LINES][SL_PANEL_INFO_MAX])
{
    for (int i = 0; i < SL_PANEL_INFO_LINES; i++)
        out[i][0] = '\0';
    if (cols < 1)
        return 0;
    size_t c = (size_t)cols < SL_PANEL_INFO_MAX - 1 ? (size_t)cols : SL_PANEL_INFO_MAX - 1;
    int n = 0;
    while (*text) {
        while (*text == ' ')
            text++;
        if (!*text)
            break;
        size_t len = strlen(text), cut = len <= c ? len : c;
        if (cut < len) {
            while (cut > 0 && text[cut] != ' ')
                cut--;
            if (cut == 0)
                cut = c;
        }
        if (n < SL_PANEL_INFO_LINES)
            snprintf(out[n], SL_PANEL_INFO_MAX, "%.*s", (int)cut, text);
        n++;
        text += cut;
    }
    return n;
}

static void add_line(sl_panel_view *v, int x, int y, sl_panel_ink ink, const char *text, int len)
{
    if (v->nlines == SL_PANEL_VIEW_LINES || len <= 0)
        return;
    sl_panel_line *l = &v->lines[v->nlines++];
    l->x = x;
    l->y = y;
    l->ink = ink;
    l->text = text;
    l->len = len;
}

#define WRAP_INDENT 2

/* Where line i of p breaks into rows of cols cells (the rows after the
 * first indented by ind): after a blank, a comma or a '(' that fits, never
 * inside a number's span; returns how many rows, the first column of
 * each in starts (may be NULL). */
static int chunks_of(const sl_panel *p, int i, int cols, int ind, int *starts)
{
    const char *line = p->text;
    for (int k = 0; k < i && line; k++) {
        line = strchr(line, '\n');
        line = line ? line + 1 : NULL;
    }
    if (!line)
        return 0;
    const char *nl = strchr(line, '\n');
    int len = nl ? (int)(nl - line) : (int)strlen(line);
    int n = 0, at = 0;
    do {
        if (starts && n < SL_PANEL_VIEW_LINES)
            starts[n] = at;
        n++;
        int room = n == 1 ? cols : cols - ind;
        if (room < 1)
            room = 1;
        if (len - at <= room)
            break;
        int end = at + room;
        /* Back to a blank or a comma, not into a span. */
        int cut = end;
        while (cut > at + 1 && line[cut - 1] != ' ' && line[cut - 1] != ',' &&
               line[cut - 1] != '(')
            cut--;
        if (cut <= at + 1)
            cut = end;
        for (int k = 0; k < p->count; k++) {
            const sl_panel_span *s = &p->spans[k];
            if (s->line == i && s->col0 < cut && s->col1 > cut && s->col0 > at)
                cut = s->col0;
        }
        at = cut;
    } while (at < len && n < SL_PANEL_VIEW_LINES);
    return n;
}

void sl_panel_place(const sl_panel *p, const sl_lab *lab, int x, int y, int w, int h, int cell_w,
                    int line_h, int pad, sl_panel_view *out)
{
    memset(out, 0, sizeof *out);
    out->x = x;
    out->y = y;
    out->w = w;
    out->h = h;
    out->cell_w = cell_w = cell_w < 1 ? 1 : cell_w;
    out->line_h = line_h = line_h < 1 ? 1 : line_h;
    int x0 = x + pad, top = y + h - pad;
    int cols = (w - 2 * pad) / cell_w, rows = (h - 2 * pad) / line_h;
    /* The built-in font's baseline: 3 of its 13 rows are below it. */
    int descent = line_h * 3 / 13;
    if (cols < 1 || rows < 1)
        return;
    int sel = valid(lab->ov.panel) ? sl_panel_find(p, lab->ov.panel) : -1;
    char about[SL_PANEL_INFO_MAX];
    if (sel >= 0)
        sl_panel_describe(lab->ov.panel, lab, about, sizeof about);
    else
        snprintf(about, sizeof about, "Tab picks a number, Up/Down change it (Shift: finely); "
                                      "or drag it up and down");
    /* The hint whole, in as many rows as it needs, as long as a row of
     * code keeps its place (it was cut after two: "...or drag it up an"). */
    int need = wrap_info(about, cols, out->info);
    int info_rows = need < SL_PANEL_INFO_LINES ? need : SL_PANEL_INFO_LINES;
    if (info_rows > rows - 1)
        info_rows = rows - 1 > 0 ? rows - 1 : 0;
    out->info_cut = need > info_rows;
    int text_rows = rows - info_rows;
    /* A line wider than the box wraps onto rows indented by WRAP_INDENT
     * cells, never inside a number (a call cut at the edge teaches
     * nothing: "light0_position[] = {0.0, 0."); the rows scroll. */
    const int ind = cols > 2 * WRAP_INDENT + 4 ? WRAP_INDENT : 0;
    int total = 0;
    for (int i = 0; i < p->lines; i++)
        total += chunks_of(p, i, cols, ind, NULL);
    if (total > text_rows)
        text_rows--; /* the last one says which lines show */
    if (text_rows < 1)
        text_rows = 0;
    int first = 0;
    if (sel >= 0 && text_rows > 0) {
        /* The selected line whole, about mid-box. */
        int sl_line = p->spans[sel].line, above = 0;
        first = sl_line;
        int own = chunks_of(p, sl_line, cols, ind, NULL);
        while (first > 0 && above + chunks_of(p, first - 1, cols, ind, NULL) + own <=
                                (text_rows + own) / 2)
            above += chunks_of(p, --first, cols, ind, NULL);
    }
    /* No room left unused at the foot when the text ends. */
    for (int used = 0;;) {
        used = 0;
        for (int i = first; i < p->lines; i++)
            used += chunks_of(p, i, cols, ind, NULL);
        if (first == 0 || used + chunks_of(p, first - 1, cols, ind, NULL) > text_rows)
            break;
        first--;
    }
    out->layout.x = x0;
    out->layout.top = top;
    out->layout.cell_w = cell_w;
    out->layout.cell_h = line_h;
    out->layout.first_line = first;

    const char *line = p->text;
    for (int i = 0; i < first && line; i++) {
        line = strchr(line, '\n');
        line = line ? line + 1 : NULL;
    }
    int r = 0, shown = 0;
    for (int li = first; li < p->lines && line; li++) {
        int starts[SL_PANEL_VIEW_LINES];
        int nc = chunks_of(p, li, cols, ind, starts);
        if (r + nc > text_rows || r + nc > SL_PANEL_VIEW_LINES)
            break;
        const char *nl = strchr(line, '\n');
        int len = nl ? (int)(nl - line) : (int)strlen(line);
        const char *lead = line;
        while (*lead == ' ')
            lead++;
        sl_panel_ink ink = strncmp(lead, "GLfloat", 7) == 0 ? SL_PANEL_INK_DATA
                           : lead[0] == '/'                 ? SL_PANEL_INK_NOTE
                                                            : SL_PANEL_INK_CALL;
        const sl_panel_span *s = sel >= 0 && p->spans[sel].line == li ? &p->spans[sel] : NULL;
        for (int c = 0; c < nc; c++, r++) {
            int c0 = starts[c], c1 = c + 1 < nc ? starts[c + 1] : len;
            int indent = c > 0 ? ind : 0, xs = x0 + indent * cell_w;
            int base = top - (r + 1) * line_h + descent;
            out->layout.row_line[r] = li;
            out->layout.row_col[r] = c0;
            out->layout.row_len[r] = c1 - c0;
            out->layout.row_indent[r] = indent;
            if (s && s->col0 >= c0 && s->col0 < c1) {
                /* Three pieces: glyphs only add pixels, so the number is
                 * drawn in its own colour rather than over the line's. */
                int e = s->col1 < c1 ? s->col1 : c1;
                add_line(out, xs, base, ink, line + c0, s->col0 - c0);
                add_line(out, xs + (s->col0 - c0) * cell_w, base, SL_PANEL_INK_SELECTED,
                         line + s->col0, e - s->col0);
                add_line(out, xs + (e - c0) * cell_w, base, ink, line + e, c1 - e);
                out->highlight = true;
                out->hx = xs + (s->col0 - c0) * cell_w;
                out->hy = top - (r + 1) * line_h;
                out->hw = (e - s->col0) * cell_w;
                out->hh = line_h;
            } else {
                add_line(out, xs, base, ink, line + c0, c1 - c0);
            }
        }
        shown++;
        line = nl ? nl + 1 : NULL;
    }
    out->layout.shown = shown;
    out->layout.rows = r;
    out->hidden_above = first;
    out->hidden_below = p->lines - first - shown;
    int row = r;
    if (out->hidden_above || out->hidden_below) {
        /* The longest form that fits the box, so it is never cut. */
        static const char *forms[3] = {"... lines %d-%d of %d (Tab scrolls)",
                                       "lines %d-%d of %d (Tab)", "%d-%d/%d"};
        for (int f = 0; f < 3; f++) {
            snprintf(out->note, sizeof out->note, forms[f], first + 1, first + shown, p->lines);
            if ((int)strlen(out->note) <= cols)
                break;
        }
        add_line(out, x0, top - (row + 1) * line_h + descent, SL_PANEL_INK_NOTE, out->note,
                 (int)strnlen(out->note, (size_t)cols));
        row++;
    }
    for (int i = 0; i < info_rows; i++)
        add_line(out, x0, top - (rows - info_rows + i + 1) * line_h + descent, SL_PANEL_INK_INFO,
                 out->info[i], (int)strlen(out->info[i]));
}

bool sl_panel_cell_at(const sl_panel_layout *l, int line, int col, int *x, int *y_top, int *room)
{
    if (l->rows == 0) {
        int row = line - l->first_line;
        if (row < 0 || row >= l->shown)
            return false;
        *x = l->x + col * l->cell_w;
        *y_top = l->top - row * l->cell_h;
        *room = 1 << 20;
        return true;
    }
    for (int r = 0; r < l->rows; r++)
        if (l->row_line[r] == line && col >= l->row_col[r] &&
            col < l->row_col[r] + l->row_len[r]) {
            *x = l->x + (l->row_indent[r] + col - l->row_col[r]) * l->cell_w;
            *y_top = l->top - r * l->cell_h;
            *room = l->row_col[r] + l->row_len[r] - col;
            return true;
        }
    return false;
}

int sl_panel_hit(const sl_panel *p, const sl_panel_layout *l, int x, int y)
{
    if (l->cell_w < 1 || l->cell_h < 1 || x < l->x || y >= l->top)
        return -1;
    int row = (l->top - 1 - y) / l->cell_h;
    if (row >= (l->rows > 0 ? l->rows : l->shown))
        return -1;
    int line = l->first_line + row, col = (x - l->x) / l->cell_w;
    if (l->rows > 0) {
        /* A wrapped line's row: its piece of the line, after the indent. */
        line = l->row_line[row];
        col = col - l->row_indent[row];
        if (col < 0 || col >= l->row_len[row])
            return -1;
        col += l->row_col[row];
    }
    for (int i = 0; i < p->count; i++) {
        const sl_panel_span *s = &p->spans[i];
        if (s->line == line && col >= s->col0 && col < s->col1)
            return i;
    }
    return -1;
}

/* ---- keys ------------------------------------------------------------ */

static sl_action redraw(const char *msg)
{
    sl_action a = {SL_ACT_REDRAW, msg};
    return a;
}

bool sl_panel_editing(const sl_lab *lab)
{
    if (!lab->ov.glcalls || !valid(lab->ov.panel))
        return false;
    sl_panel p;
    if (!sl_panel_build(lab, 1, 1, &p))
        return false;
    bool shown = sl_panel_find(&p, lab->ov.panel) >= 0;
    sl_panel_free(&p);
    return shown;
}

sl_action sl_panel_key_select(sl_lab *lab, int key)
{
    sl_panel p;
    if (!sl_panel_build(lab, 1, 1, &p))
        return redraw("out of memory building the panel");
    int i = sl_panel_find(&p, lab->ov.panel), n = p.count;
    bool back = key == SL_KEY_SHIFT_TAB;
    if (n == 0) {
        sl_panel_free(&p);
        memset(&lab->ov.panel, 0, sizeof lab->ov.panel);
        lab->ov.glcalls = true;
        return redraw("this frame's panel has no number to edit");
    }
    int next;
    if (!lab->ov.glcalls)
        next = i >= 0 ? i : back ? n - 1 : 0; /* Tab shows the panel first */
    else if (i < 0)
        next = back ? n - 1 : 0;
    else
        next = back ? i - 1 : i + 1;
    /* In an exercise Tab walks only the numbers it lets the student change. */
    while (next >= 0 && next < n && !sl_exercise_allows(lab, p.spans[next].field))
        next += back ? -1 : 1;
    lab->ov.glcalls = true;
    if (next < 0 || next >= n) {
        sl_panel_free(&p);
        memset(&lab->ov.panel, 0, sizeof lab->ov.panel);
        return redraw("no panel number selected: Up and Down turn the model again");
    }
    lab->ov.panel = p.spans[next].field;
    sl_panel_free(&p);
    return redraw(sl_panel_describe(lab->ov.panel, lab, message, sizeof message));
}

sl_action sl_panel_key_change(sl_lab *lab, int key)
{
    bool fine = key == SL_KEY_SHIFT_UP || key == SL_KEY_SHIFT_DOWN;
    int dir = key == SL_KEY_UP || key == SL_KEY_SHIFT_UP ? 1 : -1;
    return redraw(sl_panel_nudge(lab, lab->ov.panel, dir, fine));
}
