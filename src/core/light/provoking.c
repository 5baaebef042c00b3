/* provoking.c - a flat triangle's colour (see provoking.h). */
#include "core/light/provoking.h"

#include <stddef.h>

#include "core/light/reference.h"

static void eye_point(const double m[16], const float *v, double out[3])
{
    for (int k = 0; k < 3; k++)
        out[k] = m[k] * v[0] + m[4 + k] * v[1] + m[8 + k] * v[2] + m[12 + k];
}

void sl_provoking_colors(const sl_frame *f, const sl_mesh *m, float *rgba)
{
    sl_scene es; /* the lights in eye space, as GL holds them */
    double mv[16];
    sl_reference_eye_scene(f->scene, &f->camera, f->rot_x, f->rot_y, &es);
    sl_reference_modelview_camera(&f->camera, f->rot_x, f->rot_y, f->scene->scale, mv);
    const bool persp = f->camera.projection == SL_PROJ_PERSPECTIVE;
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        const uint32_t *v = m->indices + 3 * (size_t)t;
        double p[3][3], e1[3], e2[3], n[3], c[4];
        for (int i = 0; i < 3; i++)
            eye_point(mv, m->positions + 3 * (size_t)v[i], p[i]);
        for (int k = 0; k < 3; k++) {
            e1[k] = p[1][k] - p[0][k];
            e2[k] = p[2][k] - p[0][k];
        }
        double cross[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                           e1[0] * e2[1] - e1[1] * e2[0]};
        /* Counter-clockwise seen from the eye is the front: the eye is
         * at +z in an orthographic view, at the origin in a perspective
         * one. */
        double toward = persp ? -(cross[0] * p[0][0] + cross[1] * p[0][1] + cross[2] * p[0][2])
                              : cross[2];
        sl_reference_eye_normal(f->scene, mv, m->normals + 3 * (size_t)v[2], n);
        sl_reference_vertex_color_driver(&es, p[2], n, !(toward > 0.0), SL_DEPARTURE_ALL, c);
        for (int k = 0; k < 4; k++)
            rgba[4 * (size_t)t + k] = (float)c[k];
    }
}
