/* gizmo.c - the light gizmo (see gizmo.h). */
#include "gl/gizmo.h"

#include <GL/gl.h>
#include <cglm/cglm.h>
#include <math.h>

#include "core/math/vec.h"

/* Two unit vectors perpendicular to the unit vector d and each other.  The
 * helper axis is the one d is farthest from, so d x a is never shorter
 * than 0.8 and cglm's cross product needs no guard; the normalize is
 * vec.h's anyway, the one every other unit vector of the lab comes from. */
static void gizmo_basis(vec3 d, vec3 u, vec3 v)
{
    vec3 a = {0.0f, 0.0f, 0.0f};
    a[fabsf(d[0]) < 0.6f ? 0 : 1] = 1.0f;
    glm_vec3_cross(d, a, u);
    sl_vec3_normalize(u);
    glm_vec3_cross(d, u, v);
}

static void gizmo_cross(const vec3 p, float r)
{
    glBegin(GL_LINES);
    for (int k = 0; k < 3; k++) {
        vec3 a, b;
        glm_vec3_copy((float *)p, a);
        glm_vec3_copy((float *)p, b);
        a[k] -= r;
        b[k] += r;
        glVertex3fv(a);
        glVertex3fv(b);
    }
    glEnd();
}

/* A directional light: a shaft from 1.7 to 1.15 units out along its
 * direction with a two-line head at the inner end, pointing where the
 * light goes, and a small cross at the far end. */
static void draw_directional(vec3 d)
{
    vec3 a, b, u, v, uv;
    glm_vec3_scale(d, 1.7f, a);
    glm_vec3_scale(d, 1.15f, b);
    gizmo_basis(d, u, v);
    glm_vec3_add(u, v, uv);
    glBegin(GL_LINES);
    glVertex3fv(a);
    glVertex3fv(b);
    for (int sgn = -1; sgn <= 1; sgn += 2) {
        vec3 h;
        glm_vec3_copy(b, h);
        glm_vec3_muladds(d, 0.12f, h);
        glm_vec3_muladds(uv, 0.06f * (float)sgn, h);
        glVertex3fv(b);
        glVertex3fv(h);
    }
    glEnd();
    gizmo_cross(a, 0.05f);
    /* A ring about the far end, across the direction: seen end on (the
     * lecture's light at (0, 0, 1, 0) points at the viewer) the shaft and
     * head are one point, and the ring is what shows where it is. */
    const double pi = 3.14159265358979323846;
    glBegin(GL_LINE_LOOP);
    for (int j = 0; j < 24; j++) {
        vec3 q;
        glm_vec3_copy(a, q);
        glm_vec3_muladds(u, 0.15f * (float)cos(j * pi / 12), q);
        glm_vec3_muladds(v, 0.15f * (float)sin(j * pi / 12), q);
        glVertex3fv(q);
    }
    glEnd();
}

/* A spotlight's cone from its position p along the unit direction sd. */
static void draw_cone(const vec3 p, vec3 sd, float cutoff_deg)
{
    const double pi = 3.14159265358979323846;
    const float len = 2.0f;
    vec3 u, v;
    gizmo_basis(sd, u, v);
    float t = (float)tan(cutoff_deg * pi / 180.0);
    vec3 rim[16];
    for (int j = 0; j < 16; j++) {
        /* p + len * (sd + t * (cos u + sin v)) */
        float c = (float)cos(j * pi / 8), sn = (float)sin(j * pi / 8);
        vec3 w, s;
        glm_vec3_scale(u, c, w);
        glm_vec3_muladds(v, sn, w);
        glm_vec3_copy(sd, s);
        glm_vec3_muladds(w, t, s);
        glm_vec3_copy((float *)p, rim[j]);
        glm_vec3_muladds(s, len, rim[j]);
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

void sl_gizmo_draw(const sl_gizmo_lights *g, float line_px)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* Around the sphere's centre, (0,0,-6) in the eye frame whatever the
     * orbit (camera.h): sl_light_as_drawn's positions are relative to it. */
    glTranslatef(0.0f, 0.0f, -(float)SL_CAMERA_DISTANCE);
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_DEPTH_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1.0f, 1.0f, 0.0f);
    /* Lines as thick as the text is large (1 below 768 pixels): a 1-pixel
     * cross is lost on a projector.  GL clamps the width to its range
     * (WebGL's may be 1 only). */
    glLineWidth(line_px < 1.0f ? 1.0f : roundf(line_px));
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &g->drawn[i];
        if (!l->enabled)
            continue;
        const float *pos = l->position, *dir = l->spot_direction;
        if (pos[3] == 0.0f) {
            vec3 d = {pos[0], pos[1], pos[2]};
            /* A direction of (0,0,0) is possible in a scene file: no arrow. */
            if (sl_vec3_normalize(d))
                draw_directional(d);
            continue;
        }
        vec3 p = {pos[0], pos[1], pos[2]};
        glm_vec3_divs(p, pos[3], p);
        gizmo_cross(p, 0.1f);
        vec3 sd = {dir[0], dir[1], dir[2]};
        if (l->spot_cutoff != 180.0f && sl_vec3_normalize(sd))
            draw_cone(p, sd, l->spot_cutoff);
    }
    glLineWidth(1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}
