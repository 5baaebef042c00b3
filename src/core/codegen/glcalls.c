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

static bool same(const float *a, const float *b, int n)
{
    return memcmp(a, b, (size_t)n * sizeof *a) == 0;
}

const char *sl_glcalls_cm_name(int color_material)
{
    static const char *const names[] = {"", "GL_AMBIENT", "GL_DIFFUSE", "GL_AMBIENT_AND_DIFFUSE",
                                        "GL_SPECULAR", "GL_EMISSION"};
    return color_material >= 0 && color_material < 6 ? names[color_material] : "";
}

/* A light's colours, spot shape and attenuation: GL keeps these as given,
 * whatever the modelview, so they are set with the rest of the state. */
static void light(sl_text_buf *b, const sl_light *l, int i, const char *in)
{
    sl_light gl;
    sl_light_gl_defaults(&gl, i);
    char name[32];
    static const struct {
        const char *suffix, *param;
        size_t offset;
        int kind;
    } colours[] = {
        {"ambient", "GL_AMBIENT", offsetof(sl_light, ambient), SL_PK_LIGHT_AMBIENT},
        {"diffuse", "GL_DIFFUSE", offsetof(sl_light, diffuse), SL_PK_LIGHT_DIFFUSE},
        {"specular", "GL_SPECULAR", offsetof(sl_light, specular), SL_PK_LIGHT_SPECULAR},
    };
    /* The live panel writes every parameter, GL's defaults too: a number
     * that is not there cannot be edited. */
    const bool every = b->every_call;
    for (int k = 0; k < 3; k++) {
        snprintf(name, sizeof name, "light%d_%s", i, colours[k].suffix);
        vec_of(b, in, name, (const float *)((const char *)l + colours[k].offset), 4,
               colours[k].kind, i);
    }
    for (int k = 0; k < 3; k++)
        sl_text_buf_printf(b, "%sglLightfv(GL_LIGHT%d, %s, light%d_%s);\n", in, i, colours[k].param, i,
                           colours[k].suffix);
    if (every || l->spot_cutoff != gl.spot_cutoff) {
        sl_text_buf_printf(b, "%sglLightf(GL_LIGHT%d, GL_SPOT_CUTOFF, ", in, i);
        fnum(b, l->spot_cutoff, SL_PK_SPOT_CUTOFF, i, 0);
        sl_text_buf_printf(b, ");\n");
    }
    if (every || l->spot_exponent != gl.spot_exponent) {
        sl_text_buf_printf(b, "%sglLightf(GL_LIGHT%d, GL_SPOT_EXPONENT, ", in, i);
        fnum(b, l->spot_exponent, SL_PK_SPOT_EXPONENT, i, 0);
        sl_text_buf_printf(b, ");\n");
    }
    static const char *const att[3] = {"GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION",
                                       "GL_QUADRATIC_ATTENUATION"};
    for (int k = 0; k < 3; k++) {
        if (every || l->attenuation[k] != gl.attenuation[k]) {
            sl_text_buf_printf(b, "%sglLightf(GL_LIGHT%d, %s, ", in, i, att[k]);
            fnum(b, l->attenuation[k], SL_PK_ATTENUATION, i, k);
            sl_text_buf_printf(b, ");\n");
        }
    }
    sl_text_buf_printf(b, "%sglEnable(GL_LIGHT%d);\n", in, i);
}

/* Slides 3 and 20: GL transforms a light's position by the modelview, and
 * its spot direction by the modelview's upper 3x3, when glLightfv is
 * called, so these two calls stand where the light's frame's matrix is in
 * force (camera.h), as render.c's place_lights sets them. */
static void light_place(sl_text_buf *b, const sl_light *l, int i, const char *in)
{
    sl_light gl;
    sl_light_gl_defaults(&gl, i);
    char name[32];
    snprintf(name, sizeof name, "light%d_position", i);
    vec_of(b, in, name, l->position, 4, SL_PK_LIGHT_POSITION, i);
    sl_text_buf_printf(b, "%sglLightfv(GL_LIGHT%d, GL_POSITION, %s);\n", in, i, name);
    /* GL's initial direction (0,0,-1) is in eye coordinates: under any
     * other matrix the same numbers point elsewhere, so a spot (cutoff not
     * 180) outside the eye frame gets its direction set even at the
     * default.  Without a spot the direction changes nothing. */
    bool spot_moved = l->spot_cutoff != 180.0f && l->frame != SL_LIGHT_FRAME_EYE;
    if (b->every_call || spot_moved || !same(l->spot_direction, gl.spot_direction, 3)) {
        snprintf(name, sizeof name, "light%d_spot_direction", i);
        vec_of(b, in, name, l->spot_direction, 3, SL_PK_SPOT_DIRECTION, i);
        sl_text_buf_printf(b, "%sglLightfv(GL_LIGHT%d, GL_SPOT_DIRECTION, %s);\n", in, i, name);
    }
}

/* The lights of one frame, placed (render.c: none when lighting is off or
 * for the unlit fan). */
static void place_lights(sl_text_buf *b, const sl_frame *f, sl_light_frame frame,
                         const char *in)
{
    const sl_scene *s = f->scene;
    if (!s->lighting || s->object == SL_OBJECT_FAN)
        return;
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        if (s->lights[i].enabled && s->lights[i].frame == frame)
            light_place(b, &s->lights[i], i, in);
}

void sl_glcalls_state(sl_text_buf *b, const sl_frame *f, const char *in)
{
    const sl_scene *s = f->scene;
    if (!s->lighting || s->object == SL_OBJECT_FAN) {
        /* Slide 18: no lighting, the colour is glColor's (the fan sets
         * its own per vertex). */
        if (s->object != SL_OBJECT_FAN) {
            vec_of(b, in, "color", s->color, 4, SL_PK_COLOR, 0);
            sl_text_buf_printf(b, "%sglColor4fv(color);\n", in);
        }
    } else {
        sl_scene gl;
        sl_scene_gl_defaults(&gl);
        vec_of(b, in, "model_ambient", s->model_ambient, 4, SL_PK_MODEL_AMBIENT, 0);
        sl_text_buf_printf(b, "%sglLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);\n", in);
        if (s->local_viewer)
            sl_text_buf_printf(b, "%sglLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);\n", in);
        if (s->two_side)
            sl_text_buf_printf(b, "%sglLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);\n", in);
        for (int i = 0; i < SL_MAX_LIGHTS; i++)
            if (s->lights[i].enabled)
                light(b, &s->lights[i], i, in);
        const sl_material *m = &s->material;
        vec_of(b, in, "mat_ambient", m->ambient, 4, SL_PK_MAT_AMBIENT, 0);
        vec_of(b, in, "mat_diffuse", m->diffuse, 4, SL_PK_MAT_DIFFUSE, 0);
        vec_of(b, in, "mat_specular", m->specular, 4, SL_PK_MAT_SPECULAR, 0);
        vec_of(b, in, "mat_emission", m->emission, 4, SL_PK_MAT_EMISSION, 0);
        sl_text_buf_printf(b, "%sglMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mat_ambient);\n", in);
        sl_text_buf_printf(b, "%sglMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat_diffuse);\n", in);
        sl_text_buf_printf(b, "%sglMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat_specular);\n", in);
        sl_text_buf_printf(b, "%sglMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, mat_emission);\n", in);
        sl_text_buf_printf(b, "%sglMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, ", in);
        fnum(b, m->shininess, SL_PK_SHININESS, 0, 0);
        sl_text_buf_printf(b, ");\n");
        if (s->color_material != SL_CM_OFF) {
            /* Slide 28: enabling copies the current colour into the
             * tracked property at once, so glColor comes after. */
            sl_text_buf_printf(b, "%sglColorMaterial(GL_FRONT_AND_BACK, %s);\n", in,
                               sl_glcalls_cm_name(s->color_material));
            sl_text_buf_printf(b, "%sglEnable(GL_COLOR_MATERIAL);\n", in);
            vec_of(b, in, "color", s->color, 4, SL_PK_COLOR, 0);
            sl_text_buf_printf(b, "%sglColor4fv(color);\n", in);
        }
        sl_text_buf_printf(b, "%sglEnable(GL_LIGHTING);\n", in);
    }
    sl_text_buf_printf(b, "%sglShadeModel(%s);\n", in,
                       SL_SHADE_IS_FLAT(s, f->faceted) ? "GL_FLAT" : "GL_SMOOTH");
    if (f->line)
        sl_text_buf_printf(b, "%sglPolygonMode(GL_FRONT_AND_BACK, GL_LINE);\n", in);
    if (s->normalize == SL_NORMALIZE_ON)
        sl_text_buf_printf(b, "%sglEnable(GL_NORMALIZE);\n", in);
    else if (s->normalize == SL_NORMALIZE_RESCALE)
        sl_text_buf_printf(b, "%sglEnable(GL_RESCALE_NORMAL);\n", in);
    sl_text_buf_printf(b, "%sglEnable(GL_DEPTH_TEST);\n", in);
    /* The lab culls the closed sphere's back faces (frame.h's rule);
     * GL_BACK and counter-clockwise fronts are GL's initial values. */
    if (sl_frame_culls(f))
        sl_text_buf_printf(b, "%sglEnable(GL_CULL_FACE);\n", in);
}

/* An angle for glRotatef: the program's variable by name, or its value
 * (0 for -0, which rotates the same). */
static void angle(sl_text_buf *b, const char *in, float v, const char *var, int kind,
                  const char *axis)
{
    sl_text_buf_printf(b, "%sglRotatef(", in);
    if (var)
        sl_text_buf_printf(b, "%s", var);
    else
        fnum(b, v == 0.0f ? 0.0f : v, kind, 0, 0);
    sl_text_buf_printf(b, ", %s);\n", axis);
}

void sl_glcalls_modelview(sl_text_buf *b, const sl_frame *f, const char *in, bool by_name)
{
    const sl_scene *s = f->scene;
    static const char *const x_axis = "1.0, 0.0, 0.0", *const y_axis = "0.0, 1.0, 0.0",
                             *const down_y = "0.0, -1.0, 0.0";
    char d[32];
    sl_text_buf_printf(b, "%sglLoadIdentity();\n", in);
    place_lights(b, f, SL_LIGHT_FRAME_EYE, in);
    /* The camera: the world pushed 6 back and turned, the inverse of the
     * camera's orbit (camera.h).  The yaw is turned about -y, which is
     * glRotatef(-yaw) about y, so the panel shows (and edits) the yaw
     * itself. */
    sl_text_buf_printf(b, "%sglTranslatef(0.0, 0.0, %s);\n", in,
                       sl_glcalls_float(-(float)SL_CAMERA_DISTANCE, d));
    angle(b, in, f->camera.pitch, by_name ? "pitch" : NULL, SL_PK_CAM_PITCH, x_axis);
    angle(b, in, f->camera.yaw, by_name ? "yaw" : NULL, SL_PK_CAM_YAW, down_y);
    place_lights(b, f, SL_LIGHT_FRAME_WORLD, in);
    angle(b, in, f->rot_x, by_name ? "rot_x" : NULL, SL_PK_ROT_X, x_axis);
    angle(b, in, f->rot_y, by_name ? "rot_y" : NULL, SL_PK_ROT_Y, y_axis);
    place_lights(b, f, SL_LIGHT_FRAME_MODEL, in);
    /* The cut-open sphere: the plane is taken in the coordinates in force
     * when it is set, the model's before the scale, as render.c sets it. */
    if (s->clip && s->object == SL_OBJECT_SPHERE) {
        sl_text_buf_printf(b, "%sGLdouble cut[] = {0.0, 0.0, -1.0, 0.0}; /* keeps z <= 0 */\n", in);
        sl_text_buf_printf(b, "%sglClipPlane(GL_CLIP_PLANE0, cut);\n", in);
        sl_text_buf_printf(b, "%sglEnable(GL_CLIP_PLANE0);\n", in);
    }
    char x[32], y[32], z[32];
    if (s->scale[0] != 1.0f || s->scale[1] != 1.0f || s->scale[2] != 1.0f)
        sl_text_buf_printf(b, "%sglScalef(%s, %s, %s);\n", in, sl_glcalls_float(s->scale[0], x),
                           sl_glcalls_float(s->scale[1], y), sl_glcalls_float(s->scale[2], z));
}

void sl_glcalls_projection(sl_text_buf *b, const sl_camera *c, int w, int h, const char *in)
{
    if (w < 1)
        w = 1;
    if (h < 1)
        h = 1;
    const sl_camera home = {SL_PROJ_ORTHO, 0.0f, 0.0f};
    if (!c)
        c = &home;
    double o[6];
    sl_camera_projection(c, w, h, o);
    /* camera.c's numbers written as docs/design.md writes them: the half size
     * on the shorter side (1.5, or 0.25 at the frustum's near plane) and
     * the aspect a = w / h.  C evaluates -1.5 * a and 1.5 / a to the very
     * doubles camera.c hands GL, and the reader sees 1.5 * a, not
     * 2.4000000000000004. */
    char half[32], n[32], f[32], lo[48], hi[48], bo[48], to[48];
    sl_decimal_double(w >= h ? o[3] : o[1], half);
    sl_decimal_double(o[4], n);
    sl_decimal_double(o[5], f);
    const char *fn = c->projection == SL_PROJ_PERSPECTIVE ? "glFrustum" : "glOrtho";
    snprintf(lo, sizeof lo, "-%s%s", half, w > h ? " * a" : "");
    snprintf(hi, sizeof hi, "%s%s", half, w > h ? " * a" : "");
    snprintf(bo, sizeof bo, "-%s%s", half, w < h ? " / a" : "");
    snprintf(to, sizeof to, "%s%s", half, w < h ? " / a" : "");
    sl_text_buf_printf(b, "%sglViewport(0, 0, %d, %d);\n", in, w, h);
    if (w != h)
        sl_text_buf_printf(b, "%sGLdouble a = %d.0 / %d.0; /* the viewport's w / h */\n", in, w,
                           h);
    sl_text_buf_printf(b, "%sglMatrixMode(GL_PROJECTION);\n%sglLoadIdentity();\n", in, in);
    sl_text_buf_printf(b, "%s%s(%s, %s, %s, %s, %s, %s);\n", in, fn, lo, hi, bo, to, n, f);
    sl_text_buf_printf(b, "%sglMatrixMode(GL_MODELVIEW);\n", in);
}

/* The mesh drawn when it is not the lecture's icosahedron pushed onto the
 * sphere (mesh_variants.h), for the glBegin line's comment. */
static const char *of_solid(const sl_frame *f)
{
    return f->solid == SL_SOLID_OCTAHEDRON    ? " of the octahedron"
           : f->solid == SL_SOLID_TETRAHEDRON ? " of the tetrahedron"
                                              : "";
}

static const char *bisected(const sl_frame *f)
{
    return f->subdivision == SL_SUBDIV_BISECT && f->depth > 0 ? ", midpoints not pushed" : "";
}

static char *panel(const sl_frame *f, int w, int h, bool live, bool subdivided,
                   sl_glcalls_spans *spans)
{
    sl_text_buf b = {0};
    b.spans = spans;
    b.every_call = live;
    if (live)
        sl_text_buf_printf(&b, "/* this frame's GL calls: Tab picks a number, Up/Down */\n");
    else
        sl_text_buf_printf(&b, "/* the GL calls of this frame (g hides) */\n");
    sl_glcalls_projection(&b, &f->camera, w, h, "");
    sl_glcalls_state(&b, f, "");
    sl_text_buf_printf(&b, "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n");
    sl_glcalls_modelview(&b, f, "", false);
    if (f->scene->object == SL_OBJECT_FAN)
        sl_text_buf_printf(&b, "glBegin(GL_TRIANGLE_FAN); /* 10 vertices, glColor3f each (slide 33) */\n");
    else if (f->adaptive)
        /* Built for this view: its counts are the renderer's (the HUD). */
        sl_text_buf_printf(&b, "glBegin(GL_TRIANGLES); /* the adaptive mesh of this view: split "
                               "where the error is, sphere normals */\n");
    else if (live && subdivided) {
        /* Slides 61-65: the depth the recursion is called with. */
        char d[16];
        snprintf(d, sizeof d, "%d", f->depth);
        sl_text_buf_printf(&b, "glBegin(GL_TRIANGLES); /* depth ");
        num(&b, d, SL_PK_DEPTH, 0, 0);
        sl_text_buf_printf(&b, ": %llu triangles%s%s, %s normals */\n",
                           (unsigned long long)sl_frame_count(f).triangles, of_solid(f),
                           bisected(f), sl_normals_name(sl_frame_normals(f)));
    } else
        sl_text_buf_printf(&b, "glBegin(GL_TRIANGLES); /* %llu triangles%s%s, %s normals */\n",
                           (unsigned long long)sl_frame_count(f).triangles, of_solid(f),
                           bisected(f), sl_normals_name(sl_frame_normals(f)));
    sl_text_buf_printf(&b, "glEnd();\n");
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
