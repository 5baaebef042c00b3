/*
 * depth_auto.h - --depth auto: the cheapest subdivision depth that is good
 * enough for a viewport and a scene, from an error model.  No GL.
 *
 * "Good enough" is the bound the README states, against the per-pixel reference
 * (reference.h): the silhouette is off by less than half a pixel, and the
 * interior shading (Gouraud, the subdivide mode) is at most one 8-bit
 * level RMSE from per-pixel lighting.  Frame time grows with depth, so the
 * smallest depth meeting both is the cheapest.
 *
 * The model (numbers measured by shading-bench, docs/bench.md):
 *   - radius: the unit sphere spans 2/3 of the viewport's smaller side
 *     (glOrtho +-1.5), r = min(w, h) / 3 pixels, times the largest scale;
 *   - sagitta: the mesh lies inside the sphere by at most
 *     eps(d) = 0.2921 * 4^-d + 6e-8 (radius units): the constant is the
 *     measured sl_mesh_sphere_error's limit (d6: 0.29199 * 4^-6), the
 *     small term the float positions' rounding (about an ulp of 1, which
 *     shows from d7 on); an upper bound at every depth (d0: 0.205 against
 *     0.292, d1 0.066 against 0.073); the silhouette is off by eps * r
 *     pixels;
 *   - shading, two parts, both proportional to eps (measured: the RMSE
 *     falls 4x per depth once above the 8-bit floor):
 *     interpolation: Gouraud interpolates colours linearly across a
 *     triangle whose vertex normals span an arc theta, theta^2 ~ 6 eps
 *     (equilateral, circumradius theta/sqrt 3, sagitta = circumradius^2/2);
 *     linear interpolation misses a function by theta^2/8 times its second
 *     derivative, so e = 0.75 eps K2, K2 the RMS over the disc of the lit
 *     colour's curvature, in levels per radian^2: 255 times, per channel
 *     and summed over lights, 0.7 kd Ld (cos) plus sqrt(0.7 s) ks Ls
 *     ((n.h)^s has curvature s over an area ~1/s around the highlight);
 *     rim: the facet lies up to eps inside the sphere, so the point Gouraud
 *     lights and the sphere point under the same pixel differ in normal by
 *     eps tan(phi) (phi: the angle from the view axis), which grows toward
 *     the silhouette; with the diffuse gradient K1 = 255 kd Ld its mean
 *     square over the interior (to SL_AUTO_INTERIOR_MARGIN pixels from the
 *     outline, u = (1 - margin/r)^2) is (eps K1)^2 L, where
 *     L = -ln(1 - u) - u - u^2/2 (the integral of tan^2 sin^2 over the disc);
 *   - RMSE: sqrt(q^2 + (ci e)^2 + cg (eps K1)^2 L), q the floor that 8-bit
 *     rounding of both images leaves, ci and cg the ratios of mean to peak
 *     over a triangle (the gap is 0 at the vertices).  q, ci and cg are
 *     fitted to measurements (SL_AUTO_* below) and checked by
 *     tests/test_depth_auto.c against rendered images.  The fit is made
 *     near the bound (interior RMSE 0.4-1.1 levels, within 15% there);
 *     deeper, the measured RMSE keeps halving per level (d8: 0.03: once
 *     the error is under a level, a pixel's rounding differs with a
 *     probability about the error) while the model stays at q, which
 *     only makes it conservative where no decision is made.
 * Left out of the model: the diffuse terminator and a spotlight's cone
 * edge, where the lit colour has a kink (first-order error, in a band a
 * triangle wide), and positional lights' varying direction; both make
 * the estimate optimistic for such scenes.
 */
#ifndef SHADING_DEPTH_AUTO_H
#define SHADING_DEPTH_AUTO_H

#include <stdbool.h>
#include <stddef.h>

#include "core/state/frame.h"
#include "core/geom/mesh_adaptive.h"
#include "core/scene/scene.h"

/* The bound --depth auto meets. */
#define SL_AUTO_SILHOUETTE_PX 0.5
#define SL_AUTO_RMSE_LEVELS 1.0
/* eps(d) = SL_AUTO_SAGITTA * 4^-d + SL_AUTO_SAGITTA_FLOAT. */
#define SL_AUTO_SAGITTA 0.2921
#define SL_AUTO_SAGITTA_FLOAT 6e-8
/* Fitted constants of the RMSE model (see above); the margin is
 * reference.h's SL_ERROR_INTERIOR_MARGIN (the test checks they agree). */
#define SL_AUTO_RMSE_FLOOR 0.41
#define SL_AUTO_INTERP_RATIO 0.6
#define SL_AUTO_RIM_RATIO 0.51
#define SL_AUTO_INTERIOR_MARGIN 2

#define SL_AUTO_REASON_MAX 160

typedef struct sl_depth_estimate {
    double radius_px;     /* the sphere's radius on screen */
    double sagitta;       /* eps(d), radius units */
    double silhouette_px; /* eps * radius_px */
    double curvature;     /* K2, levels per radian^2 */
    double gradient;      /* K1, levels per radian */
    double interp_rmse;   /* ci e: the interpolation part, levels */
    double rim_rmse;      /* sqrt(cg L) eps K1: the rim part, levels */
    double shading_rmse;  /* interior RMSE against the reference, levels */
    bool meets;           /* both bounds met */
} sl_depth_estimate;

typedef struct sl_depth_choice {
    int depth;
    sl_depth_estimate est;        /* at depth */
    sl_depth_estimate below;      /* at depth - 1 (zeros when depth is 0) */
    char reason[SL_AUTO_REASON_MAX];
} sl_depth_choice;

/* The sphere's radius in pixels for a w x h viewport (sl_view_ortho). */
double sl_auto_radius_px(int w, int h, const sl_scene *s);
/* eps(d) of the model. */
double sl_auto_sagitta(int depth);
/* K2 and K1 of the model: 0 when lighting is off (a constant colour). */
double sl_auto_curvature(const sl_scene *s);
double sl_auto_gradient(const sl_scene *s);
/* The model's figures for depth d. */
sl_depth_estimate sl_auto_estimate(int depth, int w, int h, const sl_scene *s);
/* The smallest depth in [0, max_depth] whose estimate meets the bound, or
 * max_depth when none does (the reason then says so).  The reason is one
 * line for the HUD and --stats: the depth, the bound that decided it and
 * the figures of the depth below. */
void sl_depth_auto(int w, int h, const sl_scene *s, int max_depth, sl_depth_choice *out);

/* Triangles smaller than this on screen (px²) are held to the adaptive
 * tolerance in proportion to sqrt(area / this), the bound being an RMSE:
 * shading-bench measured, at 512², the cheapest tolerance meeting the bound
 * with 1528 triangles for the lecture scene and 1520 for the highlight one
 * at 256 px², against 1686 and 2058 holding every triangle to it. */
#define SL_AUTO_ADAPTIVE_SMALL_PX2 256.0

/* The same bound for the adaptive mesh (mesh_adaptive.h): its parameters
 * for frame f (its scene, rotation and camera) in a w x h viewport, with
 * the shading tolerance `tolerance` levels (the largest error of a
 * triangle of SL_AUTO_ADAPTIVE_SMALL_PX2 pixels or more, where the bound
 * above is an RMSE; shading-bench measures which tolerance meets it) and
 * the outline to SL_AUTO_SILHOUETTE_PX.
 * The view and the lights are taken into the model frame, wherever the
 * lights are set (eye, world, model: camera.h).  The generator's model is
 * directional lights and a distant viewer: a positional light counts as
 * the direction from the sphere's centre to it, at most 1/constant as
 * bright (as K1 and K2 above), the perspective camera as a distant one
 * along its axis; a spotlight's cone and a local viewer are left out; all
 * of which makes the mesh approximate for such scenes.  False with a
 * reason for a scene the unit sphere does not model (scale other than 1)
 * or bad values (sl_adaptive_params_check). */
bool sl_auto_adaptive_params(const sl_frame *f, int w, int h, double tolerance,
                             sl_adaptive_params *out, char *err, size_t errlen);

#endif
