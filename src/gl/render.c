/*
 * render.c - the scene frame (see render.h): the state a frame sets (the
 * viewport, the contract's projection, lights, material, shading, polygon
 * mode, the model transform), the slides' sphere and fan, and the draw
 * paths of the cached mesh (immediate recursion, display list, client
 * arrays, buffer objects; their GL objects are gl_mesh.h's).
 */
#include "gl/render.h"

#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/state/adaptive_picks.h"
#include "core/state/depth_auto.h"
#include "gl/gl_mesh.h"
#include "core/geom/mesh.h"
#include "core/geom/mesh_adaptive.h"

struct sl_renderer {
    sl_mesh_cache meshes;
    /* GL copies of the cached meshes: pure functions of (kind, depth), so
     * they stay valid when the CPU copy is evicted from the mesh cache. */
    sl_gl_mesh gl[SL_MESH_KIND_COUNT][SL_MESH_MAX_DEPTH + 1];
    sl_view_cache views;
    /* The adaptive mesh last drawn, its parameters and its GL copy: one
     * view's, rebuilt when the parameters change (1-3 ms at 512²). */
    bool adaptive_built;
    sl_adaptive_params adaptive_params;
    sl_mesh adaptive_mesh;
    sl_adaptive_stats adaptive_stats;
    sl_gl_mesh adaptive_gl;
    sl_adaptive_info adaptive_info;
    double adaptive_forced;
    sl_adaptive_picks picks;
};

const double sl_render_adaptive_tols[SL_RENDER_ADAPTIVE_N_TOLS] = {
    64.0, 32.0, 16.0, 12.0, 8.0, 6.0, 4.0, 3.0, 2.0, 1.5, 1.0};

sl_renderer *sl_renderer_create(void)
{
    sl_renderer *r = calloc(1, sizeof *r);
    if (r) {
        sl_mesh_cache_init(&r->meshes);
        sl_view_cache_init(&r->views);
    }
    return r;
}

void sl_renderer_destroy(sl_renderer *r, bool gl_alive)
{
    if (!r)
        return;
    if (gl_alive) {
        for (int k = 0; k < SL_MESH_KIND_COUNT; k++)
            for (int d = 0; d <= SL_MESH_MAX_DEPTH; d++)
                sl_gl_mesh_release(&r->gl[k][d]);
        sl_gl_mesh_release(&r->adaptive_gl);
    }
    sl_mesh_free(&r->adaptive_mesh);
    sl_mesh_cache_free(&r->meshes);
    sl_view_cache_free(&r->views);
    free(r);
}

sl_mesh_cache *sl_renderer_meshes(sl_renderer *r)
{
    return &r->meshes;
}

sl_view_cache *sl_renderer_views(sl_renderer *r)
{
    return &r->views;
}

static void apply_light(GLenum id, const sl_light *l)
{
    if (!l->enabled) {
        /* Lights that are off are not enabled: the vertex program Mesa
         * builds for the state then has no code for them. */
        glDisable(id);
        return;
    }
    glEnable(id);
    glLightfv(id, GL_AMBIENT, l->ambient);
    glLightfv(id, GL_DIFFUSE, l->diffuse);
    glLightfv(id, GL_SPECULAR, l->specular);
    glLightf(id, GL_SPOT_CUTOFF, l->spot_cutoff);
    glLightf(id, GL_SPOT_EXPONENT, l->spot_exponent);
    glLightf(id, GL_CONSTANT_ATTENUATION, l->attenuation[0]);
    glLightf(id, GL_LINEAR_ATTENUATION, l->attenuation[1]);
    glLightf(id, GL_QUADRATIC_ATTENUATION, l->attenuation[2]);
}

static void apply_scene(const sl_scene *s)
{
    /* The fan (slides 33-38) is drawn with lighting off: it has no
     * normals, only a glColor per vertex. */
    if (!s->lighting || s->object == SL_OBJECT_FAN) {
        glDisable(GL_LIGHTING);
        glDisable(GL_COLOR_MATERIAL);
        glColor4fv(s->color);
        return;
    }
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s->model_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s->local_viewer ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s->two_side ? GL_TRUE : GL_FALSE);
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        apply_light(GL_LIGHT0 + (GLenum)i, &s->lights[i]);

    /* Colour material off first: while it is on, glMaterial for the
     * tracked property is overridden, and after it the material keeps the
     * last colour, so a scene without it must set every property again. */
    glDisable(GL_COLOR_MATERIAL);
    const sl_material *m = &s->material;
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m->ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m->diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, m->specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, m->emission);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m->shininess);
    if (s->color_material != SL_CM_OFF) {
        static const GLenum cm[] = {0, GL_AMBIENT, GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE,
                                    GL_SPECULAR, GL_EMISSION};
        /* Mesa 22.3 does not re-apply the current colour to the material
         * when colour material is enabled again with a colour equal to the
         * last one, so from the second frame on the glMaterial above would
         * win (measured: test_mesa_vertex.mesa_color_material_needs_color_
         * per_vertex).  Setting the tracked property to the colour first
         * gives GL's defined result whatever the driver skips. */
        GLenum prop = cm[s->color_material];
        if (prop == GL_AMBIENT_AND_DIFFUSE) {
            glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, s->color);
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, s->color);
        } else {
            glMaterialfv(GL_FRONT_AND_BACK, prop, s->color);
        }
        glColorMaterial(GL_FRONT_AND_BACK, prop);
        glEnable(GL_COLOR_MATERIAL);
    }
    glColor4fv(s->color);
}

/* Slides 54 and 58-65, drawn the slides' way: glBegin every frame and the
 * recursion recomputing each midpoint (the baseline the other paths are
 * measured against).  Vertex order and arithmetic match the cached mesh
 * exactly, so the image is the same. */
static void draw_triangle(const float *a, const float *b, const float *c, bool faceted)
{
    if (faceted) {
        float n[3];
        sl_triangle_normal(a, b, c, n);
        glNormal3fv(n);
        glVertex3fv(a);
        glVertex3fv(b);
        glVertex3fv(c);
    } else {
        glNormal3fv(a);
        glVertex3fv(a);
        glNormal3fv(b);
        glVertex3fv(b);
        glNormal3fv(c);
        glVertex3fv(c);
    }
}

static void subdivide(const float *v1, const float *v2, const float *v3, int depth, bool faceted)
{
    if (depth == 0) {
        draw_triangle(v1, v2, v3, faceted);
        return;
    }
    float v12[3], v23[3], v31[3];
    sl_sphere_midpoint(v1, v2, v12);
    sl_sphere_midpoint(v2, v3, v23);
    sl_sphere_midpoint(v3, v1, v31);
    subdivide(v1, v12, v31, depth - 1, faceted);
    subdivide(v2, v23, v12, depth - 1, faceted);
    subdivide(v3, v31, v23, depth - 1, faceted);
    subdivide(v12, v23, v31, depth - 1, faceted);
}

static void draw_recursive(int depth, bool faceted)
{
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 20; i++)
        subdivide(sl_ico_vertices[sl_ico_faces[i][0]], sl_ico_vertices[sl_ico_faces[i][1]],
                  sl_ico_vertices[sl_ico_faces[i][2]], depth, faceted);
    glEnd();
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

sl_draw_path sl_render_path_for(sl_draw_path path, uint64_t triangles)
{
    if (path != SL_DRAW_AUTO)
        return path;
    return triangles <= AUTO_DLIST_MAX_TRIANGLES ? SL_DRAW_DLIST : SL_DRAW_VBO;
}

sl_draw_path sl_render_path(const sl_frame *f)
{
    int d = f->depth < 0 ? 0 : f->depth > SL_MESH_MAX_DEPTH ? SL_MESH_MAX_DEPTH : f->depth;
    sl_solid solid = f->solid >= 0 && f->solid < SL_SOLID_COUNT ? f->solid : SL_SOLID_ICOSAHEDRON;
    return sl_render_path_for(f->path, sl_solid_triangles(solid, d));
}

bool sl_render_adaptive_picked(const sl_renderer *r, const sl_frame *f, int w, int h,
                               double *tolerance, double *interior_rmse)
{
    return sl_adaptive_picks_find(&r->picks, f, w, h, tolerance, interior_rmse);
}

void sl_render_adaptive_keep(sl_renderer *r, const sl_frame *f, int w, int h, double tolerance,
                             double interior_rmse)
{
    sl_adaptive_picks_keep(&r->picks, f, w, h, tolerance, interior_rmse);
}

void sl_render_adaptive_force(sl_renderer *r, double tolerance)
{
    r->adaptive_forced = tolerance > 0.0 ? tolerance : 0.0;
}

sl_adaptive_info sl_render_adaptive_info(const sl_renderer *r)
{
    return r->adaptive_info;
}

/* The adaptive mesh of f for a w x h viewport: rebuilt (and its GL copy
 * released) only when its parameters change. */
static bool draw_adaptive(sl_renderer *r, const sl_frame *f, int w, int h, char *err,
                          size_t errlen)
{
    double tol = r->adaptive_forced, rmse = -1.0;
    if (!(tol > 0.0) && !sl_render_adaptive_picked(r, f, w, h, &tol, &rmse))
        tol = SL_RENDER_ADAPTIVE_DEFAULT_TOL;
    sl_adaptive_params p;
    if (!sl_auto_adaptive_params(f, w, h, tol, &p, err, errlen))
        return false;
    if (!r->adaptive_built || !sl_adaptive_params_equal(&p, &r->adaptive_params)) {
        sl_mesh m;
        sl_adaptive_stats st;
        if (!sl_mesh_adaptive(&p, &m, &st, err, errlen))
            return false;
        sl_gl_mesh_release(&r->adaptive_gl);
        sl_mesh_free(&r->adaptive_mesh);
        r->adaptive_mesh = m;
        r->adaptive_stats = st;
        r->adaptive_params = p;
        r->adaptive_built = true;
    }
    r->adaptive_info.drawn = true;
    r->adaptive_info.triangles = r->adaptive_stats.triangles;
    r->adaptive_info.vertices = r->adaptive_stats.vertices;
    r->adaptive_info.deepest = r->adaptive_stats.deepest;
    r->adaptive_info.tolerance = tol;
    r->adaptive_info.interior_rmse = r->adaptive_forced > 0.0 ? -1.0 : rmse;
    /* Rebuilt with the view, so never a display list (a compile per
     * rotation); buffer objects as at the depths it competes with. */
    sl_draw_path path = sl_render_path_for(f->path, r->adaptive_stats.triangles);
    if (path == SL_DRAW_DLIST)
        path = SL_DRAW_VBO;
    sl_gl_mesh_draw(&r->adaptive_gl, &r->adaptive_mesh, path);
    return true;
}

static bool draw_sphere(sl_renderer *r, const sl_frame *f, int w, int h, char *err,
                        size_t errlen)
{
    if (f->adaptive)
        return draw_adaptive(r, f, w, h, err, errlen);
    if (f->depth < 0 || f->depth > SL_MESH_MAX_DEPTH) {
        snprintf(err, errlen, "depth %d is out of range: expected 0 to %d", f->depth,
                 SL_MESH_MAX_DEPTH);
        return false;
    }
    sl_draw_path path = sl_render_path(f);
    /* The slides' recursion draws the lecture's mesh; the other solids,
     * bisection alone and averaged normals (mesh_variants.h) go through
     * their cached mesh, glBegin and all on the immediate path. */
    if (path == SL_DRAW_IMMEDIATE && sl_frame_is_lecture_mesh(f)) {
        draw_recursive(f->depth, sl_frame_normals(f) == SL_NORMALS_FACE);
        return true;
    }
    sl_mesh_kind kind = sl_frame_mesh_kind(f);
    sl_gl_mesh *g = &r->gl[kind][f->depth];
    if (sl_gl_mesh_draw_compiled(g, path))
        return true;
    const sl_mesh *m = sl_mesh_cache_get(&r->meshes, kind, f->depth, NULL, err, errlen);
    if (!m)
        return false;
    sl_gl_mesh_draw(g, m, path);
    return true;
}

/* Slides 3 and 20: GL transforms a light's position (by the modelview)
 * and spot direction (by its upper 3x3) when glLightfv is called, so the
 * lights of each frame are set where that frame's matrix is in force
 * (camera.h lists the calls). */
static void place_lights(const sl_scene *s, sl_light_frame frame)
{
    if (!s->lighting || s->object == SL_OBJECT_FAN)
        return;
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &s->lights[i];
        if (!l->enabled || l->frame != frame)
            continue;
        glLightfv(GL_LIGHT0 + (GLenum)i, GL_POSITION, l->position);
        glLightfv(GL_LIGHT0 + (GLenum)i, GL_SPOT_DIRECTION, l->spot_direction);
    }
}

/* Every piece of state a frame depends on, up to the model transform:
 * sl_render, mesh_draw.c and the per-pixel views all start here, so their
 * images agree. */
void sl_render_begin(const sl_frame *f, int x, int y, int w, int h)
{
    const sl_scene *s = f->scene;
    glViewport(x, y, w, h);
    /* The scissor keeps the clear inside this viewport, so the compare
     * view can draw several frames side by side. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, w, h);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);

    double o[6];
    sl_camera_projection(&f->camera, w, h, o);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (f->camera.projection == SL_PROJ_PERSPECTIVE)
        glFrustum(o[0], o[1], o[2], o[3], o[4], o[5]);
    else
        glOrtho(o[0], o[1], o[2], o[3], o[4], o[5]);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    /* Back faces of the closed sphere are never seen: culling them halves
     * the triangles llvmpipe sets up (frame.h says when it applies). */
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    if (sl_frame_culls(f))
        glEnable(GL_CULL_FACE);
    else
        glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    apply_scene(s);
    glShadeModel(SL_SHADE_IS_FLAT(s, f->faceted) ? GL_FLAT : GL_SMOOTH);
    glPolygonMode(GL_FRONT_AND_BACK, f->line ? GL_LINE : GL_FILL);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    if (s->normalize == SL_NORMALIZE_ON)
        glEnable(GL_NORMALIZE);
    else if (s->normalize == SL_NORMALIZE_RESCALE)
        glEnable(GL_RESCALE_NORMAL);

    /* The modelview of camera.h, each frame's lights where its matrix is. */
    place_lights(s, SL_LIGHT_FRAME_EYE);
    glTranslatef(0.0f, 0.0f, -(float)SL_CAMERA_DISTANCE);
    glRotatef(f->camera.pitch, 1.0f, 0.0f, 0.0f);
    glRotatef(f->camera.yaw, 0.0f, -1.0f, 0.0f);
    place_lights(s, SL_LIGHT_FRAME_WORLD);
    glRotatef(f->rot_x, 1.0f, 0.0f, 0.0f);
    glRotatef(f->rot_y, 0.0f, 1.0f, 0.0f);
    place_lights(s, SL_LIGHT_FRAME_MODEL);
    /* The cut-open sphere: GL keeps the points where the plane's equation
     * is >= 0, in the coordinates in force when it is set (the model's,
     * before the scale), so -z >= 0 removes the half that faces the
     * viewer at rotation 0,0 and the inside shows. */
    if (s->clip && s->object == SL_OBJECT_SPHERE) {
        static const GLdouble cut[4] = {0.0, 0.0, -1.0, 0.0};
        glClipPlane(GL_CLIP_PLANE0, cut);
        glEnable(GL_CLIP_PLANE0);
    } else {
        glDisable(GL_CLIP_PLANE0);
    }
    glScalef(s->scale[0], s->scale[1], s->scale[2]);
}

/* Slides 33-38: the colour-cycled triangle fan, a glColor3f per vertex.
 * The slide writes glColor3f(i&0x04, i&0x02, i&0x01), values 0 or 4, 0
 * or 2, 0 or 1; GL clamps vertex colours to [0,1], so this writes what GL
 * sees.  With GL_FLAT each triangle takes the colour of its last vertex
 * (vertex i+2 of the fan), with GL_SMOOTH the colours blend.  The
 * arithmetic is export_c.c's, so the exported program draws the same. */
static void draw_fan(void)
{
    const double pi = 3.14159265358979323846;
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(0.0f, 0.0f);
    for (int i = 0; i <= 8; ++i) {
        glColor3f((i & 0x04) ? 1.0f : 0.0f, (i & 0x02) ? 1.0f : 0.0f, (i & 0x01) ? 1.0f : 0.0f);
        glVertex2f((float)cos(i * pi / 4), (float)sin(i * pi / 4));
    }
    glEnd();
}

void sl_render_end(void)
{
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CULL_FACE);
}

bool sl_render(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h, char *err,
               size_t errlen)
{
    if (f->view != SL_VIEW_GEOMETRY) {
        snprintf(err, errlen, "sl_render draws geometry frames: a per-pixel view goes through "
                              "sl_render_view");
        return false;
    }
    sl_render_begin(f, x, y, w, h);
    bool ok = true;
    if (f->scene->object == SL_OBJECT_FAN)
        draw_fan();
    else
        ok = draw_sphere(r, f, w, h, err, errlen);
    sl_render_end();
    return ok;
}
