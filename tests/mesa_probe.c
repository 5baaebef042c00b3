/* mesa_probe.c - Mesa's vertex colours under the renderer's state, and the
 * reference's colour of the same vertex (see mesa_probe.h). */
#define GL_GLEXT_PROTOTYPES 1
#include "mesa_probe.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gl/gl_mesh.h"
#include "gl/mesh_draw.h"
#include "core/light/reference.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* The probe's viewport for mesa_probe_pixel: 16x16, the centre pixel is
 * well inside the triangle. */
#define PIXEL_VIEW 16

static const sl_camera home = {SL_PROJ_ORTHO, 0.0f, 0.0f};

void mesa_probe_modelview(const sl_scene *s, double rot_x, double rot_y, double mv[16])
{
    sl_reference_modelview_camera(&home, rot_x, rot_y, s->scale, mv);
}

/* The probes' scenes keep their lights in the world or eye frame, which
 * the rotation does not move: their eye-space lights need only the
 * camera at home. */
static void eye_scene(const sl_scene *s, sl_scene *out)
{
    sl_reference_eye_scene(s, &home, 0.0, 0.0, out);
}

void mesa_probe_reference(const sl_scene *s, const double mv[16], const probe_vertex *v,
                          unsigned departures, double rgba[4])
{
    double n[3];
    sl_scene es;
    eye_scene(s, &es);
    sl_reference_eye_normal(&es, mv, v->normal, n);
    sl_reference_vertex_color_driver(&es, v->pos, n, v->back, departures, rgba);
}

/* The reference at an eye-space normal and position given directly. */
static void colour_at(const sl_scene *s, const double pos[3], const double n[3], bool back,
                      unsigned departures, uint8_t out[4])
{
    double c[4];
    sl_reference_vertex_color_driver(s, pos, n, back, departures, c);
    for (int k = 0; k < 4; k++)
        out[k] = sl_reference_to_u8(c[k]);
}

/* True when the vertex lies within 1e-5 of a spotlight's cone edge
 * (-l.s against cos(cutoff)): a directional spot's -l.s is the same at
 * every vertex, so moving the vertex does not find that edge. */
static bool near_cone_edge(const sl_scene *s, const double pos[3])
{
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *L = &s->lights[i];
        if (!L->enabled || L->spot_cutoff == 180.0f)
            continue;
        double l[3], d[3] = {L->spot_direction[0], L->spot_direction[1], L->spot_direction[2]};
        for (int k = 0; k < 3; k++)
            l[k] = L->position[3] != 0.0f ? L->position[k] / L->position[3] - pos[k]
                                          : L->position[k];
        double ll = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
        double dd = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (ll == 0.0 || dd == 0.0)
            continue;
        double c = -(l[0] * d[0] + l[1] * d[1] + l[2] * d[2]) / (ll * dd);
        if (fabs(c - cos(L->spot_cutoff * M_PI / 180.0)) < 1e-5)
            return true;
    }
    return false;
}

bool mesa_probe_near_jump(const sl_scene *scene, const double mv[16], const probe_vertex *v,
                          unsigned departures)
{
    sl_scene es;
    eye_scene(scene, &es);
    const sl_scene *s = &es;
    if (s->lighting && near_cone_edge(s, v->pos))
        return true;
    double n[3];
    sl_reference_eye_normal(s, mv, v->normal, n);
    uint8_t base[4];
    colour_at(s, v->pos, n, v->back, departures, base);
    /* 1e-5 is about 100 float ulps of a unit vector: far more than Mesa's
     * float arithmetic moves a normal or a position, far less than any
     * continuous change of the equation needs to move a colour by 2
     * levels (at shininess 128, (n.h)^128 moves 255 * 128 * 1e-5 = 0.3
     * levels). */
    double nlen = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double dn = 1e-5 * (nlen > 1.0 ? nlen : 1.0);
    double plen = sqrt(v->pos[0] * v->pos[0] + v->pos[1] * v->pos[1] + v->pos[2] * v->pos[2]);
    double dp = 1e-5 * (plen > 1.0 ? plen : 1.0);
    for (int k = 0; k < 12; k++) {
        double m[3] = {n[0], n[1], n[2]}, p[3] = {v->pos[0], v->pos[1], v->pos[2]};
        int axis = (k / 2) % 3;
        double sign = k % 2 ? 1.0 : -1.0;
        if (k < 6)
            m[axis] += sign * dn;
        else
            p[axis] += sign * dp;
        uint8_t o[4];
        colour_at(s, p, m, v->back, departures, o);
        for (int ch = 0; ch < 4; ch++)
            if (abs((int)o[ch] - (int)base[ch]) > 1)
                return true;
    }
    return false;
}

int mesa_probe_diff_u8(const uint8_t got[4], const double want[4], bool with_alpha)
{
    int worst = 0;
    for (int k = 0; k < (with_alpha ? 4 : 3); k++) {
        int d = abs((int)got[k] - (int)sl_reference_to_u8(want[k]));
        if (d > worst)
            worst = d;
    }
    return worst;
}

/* The renderer's whole state for the frame, without its geometry
 * (render.h's sl_render_begin: what sl_render and sl_render_mesh set). */
static void renderer_state(sl_renderer *r, const sl_frame *f, int w, int h)
{
    (void)r; /* the frame's state is the renderer's, not per handle */
    /* The probes draw single triangles, back-facing ones on purpose: the
     * frame's state with every face kept (frame.h: no_cull). */
    sl_frame g = *f;
    g.no_cull = true;
    sl_render_begin(&g, 0, 0, w, h);
}

void mesa_probe_state(sl_renderer *r, const sl_frame *f, int w, int h, double mv[16],
                      double proj[16])
{
    renderer_state(r, f, w, h);
    glGetDoublev(GL_MODELVIEW_MATRIX, mv);
    glGetDoublev(GL_PROJECTION_MATRIX, proj);
}

bool mesa_probe_invert4(const double m[16], double inv[16])
{
    /* Cofactors of the column-major matrix (the classic expansion). */
    double a[16];
    a[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] +
           m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
    a[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] -
           m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
    a[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] +
           m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
    a[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] -
            m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
    a[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] -
           m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
    a[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] +
           m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
    a[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] -
           m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
    a[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] +
            m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
    a[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] +
           m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
    a[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] -
           m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
    a[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] +
            m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
    a[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] -
            m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
    a[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] -
           m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
    a[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] +
           m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
    a[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] -
            m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
    a[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] +
            m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
    double det = m[0] * a[0] + m[1] * a[4] + m[2] * a[8] + m[3] * a[12];
    if (det == 0.0 || !isfinite(det))
        return false;
    for (int k = 0; k < 16; k++)
        inv[k] = a[k] / det;
    return true;
}

void mesa_probe_pixel(sl_renderer *r, const sl_frame *frame, const probe_vertex *v,
                      const probe_options *opt, uint8_t rgba[4])
{
    sl_frame f = *frame;
    f.faceted = true;
    double mv[16], proj[16], inv[16];
    mesa_probe_state(r, &f, PIXEL_VIEW, PIXEL_VIEW, mv, proj);
    if (opt && opt->after_state)
        opt->after_state(f.scene);
    /* Only what does not enter the lighting changes from here on: the
     * projection, the clear colour, depth test, shade model.  The
     * modelview is the renderer's (its lights were placed before it). */
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f); /* not a lighting result: a miss shows */
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT); /* the last vertex's colour fills the triangle */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* Window around (P.x, P.y - 10): the triangle's middle, far from P. */
    glOrtho(v->pos[0] - 1.0, v->pos[0] + 1.0, v->pos[1] - 11.0, v->pos[1] - 9.0,
            -v->pos[2] - 1000.0, -v->pos[2] + 1000.0);
    glMatrixMode(GL_MODELVIEW);
    if (!mesa_probe_invert4(mv, inv)) {
        fprintf(stderr, "mesa_probe: the renderer's modelview is singular\n");
        abort();
    }
    double eye[3][3] = {
        {v->pos[0] - 1000.0, v->pos[1] - 1000.0, v->pos[2]},
        {v->pos[0] + 1000.0, v->pos[1] - 1000.0, v->pos[2]},
        {v->pos[0], v->pos[1], v->pos[2]},
    };
    if (v->back) {
        double t[3] = {eye[0][0], eye[0][1], eye[0][2]};
        memcpy(eye[0], eye[1], sizeof eye[0]);
        memcpy(eye[1], t, sizeof t);
    }
    bool colour_per_vertex = !(opt && opt->color_before_begin);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++) {
        double o[3];
        for (int k = 0; k < 3; k++)
            o[k] = inv[k] * eye[i][0] + inv[4 + k] * eye[i][1] + inv[8 + k] * eye[i][2] +
                   inv[12 + k];
        /* Only the last vertex's normal matters under GL_FLAT.  The colour
         * per vertex: Mesa 22.3 can miss a glColor made before glBegin for
         * GL_COLOR_MATERIAL (test_mesa_vertex.
         * mesa_color_material_needs_color_per_vertex). */
        glNormal3fv(v->normal);
        if (colour_per_vertex)
            glColor4fv(f.scene->color);
        glVertex3d(o[0], o[1], o[2]);
    }
    glEnd();
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(PIXEL_VIEW / 2, PIXEL_VIEW / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    if (glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "mesa_probe: GL error drawing a probe triangle\n");
        abort();
    }
}

bool mesa_probe_feedback(sl_renderer *r, const sl_frame *f, const sl_mesh *m, int w, int h,
                         float (*rgba)[4], char *err, size_t errlen)
{
    const size_t tris = m->triangle_count;
    /* GL_3D_COLOR in RGBA mode: a polygon is its token, its count and
     * three vertices of x y z r g b a.  Room for twice that: a clipped
     * triangle comes back with more vertices and must be seen. */
    const size_t per = 2 + 3 * 7;
    size_t cap = 2 * per * tris + 64;
    GLfloat *buf = malloc(cap * sizeof *buf);
    if (!buf) {
        snprintf(err, errlen, "out of memory for a feedback buffer of %zu floats", cap);
        return false;
    }
    double saved_mv[16], saved_proj[16];
    glFeedbackBuffer((GLsizei)cap, GL_3D_COLOR, buf);
    glRenderMode(GL_FEEDBACK);
    /* The state pass in feedback mode too: Mesa builds another vertex
     * program for feedback, and this one is then the draw's. */
    mesa_probe_state(r, f, w, h, saved_mv, saved_proj);
    /* The mesh's GL copy (a display list or buffers on those paths) is
     * this draw's alone. */
    sl_gl_mesh gl = {0};
    sl_frame all = *f; /* every triangle comes back: none culled */
    all.no_cull = true;
    bool drew = sl_render_mesh(&all, m, &gl, 0, 0, w, h, err, errlen);
    GLint used = glRenderMode(GL_RENDER);
    sl_gl_mesh_release(&gl);
    if (!drew) {
        free(buf);
        return false;
    }
    if (used < 0) {
        snprintf(err, errlen, "feedback buffer of %zu floats overflowed", cap);
        free(buf);
        return false;
    }
    /* Where each vertex must land: GL's own matrices (read before the
     * draw, the renderer sets them again in it) and the viewport at (0, 0). */
    double mv[16], proj[16];
    memcpy(mv, saved_mv, sizeof mv);
    memcpy(proj, saved_proj, sizeof proj);
    size_t at = 0, tri = 0;
    bool ok = true;
    while (ok && at < (size_t)used) {
        GLfloat token = buf[at++];
        if (token != (GLfloat)GL_POLYGON_TOKEN || at >= (size_t)used || buf[at] != 3.0f ||
            tri >= tris) {
            snprintf(err, errlen,
                     "feedback item %zu: token %g count %g: expected an unclipped triangle "
                     "(GL_POLYGON_TOKEN, 3) for each of %zu triangles",
                     tri, (double)token, at < (size_t)used ? (double)buf[at] : -1.0, tris);
            ok = false;
            break;
        }
        at++;
        for (int k = 0; k < 3; k++, at += 7) {
            size_t vi = 3 * tri + (size_t)k;
            const float *p = &m->positions[3 * m->indices[vi]];
            double e[4], c[4];
            for (int j = 0; j < 4; j++)
                e[j] = mv[j] * p[0] + mv[4 + j] * p[1] + mv[8 + j] * p[2] + mv[12 + j];
            for (int j = 0; j < 4; j++)
                c[j] = proj[j] * e[0] + proj[4 + j] * e[1] + proj[8 + j] * e[2] +
                       proj[12 + j] * e[3];
            double wx = (c[0] / c[3] + 1.0) * 0.5 * w;
            double wy = (c[1] / c[3] + 1.0) * 0.5 * h;
            double wz = (c[2] / c[3] + 1.0) * 0.5;
            /* Float arithmetic on a 64-pixel viewport: well under 1e-3
             * pixel; a vertex out of order is pixels away. */
            if (fabs(buf[at] - wx) > 1e-2 || fabs(buf[at + 1] - wy) > 1e-2 ||
                fabs(buf[at + 2] - wz) > 1e-4) {
                snprintf(err, errlen,
                         "feedback triangle %zu vertex %d at (%g, %g, %g): expected (%g, %g, %g)",
                         tri, k, (double)buf[at], (double)buf[at + 1], (double)buf[at + 2], wx, wy,
                         wz);
                ok = false;
                break;
            }
            memcpy(rgba[vi], &buf[at + 3], 4 * sizeof(float));
        }
        tri++;
    }
    if (ok && tri != tris) {
        snprintf(err, errlen, "feedback returned %zu of %zu triangles", tri, tris);
        ok = false;
    }
    free(buf);
    return ok;
}
