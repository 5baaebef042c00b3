/* glcalls.c - the GL calls of a frame as C text (see glcalls.h). */
#include "core/codegen/glcalls.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/scene/camera.h"
#include "core/math/decimal.h"
#include "core/geom/mesh.h"

void sl_text_buf_printf(sl_text_buf *b, const char *fmt, ...)
{
    if (b->failed)
        return;
    for (;;) {
        size_t room = b->cap - b->len;
        va_list ap;
        va_start(ap, fmt);
        int n = b->s ? vsnprintf(b->s + b->len, room, fmt, ap) : -2;
        va_end(ap);
        if (n == -1) {
            b->failed = true;
            return;
        }
        if (n >= 0 && (size_t)n < room) {
            b->len += (size_t)n;
            return;
        }
        size_t need = b->len + (n > 0 ? (size_t)n : 0) + 1;
        size_t cap = b->cap ? b->cap : 1024;
        while (cap < need)
            cap *= 2;
        char *s = realloc(b->s, cap);
        if (!s) {
            b->failed = true;
            return;
        }
        if (!b->s)
            s[0] = '\0';
        b->s = s;
        b->cap = cap;
    }
}

void sl_text_buf_free(sl_text_buf *b)
{
    free(b->s);
    memset(b, 0, sizeof *b);
}

const char *sl_glcalls_float(float v, char buf[32])
{
    return sl_decimal_float(v, buf);
}

/* Prints a number the live panel can edit: its bytes in the text are
 * recorded with the field behind it (panel.h), when the buffer asks. */
static void num(sl_text_buf *b, const char *text, int kind, int light, int channel)
{
    size_t start = b->len;
    sl_text_buf_printf(b, "%s", text);
    sl_glcalls_spans *sp = b->spans;
    if (!sp || !kind || b->failed || sp->failed)
        return;
    if (sp->n == sp->cap) {
        size_t cap = sp->cap ? 2 * sp->cap : 64;
        sl_glcalls_span *v = realloc(sp->v, cap * sizeof *v);
        if (!v) {
            sp->failed = true;
            return;
        }
        sp->v = v;
        sp->cap = cap;
    }
    sl_glcalls_span *x = &sp->v[sp->n++];
    x->start = start;
    x->end = b->len;
    x->field.kind = kind;
    x->field.light = light;
    x->field.channel = channel;
}

static void fnum(sl_text_buf *b, float v, int kind, int light, int channel)
{
    char f[32];
    num(b, sl_glcalls_float(v, f), kind, light, channel);
}

static void vec_of(sl_text_buf *b, const char *indent, const char *name, const float *v, int n,
                   int kind, int light)
{
    sl_text_buf_printf(b, "%sGLfloat %s[] = {", indent, name);
    for (int i = 0; i < n; i++) {
        sl_text_buf_printf(b, "%s", i ? ", " : "");
        fnum(b, v[i], kind, light, i);
    }
    sl_text_buf_printf(b, "};\n");
}

const char *sl_glcalls_cm_name(int color_material)
{
    static const char *const names[] = {"", "GL_AMBIENT", "GL_DIFFUSE", "GL_AMBIENT_AND_DIFFUSE",
                                        "GL_SPECULAR", "GL_EMISSION"};
    return color_material >= 0 && color_material < 6 ? names[color_material] : "";
}

/* The lower-case name of a parameter, for the arrays the lecture names
 * after the light and the parameter (light0_position). */
static const char *param_word(unsigned pname)
{
    switch (pname) {
    case SL_GL_AMBIENT:
        return "ambient";
    case SL_GL_DIFFUSE:
        return "diffuse";
    case SL_GL_SPECULAR:
        return "specular";
    case SL_GL_EMISSION:
        return "emission";
    case SL_GL_POSITION:
        return "position";
    case SL_GL_SPOT_DIRECTION:
        return "spot_direction";
    default:
        return "?";
    }
}

/* The live panel's kind of the number a call's array or value holds. */
static int kind_of(const sl_call *k)
{
    /* The panel's numbers edit the front material; the back's are shown. */
    if ((k->op == SL_CALL_MATERIALFV || k->op == SL_CALL_MATERIALF) && k->e[0] == SL_GL_BACK)
        return SL_PK_NONE;
    switch ((sl_call_op)k->op) {
    case SL_CALL_LIGHTFV:
        return k->e[1] == SL_GL_AMBIENT    ? SL_PK_LIGHT_AMBIENT
               : k->e[1] == SL_GL_DIFFUSE  ? SL_PK_LIGHT_DIFFUSE
               : k->e[1] == SL_GL_SPECULAR ? SL_PK_LIGHT_SPECULAR
               : k->e[1] == SL_GL_POSITION ? SL_PK_LIGHT_POSITION
                                           : SL_PK_SPOT_DIRECTION;
    case SL_CALL_LIGHTF:
        return k->e[1] == SL_GL_SPOT_CUTOFF     ? SL_PK_SPOT_CUTOFF
               : k->e[1] == SL_GL_SPOT_EXPONENT ? SL_PK_SPOT_EXPONENT
                                                : SL_PK_ATTENUATION;
    case SL_CALL_LIGHT_MODELFV:
        return SL_PK_MODEL_AMBIENT;
    case SL_CALL_COLOR4FV:
        return SL_PK_COLOR;
    case SL_CALL_MATERIALFV:
        return k->e[1] == SL_GL_AMBIENT    ? SL_PK_MAT_AMBIENT
               : k->e[1] == SL_GL_DIFFUSE  ? SL_PK_MAT_DIFFUSE
               : k->e[1] == SL_GL_SPECULAR ? SL_PK_MAT_SPECULAR
                                           : SL_PK_MAT_EMISSION;
    case SL_CALL_MATERIALF:
        return SL_PK_SHININESS;
    case SL_CALL_ROTATEF:
        return k->role == SL_ROLE_PITCH   ? SL_PK_CAM_PITCH
               : k->role == SL_ROLE_YAW   ? SL_PK_CAM_YAW
               : k->role == SL_ROLE_ROT_X ? SL_PK_ROT_X
                                          : SL_PK_ROT_Y;
    default:
        return SL_PK_NONE;
    }
}

static int light_of(const sl_call *k)
{
    return k->op == SL_CALL_LIGHTFV || k->op == SL_CALL_LIGHTF ? (int)(k->e[0] - SL_GL_LIGHT0) : 0;
}

/* The array a vector call takes, named as the lecture names it. */
static void array_name(const sl_call *k, char *name, size_t size)
{
    switch ((sl_call_op)k->op) {
    case SL_CALL_LIGHTFV:
        snprintf(name, size, "light%d_%s", light_of(k), param_word(k->e[1]));
        break;
    case SL_CALL_MATERIALFV:
        snprintf(name, size, "mat_%s%s", k->e[0] == SL_GL_BACK ? "back_" : "",
                 param_word(k->e[1]));
        break;
    case SL_CALL_LIGHT_MODELFV:
        snprintf(name, size, "model_ambient");
        break;
    default:
        snprintf(name, size, "color");
        break;
    }
}

static bool has_array(const sl_call *k)
{
    return k->op == SL_CALL_LIGHTFV || k->op == SL_CALL_MATERIALFV ||
           k->op == SL_CALL_LIGHT_MODELFV || k->op == SL_CALL_COLOR4FV;
}

/* How the text writes the list: the live panel's extras, the angles by
 * name (the export's variables), the viewport last seen (the projection
 * is written in its aspect a). */
typedef struct writer {
    sl_text_buf *b;
    const char *in;
    bool by_name;
    int w, h;
} writer;

/* glOrtho / glFrustum as docs/design.md writes them: the half size on the
 * shorter side (1.5, or 0.25 at the frustum's near plane) and the aspect
 * a = w / h.  C evaluates -1.5 * a and 1.5 / a to the very doubles
 * camera.c hands GL, and the reader sees 1.5 * a, not 2.4000000000000004. */
static void projection_call(writer *wr, const sl_call *k)
{
    int w = wr->w, h = wr->h;
    char half[32], n[32], f[32], lo[48], hi[48], bo[48], to[48];
    sl_decimal_double(w >= h ? k->d[3] : k->d[1], half);
    sl_decimal_double(k->d[4], n);
    sl_decimal_double(k->d[5], f);
    snprintf(lo, sizeof lo, "-%s%s", half, w > h ? " * a" : "");
    snprintf(hi, sizeof hi, "%s%s", half, w > h ? " * a" : "");
    snprintf(bo, sizeof bo, "-%s%s", half, w < h ? " / a" : "");
    snprintf(to, sizeof to, "%s%s", half, w < h ? " / a" : "");
    sl_text_buf_printf(wr->b, "%s%s(%s, %s, %s, %s, %s, %s);\n", wr->in,
                       k->op == SL_CALL_FRUSTUM ? "glFrustum" : "glOrtho", lo, hi, bo, to, n, f);
}

/* An angle for glRotatef: the program's variable by name, or its value
 * (0 for -0, which rotates the same). */
static void rotate_call(writer *wr, const sl_call *k)
{
    static const char *const vars[] = {"", "pitch", "yaw", "rot_x", "rot_y"};
    char x[32], y[32], z[32];
    sl_text_buf_printf(wr->b, "%sglRotatef(", wr->in);
    if (wr->by_name && k->role != SL_ROLE_NONE)
        sl_text_buf_printf(wr->b, "%s", vars[k->role]);
    else
        fnum(wr->b, k->f[0] == 0.0f ? 0.0f : k->f[0], kind_of(k), 0, 0);
    sl_text_buf_printf(wr->b, ", %s, %s, %s);\n", sl_glcalls_float(k->f[1], x),
                       sl_glcalls_float(k->f[2], y), sl_glcalls_float(k->f[3], z));
}

/* One call's statement (its array declared before it, unless a group
 * declared it already). */
static void call_text(writer *wr, const sl_call *k)
{
    sl_text_buf *b = wr->b;
    const char *in = wr->in;
    char name[48], x[32], y[32], z[32];
    if (has_array(k))
        array_name(k, name, sizeof name);
    switch ((sl_call_op)k->op) {
    case SL_CALL_VIEWPORT:
        wr->w = k->i[2] < 1 ? 1 : k->i[2];
        wr->h = k->i[3] < 1 ? 1 : k->i[3];
        sl_text_buf_printf(b, "%sglViewport(%d, %d, %d, %d);\n", in, k->i[0], k->i[1], wr->w, wr->h);
        if (wr->w != wr->h)
            sl_text_buf_printf(b, "%sGLdouble a = %d.0 / %d.0; /* the viewport's w / h */\n", in,
                               wr->w, wr->h);
        break;
    case SL_CALL_MATRIX_MODE:
        sl_text_buf_printf(b, "%sglMatrixMode(%s);\n", in, sl_gl_name(k->e[0]));
        break;
    case SL_CALL_LOAD_IDENTITY:
        sl_text_buf_printf(b, "%sglLoadIdentity();\n", in);
        break;
    case SL_CALL_ORTHO:
    case SL_CALL_FRUSTUM:
        projection_call(wr, k);
        break;
    case SL_CALL_ENABLE:
    case SL_CALL_DISABLE:
        sl_text_buf_printf(b, "%s%s(%s);\n", in, k->op == SL_CALL_ENABLE ? "glEnable" : "glDisable",
                           sl_gl_name(k->e[0]));
        break;
    case SL_CALL_DEPTH_FUNC:
    case SL_CALL_FRONT_FACE:
    case SL_CALL_CULL_FACE:
    case SL_CALL_SHADE_MODEL: {
        static const char *const fn[] = {[SL_CALL_DEPTH_FUNC] = "glDepthFunc",
                                         [SL_CALL_FRONT_FACE] = "glFrontFace",
                                         [SL_CALL_CULL_FACE] = "glCullFace",
                                         [SL_CALL_SHADE_MODEL] = "glShadeModel"};
        sl_text_buf_printf(b, "%s%s(%s);\n", in, fn[k->op], sl_gl_name(k->e[0]));
        break;
    }
    case SL_CALL_POLYGON_MODE:
        sl_text_buf_printf(b, "%sglPolygonMode(%s, %s);\n", in, sl_gl_name(k->e[0]),
                           sl_gl_name(k->e[1]));
        break;
    case SL_CALL_LIGHT_MODELFV:
        sl_text_buf_printf(b, "%sglLightModelfv(%s, %s);\n", in, sl_gl_name(k->e[0]), name);
        break;
    case SL_CALL_LIGHT_MODELI:
        sl_text_buf_printf(b, "%sglLightModeli(%s, %s);\n", in, sl_gl_name(k->e[0]),
                           k->e[1] ? "GL_TRUE" : "GL_FALSE");
        break;
    case SL_CALL_LIGHTFV:
        sl_text_buf_printf(b, "%sglLightfv(%s, %s, %s);\n", in, sl_gl_name(k->e[0]),
                           sl_gl_name(k->e[1]), name);
        break;
    case SL_CALL_MATERIALFV:
        sl_text_buf_printf(b, "%sglMaterialfv(%s, %s, %s);\n", in, sl_gl_name(k->e[0]),
                           sl_gl_name(k->e[1]), name);
        break;
    case SL_CALL_LIGHTF:
    case SL_CALL_MATERIALF: {
        int channel = k->e[1] == SL_GL_LINEAR_ATTENUATION      ? 1
                      : k->e[1] == SL_GL_QUADRATIC_ATTENUATION ? 2
                                                               : 0;
        sl_text_buf_printf(b, "%s%s(%s, %s, ", in, k->op == SL_CALL_LIGHTF ? "glLightf" : "glMaterialf",
                           sl_gl_name(k->e[0]), sl_gl_name(k->e[1]));
        fnum(b, k->f[0], kind_of(k), light_of(k), channel);
        sl_text_buf_printf(b, ");\n");
        break;
    }
    case SL_CALL_COLOR_MATERIAL:
        sl_text_buf_printf(b, "%sglColorMaterial(%s, %s);\n", in, sl_gl_name(k->e[0]),
                           sl_gl_name(k->e[1]));
        break;
    case SL_CALL_COLOR4FV:
        sl_text_buf_printf(b, "%sglColor4fv(%s);\n", in, name);
        break;
    case SL_CALL_CLEAR:
        /* Every list clears colour; a per-pixel view, no depth (calls.c). */
        sl_text_buf_printf(b, "%sglClear(GL_COLOR_BUFFER_BIT%s);\n", in,
                           k->e[0] & SL_GL_DEPTH_BUFFER_BIT ? " | GL_DEPTH_BUFFER_BIT" : "");
        break;
    case SL_CALL_TRANSLATEF:
    case SL_CALL_SCALEF:
        sl_text_buf_printf(b, "%s%s(%s, %s, %s);\n", in,
                           k->op == SL_CALL_TRANSLATEF ? "glTranslatef" : "glScalef",
                           sl_glcalls_float(k->f[0], x), sl_glcalls_float(k->f[1], y),
                           sl_glcalls_float(k->f[2], z));
        break;
    case SL_CALL_ROTATEF:
        rotate_call(wr, k);
        break;
    case SL_CALL_CLIP_PLANE: {
        /* The plane is taken in the coordinates in force when it is set,
         * the model's before the scale. */
        char p[4][32];
        for (int i = 0; i < 4; i++)
            sl_decimal_double(k->d[i], p[i]);
        sl_text_buf_printf(b, "%sGLdouble cut[] = {%s, %s, %s, %s}; /* keeps z <= 0 */\n", in, p[0],
                           p[1], p[2], p[3]);
        sl_text_buf_printf(b, "%sglClipPlane(%s, cut);\n", in, sl_gl_name(k->e[0]));
        break;
    }
    case SL_CALL_SCISSOR:
    case SL_CALL_CLEAR_COLOR:
    case SL_CALL_DRAW:
    case SL_CALL_OP_COUNT:
        break;
    }
}

static bool written(const sl_call *k, bool live)
{
    return k->show == SL_SHOW || (live && k->show == SL_SHOW_LIVE);
}

/* The calls of the given parts that the text writes, in the list's
 * order; a group of vector calls (with_next) declares its arrays first
 * and then makes its calls, as slides 66-67 do. */
static void parts_text(writer *wr, const sl_calls *c, unsigned parts)
{
    const bool live = wr->b->every_call;
    for (int i = 0; i < c->n; i++) {
        const sl_call *k = &c->v[i];
        if (!(parts & (1u << k->part)) || !written(k, live))
            continue;
        int last = i;
        while (c->v[last].with_next && last + 1 < c->n)
            last++;
        for (int j = i; j <= last; j++) {
            const sl_call *g = &c->v[j];
            if (has_array(g) && written(g, live)) {
                char name[48];
                array_name(g, name, sizeof name);
                vec_of(wr->b, wr->in, name, g->f, g->n, kind_of(g), light_of(g));
            }
        }
        for (int j = i; j <= last; j++)
            if (written(&c->v[j], live))
                call_text(wr, &c->v[j]);
        i = last;
    }
}

#define PART(p) (1u << (p))

void sl_glcalls_state(sl_text_buf *b, const sl_calls *c, const char *indent)
{
    writer wr = {b, indent, false, 1, 1};
    parts_text(&wr, c, PART(SL_PART_STATE));
}

void sl_glcalls_modelview(sl_text_buf *b, const sl_calls *c, const char *indent, bool by_name)
{
    writer wr = {b, indent, by_name, 1, 1};
    parts_text(&wr, c, PART(SL_PART_MODELVIEW));
}

bool sl_glcalls_list(const sl_frame *f, int w, int h, sl_calls *c)
{
    char err[8];
    return sl_calls_build(c, f, 0, 0, w < 1 ? 1 : w, h < 1 ? 1 : h, true, NULL, err, sizeof err);
}

/* The glBegin line of what the list draws, and its glEnd. */
static void draw_text(sl_text_buf *b, const sl_call_draw *d, bool live, bool subdivided)
{
    const char *solid = d->solid == SL_SOLID_OCTAHEDRON    ? " of the octahedron"
                        : d->solid == SL_SOLID_TETRAHEDRON ? " of the tetrahedron"
                                                           : "";
    /* How the triangles were split, where the depth made any (slide 61). */
    const sl_subdivision sub = d->depth > 0 ? d->subdivision : SL_SUBDIV_PUSH;
    const char *bisected = sub == SL_SUBDIV_BISECT   ? ", midpoints not pushed"
                           : sub == SL_SUBDIV_CENTRE ? ", split at the centres"
                           : sub == SL_SUBDIV_ANGLES ? ", split by bisecting the angles"
                                                     : "";
    if (d->what == SL_GEOM_FAN)
        sl_text_buf_printf(b, "glBegin(GL_TRIANGLE_FAN); /* 10 vertices, glColor3f each (slide 33) */\n");
    else if (d->what == SL_GEOM_ADAPTIVE)
        /* Built for this view: its counts are the renderer's (the HUD). */
        sl_text_buf_printf(b, "glBegin(GL_TRIANGLES); /* the adaptive mesh of this view: split "
                              "where the error is, sphere normals */\n");
    else if (live && subdivided) {
        /* Slides 61-65: the depth the recursion is called with. */
        char depth[16];
        snprintf(depth, sizeof depth, "%d", d->depth);
        sl_text_buf_printf(b, "glBegin(GL_TRIANGLES); /* depth ");
        num(b, depth, SL_PK_DEPTH, 0, 0);
        sl_text_buf_printf(b, ": %llu triangles%s%s, %s normals */\n",
                           (unsigned long long)d->triangles, solid, bisected,
                           sl_normals_name(d->normals));
    } else
        sl_text_buf_printf(b, "glBegin(GL_TRIANGLES); /* %llu triangles%s%s, %s normals */\n",
                           (unsigned long long)d->triangles, solid, bisected,
                           sl_normals_name(d->normals));
    sl_text_buf_printf(b, "glEnd();\n");
}

static char *panel(const sl_frame *f, int w, int h, bool live, bool subdivided,
                   sl_glcalls_spans *spans)
{
    sl_calls c;
    if (!sl_glcalls_list(f, w, h, &c))
        return NULL;
    sl_text_buf b = {0};
    b.spans = spans;
    b.every_call = live;
    if (live)
        sl_text_buf_printf(&b, "/* this frame's GL calls: Tab picks a number, Up/Down */\n");
    else
        sl_text_buf_printf(&b, "/* the GL calls of this frame (g hides) */\n");
    writer wr = {&b, "", false, 1, 1};
    parts_text(&wr, &c,
               PART(SL_PART_PROJECTION) | PART(SL_PART_STATE) | PART(SL_PART_CLEAR) |
                   PART(SL_PART_MODELVIEW));
    draw_text(&b, &c.draw, live, subdivided);
    if (b.failed || (spans && spans->failed)) {
        sl_text_buf_free(&b);
        return NULL;
    }
    return b.s;
}

char *sl_glcalls_panel(const sl_frame *f, int w, int h)
{
    return panel(f, w, h, false, false, NULL);
}

char *sl_glcalls_panel_live(const sl_frame *f, int w, int h, bool subdivided,
                            sl_glcalls_spans *spans)
{
    return panel(f, w, h, true, subdivided, spans);
}
