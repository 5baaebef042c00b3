/*
 * test_calls_record.c - the panel's text is the calls that ran.  The link
 * wraps the GL functions the executor calls (-Wl,--wrap, tests/
 * CMakeLists.txt), so each call sl_render makes is recorded with its
 * arguments before it reaches GL; the panel's text is read back into
 * calls (its arrays, enumerants, numbers and the aspect a); the two must
 * be one sequence, except for recorded calls a program in a fresh context
 * does not need, which this file names by GL's rules, not the list's.
 */
#include "sl_test.h"

#include <GL/gl.h>
#include <stdlib.h>
#include <string.h>

#include "core/codegen/glcalls.h"
#include "core/lab/lab.h"
#include "core/scene/scene.h"
#include "gl/gl_mesh.h"
#include "gl/render.h"
#include "platform/headless.h"

#define MAX_CALLS 400
#define MAX_ARGS 8

typedef struct call {
    char name[24];
    double a[MAX_ARGS];
    int n;
    bool doubles; /* the arguments are GLdouble: compared exactly, not as floats */
} call;

typedef struct calls {
    call v[MAX_CALLS];
    int n;
} calls;

/* The recorder: on between rec_start and rec_stop; a draw's own GL calls
 * (gl_mesh.c's) are one "draw", not recorded one by one. */
static calls rec;
static bool recording, in_draw, begun;

static call *put(const char *name, bool doubles)
{
    if (!recording || in_draw || rec.n == MAX_CALLS)
        return NULL;
    call *c = &rec.v[rec.n++];
    memset(c, 0, sizeof *c);
    snprintf(c->name, sizeof c->name, "%s", name);
    c->doubles = doubles;
    return c;
}

static void args(call *c, int n, ...)
{
    if (!c)
        return;
    va_list ap;
    va_start(ap, n);
    for (int i = 0; i < n; i++)
        c->a[c->n++] = va_arg(ap, double);
    va_end(ap);
}

static void vec(call *c, const float *v, int n)
{
    for (int i = 0; c && i < n; i++)
        c->a[c->n++] = v[i];
}

#define WRAP(ret, fn, params) \
    ret __real_##fn params;   \
    ret __wrap_##fn params;   \
    ret __wrap_##fn params

WRAP(void, glViewport, (GLint x, GLint y, GLsizei w, GLsizei h))
{
    args(put("glViewport", false), 4, (double)x, (double)y, (double)w, (double)h);
    __real_glViewport(x, y, w, h);
}
WRAP(void, glScissor, (GLint x, GLint y, GLsizei w, GLsizei h))
{
    args(put("glScissor", false), 4, (double)x, (double)y, (double)w, (double)h);
    __real_glScissor(x, y, w, h);
}
WRAP(void, glClearColor, (GLclampf r, GLclampf g, GLclampf b, GLclampf a))
{
    args(put("glClearColor", false), 4, (double)r, (double)g, (double)b, (double)a);
    __real_glClearColor(r, g, b, a);
}
WRAP(void, glClear, (GLbitfield m))
{
    args(put("glClear", false), 1, (double)m);
    __real_glClear(m);
}
WRAP(void, glMatrixMode, (GLenum m))
{
    args(put("glMatrixMode", false), 1, (double)m);
    __real_glMatrixMode(m);
}
WRAP(void, glLoadIdentity, (void))
{
    put("glLoadIdentity", false);
    __real_glLoadIdentity();
}
WRAP(void, glOrtho, (GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f))
{
    args(put("glOrtho", true), 6, l, r, b, t, n, f);
    __real_glOrtho(l, r, b, t, n, f);
}
WRAP(void, glFrustum, (GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f))
{
    args(put("glFrustum", true), 6, l, r, b, t, n, f);
    __real_glFrustum(l, r, b, t, n, f);
}
WRAP(void, glEnable, (GLenum e))
{
    args(put("glEnable", false), 1, (double)e);
    __real_glEnable(e);
}
WRAP(void, glDisable, (GLenum e))
{
    args(put("glDisable", false), 1, (double)e);
    __real_glDisable(e);
}
WRAP(void, glDepthFunc, (GLenum e))
{
    args(put("glDepthFunc", false), 1, (double)e);
    __real_glDepthFunc(e);
}
WRAP(void, glFrontFace, (GLenum e))
{
    args(put("glFrontFace", false), 1, (double)e);
    __real_glFrontFace(e);
}
WRAP(void, glCullFace, (GLenum e))
{
    args(put("glCullFace", false), 1, (double)e);
    __real_glCullFace(e);
}
WRAP(void, glShadeModel, (GLenum e))
{
    args(put("glShadeModel", false), 1, (double)e);
    __real_glShadeModel(e);
}
WRAP(void, glPolygonMode, (GLenum f, GLenum m))
{
    args(put("glPolygonMode", false), 2, (double)f, (double)m);
    __real_glPolygonMode(f, m);
}
WRAP(void, glLightModelfv, (GLenum p, const GLfloat *v))
{
    call *c = put("glLightModelfv", false);
    args(c, 1, (double)p);
    vec(c, v, 4);
    __real_glLightModelfv(p, v);
}
WRAP(void, glLightModeli, (GLenum p, GLint v))
{
    args(put("glLightModeli", false), 2, (double)p, (double)v);
    __real_glLightModeli(p, v);
}
WRAP(void, glLightfv, (GLenum l, GLenum p, const GLfloat *v))
{
    call *c = put("glLightfv", false);
    args(c, 2, (double)l, (double)p);
    vec(c, v, p == GL_SPOT_DIRECTION ? 3 : 4);
    __real_glLightfv(l, p, v);
}
WRAP(void, glLightf, (GLenum l, GLenum p, GLfloat v))
{
    args(put("glLightf", false), 3, (double)l, (double)p, (double)v);
    __real_glLightf(l, p, v);
}
WRAP(void, glMaterialfv, (GLenum f, GLenum p, const GLfloat *v))
{
    call *c = put("glMaterialfv", false);
    args(c, 2, (double)f, (double)p);
    vec(c, v, 4);
    __real_glMaterialfv(f, p, v);
}
WRAP(void, glMaterialf, (GLenum f, GLenum p, GLfloat v))
{
    args(put("glMaterialf", false), 3, (double)f, (double)p, (double)v);
    __real_glMaterialf(f, p, v);
}
WRAP(void, glColorMaterial, (GLenum f, GLenum m))
{
    args(put("glColorMaterial", false), 2, (double)f, (double)m);
    __real_glColorMaterial(f, m);
}
WRAP(void, glColor4fv, (const GLfloat *v))
{
    vec(put("glColor4fv", false), v, 4);
    __real_glColor4fv(v);
}
WRAP(void, glTranslatef, (GLfloat x, GLfloat y, GLfloat z))
{
    args(put("glTranslatef", false), 3, (double)x, (double)y, (double)z);
    __real_glTranslatef(x, y, z);
}
WRAP(void, glRotatef, (GLfloat d, GLfloat x, GLfloat y, GLfloat z))
{
    args(put("glRotatef", false), 4, (double)d, (double)x, (double)y, (double)z);
    __real_glRotatef(d, x, y, z);
}
WRAP(void, glScalef, (GLfloat x, GLfloat y, GLfloat z))
{
    args(put("glScalef", false), 3, (double)x, (double)y, (double)z);
    __real_glScalef(x, y, z);
}
WRAP(void, glClipPlane, (GLenum p, const GLdouble *eq))
{
    args(put("glClipPlane", true), 5, (double)p, eq[0], eq[1], eq[2], eq[3]);
    __real_glClipPlane(p, eq);
}
/* The geometry: the slides' recursion and the fan begin with glBegin,
 * the cached meshes go through gl_mesh.h. */
WRAP(void, glBegin, (GLenum m))
{
    if (!in_draw) {
        put("draw", false);
        in_draw = begun = true;
    }
    __real_glBegin(m);
}
WRAP(void, glEnd, (void))
{
    __real_glEnd();
    if (begun)
        in_draw = begun = false;
}
WRAP(void, sl_gl_mesh_draw, (sl_gl_mesh * g, const sl_mesh *m, sl_draw_path p))
{
    put("draw", false);
    bool was = in_draw;
    in_draw = true;
    __real_sl_gl_mesh_draw(g, m, p);
    in_draw = was;
}
WRAP(bool, sl_gl_mesh_draw_compiled, (const sl_gl_mesh *g, sl_draw_path p))
{
    put("draw", false);
    bool was = in_draw;
    in_draw = true;
    bool ok = __real_sl_gl_mesh_draw_compiled(g, p);
    in_draw = was;
    return ok;
}

/* --- the panel read back as calls ----------------------------------- */

static const struct {
    const char *name;
    GLenum value;
} gl_names[] = {
    {"GL_PROJECTION", GL_PROJECTION}, {"GL_MODELVIEW", GL_MODELVIEW},
    {"GL_LIGHTING", GL_LIGHTING},     {"GL_LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT},
    {"GL_LIGHT_MODEL_LOCAL_VIEWER", GL_LIGHT_MODEL_LOCAL_VIEWER},
    {"GL_LIGHT_MODEL_TWO_SIDE", GL_LIGHT_MODEL_TWO_SIDE},
    {"GL_TRUE", GL_TRUE},             {"GL_FALSE", GL_FALSE},
    {"GL_AMBIENT", GL_AMBIENT},       {"GL_DIFFUSE", GL_DIFFUSE},
    {"GL_SPECULAR", GL_SPECULAR},     {"GL_EMISSION", GL_EMISSION},
    {"GL_SHININESS", GL_SHININESS},   {"GL_AMBIENT_AND_DIFFUSE", GL_AMBIENT_AND_DIFFUSE},
    {"GL_POSITION", GL_POSITION},     {"GL_SPOT_DIRECTION", GL_SPOT_DIRECTION},
    {"GL_SPOT_CUTOFF", GL_SPOT_CUTOFF}, {"GL_SPOT_EXPONENT", GL_SPOT_EXPONENT},
    {"GL_CONSTANT_ATTENUATION", GL_CONSTANT_ATTENUATION},
    {"GL_LINEAR_ATTENUATION", GL_LINEAR_ATTENUATION},
    {"GL_QUADRATIC_ATTENUATION", GL_QUADRATIC_ATTENUATION},
    {"GL_FRONT", GL_FRONT},           {"GL_BACK", GL_BACK},
    {"GL_FRONT_AND_BACK", GL_FRONT_AND_BACK},
    {"GL_COLOR_MATERIAL", GL_COLOR_MATERIAL},
    {"GL_FLAT", GL_FLAT},             {"GL_SMOOTH", GL_SMOOTH},
    {"GL_LINE", GL_LINE},             {"GL_FILL", GL_FILL},
    {"GL_NORMALIZE", GL_NORMALIZE},   {"GL_RESCALE_NORMAL", GL_RESCALE_NORMAL},
    {"GL_DEPTH_TEST", GL_DEPTH_TEST}, {"GL_CULL_FACE", GL_CULL_FACE},
    {"GL_CLIP_PLANE0", GL_CLIP_PLANE0},
    {"GL_COLOR_BUFFER_BIT", GL_COLOR_BUFFER_BIT},
    {"GL_DEPTH_BUFFER_BIT", GL_DEPTH_BUFFER_BIT},
};

typedef struct array {
    char name[40];
    double v[4];
    int n;
} array;

typedef struct reader {
    array arrays[64];
    int n_arrays;
    double a; /* the viewport's aspect, when the text declares it */
} reader;

static bool enum_value(const char *t, double *out)
{
    if (strncmp(t, "GL_LIGHT", 8) == 0 && t[8] >= '0' && t[8] <= '7' && t[9] == '\0') {
        *out = GL_LIGHT0 + (t[8] - '0');
        return true;
    }
    for (size_t i = 0; i < sizeof gl_names / sizeof gl_names[0]; i++)
        if (strcmp(gl_names[i].name, t) == 0) {
            *out = gl_names[i].value;
            return true;
        }
    return false;
}

/* One argument of the text: an array (its values), enumerants joined by
 * '|', a number, or a number times or over the aspect a. */
static void read_arg(reader *rd, char *t, call *c, const char *line)
{
    while (*t == ' ')
        t++;
    for (int i = 0; i < rd->n_arrays; i++)
        if (strcmp(rd->arrays[i].name, t) == 0) {
            for (int k = 0; k < rd->arrays[i].n; k++)
                c->a[c->n++] = rd->arrays[i].v[k];
            return;
        }
    if (strncmp(t, "GL_", 3) == 0) {
        double v = 0.0, sum = 0.0;
        for (char *p = strtok(t, " |"); p; p = strtok(NULL, " |")) {
            if (!enum_value(p, &v))
                fail_msg("unknown enumerant '%s' in: %s", p, line);
            sum += v;
        }
        c->a[c->n++] = sum;
        return;
    }
    char *end;
    double v = strtod(t, &end);
    if (end == t)
        fail_msg("cannot read argument '%s' in: %s", t, line);
    if (strcmp(end, " * a") == 0)
        v = v * rd->a;
    else if (strcmp(end, " / a") == 0)
        v = v / rd->a;
    else if (*end)
        fail_msg("cannot read argument '%s' in: %s", t, line);
    c->a[c->n++] = v;
}

/* The text's calls, in order; glBegin is the draw, glEnd closes it. */
static void read_panel(const char *text, calls *out)
{
    reader rd;
    memset(&rd, 0, sizeof rd);
    memset(out, 0, sizeof *out);
    char *copy = strdup(text);
    assert_non_null(copy);
    for (char *save = NULL, *line = strtok_r(copy, "\n", &save); line;
         line = strtok_r(NULL, "\n", &save)) {
        while (*line == ' ')
            line++;
        char *comment = strstr(line, " /*");
        if (comment && comment != line)
            *comment = '\0';
        if (strncmp(line, "/*", 2) == 0 || strcmp(line, "glEnd();") == 0)
            continue;
        int w, h;
        if (sscanf(line, "GLdouble a = %d.0 / %d.0;", &w, &h) == 2) {
            rd.a = (double)w / (double)h;
            continue;
        }
        if (strncmp(line, "GLfloat ", 8) == 0 || strncmp(line, "GLdouble ", 9) == 0) {
            array *ar = &rd.arrays[rd.n_arrays++];
            assert_true(rd.n_arrays < 64);
            char *name = strchr(line, ' ') + 1, *br = strchr(name, '[');
            char *open = strchr(line, '{');
            assert_non_null(br);
            assert_non_null(open);
            snprintf(ar->name, sizeof ar->name, "%.*s", (int)(br - name), name);
            for (char *p = open + 1; *p && *p != '}' && ar->n < 4;) {
                char *end;
                ar->v[ar->n++] = strtod(p, &end);
                p = end + strspn(end, ", ");
            }
            continue;
        }
        call *c = &out->v[out->n++];
        assert_true(out->n < MAX_CALLS);
        memset(c, 0, sizeof *c);
        char *paren = strchr(line, '(');
        if (!paren || strncmp(line, "gl", 2) != 0)
            fail_msg("not a call: %s", line);
        if (strncmp(line, "glBegin(", 8) == 0) {
            snprintf(c->name, sizeof c->name, "draw");
            continue;
        }
        snprintf(c->name, sizeof c->name, "%.*s", (int)(paren - line), line);
        char *close = strrchr(line, ')');
        assert_non_null(close);
        *close = '\0';
        char *p = paren + 1;
        while (*p) {
            char *comma = strchr(p, ',');
            if (comma)
                *comma = '\0';
            if (*p)
                read_arg(&rd, p, c, line);
            if (!comma)
                break;
            p = comma + 1;
        }
    }
    free(copy);
}

static bool same_call(const call *r, const call *t)
{
    if (strcmp(r->name, t->name) != 0 || r->n != t->n)
        return false;
    for (int i = 0; i < r->n; i++)
        if (r->doubles ? r->a[i] != t->a[i] : (float)r->a[i] != (float)t->a[i])
            return false;
    return true;
}

static void describe(const call *c, char *buf, size_t size)
{
    int n = snprintf(buf, size, "%s(", c->name);
    for (int i = 0; i < c->n && n > 0 && (size_t)n < size; i++)
        n += snprintf(buf + n, size - (size_t)n, "%s%.9g", i ? ", " : "", c->a[i]);
    if (n > 0 && (size_t)n < size)
        snprintf(buf + n, size - (size_t)n, ")");
}

/* GL's rules for the calls a program in a fresh context can leave out,
 * for the frame's scene: the viewport's own clear, GL's initial values,
 * and values GL replaces before it uses them. */
static bool needless(const call *c, const sl_scene *s)
{
    const char *n = c->name;
    const double *a = c->a;
    if (!strcmp(n, "glScissor") || !strcmp(n, "glClearColor"))
        return true;
    if ((!strcmp(n, "glEnable") || !strcmp(n, "glDisable")) && a[0] == GL_SCISSOR_TEST)
        return true;
    if (!strcmp(n, "glDisable"))
        return a[0] != GL_DITHER; /* every other capability starts disabled */
    if (!strcmp(n, "glDepthFunc"))
        return a[0] == GL_LESS;
    if (!strcmp(n, "glFrontFace"))
        return a[0] == GL_CCW;
    if (!strcmp(n, "glCullFace"))
        return a[0] == GL_BACK;
    if (!strcmp(n, "glPolygonMode"))
        return a[0] == GL_FRONT_AND_BACK && a[1] == GL_FILL;
    if (!strcmp(n, "glLightModeli"))
        return a[1] == GL_FALSE;
    if (!strcmp(n, "glScalef"))
        return a[0] == 1.0 && a[1] == 1.0 && a[2] == 1.0;
    if (!strcmp(n, "glLightf")) {
        const double initial = a[1] == GL_SPOT_CUTOFF             ? 180.0
                               : a[1] == GL_CONSTANT_ATTENUATION ? 1.0
                                                                  : 0.0;
        return a[2] == initial;
    }
    if (!strcmp(n, "glLightfv") && a[1] == GL_SPOT_DIRECTION) {
        /* (0,0,-1) is the initial direction in the eye frame; without a
         * spot the direction changes nothing. */
        const sl_light *l = &s->lights[(int)a[0] - GL_LIGHT0];
        return l->spot_cutoff == 180.0f ||
               (l->frame == SL_LIGHT_FRAME_EYE && a[2] == 0.0 && a[3] == 0.0 && a[4] == -1.0);
    }
    bool lit = s->lighting && s->object == SL_OBJECT_SPHERE;
    if (!strcmp(n, "glColor4fv"))
        /* Lit and untracked, GL never reads the colour; the fan sets its
         * own per vertex. */
        return s->object == SL_OBJECT_FAN || (lit && s->color_material == SL_CM_OFF);
    if (!strcmp(n, "glMaterialfv") && s->color_material != SL_CM_OFF) {
        /* The property colour material tracks is the colour anyway. */
        static const GLenum tracked[] = {0, GL_AMBIENT, GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE,
                                         GL_SPECULAR, GL_EMISSION};
        GLenum t = tracked[s->color_material];
        bool is = a[1] == t || (t == GL_AMBIENT_AND_DIFFUSE && (a[1] == GL_AMBIENT || a[1] == GL_DIFFUSE));
        return is && (float)a[2] == s->color[0] && (float)a[3] == s->color[1] &&
               (float)a[4] == s->color[2] && (float)a[5] == s->color[3];
    }
    return false;
}

/* The recorded calls are the text's, in order, with needless ones
 * between; on failure why says which call broke the match. */
static bool text_is_recorded(const calls *got, const calls *text, const sl_scene *s, char *why,
                             size_t size)
{
    int j = 0;
    char d[256];
    for (int i = 0; i < got->n; i++) {
        if (j < text->n && same_call(&got->v[i], &text->v[j])) {
            j++;
            continue;
        }
        if (!needless(&got->v[i], s)) {
            describe(&got->v[i], d, sizeof d);
            char t[256] = "(end of text)";
            if (j < text->n)
                describe(&text->v[j], t, sizeof t);
            snprintf(why, size, "call %d ran but is not in the text: %s (the text has %s)", i, d,
                     t);
            return false;
        }
    }
    if (j < text->n) {
        describe(&text->v[j], d, sizeof d);
        snprintf(why, size, "the text's call %d never ran: %s", j, d);
        return false;
    }
    return true;
}

/* --- the states -------------------------------------------------------- */

typedef struct variant {
    const char *preset;
    sl_mode mode;
    int depth;
    bool line;
    sl_draw_path path;
    int w, h;
    void (*tweak)(sl_lab *lab);
} variant;

static void perspective_orbit(sl_lab *lab)
{
    lab->s.camera.projection = SL_PROJ_PERSPECTIVE;
    lab->s.camera.yaw = 25.0f;
    lab->s.camera.pitch = -15.0f;
}

static void cut_open_two_sided(sl_lab *lab)
{
    lab->s.scene.clip = true;
    lab->s.scene.two_side = true;
    lab->s.scene.local_viewer = true;
}

static void lights_in_every_frame(sl_lab *lab)
{
    sl_scene *s = &lab->s.scene;
    s->lights[0].frame = SL_LIGHT_FRAME_MODEL;
    s->lights[1] = s->lights[0];
    s->lights[1].enabled = true;
    s->lights[1].frame = SL_LIGHT_FRAME_EYE;
    s->lights[1].spot_cutoff = 25.0f;
    s->lights[1].position[3] = 1.0f;
    s->lights[2] = s->lights[1];
    s->lights[2].frame = SL_LIGHT_FRAME_WORLD;
    s->lights[2].attenuation[1] = 0.5f;
    perspective_orbit(lab);
}

static void tracked_colour(sl_lab *lab)
{
    lab->s.scene.color_material = SL_CM_AMBIENT_AND_DIFFUSE;
    lab->s.scene.color[1] = 0.25f;
}

static void tracked_diffuse_scaled(sl_lab *lab)
{
    lab->s.scene.color_material = SL_CM_DIFFUSE;
    lab->s.scene.scale[1] = 0.5f;
    lab->s.scene.normalize = SL_NORMALIZE_ON;
}

static void unlit(sl_lab *lab)
{
    lab->s.scene.lighting = false;
    lab->s.scene.scale[0] = 2.0f;
    lab->s.scene.scale[1] = 2.0f;
    lab->s.scene.scale[2] = 2.0f;
    lab->s.scene.normalize = SL_NORMALIZE_RESCALE;
}

static void back_material_of_its_own(sl_lab *lab)
{
    cut_open_two_sided(lab);
    lab->s.scene.back_own = true;
    lab->s.scene.back = lab->s.scene.material;
    lab->s.scene.back.diffuse[2] = 0.9f;
    lab->s.scene.back.shininess = 3.0f;
}

static void adaptive(sl_lab *lab)
{
    lab->s.subdivision = SL_SUBDIV_ADAPTIVE;
}

static void octahedron_bisected(sl_lab *lab)
{
    lab->s.solid = SL_SOLID_OCTAHEDRON;
    lab->s.subdivision = SL_SUBDIV_BISECT;
    lab->s.normals = SL_NORMALS_AVERAGE;
}

static const variant variants[] = {
    {"lecture", SL_MODE_FLAT, 0, false, SL_DRAW_DEFAULT, 64, 64, NULL},
    {"lecture", SL_MODE_INTERPOLATE, 0, true, SL_DRAW_IMMEDIATE, 64, 64, NULL},
    {"lecture", SL_MODE_SUBDIVIDE, 3, false, SL_DRAW_VBO, 80, 60, perspective_orbit},
    {"lecture", SL_MODE_SUBDIVIDE, 2, false, SL_DRAW_DLIST, 60, 80, cut_open_two_sided},
    {"lecture", SL_MODE_SUBDIVIDE, 2, false, SL_DRAW_ARRAYS, 64, 64, lights_in_every_frame},
    {"lecture", SL_MODE_FACETED, 2, true, SL_DRAW_IMMEDIATE, 64, 64, tracked_colour},
    {"lecture", SL_MODE_INTERPOLATE, 0, false, SL_DRAW_DEFAULT, 64, 64, tracked_diffuse_scaled},
    {"lecture", SL_MODE_SUBDIVIDE, 1, false, SL_DRAW_DEFAULT, 64, 64, unlit},
    {"lecture", SL_MODE_SUBDIVIDE, 3, false, SL_DRAW_DEFAULT, 64, 64, adaptive},
    {"lecture", SL_MODE_SUBDIVIDE, 2, false, SL_DRAW_IMMEDIATE, 64, 64, octahedron_bisected},
    {"fan", SL_MODE_FLAT, 0, false, SL_DRAW_DEFAULT, 64, 64, NULL},
    {"spot", SL_MODE_SUBDIVIDE, 2, false, SL_DRAW_DEFAULT, 64, 64, NULL},
    {"highlight", SL_MODE_INTERPOLATE, 0, false, SL_DRAW_DEFAULT, 64, 64, cut_open_two_sided},
    {"highlight", SL_MODE_SUBDIVIDE, 2, false, SL_DRAW_DEFAULT, 64, 64, back_material_of_its_own},
};

static sl_lab lab_of(const variant *v)
{
    sl_lab lab;
    sl_lab_init(&lab);
    sl_scene s;
    if (!sl_scene_preset(v->preset, &s))
        fail_msg("no preset %s", v->preset);
    sl_lab_set_scene(&lab, &s);
    lab.s.mode = v->mode;
    lab.s.depth = v->depth;
    lab.s.line = v->line;
    lab.s.path = v->path;
    lab.s.rot_x = 20.0f;
    lab.s.rot_y = 30.0f;
    if (v->tweak)
        v->tweak(&lab);
    return lab;
}

/* The calls sl_render makes for f, recorded. */
static void record(sl_renderer *r, const sl_frame *f, int w, int h)
{
    char err[256];
    rec.n = 0;
    recording = true;
    bool ok = sl_render(r, f, 0, 0, w, h, err, sizeof err);
    recording = false;
    if (!ok)
        fail_msg("render: %s", err);
    assert_true(rec.n < MAX_CALLS);
}

static void check_variant(sl_renderer *r, const variant *v, bool live)
{
    sl_lab lab = lab_of(v);
    sl_frame f = sl_frame_for(&lab, lab.s.mode);
    sl_glcalls_spans sp = {0};
    char *text = live ? sl_glcalls_panel_live(&f, v->w, v->h, true, &sp)
                      : sl_glcalls_panel(&f, v->w, v->h);
    free(sp.v);
    assert_non_null(text);
    static calls from_text;
    read_panel(text, &from_text);
    /* Twice: the second frame draws the GL copy the first one made. */
    for (int rep = 0; rep < 2; rep++) {
        record(r, &f, v->w, v->h);
        char why[600];
        if (!text_is_recorded(&rec, &from_text, &lab.s.scene, why, sizeof why))
            fail_msg("%s (variant %s, mode %d, %s, frame %d): %s\n%s", live ? "live panel" : "panel",
                     v->preset, (int)v->mode, v->tweak ? "tweaked" : "as is", rep + 1, why, text);
    }
    free(text);
}

static sl_headless *context(void)
{
    char err[256];
    sl_headless *ctx = sl_headless_create(80, 80, err, sizeof err);
    if (!ctx)
        fail_msg("context: %s", err);
    return ctx;
}

static void run_all(bool live)
{
    sl_headless *ctx = context();
    sl_renderer *r = sl_renderer_create();
    for (size_t i = 0; i < sizeof variants / sizeof variants[0]; i++)
        check_variant(r, &variants[i], live);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

static void panel_text_is_the_recorded_calls(void **state)
{
    (void)state;
    run_all(false);
}

static void live_panel_text_is_the_recorded_calls(void **state)
{
    (void)state;
    run_all(true);
}

/* The comparison can fail: a changed value, a call the text lacks and a
 * call that did not run are each caught. */
static void a_wrong_text_is_caught(void **state)
{
    (void)state;
    sl_headless *ctx = context();
    sl_renderer *r = sl_renderer_create();
    sl_lab lab = lab_of(&variants[4]);
    sl_frame f = sl_frame_for(&lab, lab.s.mode);
    char *text = sl_glcalls_panel(&f, 64, 64);
    assert_non_null(text);
    static calls from_text, bad;
    read_panel(text, &from_text);
    record(r, &f, 64, 64);
    char why[600];
    assert_true(text_is_recorded(&rec, &from_text, &lab.s.scene, why, sizeof why));
    int rot = -1, mat = -1;
    for (int i = 0; i < from_text.n; i++) {
        if (rot < 0 && !strcmp(from_text.v[i].name, "glRotatef"))
            rot = i;
        if (mat < 0 && !strcmp(from_text.v[i].name, "glMaterialfv"))
            mat = i;
    }
    assert_true(rot >= 0 && mat >= 0);
    bad = from_text;
    bad.v[rot].a[0] += 1.0;
    assert_false(text_is_recorded(&rec, &bad, &lab.s.scene, why, sizeof why));
    assert_non_null(strstr(why, "glRotatef"));
    bad = from_text;
    memmove(&bad.v[mat], &bad.v[mat + 1], (size_t)(bad.n - mat - 1) * sizeof bad.v[0]);
    bad.n--;
    assert_false(text_is_recorded(&rec, &bad, &lab.s.scene, why, sizeof why));
    assert_non_null(strstr(why, "not in the text"));
    bad = from_text;
    bad.v[bad.n++] = from_text.v[rot];
    assert_false(text_is_recorded(&rec, &bad, &lab.s.scene, why, sizeof why));
    assert_non_null(strstr(why, "never ran"));
    free(text);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(panel_text_is_the_recorded_calls),
        cmocka_unit_test(live_panel_text_is_the_recorded_calls),
        cmocka_unit_test(a_wrong_text_is_caught),
    };
    return sl_test_main(argc, argv, tests, sizeof tests / sizeof tests[0], "calls_record");
}
