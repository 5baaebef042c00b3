/* depth_auto.c - the error model behind --depth auto (see depth_auto.h). */
#include "core/state/depth_auto.h"

#include <cglm/cglm.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

double sl_auto_radius_px(int w, int h, const sl_scene *s)
{
    int side = w < h ? w : h;
    if (side < 1)
        side = 1;
    double scale = 1.0;
    if (s) {
        scale = fabs(s->scale[0]);
        for (int i = 1; i < 3; i++)
            if (fabs(s->scale[i]) > scale)
                scale = fabs(s->scale[i]);
    }
    return side / 3.0 * scale;
}

double sl_auto_sagitta(int depth)
{
    return SL_AUTO_SAGITTA * ldexp(1.0, -2 * depth) + SL_AUTO_SAGITTA_FLOAT;
}

/* The material colour GL lights with for one property: the tracked
 * property follows glColor when colour material is on. */
static const float *material_of(const sl_scene *s, sl_color_material prop)
{
    const sl_material *m = &s->material;
    sl_color_material cm = s->color_material;
    bool tracked = cm == prop || (cm == SL_CM_AMBIENT_AND_DIFFUSE &&
                                  (prop == SL_CM_AMBIENT || prop == SL_CM_DIFFUSE));
    if (tracked)
        return s->color;
    switch (prop) {
    case SL_CM_AMBIENT:
        return m->ambient;
    case SL_CM_DIFFUSE:
        return m->diffuse;
    case SL_CM_EMISSION:
        return m->emission;
    default:
        return m->specular;
    }
}

/* The most a light's attenuation lets through: a positional light is at
 * most 1/constant as bright as its colours say (attenuation >= the
 * constant term); a directional one is not attenuated. */
static double att_bound(const sl_light *l)
{
    if (l->position[3] != 0.0f && l->attenuation[0] > 0.0f)
        return 1.0 / l->attenuation[0];
    return 1.0;
}

/* The largest channel of sum over lights of (diffuse weight * kd Ld +
 * specular weight * ks Ls), times 255. */
static double per_channel(const sl_scene *s, double wd, double ws)
{
    if (!s || !s->lighting)
        return 0.0;
    const float *kd = material_of(s, SL_CM_DIFFUSE);
    const float *ks = material_of(s, SL_CM_SPECULAR);
    double best = 0.0;
    for (int c = 0; c < 3; c++) {
        double k = 0.0;
        for (int i = 0; i < SL_MAX_LIGHTS; i++) {
            const sl_light *l = &s->lights[i];
            if (!l->enabled)
                continue;
            double att = att_bound(l);
            /* Colours are clamped at the end, so a product counts by its
             * magnitude whatever its sign. */
            k += att * (wd * fabs((double)kd[c] * l->diffuse[c]) +
                        ws * fabs((double)ks[c] * l->specular[c]));
        }
        if (k > best)
            best = k;
    }
    return 255.0 * best;
}

double sl_auto_curvature(const sl_scene *s)
{
    /* Shininess 0: (n.h)^0 is a step at the terminator, no curvature (its
     * kink is outside the model, see the header). */
    double shin = s ? s->material.shininess : 0.0;
    return per_channel(s, 0.7, sqrt(0.7 * shin));
}

double sl_auto_gradient(const sl_scene *s)
{
    return per_channel(s, 1.0, 0.0);
}

sl_depth_estimate sl_auto_estimate(int depth, int w, int h, const sl_scene *s)
{
    sl_depth_estimate e;
    memset(&e, 0, sizeof e);
    e.radius_px = sl_auto_radius_px(w, h, s);
    e.sagitta = sl_auto_sagitta(depth);
    e.silhouette_px = e.sagitta * e.radius_px;
    e.curvature = sl_auto_curvature(s);
    e.gradient = sl_auto_gradient(s);
    /* theta^2 / 8 * K2 with theta^2 = 6 eps. */
    e.interp_rmse = SL_AUTO_INTERP_RATIO * 0.75 * e.sagitta * e.curvature;
    double L = 0.0;
    if (e.radius_px > SL_AUTO_INTERIOR_MARGIN) {
        double u = (1.0 - SL_AUTO_INTERIOR_MARGIN / e.radius_px);
        u *= u;
        L = -log(1.0 - u) - u - 0.5 * u * u;
    }
    e.rim_rmse = sqrt(SL_AUTO_RIM_RATIO * (L > 0.0 ? L : 0.0)) * e.sagitta * e.gradient;
    e.shading_rmse = sqrt(SL_AUTO_RMSE_FLOOR * SL_AUTO_RMSE_FLOOR + e.interp_rmse * e.interp_rmse +
                          e.rim_rmse * e.rim_rmse);
    e.meets = e.silhouette_px < SL_AUTO_SILHOUETTE_PX && e.shading_rmse <= SL_AUTO_RMSE_LEVELS;
    return e;
}

void sl_depth_auto(int w, int h, const sl_scene *s, int max_depth, sl_depth_choice *out)
{
    memset(out, 0, sizeof *out);
    if (max_depth < 0)
        max_depth = 0;
    int d = 0;
    while (d < max_depth && !sl_auto_estimate(d, w, h, s).meets)
        d++;
    out->depth = d;
    out->est = sl_auto_estimate(d, w, h, s);
    if (d > 0)
        out->below = sl_auto_estimate(d - 1, w, h, s);

    const sl_depth_estimate *e = &out->est, *b = &out->below;
    if (!e->meets) {
        snprintf(out->reason, sizeof out->reason,
                 "auto: no depth up to %d meets the bound (silhouette %.2f px, rmse ~%.2f)", d,
                 e->silhouette_px, e->shading_rmse);
        return;
    }
    char why[96];
    if (d == 0)
        snprintf(why, sizeof why, "depth 0 suffices");
    else if (b->silhouette_px >= SL_AUTO_SILHOUETTE_PX)
        snprintf(why, sizeof why, "d%d: silhouette %.2f px", d - 1, b->silhouette_px);
    else
        snprintf(why, sizeof why, "d%d: rmse ~%.2f", d - 1, b->shading_rmse);
    snprintf(out->reason, sizeof out->reason,
             "auto: silhouette %.2f px < %.1f at r=%.0f px, rmse ~%.2f <= %.0f (%s)",
             e->silhouette_px, SL_AUTO_SILHOUETTE_PX, e->radius_px, e->shading_rmse,
             SL_AUTO_RMSE_LEVELS, why);
}

/* eye = R model + t for the frame's modelview (camera view times the
 * model rotation, camera.h); R's transpose takes eye vectors into the
 * model frame. */
static void to_model(double R[3][3], const double e[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = R[0][i] * e[0] + R[1][i] * e[1] + R[2][i] * e[2];
}

bool sl_auto_adaptive_params(const sl_frame *f, int w, int h, double tolerance,
                             sl_adaptive_params *out, char *err, size_t errlen)
{
    sl_adaptive_params_init(out);
    const sl_scene *s = f ? f->scene : NULL;
    if (!s) {
        snprintf(err, errlen, "adaptive mesh: no scene");
        return false;
    }
    if (s->scale[0] != 1.0f || s->scale[1] != 1.0f || s->scale[2] != 1.0f) {
        snprintf(err, errlen,
                 "adaptive mesh: scene scale (%g, %g, %g): the adaptive mesh models the unit "
                 "sphere, expected 1 1 1",
                 s->scale[0], s->scale[1], s->scale[2]);
        return false;
    }
    mat4 view, model, mv;
    sl_camera_view(&f->camera, view);
    sl_camera_model(f->rot_x, f->rot_y, NULL, model);
    glm_mat4_mul(view, model, mv);
    /* cglm is column-major: mv[col][row]; R[row][col]. */
    double R[3][3], centre[3] = {mv[3][0], mv[3][1], mv[3][2]};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            R[r][c] = mv[c][r];
    /* The viewer: along +z in eye space for the orthographic view; the
     * perspective one is taken as distant too, from the centre to the eye. */
    const double ez[3] = {0.0, 0.0, 1.0};
    to_model(R, ez, out->view);
    out->radius_px = sl_auto_radius_px(w, h, s);
    out->silhouette_px = SL_AUTO_SILHOUETTE_PX;
    out->margin_px = SL_AUTO_INTERIOR_MARGIN;
    out->small_px2 = SL_AUTO_ADAPTIVE_SMALL_PX2;
    out->tolerance = tolerance;
    if (!s->lighting) {
        for (int c = 0; c < 3; c++)
            out->base[c] = 255.0 * s->color[c];
        return sl_adaptive_params_check(out, err, errlen);
    }
    const float *ka = material_of(s, SL_CM_AMBIENT), *kd = material_of(s, SL_CM_DIFFUSE);
    const float *ks = material_of(s, SL_CM_SPECULAR), *ke = material_of(s, SL_CM_EMISSION);
    for (int c = 0; c < 3; c++)
        out->base[c] = 255.0 * ((double)ke[c] + (double)s->model_ambient[c] * ka[c]);
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &s->lights[i];
        if (!l->enabled)
            continue;
        double att = att_bound(l);
        for (int c = 0; c < 3; c++)
            out->base[c] += 255.0 * att * (double)l->ambient[c] * ka[c];
        float pos[4], spot[3];
        sl_camera_light_eye(&f->camera, f->rot_x, f->rot_y, l, pos, spot);
        /* A directional light's own direction; a positional one's from the
         * sphere's centre to it. */
        double e[3] = {pos[0], pos[1], pos[2]};
        if (pos[3] != 0.0f)
            for (int k = 0; k < 3; k++)
                e[k] = pos[k] / pos[3] - centre[k];
        if (e[0] == 0.0 && e[1] == 0.0 && e[2] == 0.0)
            continue; /* a light at the centre: no direction to model */
        sl_adaptive_light *a = &out->lights[out->n_lights++];
        to_model(R, e, a->dir);
        for (int c = 0; c < 3; c++) {
            a->diffuse[c] = 255.0 * att * (double)kd[c] * l->diffuse[c];
            a->specular[c] = 255.0 * att * (double)ks[c] * l->specular[c];
        }
        a->shininess = s->material.shininess;
    }
    return sl_adaptive_params_check(out, err, errlen);
}
