/*
 * depth_auto.h - --depth auto: the cheapest subdivision depth that is good
 * enough for a viewport and a scene, from an error model.  No GL.
 * Good enough: the silhouette within half a pixel and the interior at most
 * one 8-bit level RMSE from the per-pixel reference (reference.h).  The
 * model and its fitted constants are derived in docs/models.md.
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
