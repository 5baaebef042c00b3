/* calls_run.c - the call list run by GL (see calls_run.h).  Its only
 * calls outside GL are gl_mesh.h's draws and, for the slides' recursion,
 * mesh.h's midpoint and face normal: the very arithmetic of the cached
 * mesh, so that the two paths draw the same image. */
#include "gl/calls_run.h"

#include <GL/gl.h>
#include <math.h>

#include "core/geom/mesh.h"
#include "gl/gl_entry.h" /* GL_RESCALE_NORMAL, which mingw's gl.h lacks */

/* calls.h spells GL's enumerants with GL's values. */
_Static_assert(SL_GL_LIGHT0 == GL_LIGHT0 && SL_GL_CLIP_PLANE0 == GL_CLIP_PLANE0 &&
                   SL_GL_RESCALE_NORMAL == GL_RESCALE_NORMAL && SL_GL_FRONT == GL_FRONT &&
                   SL_GL_BACK == GL_BACK && SL_GL_FRONT_AND_BACK == GL_FRONT_AND_BACK &&
                   SL_GL_LESS == GL_LESS && SL_GL_CCW == GL_CCW && SL_GL_TRUE == GL_TRUE &&
                   SL_GL_FALSE == GL_FALSE,
               "faces and values");
_Static_assert(SL_GL_CULL_FACE == GL_CULL_FACE && SL_GL_LIGHTING == GL_LIGHTING &&
                   SL_GL_COLOR_MATERIAL == GL_COLOR_MATERIAL && SL_GL_DEPTH_TEST == GL_DEPTH_TEST &&
                   SL_GL_NORMALIZE == GL_NORMALIZE && SL_GL_BLEND == GL_BLEND &&
                   SL_GL_SCISSOR_TEST == GL_SCISSOR_TEST && SL_GL_TEXTURE_2D == GL_TEXTURE_2D,
               "capabilities");
_Static_assert(SL_GL_LIGHT_MODEL_LOCAL_VIEWER == GL_LIGHT_MODEL_LOCAL_VIEWER &&
                   SL_GL_LIGHT_MODEL_TWO_SIDE == GL_LIGHT_MODEL_TWO_SIDE &&
                   SL_GL_LIGHT_MODEL_AMBIENT == GL_LIGHT_MODEL_AMBIENT &&
                   SL_GL_AMBIENT == GL_AMBIENT && SL_GL_DIFFUSE == GL_DIFFUSE &&
                   SL_GL_SPECULAR == GL_SPECULAR && SL_GL_POSITION == GL_POSITION &&
                   SL_GL_SPOT_DIRECTION == GL_SPOT_DIRECTION &&
                   SL_GL_SPOT_EXPONENT == GL_SPOT_EXPONENT && SL_GL_SPOT_CUTOFF == GL_SPOT_CUTOFF &&
                   SL_GL_CONSTANT_ATTENUATION == GL_CONSTANT_ATTENUATION &&
                   SL_GL_LINEAR_ATTENUATION == GL_LINEAR_ATTENUATION &&
                   SL_GL_QUADRATIC_ATTENUATION == GL_QUADRATIC_ATTENUATION &&
                   SL_GL_EMISSION == GL_EMISSION && SL_GL_SHININESS == GL_SHININESS &&
                   SL_GL_AMBIENT_AND_DIFFUSE == GL_AMBIENT_AND_DIFFUSE,
               "lights and materials");
_Static_assert(SL_GL_MODELVIEW == GL_MODELVIEW && SL_GL_PROJECTION == GL_PROJECTION &&
                   SL_GL_LINE == GL_LINE && SL_GL_FILL == GL_FILL && SL_GL_FLAT == GL_FLAT &&
                   SL_GL_SMOOTH == GL_SMOOTH && SL_GL_COLOR_BUFFER_BIT == GL_COLOR_BUFFER_BIT &&
                   SL_GL_DEPTH_BUFFER_BIT == GL_DEPTH_BUFFER_BIT,
               "matrices, modes and buffers");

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

/* Slides 33-38: the colour-cycled triangle fan, a glColor3f per vertex.
 * The slide writes glColor3f(i&0x04, i&0x02, i&0x01), values 0 or 4, 0
 * or 2, 0 or 1; GL clamps vertex colours to [0,1], so this writes what GL
 * sees.  With GL_FLAT each triangle takes the colour of its last vertex
 * (vertex i+2 of the fan), with GL_SMOOTH the colours blend.  The
 * arithmetic is export_c.c's, so the exported program draws the same. */
static void fan_vertex(int i)
{
    const double pi = 3.14159265358979323846;
    glVertex2f((float)cos(i * pi / 4), (float)sin(i * pi / 4));
}

static void fan_color(int i)
{
    glColor3f((i & 0x04) ? 1.0f : 0.0f, (i & 0x02) ? 1.0f : 0.0f, (i & 0x01) ? 1.0f : 0.0f);
}

static void draw_fan(bool flat)
{
    if (flat && SL_CALLS_FLAT_BY_PROVOKING_VERTEX) {
        /* Triangle i of the fan is the centre, outer vertex i and outer
         * vertex i + 1, whose colour it takes. */
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 8; ++i) {
            fan_color(i + 1);
            glVertex2f(0.0f, 0.0f);
            fan_vertex(i);
            fan_vertex(i + 1);
        }
        glEnd();
        return;
    }
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(0.0f, 0.0f);
    for (int i = 0; i <= 8; ++i) {
        fan_color(i);
        fan_vertex(i);
    }
    glEnd();
}

/* The browser's GL_FLAT (calls_run.h): the mesh's triangles unlit, each
 * in the colour core computed for its provoking vertex (rgba, 4 floats a
 * triangle). */
static void draw_provoking(const sl_mesh *m, const float *rgba)
{
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        const uint32_t *v = m->indices + 3 * (size_t)t;
        glColor4fv(rgba + 4 * (size_t)t);
        for (int k = 0; k < 3; k++)
            glVertex3fv(m->positions + 3 * (size_t)v[k]);
    }
    glEnd();
    glEnable(GL_LIGHTING);
}

static void draw(const sl_call_draw *d, const sl_calls_gl *gl, bool flat)
{
    /* The browser's GL_FLAT, lit: the colours core computed (a mask's
     * list has none). */
    bool provoking = d->face_rgba && d->mesh;
    switch (d->what) {
    case SL_GEOM_NONE:
        break;
    case SL_GEOM_FAN:
        draw_fan(flat);
        break;
    case SL_GEOM_RECURSION:
        draw_recursive(d->depth, d->face_normals);
        break;
    case SL_GEOM_MESH: {
        if (provoking) {
            draw_provoking(d->mesh, d->face_rgba);
            break;
        }
        sl_gl_mesh *g = &gl->meshes[d->kind][d->depth];
        /* No CPU mesh: calls.c found the GL copy for the path made. */
        if (!d->mesh) {
            sl_gl_mesh_draw_compiled(g, d->path);
            break;
        }
        sl_gl_mesh_draw(g, d->mesh, d->path);
        if (d->path == SL_DRAW_DLIST || d->path == SL_DRAW_VBO)
            gl->compiled[d->kind][d->depth] |= (uint8_t)(1u << d->path);
        break;
    }
    case SL_GEOM_ADAPTIVE:
        if (d->rebuilt)
            sl_gl_mesh_release(gl->adaptive);
        if (provoking) {
            draw_provoking(d->mesh, d->face_rgba);
            break;
        }
        sl_gl_mesh_draw(gl->adaptive, d->mesh, d->path);
        break;
    }
}

void sl_calls_run(const sl_calls *c, const sl_calls_gl *gl)
{
    bool flat = false; /* the list's own glShadeModel, before its draw */
    for (int i = 0; i < c->n; i++) {
        const sl_call *k = &c->v[i];
        switch ((sl_call_op)k->op) {
        case SL_CALL_VIEWPORT:
            glViewport(k->i[0], k->i[1], k->i[2], k->i[3]);
            break;
        case SL_CALL_SCISSOR:
            glScissor(k->i[0], k->i[1], k->i[2], k->i[3]);
            break;
        case SL_CALL_CLEAR_COLOR:
            glClearColor(k->f[0], k->f[1], k->f[2], k->f[3]);
            break;
        case SL_CALL_CLEAR:
            glClear(k->e[0]);
            break;
        case SL_CALL_MATRIX_MODE:
            glMatrixMode(k->e[0]);
            break;
        case SL_CALL_LOAD_IDENTITY:
            glLoadIdentity();
            break;
        case SL_CALL_ORTHO:
            glOrtho(k->d[0], k->d[1], k->d[2], k->d[3], k->d[4], k->d[5]);
            break;
        case SL_CALL_FRUSTUM:
            glFrustum(k->d[0], k->d[1], k->d[2], k->d[3], k->d[4], k->d[5]);
            break;
        case SL_CALL_ENABLE:
            glEnable(k->e[0]);
            break;
        case SL_CALL_DISABLE:
            glDisable(k->e[0]);
            break;
        case SL_CALL_DEPTH_FUNC:
            glDepthFunc(k->e[0]);
            break;
        case SL_CALL_FRONT_FACE:
            glFrontFace(k->e[0]);
            break;
        case SL_CALL_CULL_FACE:
            glCullFace(k->e[0]);
            break;
        case SL_CALL_SHADE_MODEL:
            glShadeModel(k->e[0]);
            flat = k->e[0] == GL_FLAT;
            break;
        case SL_CALL_POLYGON_MODE:
            glPolygonMode(k->e[0], k->e[1]);
            break;
        case SL_CALL_LIGHT_MODELFV:
            glLightModelfv(k->e[0], k->f);
            break;
        case SL_CALL_LIGHT_MODELI:
            glLightModeli(k->e[0], (GLint)k->e[1]);
            break;
        case SL_CALL_LIGHTFV:
            glLightfv(k->e[0], k->e[1], k->f);
            break;
        case SL_CALL_LIGHTF:
            glLightf(k->e[0], k->e[1], k->f[0]);
            break;
        case SL_CALL_MATERIALFV:
            glMaterialfv(k->e[0], k->e[1], k->f);
            break;
        case SL_CALL_MATERIALF:
            glMaterialf(k->e[0], k->e[1], k->f[0]);
            break;
        case SL_CALL_COLOR_MATERIAL:
            glColorMaterial(k->e[0], k->e[1]);
            break;
        case SL_CALL_COLOR4FV:
            glColor4fv(k->f);
            break;
        case SL_CALL_TRANSLATEF:
            glTranslatef(k->f[0], k->f[1], k->f[2]);
            break;
        case SL_CALL_ROTATEF:
            glRotatef(k->f[0], k->f[1], k->f[2], k->f[3]);
            break;
        case SL_CALL_SCALEF:
            glScalef(k->f[0], k->f[1], k->f[2]);
            break;
        case SL_CALL_CLIP_PLANE:
            glClipPlane(k->e[0], k->d);
            break;
        case SL_CALL_DRAW:
            draw(&c->draw, gl, flat);
            break;
        case SL_CALL_OP_COUNT:
            break;
        }
    }
}
