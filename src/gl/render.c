/* render.c - the only module that issues GL calls for the scene (see render.h). */
#define GL_GLEXT_PROTOTYPES 1
#include "shading/render.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shading/mesh.h"
#include "shading/reference.h"
#include "shading/vec.h"

/* GL objects per cached mesh: they describe geometry that is a pure
 * function of (kind, depth), so they stay valid when the CPU copy is
 * evicted from the mesh cache. */
typedef struct gl_mesh {
    GLuint list;
    GLuint vbo[3]; /* positions, normals (0 when shared), indices */
    GLsizei index_count;
} gl_mesh;

/* The GL copy of the last mesh sl_render_mesh compiled, and what it was
 * made from. */
typedef struct ext_mesh {
    gl_mesh gl;
    const sl_mesh *mesh;
    const float *positions;
    const uint32_t *indices;
    uint32_t vertex_count, triangle_count;
} ext_mesh;

struct sl_renderer {
    sl_mesh_cache meshes;
    gl_mesh gl[SL_MESH_KIND_COUNT][SL_MESH_MAX_DEPTH + 1];
    ext_mesh ext;
};

static void delete_gl_mesh(gl_mesh *g)
{
    if (g->list)
        glDeleteLists(g->list, 1);
    for (int i = 0; i < 3; i++)
        if (g->vbo[i])
            glDeleteBuffers(1, &g->vbo[i]);
    memset(g, 0, sizeof *g);
}

sl_renderer *sl_renderer_create(void)
{
    sl_renderer *r = calloc(1, sizeof *r);
    if (r)
        sl_mesh_cache_init(&r->meshes);
    return r;
}

void sl_renderer_destroy(sl_renderer *r, bool gl_alive)
{
    if (!r)
        return;
    if (gl_alive) {
        for (int k = 0; k < SL_MESH_KIND_COUNT; k++)
            for (int d = 0; d <= SL_MESH_MAX_DEPTH; d++)
                delete_gl_mesh(&r->gl[k][d]);
        delete_gl_mesh(&r->ext.gl);
    }
    sl_mesh_cache_free(&r->meshes);
    free(r);
}

sl_mesh_cache *sl_renderer_meshes(sl_renderer *r)
{
    return &r->meshes;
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
    /* Transformed by the modelview in force, the identity here: the
     * lights stay fixed to the viewer while the model turns (slide 4's
     * warning). */
    glLightfv(id, GL_POSITION, l->position);
    glLightfv(id, GL_SPOT_DIRECTION, l->spot_direction);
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

static void emit_mesh(const sl_mesh *m)
{
    glBegin(GL_TRIANGLES);
    for (size_t i = 0; i < (size_t)m->triangle_count * 3; i++) {
        size_t v = 3 * (size_t)m->indices[i];
        glNormal3fv(&m->normals[v]);
        glVertex3fv(&m->positions[v]);
    }
    glEnd();
}

static void draw_arrays(const sl_mesh *m)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m->positions);
    glNormalPointer(GL_FLOAT, 0, m->normals);
    glDrawElements(GL_TRIANGLES, (GLsizei)(m->triangle_count * 3), GL_UNSIGNED_INT, m->indices);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void upload_vbo(gl_mesh *g, const sl_mesh *m)
{
    GLsizeiptr vbytes = (GLsizeiptr)m->vertex_count * 3 * (GLsizeiptr)sizeof(float);
    glGenBuffers(1, &g->vbo[0]);
    glBindBuffer(GL_ARRAY_BUFFER, g->vbo[0]);
    glBufferData(GL_ARRAY_BUFFER, vbytes, m->positions, GL_STATIC_DRAW);
    if (m->normals != m->positions) {
        glGenBuffers(1, &g->vbo[1]);
        glBindBuffer(GL_ARRAY_BUFFER, g->vbo[1]);
        glBufferData(GL_ARRAY_BUFFER, vbytes, m->normals, GL_STATIC_DRAW);
    }
    glGenBuffers(1, &g->vbo[2]);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g->vbo[2]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 (GLsizeiptr)m->triangle_count * 3 * (GLsizeiptr)sizeof(uint32_t), m->indices,
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    g->index_count = (GLsizei)(m->triangle_count * 3);
}

static void draw_vbo(const gl_mesh *g)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, g->vbo[0]);
    glVertexPointer(3, GL_FLOAT, 0, NULL);
    if (g->vbo[1])
        glBindBuffer(GL_ARRAY_BUFFER, g->vbo[1]);
    glNormalPointer(GL_FLOAT, 0, NULL);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g->vbo[2]);
    glDrawElements(GL_TRIANGLES, g->index_count, GL_UNSIGNED_INT, NULL);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

/* Draws m along a path that keeps GL objects in g (made on first use). */
static void draw_cached(gl_mesh *g, const sl_mesh *m, sl_draw_path path)
{
    switch (path) {
    case SL_DRAW_DLIST:
        if (!g->list) {
            g->list = glGenLists(1);
            glNewList(g->list, GL_COMPILE);
            emit_mesh(m);
            glEndList();
        }
        glCallList(g->list);
        break;
    case SL_DRAW_VBO:
        if (!g->vbo[0])
            upload_vbo(g, m);
        draw_vbo(g);
        break;
    case SL_DRAW_IMMEDIATE:
        emit_mesh(m);
        break;
    default:
        draw_arrays(m);
        break;
    }
}

static bool draw_sphere(sl_renderer *r, const sl_frame *f, char *err, size_t errlen)
{
    if (f->depth < 0 || f->depth > SL_MESH_MAX_DEPTH) {
        snprintf(err, errlen, "depth %d is out of range: expected 0 to %d", f->depth,
                 SL_MESH_MAX_DEPTH);
        return false;
    }
    if (f->path == SL_DRAW_IMMEDIATE) {
        draw_recursive(f->depth, f->faceted);
        return true;
    }
    sl_mesh_kind kind = f->faceted ? SL_MESH_FACETED : SL_MESH_SMOOTH;
    gl_mesh *g = &r->gl[kind][f->depth];
    if ((f->path == SL_DRAW_DLIST && g->list) || (f->path == SL_DRAW_VBO && g->vbo[0])) {
        if (f->path == SL_DRAW_DLIST)
            glCallList(g->list);
        else
            draw_vbo(g);
        return true;
    }
    const sl_mesh *m = sl_mesh_cache_get(&r->meshes, kind, f->depth, NULL, err, errlen);
    if (!m)
        return false;
    draw_cached(g, m, f->path);
    return true;
}

/* Every piece of state a frame depends on, up to the model transform:
 * sl_render and sl_render_mesh share it, so their images agree. */
static void begin_frame(const sl_frame *f, int x, int y, int w, int h)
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
    sl_view_ortho(w, h, o);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(o[0], o[1], o[2], o[3], o[4], o[5]);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (f->cull_back) {
        glCullFace(GL_BACK);
        glEnable(GL_CULL_FACE);
    } else {
        glDisable(GL_CULL_FACE);
    }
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

    glRotatef(f->rot_x, 1.0f, 0.0f, 0.0f);
    glRotatef(f->rot_y, 0.0f, 1.0f, 0.0f);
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

static void cross3(const float a[3], const float b[3], float out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Two unit vectors perpendicular to the unit vector d and each other. */
static void gizmo_basis(const float d[3], float u[3], float v[3])
{
    float a[3] = {0.0f, 0.0f, 0.0f};
    a[fabsf(d[0]) < 0.6f ? 0 : 1] = 1.0f;
    cross3(d, a, u);
    sl_vec3_normalize(u);
    cross3(d, u, v);
}

static void gizmo_cross(const float p[3], float r)
{
    glBegin(GL_LINES);
    for (int k = 0; k < 3; k++) {
        float a[3] = {p[0], p[1], p[2]}, b[3] = {p[0], p[1], p[2]};
        a[k] -= r;
        b[k] += r;
        glVertex3fv(a);
        glVertex3fv(b);
    }
    glEnd();
}

/* The light gizmo, drawn in eye coordinates (where the lights are), in
 * yellow, over the picture: lighting and depth test off so a light
 * behind the sphere still shows.  A marker at a positional light, an
 * arrow towards the centre for a directional one, and for a spotlight
 * its cone (eight edges and the rim, 2 units long). */
static void draw_gizmo(const sl_scene *s)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_DEPTH_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1.0f, 1.0f, 0.0f);
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &s->lights[i];
        if (!l->enabled)
            continue;
        float d[3] = {l->position[0], l->position[1], l->position[2]};
        if (l->position[3] == 0.0f) {
            if (!sl_vec3_normalize(d))
                continue;
            float a[3], b[3], u[3], v[3];
            for (int k = 0; k < 3; k++) {
                a[k] = 1.7f * d[k];
                b[k] = 1.15f * d[k];
            }
            gizmo_basis(d, u, v);
            glBegin(GL_LINES);
            glVertex3fv(a);
            glVertex3fv(b);
            for (int sgn = -1; sgn <= 1; sgn += 2) {
                float h[3];
                for (int k = 0; k < 3; k++)
                    h[k] = b[k] + 0.12f * d[k] + 0.06f * (float)sgn * (u[k] + v[k]);
                glVertex3fv(b);
                glVertex3fv(h);
            }
            glEnd();
            gizmo_cross(a, 0.05f);
            continue;
        }
        float p[3];
        for (int k = 0; k < 3; k++)
            p[k] = l->position[k] / l->position[3];
        gizmo_cross(p, 0.1f);
        float sd[3] = {l->spot_direction[0], l->spot_direction[1], l->spot_direction[2]};
        if (l->spot_cutoff == 180.0f || !sl_vec3_normalize(sd))
            continue;
        float u[3], v[3];
        gizmo_basis(sd, u, v);
        const double pi = 3.14159265358979323846;
        float t = (float)tan(l->spot_cutoff * pi / 180.0);
        const float len = 2.0f;
        float rim[16][3];
        for (int j = 0; j < 16; j++) {
            float c = (float)cos(j * pi / 8), sn = (float)sin(j * pi / 8);
            for (int k = 0; k < 3; k++)
                rim[j][k] = p[k] + len * (sd[k] + t * (c * u[k] + sn * v[k]));
        }
        glBegin(GL_LINES);
        for (int j = 0; j < 16; j += 2) {
            glVertex3fv(p);
            glVertex3fv(rim[j]);
        }
        glEnd();
        glBegin(GL_LINE_LOOP);
        for (int j = 0; j < 16; j++)
            glVertex3fv(rim[j]);
        glEnd();
    }
}

/* --- issue 5: the reference and error views ---------------------------
 * Their pixels come from reference.c (no GL); GL only reads the geometry
 * back and draws the result with glDrawPixels, so the views stay in the
 * legacy pipeline.  A teaching view, not a hot path: the reference costs
 * one lighting evaluation per pixel on the CPU. */

/* Colour and coverage (depth < 1: something was drawn) of a viewport,
 * top row first as image.h wants. */
bool sl_read_rgb(int x, int y, int w, int h, sl_image *out, char *err, size_t errlen)
{
    if (!sl_image_alloc(out, w, h, err, errlen))
        return false;
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, w, h, GL_RGB, GL_UNSIGNED_BYTE, out->pixels);
    sl_image_flip_rows(out);
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, errlen, "GL error 0x%04x while reading the image", (unsigned)e);
        sl_image_free(out);
        return false;
    }
    return true;
}

bool sl_read_coverage(int x, int y, int w, int h, uint8_t *cov, char *err, size_t errlen)
{
    float *depth = malloc((size_t)w * (size_t)h * sizeof *depth);
    if (!depth) {
        snprintf(err, errlen, "out of memory reading a %dx%d depth buffer", w, h);
        return false;
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    /* GL's rows are bottom-up; the image and the reference are top-first. */
    for (int row = 0; row < h; row++)
        for (int col = 0; col < w; col++)
            cov[(size_t)row * w + col] = depth[(size_t)(h - 1 - row) * w + col] < 1.0f;
    free(depth);
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, errlen, "GL error 0x%04x while reading the depth buffer", (unsigned)e);
        return false;
    }
    return true;
}

static bool read_viewport(int x, int y, int w, int h, sl_image *img, uint8_t *cov, char *err,
                          size_t errlen)
{
    if (!sl_read_rgb(x, y, w, h, img, err, errlen))
        return false;
    if (!sl_read_coverage(x, y, w, h, cov, err, errlen)) {
        sl_image_free(img);
        return false;
    }
    return true;
}

static void draw_image(sl_image *img, int x, int y)
{
    sl_image_flip_rows(img); /* GL's rows run bottom-up */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelZoom(1.0f, 1.0f);
    glWindowPos2i(x, y);
    glDrawPixels(img->width, img->height, GL_RGB, GL_UNSIGNED_BYTE, img->pixels);
}

/* The reference (and, for the error view, the geometry read back and the
 * heat map) for a frame in a viewport. */
static bool render_pixels(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h,
                          char *err, size_t errlen)
{
    if (!sl_reference_supports(f->scene)) {
        /* No reference for the fan (or a flattened sphere): the views
         * show the scene as it is rather than stop the lab. */
        sl_frame g = *f;
        g.view = SL_VIEW_GEOMETRY;
        return sl_render(r, &g, x, y, w, h, err, errlen);
    }
    sl_image ref = {0}, got = {0}, heat = {0};
    size_t n = (size_t)(w > 0 ? w : 1) * (size_t)(h > 0 ? h : 1);
    uint8_t *cov = malloc(2 * n);
    bool ok = cov != NULL;
    if (!ok)
        snprintf(err, errlen, "out of memory for a %dx%d reference", w, h);
    if (ok && f->view == SL_VIEW_ERROR) {
        sl_frame g = *f;
        g.view = SL_VIEW_GEOMETRY;
        ok = sl_render(r, &g, x, y, w, h, err, errlen) &&
             read_viewport(x, y, w, h, &got, cov + n, err, errlen);
    }
    ok = ok && sl_reference_image(f->scene, f->rot_x, f->rot_y, w, h, &ref, cov, err, errlen);
    if (ok && f->view == SL_VIEW_ERROR)
        ok = sl_heat_map(&got, cov + n, &ref, cov, &heat, err, errlen);
    if (ok) {
        begin_frame(f, x, y, w, h);
        draw_image(f->view == SL_VIEW_ERROR ? &heat : &ref, x, y);
    }
    sl_image_free(&ref);
    sl_image_free(&got);
    sl_image_free(&heat);
    free(cov);
    return ok;
}

bool sl_render_error_figures(sl_renderer *r, const sl_frame *f, int w, int h,
                             sl_error_figures *out, char *err, size_t errlen)
{
    sl_image ref = {0}, got = {0};
    size_t n = (size_t)(w > 0 ? w : 1) * (size_t)(h > 0 ? h : 1);
    uint8_t *cov = malloc(2 * n);
    if (!cov) {
        snprintf(err, errlen, "out of memory for a %dx%d reference", w, h);
        return false;
    }
    bool ok = sl_reference_image(f->scene, f->rot_x, f->rot_y, w, h, &ref, cov, err, errlen);
    if (ok && f->view == SL_VIEW_REFERENCE) {
        ok = sl_error_measure(&ref, cov, &ref, cov, out, err, errlen);
    } else if (ok) {
        sl_frame g = *f;
        g.view = SL_VIEW_GEOMETRY;
        ok = sl_render(r, &g, 0, 0, w, h, err, errlen) &&
             read_viewport(0, 0, w, h, &got, cov + n, err, errlen) &&
             sl_error_measure(&got, cov + n, &ref, cov, out, err, errlen);
    }
    sl_image_free(&ref);
    sl_image_free(&got);
    free(cov);
    return ok;
}

bool sl_render(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h, char *err,
               size_t errlen)
{
    if (f->view != SL_VIEW_GEOMETRY)
        return render_pixels(r, f, x, y, w, h, err, errlen);
    begin_frame(f, x, y, w, h);
    bool ok = true;
    if (f->scene->object == SL_OBJECT_FAN)
        draw_fan();
    else
        ok = draw_sphere(r, f, err, errlen);
    if (ok && f->gizmo)
        draw_gizmo(f->scene);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    return ok;
}

void sl_render_forget_mesh(sl_renderer *r)
{
    delete_gl_mesh(&r->ext.gl);
    memset(&r->ext, 0, sizeof r->ext);
}

bool sl_render_mesh(sl_renderer *r, const sl_frame *f, const sl_mesh *m, int x, int y, int w,
                    int h, char *err, size_t errlen)
{
    if (!m || !m->positions || !m->normals || !m->indices) {
        snprintf(err, errlen, "sl_render_mesh: the mesh has no arrays");
        return false;
    }
    ext_mesh *e = &r->ext;
    if (e->mesh != m || e->positions != m->positions || e->indices != m->indices ||
        e->vertex_count != m->vertex_count || e->triangle_count != m->triangle_count) {
        sl_render_forget_mesh(r);
        e->mesh = m;
        e->positions = m->positions;
        e->indices = m->indices;
        e->vertex_count = m->vertex_count;
        e->triangle_count = m->triangle_count;
    }
    begin_frame(f, x, y, w, h);
    draw_cached(&e->gl, m, f->path);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    return true;
}

const char *sl_gl_renderer(void)
{
    const GLubyte *s = glGetString(GL_RENDERER);
    return s ? (const char *)s : "unknown";
}

const char *sl_gl_version(void)
{
    const GLubyte *s = glGetString(GL_VERSION);
    return s ? (const char *)s : "unknown";
}
