/* calls.c - a frame's GL calls as data (see calls.h). */
#include "core/state/calls.h"

#include "core/light/provoking.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/scene/camera.h"
#include "core/state/depth_auto.h"

static sl_call *add(sl_calls *c, sl_call_op op, sl_call_part part, sl_call_show show)
{
    /* A full list is failed (sl_calls_build says so): its last call is
     * written over rather than the memory after it. */
    if (c->n == SL_CALLS_MAX)
        c->overflow = true;
    sl_call *k = &c->v[c->overflow ? SL_CALLS_MAX - 1 : c->n++];
    memset(k, 0, sizeof *k);
    k->op = (uint8_t)op;
    k->part = (uint8_t)part;
    k->show = (uint8_t)show;
    return k;
}

static void add_e(sl_calls *c, sl_call_op op, sl_call_part part, sl_call_show show, unsigned e0)
{
    add(c, op, part, show)->e[0] = e0;
}

static void add_fv(sl_calls *c, sl_call_op op, sl_call_part part, sl_call_show show, unsigned e0,
                   unsigned e1, const float *v, int n)
{
    sl_call *k = add(c, op, part, show);
    k->e[0] = e0;
    k->e[1] = e1;
    k->n = (uint8_t)n;
    memcpy(k->f, v, (size_t)n * sizeof *v);
}

static void add_f3(sl_calls *c, sl_call_op op, sl_call_part part, sl_call_show show, float a,
                   float b, float d)
{
    const float v[3] = {a, b, d};
    add_fv(c, op, part, show, 0, 0, v, 3);
}

static bool same(const float *a, const float *b, int n)
{
    return memcmp(a, b, (size_t)n * sizeof *a) == 0;
}

/* glViewport and the projection of docs/design.md's contract. */
static void projection(sl_calls *c, const sl_camera *cam, int x, int y, int w, int h)
{
    sl_call *k = add(c, SL_CALL_VIEWPORT, SL_PART_PROJECTION, SL_SHOW);
    k->i[0] = x;
    k->i[1] = y;
    k->i[2] = w;
    k->i[3] = h;
    add_e(c, SL_CALL_MATRIX_MODE, SL_PART_PROJECTION, SL_SHOW, SL_GL_PROJECTION);
    add(c, SL_CALL_LOAD_IDENTITY, SL_PART_PROJECTION, SL_SHOW);
    k = add(c, cam->projection == SL_PROJ_PERSPECTIVE ? SL_CALL_FRUSTUM : SL_CALL_ORTHO,
            SL_PART_PROJECTION, SL_SHOW);
    sl_camera_projection(cam, w < 1 ? 1 : w, h < 1 ? 1 : h, k->d);
    add_e(c, SL_CALL_MATRIX_MODE, SL_PART_PROJECTION, SL_SHOW, SL_GL_MODELVIEW);
}

/* A light's colours, spot shape and attenuation: GL keeps these as given,
 * whatever the modelview.  A parameter at GL's initial value changes
 * nothing in a fresh context: the live panel writes it (to be edited),
 * the others leave it out. */
static void light(sl_calls *c, const sl_light *l, int i)
{
    const unsigned id = SL_GL_LIGHT0 + (unsigned)i;
    if (!l->enabled) {
        /* Lights that are off are not enabled: the vertex program Mesa
         * builds for the state then has no code for them. */
        add_e(c, SL_CALL_DISABLE, SL_PART_STATE, SL_SHOW_NEVER, id);
        return;
    }
    sl_light gl;
    sl_light_gl_defaults(&gl, i);
    add_fv(c, SL_CALL_LIGHTFV, SL_PART_STATE, SL_SHOW, id, SL_GL_AMBIENT, l->ambient, 4);
    c->v[c->n - 1].with_next = true;
    add_fv(c, SL_CALL_LIGHTFV, SL_PART_STATE, SL_SHOW, id, SL_GL_DIFFUSE, l->diffuse, 4);
    c->v[c->n - 1].with_next = true;
    add_fv(c, SL_CALL_LIGHTFV, SL_PART_STATE, SL_SHOW, id, SL_GL_SPECULAR, l->specular, 4);
    const struct {
        unsigned pname;
        float v, initial;
    } f[] = {
        {SL_GL_SPOT_CUTOFF, l->spot_cutoff, gl.spot_cutoff},
        {SL_GL_SPOT_EXPONENT, l->spot_exponent, gl.spot_exponent},
        {SL_GL_CONSTANT_ATTENUATION, l->attenuation[0], gl.attenuation[0]},
        {SL_GL_LINEAR_ATTENUATION, l->attenuation[1], gl.attenuation[1]},
        {SL_GL_QUADRATIC_ATTENUATION, l->attenuation[2], gl.attenuation[2]},
    };
    for (size_t k = 0; k < sizeof f / sizeof f[0]; k++)
        add_fv(c, SL_CALL_LIGHTF, SL_PART_STATE, f[k].v != f[k].initial ? SL_SHOW : SL_SHOW_LIVE,
               id, f[k].pname, &f[k].v, 1);
    add_e(c, SL_CALL_ENABLE, SL_PART_STATE, SL_SHOW, id);
}

/* One face's material (glMaterialfv's face argument). */
static void material(sl_calls *c, unsigned face, const sl_material *m)
{
    const sl_call_part P = SL_PART_STATE;
    add_fv(c, SL_CALL_MATERIALFV, P, SL_SHOW, face, SL_GL_AMBIENT, m->ambient, 4);
    c->v[c->n - 1].with_next = true;
    add_fv(c, SL_CALL_MATERIALFV, P, SL_SHOW, face, SL_GL_DIFFUSE, m->diffuse, 4);
    c->v[c->n - 1].with_next = true;
    add_fv(c, SL_CALL_MATERIALFV, P, SL_SHOW, face, SL_GL_SPECULAR, m->specular, 4);
    c->v[c->n - 1].with_next = true;
    add_fv(c, SL_CALL_MATERIALFV, P, SL_SHOW, face, SL_GL_EMISSION, m->emission, 4);
    add_fv(c, SL_CALL_MATERIALF, P, SL_SHOW, face, SL_GL_SHININESS, &m->shininess, 1);
}

/* Lighting, the light model, the lights and the material, or the colour
 * when lighting is off. */
static void scene_state(sl_calls *c, const sl_scene *s)
{
    const sl_call_part P = SL_PART_STATE;
    if (!s->lighting || s->object == SL_OBJECT_FAN) {
        /* Slide 18: no lighting, the colour is glColor's.  The fan (slides
         * 33-38) has no normals, only a glColor per vertex, which replaces
         * this one before a vertex uses it. */
        add_e(c, SL_CALL_DISABLE, P, SL_SHOW_NEVER, SL_GL_LIGHTING);
        add_e(c, SL_CALL_DISABLE, P, SL_SHOW_NEVER, SL_GL_COLOR_MATERIAL);
        add_fv(c, SL_CALL_COLOR4FV, P, s->object == SL_OBJECT_FAN ? SL_SHOW_NEVER : SL_SHOW, 0, 0,
               s->color, 4);
        return;
    }
    add_fv(c, SL_CALL_LIGHT_MODELFV, P, SL_SHOW, SL_GL_LIGHT_MODEL_AMBIENT, 0, s->model_ambient, 4);
    sl_call *k = add(c, SL_CALL_LIGHT_MODELI, P, s->local_viewer ? SL_SHOW : SL_SHOW_NEVER);
    k->e[0] = SL_GL_LIGHT_MODEL_LOCAL_VIEWER;
    k->e[1] = s->local_viewer ? SL_GL_TRUE : SL_GL_FALSE;
    k = add(c, SL_CALL_LIGHT_MODELI, P, s->two_side ? SL_SHOW : SL_SHOW_NEVER);
    k->e[0] = SL_GL_LIGHT_MODEL_TWO_SIDE;
    k->e[1] = s->two_side ? SL_GL_TRUE : SL_GL_FALSE;
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        light(c, &s->lights[i], i);

    /* Colour material off first: while it is on, glMaterial for the
     * tracked property is overridden, and after it the material keeps the
     * last colour, so a scene without it must set every property again. */
    add_e(c, SL_CALL_DISABLE, P, SL_SHOW_NEVER, SL_GL_COLOR_MATERIAL);
    /* One material for both faces is GL_FRONT_AND_BACK; a back of its
     * own is the lecture's GL_FRONT and then GL_BACK. */
    const unsigned face = SL_GL_FRONT_AND_BACK;
    if (s->back_own) {
        material(c, SL_GL_FRONT, &s->material);
        material(c, SL_GL_BACK, &s->back);
    } else {
        material(c, face, &s->material);
    }
    if (s->color_material != SL_CM_OFF) {
        static const unsigned cm[] = {0, SL_GL_AMBIENT, SL_GL_DIFFUSE, SL_GL_AMBIENT_AND_DIFFUSE,
                                      SL_GL_SPECULAR, SL_GL_EMISSION};
        /* Mesa 22.3 does not re-apply the current colour to the material
         * when colour material is enabled again with a colour equal to the
         * last one, so from the second frame on the glMaterial above would
         * win (measured: test_mesa_vertex.mesa_color_material_needs_color_
         * per_vertex).  Setting the tracked property to the colour first
         * gives GL's defined result whatever the driver skips; by GL's
         * rule it is the colour anyway, so the text leaves it out. */
        unsigned prop = cm[s->color_material];
        if (prop == SL_GL_AMBIENT_AND_DIFFUSE) {
            add_fv(c, SL_CALL_MATERIALFV, P, SL_SHOW_NEVER, face, SL_GL_AMBIENT, s->color, 4);
            add_fv(c, SL_CALL_MATERIALFV, P, SL_SHOW_NEVER, face, SL_GL_DIFFUSE, s->color, 4);
        } else {
            add_fv(c, SL_CALL_MATERIALFV, P, SL_SHOW_NEVER, face, prop, s->color, 4);
        }
        /* Slide 28: enabling copies the current colour into the tracked
         * property at once, so glColor comes after. */
        k = add(c, SL_CALL_COLOR_MATERIAL, P, SL_SHOW);
        k->e[0] = face;
        k->e[1] = prop;
        add_e(c, SL_CALL_ENABLE, P, SL_SHOW, SL_GL_COLOR_MATERIAL);
        add_fv(c, SL_CALL_COLOR4FV, P, SL_SHOW, 0, 0, s->color, 4);
    } else {
        /* Lit and not tracked, GL never reads the colour. */
        add_fv(c, SL_CALL_COLOR4FV, P, SL_SHOW_NEVER, 0, 0, s->color, 4);
    }
    add_e(c, SL_CALL_ENABLE, P, SL_SHOW, SL_GL_LIGHTING);
}

/* Every piece of state the frame depends on besides the modelview: GL's
 * initial values too, so that no state leaks from one frame to the next. */
static void state(sl_calls *c, const sl_frame *f)
{
    const sl_scene *s = f->scene;
    const sl_call_part P = SL_PART_STATE;
    add_e(c, SL_CALL_DEPTH_FUNC, P, SL_SHOW_NEVER, SL_GL_LESS);
    add_e(c, SL_CALL_FRONT_FACE, P, SL_SHOW_NEVER, SL_GL_CCW);
    add_e(c, SL_CALL_CULL_FACE, P, SL_SHOW_NEVER, SL_GL_BACK);
    add_e(c, SL_CALL_DISABLE, P, SL_SHOW_NEVER, SL_GL_BLEND);
    add_e(c, SL_CALL_DISABLE, P, SL_SHOW_NEVER, SL_GL_TEXTURE_2D);
    scene_state(c, s);
    add_e(c, SL_CALL_SHADE_MODEL, P, SL_SHOW, SL_SHADE_IS_FLAT(s, f->faceted) ? SL_GL_FLAT : SL_GL_SMOOTH);
    sl_call *k = add(c, SL_CALL_POLYGON_MODE, P, f->line ? SL_SHOW : SL_SHOW_NEVER);
    k->e[0] = SL_GL_FRONT_AND_BACK;
    k->e[1] = f->line ? SL_GL_LINE : SL_GL_FILL;
    bool on = s->normalize == SL_NORMALIZE_ON, rescale = s->normalize == SL_NORMALIZE_RESCALE;
    add_e(c, on ? SL_CALL_ENABLE : SL_CALL_DISABLE, P, on ? SL_SHOW : SL_SHOW_NEVER, SL_GL_NORMALIZE);
    add_e(c, rescale ? SL_CALL_ENABLE : SL_CALL_DISABLE, P, rescale ? SL_SHOW : SL_SHOW_NEVER,
          SL_GL_RESCALE_NORMAL);
    add_e(c, SL_CALL_ENABLE, P, SL_SHOW, SL_GL_DEPTH_TEST);
    /* Back faces of the closed sphere are never seen: culling them halves
     * the triangles llvmpipe sets up (frame.h says when it applies);
     * GL_BACK and counter-clockwise fronts are GL's initial values. */
    bool cull = sl_frame_culls(f);
    add_e(c, cull ? SL_CALL_ENABLE : SL_CALL_DISABLE, P, cull ? SL_SHOW : SL_SHOW_NEVER,
          SL_GL_CULL_FACE);
}

/* The clear, kept inside this viewport by the scissor, so the compare
 * view can draw several frames side by side.  A per-pixel view is pixels
 * put by glDrawPixels with the depth test off: nothing in it reads or
 * writes depth, and every frame drawn after it in the viewport clears its
 * own.  So it clears colour alone: on llvmpipe the depth clear was 15% of
 * a 1280x960 reference frame (measured, 4.35-4.61 against 3.67-3.99 ms). */
static void clear(sl_calls *c, const sl_frame *f, int x, int y, int w, int h)
{
    const sl_call_part P = SL_PART_CLEAR;
    add_e(c, SL_CALL_ENABLE, P, SL_SHOW_NEVER, SL_GL_SCISSOR_TEST);
    sl_call *k = add(c, SL_CALL_SCISSOR, P, SL_SHOW_NEVER);
    k->i[0] = x;
    k->i[1] = y;
    k->i[2] = w;
    k->i[3] = h;
    static const float black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    add_fv(c, SL_CALL_CLEAR_COLOR, P, SL_SHOW_NEVER, 0, 0, black, 4);
    add_e(c, SL_CALL_CLEAR, P, SL_SHOW,
          SL_GL_COLOR_BUFFER_BIT | (f->view == SL_VIEW_GEOMETRY ? SL_GL_DEPTH_BUFFER_BIT : 0u));
    add_e(c, SL_CALL_DISABLE, P, SL_SHOW_NEVER, SL_GL_SCISSOR_TEST);
}

/* Slides 3 and 20: GL transforms a light's position (by the modelview)
 * and spot direction (by its upper 3x3) when glLightfv is called, so the
 * lights of each frame are set where that frame's matrix is in force
 * (camera.h lists the calls). */
static void place_lights(sl_calls *c, const sl_scene *s, sl_light_frame frame)
{
    if (!s->lighting || s->object == SL_OBJECT_FAN)
        return;
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &s->lights[i];
        if (!l->enabled || l->frame != frame)
            continue;
        const unsigned id = SL_GL_LIGHT0 + (unsigned)i;
        add_fv(c, SL_CALL_LIGHTFV, SL_PART_MODELVIEW, SL_SHOW, id, SL_GL_POSITION, l->position, 4);
        /* GL's initial direction (0,0,-1) is in eye coordinates: under any
         * other matrix the same numbers point elsewhere, so a spot (cutoff
         * not 180) outside the eye frame gets its direction written even
         * at the default.  Without a spot the direction changes nothing. */
        sl_light gl;
        sl_light_gl_defaults(&gl, i);
        bool spot_moved = l->spot_cutoff != 180.0f && l->frame != SL_LIGHT_FRAME_EYE;
        bool shown = spot_moved || !same(l->spot_direction, gl.spot_direction, 3);
        add_fv(c, SL_CALL_LIGHTFV, SL_PART_MODELVIEW, shown ? SL_SHOW : SL_SHOW_LIVE, id,
               SL_GL_SPOT_DIRECTION, l->spot_direction, 3);
    }
}

static void rotate(sl_calls *c, float deg, float ax, float ay, float az, sl_call_role role)
{
    sl_call *k = add(c, SL_CALL_ROTATEF, SL_PART_MODELVIEW, SL_SHOW);
    k->f[0] = deg;
    k->f[1] = ax;
    k->f[2] = ay;
    k->f[3] = az;
    k->n = 4;
    k->role = (uint8_t)role;
}

/* The modelview of camera.h, each frame's lights where its matrix is. */
static void modelview(sl_calls *c, const sl_frame *f)
{
    const sl_scene *s = f->scene;
    const sl_call_part P = SL_PART_MODELVIEW;
    add(c, SL_CALL_LOAD_IDENTITY, P, SL_SHOW);
    place_lights(c, s, SL_LIGHT_FRAME_EYE);
    add_f3(c, SL_CALL_TRANSLATEF, P, SL_SHOW, 0.0f, 0.0f, -(float)SL_CAMERA_DISTANCE);
    rotate(c, f->camera.pitch, 1.0f, 0.0f, 0.0f, SL_ROLE_PITCH);
    rotate(c, f->camera.yaw, 0.0f, -1.0f, 0.0f, SL_ROLE_YAW);
    place_lights(c, s, SL_LIGHT_FRAME_WORLD);
    rotate(c, f->rot_x, 1.0f, 0.0f, 0.0f, SL_ROLE_ROT_X);
    rotate(c, f->rot_y, 0.0f, 1.0f, 0.0f, SL_ROLE_ROT_Y);
    place_lights(c, s, SL_LIGHT_FRAME_MODEL);
    /* The cut-open sphere: GL keeps the points where the plane's equation
     * is >= 0, in the coordinates in force when it is set (the model's,
     * before the scale), so -z >= 0 removes the half that faces the
     * viewer at rotation 0,0 and the inside shows. */
    if (s->clip && s->object == SL_OBJECT_SPHERE) {
        sl_call *k = add(c, SL_CALL_CLIP_PLANE, P, SL_SHOW);
        k->e[0] = SL_GL_CLIP_PLANE0;
        k->d[2] = -1.0;
        add_e(c, SL_CALL_ENABLE, P, SL_SHOW, SL_GL_CLIP_PLANE0);
    } else {
        add_e(c, SL_CALL_DISABLE, P, SL_SHOW_NEVER, SL_GL_CLIP_PLANE0);
    }
    bool unit = s->scale[0] == 1.0f && s->scale[1] == 1.0f && s->scale[2] == 1.0f;
    add_f3(c, SL_CALL_SCALEF, P, unit ? SL_SHOW_NEVER : SL_SHOW, s->scale[0], s->scale[1],
           s->scale[2]);
}

/* SL_DRAW_AUTO's choice, by the triangles a mesh has.  Measured as
 * shading-bench --measure paths measures (512x512, lecture scene, back
 * faces culled; the first frame after a depth change, by a fresh renderer
 * that builds and compiles the mesh inside it, and the steady frame), in
 * wall ms and, in brackets, the process's CPU ms, which the shared
 * machine's load (4-7 on 2 cores) inflates less; Gouraud unless flat.
 *
 *   depth  dlist first    vbo first      dlist steady   vbo steady
 *   0      under 1        under 1        0.37 (0.36)    0.41 (0.41)
 *   2      0.85 (0.81)    0.72 (0.71)    0.82 (0.61)    0.77 (0.60)
 *   3      3.19 (1.69)    1.01 (1.01)    1.42 (0.95)    1.55 (0.90)
 *   5      13.2 (8.71)    8.51 (4.01)    3.37 (3.36)    3.51 (3.48)
 *   6      48.2 (31.7)    21.4 (13.1)    24.6 (15.3)    23.0 (14.6)
 *   7      187  (123)     74.5 (49.4)    53.2 (51.6)    54.3 (51.1)
 *   8      641  (412)     248  (156)     201  (134)     199  (135)
 *   8 flat 1362 (917)     385  (257)     269  (167)     224  (153)
 *
 * The steady frames of the two are within the run's noise at every depth
 * but the shallowest, where the list's one call per frame against the
 * buffers' ten saves some 40 us; compiling a list costs from depth 3 on,
 * and 2.3-3.5x the first frame from depth 6.  Client arrays' first frame
 * is a little cheaper still (no upload: d8 222 ms) but they are sent
 * again every frame (d8 steady 241 ms).  So: the display list to depth 2,
 * buffer objects from depth 3. */
#define AUTO_DLIST_MAX_TRIANGLES (20u << (2 * 2))

sl_draw_path sl_calls_path_for(sl_draw_path path, uint64_t triangles)
{
    if (path != SL_DRAW_AUTO)
        return path;
    return triangles <= AUTO_DLIST_MAX_TRIANGLES ? SL_DRAW_DLIST : SL_DRAW_VBO;
}

sl_draw_path sl_calls_path(const sl_frame *f)
{
    int d = f->depth < 0 ? 0 : f->depth > SL_MESH_MAX_DEPTH ? SL_MESH_MAX_DEPTH : f->depth;
    sl_solid solid = f->solid >= 0 && f->solid < SL_SOLID_COUNT ? f->solid : SL_SOLID_ICOSAHEDRON;
    return sl_calls_path_for(f->path, sl_solid_triangles(solid, d));
}

/* The adaptive mesh of f for a w x h viewport, with the tolerance picked
 * for its view (or forced, or the default): rebuilt only when its
 * parameters change. */
static bool adaptive(sl_call_draw *d, const sl_frame *f, int w, int h, sl_calls_env *env,
                     char *err, size_t errlen)
{
    sl_adaptive_slot *a = env->adaptive;
    double tol = a->forced, rmse = -1.0;
    if (!(tol > 0.0) && !sl_adaptive_picks_find(&a->picks, f, w, h, &tol, &rmse))
        tol = env->default_tolerance;
    sl_adaptive_params p;
    if (!sl_auto_adaptive_params(f, w, h, tol, &p, err, errlen))
        return false;
    if (!a->built || !sl_adaptive_params_equal(&p, &a->params)) {
        sl_mesh m;
        sl_adaptive_stats st;
        if (!sl_mesh_adaptive(&p, &m, &st, err, errlen))
            return false;
        sl_mesh_free(&a->mesh);
        a->mesh = m;
        a->stats = st;
        a->params = p;
        a->built = true;
        d->rebuilt = true;
    }
    a->info.drawn = true;
    a->info.triangles = a->stats.triangles;
    a->info.vertices = a->stats.vertices;
    a->info.deepest = a->stats.deepest;
    a->info.tolerance = tol;
    a->info.interior_rmse = a->forced > 0.0 ? -1.0 : rmse;
    d->mesh = &a->mesh;
    /* Rebuilt with the view, so never a display list (a compile per
     * rotation); buffer objects as at the depths it competes with. */
    d->path = sl_calls_path_for(f->path, a->stats.triangles);
    if (d->path == SL_DRAW_DLIST)
        d->path = SL_DRAW_VBO;
    d->triangles = a->stats.triangles;
    return true;
}

/* Whether the browser's executor draws f's mesh in its triangles'
 * provoking colours (calls_run.h): a lit GL_FLAT frame of the sphere,
 * when env asks for them. */
static bool provoking_colors(const sl_frame *f, const sl_calls_env *env)
{
    return env && env->flat_colors && f->scene->lighting &&
           SL_SHADE_IS_FLAT(f->scene, f->faceted);
}

/* d->face_rgba for the mesh d draws, computed into env's buffer (false
 * when it cannot grow). */
static bool face_colors(sl_call_draw *d, const sl_frame *f, sl_calls_env *env, char *err,
                        size_t errlen)
{
    sl_face_colors *fc = env->flat_colors;
    size_t n = d->mesh->triangle_count;
    if (n > fc->cap) {
        float *p = realloc(fc->rgba, (n ? n : 1) * 4 * sizeof *p);
        if (!p) {
            snprintf(err, errlen, "out of memory for %zu flat triangles' colours", n);
            return false;
        }
        fc->rgba = p;
        fc->cap = n;
    }
    sl_provoking_colors(f, d->mesh, fc->rgba);
    d->face_rgba = fc->rgba;
    return true;
}

/* What the frame draws, and (with env) the mesh it needs. */
static bool geometry(sl_call_draw *d, const sl_frame *f, int w, int h, sl_calls_env *env,
                     char *err, size_t errlen)
{
    if (f->scene->object == SL_OBJECT_FAN) {
        d->what = SL_GEOM_FAN;
        d->triangles = 8;
        return true;
    }
    d->solid = f->solid;
    d->subdivision = sl_subdivision_uniform(f->subdivision);
    d->normals = sl_frame_normals(f);
    if (f->adaptive) {
        d->what = SL_GEOM_ADAPTIVE;
        if (!env || !adaptive(d, f, w, h, env, err, errlen))
            return !env;
        return !provoking_colors(f, env) || face_colors(d, f, env, err, errlen);
    }
    /* The text's list (no env) fetches no mesh, and names any depth. */
    if (env && (f->depth < 0 || f->depth > SL_MESH_MAX_DEPTH)) {
        snprintf(err, errlen, "depth %d is out of range: expected 0 to %d", f->depth,
                 SL_MESH_MAX_DEPTH);
        return false;
    }
    d->depth = f->depth;
    d->triangles = sl_frame_count(f).triangles;
    d->path = sl_calls_path(f);
    /* The slides' recursion draws the lecture's mesh; the other solids,
     * bisection alone, slide 61's other two methods and averaged normals
     * (mesh_variants.h) go through
     * their cached mesh, glBegin and all on the immediate path. */
    /* (In the browser a lit flat frame draws the same mesh from the
     * cache, in its provoking colours.) */
    if (d->path == SL_DRAW_IMMEDIATE && sl_frame_is_lecture_mesh(f) &&
        !provoking_colors(f, env)) {
        d->what = SL_GEOM_RECURSION;
        d->face_normals = d->normals == SL_NORMALS_FACE;
        return true;
    }
    d->what = SL_GEOM_MESH;
    d->kind = sl_frame_mesh_kind(f);
    bool compiled = (d->path == SL_DRAW_DLIST || d->path == SL_DRAW_VBO) && env && env->compiled &&
                    (env->compiled[d->kind][d->depth] & (1u << d->path));
    bool colors = provoking_colors(f, env);
    if (!env || (compiled && !colors))
        return true;
    d->mesh = sl_mesh_cache_get(env->meshes, d->kind, d->depth, NULL, err, errlen);
    return d->mesh != NULL && (!colors || face_colors(d, f, env, err, errlen));
}

static void end(sl_calls *c)
{
    sl_call *k = add(c, SL_CALL_POLYGON_MODE, SL_PART_END, SL_SHOW_NEVER);
    k->e[0] = SL_GL_FRONT_AND_BACK;
    k->e[1] = SL_GL_FILL;
    add_e(c, SL_CALL_DISABLE, SL_PART_END, SL_SHOW_NEVER, SL_GL_CLIP_PLANE0);
    add_e(c, SL_CALL_DISABLE, SL_PART_END, SL_SHOW_NEVER, SL_GL_CULL_FACE);
}

bool sl_calls_build(sl_calls *c, const sl_frame *f, int x, int y, int w, int h,
                    bool with_geometry, sl_calls_env *env, char *err, size_t errlen)
{
    c->n = 0;
    c->overflow = false;
    memset(&c->draw, 0, sizeof c->draw);
    if (with_geometry && !geometry(&c->draw, f, w, h, env, err, errlen))
        return false;
    projection(c, &f->camera, x, y, w, h);
    state(c, f);
    clear(c, f, x, y, w, h);
    modelview(c, f);
    if (with_geometry) {
        add(c, SL_CALL_DRAW, SL_PART_DRAW, SL_SHOW);
        end(c);
    }
    if (c->overflow) {
        snprintf(err, errlen, "the frame's calls overflow the list of %d", SL_CALLS_MAX);
        return false;
    }
    return true;
}

void sl_calls_end(sl_calls *c)
{
    c->n = 0;
    c->overflow = false;
    memset(&c->draw, 0, sizeof c->draw);
    end(c);
}

void sl_adaptive_slot_free(sl_adaptive_slot *a)
{
    sl_mesh_free(&a->mesh);
    memset(a, 0, sizeof *a);
}

const char *sl_gl_name(unsigned e)
{
    static const struct {
        unsigned e;
        const char *name;
    } names[] = {
        {SL_GL_LESS, "GL_LESS"},
        {SL_GL_FRONT, "GL_FRONT"},
        {SL_GL_BACK, "GL_BACK"},
        {SL_GL_FRONT_AND_BACK, "GL_FRONT_AND_BACK"},
        {SL_GL_CCW, "GL_CCW"},
        {SL_GL_CULL_FACE, "GL_CULL_FACE"},
        {SL_GL_LIGHTING, "GL_LIGHTING"},
        {SL_GL_LIGHT_MODEL_LOCAL_VIEWER, "GL_LIGHT_MODEL_LOCAL_VIEWER"},
        {SL_GL_LIGHT_MODEL_TWO_SIDE, "GL_LIGHT_MODEL_TWO_SIDE"},
        {SL_GL_LIGHT_MODEL_AMBIENT, "GL_LIGHT_MODEL_AMBIENT"},
        {SL_GL_COLOR_MATERIAL, "GL_COLOR_MATERIAL"},
        {SL_GL_DEPTH_TEST, "GL_DEPTH_TEST"},
        {SL_GL_NORMALIZE, "GL_NORMALIZE"},
        {SL_GL_BLEND, "GL_BLEND"},
        {SL_GL_SCISSOR_TEST, "GL_SCISSOR_TEST"},
        {SL_GL_TEXTURE_2D, "GL_TEXTURE_2D"},
        {SL_GL_AMBIENT, "GL_AMBIENT"},
        {SL_GL_DIFFUSE, "GL_DIFFUSE"},
        {SL_GL_SPECULAR, "GL_SPECULAR"},
        {SL_GL_POSITION, "GL_POSITION"},
        {SL_GL_SPOT_DIRECTION, "GL_SPOT_DIRECTION"},
        {SL_GL_SPOT_EXPONENT, "GL_SPOT_EXPONENT"},
        {SL_GL_SPOT_CUTOFF, "GL_SPOT_CUTOFF"},
        {SL_GL_CONSTANT_ATTENUATION, "GL_CONSTANT_ATTENUATION"},
        {SL_GL_LINEAR_ATTENUATION, "GL_LINEAR_ATTENUATION"},
        {SL_GL_QUADRATIC_ATTENUATION, "GL_QUADRATIC_ATTENUATION"},
        {SL_GL_EMISSION, "GL_EMISSION"},
        {SL_GL_SHININESS, "GL_SHININESS"},
        {SL_GL_AMBIENT_AND_DIFFUSE, "GL_AMBIENT_AND_DIFFUSE"},
        {SL_GL_MODELVIEW, "GL_MODELVIEW"},
        {SL_GL_PROJECTION, "GL_PROJECTION"},
        {SL_GL_LINE, "GL_LINE"},
        {SL_GL_FILL, "GL_FILL"},
        {SL_GL_FLAT, "GL_FLAT"},
        {SL_GL_SMOOTH, "GL_SMOOTH"},
        {SL_GL_CLIP_PLANE0, "GL_CLIP_PLANE0"},
        {SL_GL_RESCALE_NORMAL, "GL_RESCALE_NORMAL"},
    };
    static const char *const lights[SL_MAX_LIGHTS] = {"GL_LIGHT0", "GL_LIGHT1", "GL_LIGHT2",
                                                      "GL_LIGHT3", "GL_LIGHT4", "GL_LIGHT5",
                                                      "GL_LIGHT6", "GL_LIGHT7"};
    if (e >= SL_GL_LIGHT0 && e < SL_GL_LIGHT0 + SL_MAX_LIGHTS)
        return lights[e - SL_GL_LIGHT0];
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (names[i].e == e)
            return names[i].name;
    return "?";
}
