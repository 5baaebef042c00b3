/*
 * reference.h - GL's fixed-function lighting equation in double precision,
 * a per-pixel (Phong-shaded, slide 48) reference image of the exact unit
 * sphere, the error figures of a rendered image against it, and the heat
 * map the error view shows.  No GL in here: render.c draws the results.
 *
 * The equation is OpenGL 2.1 section 2.14.1 as Mesa 22.3 evaluates it
 * (the vertex program src/mesa/main/ffvertex_prog.c builds from the
 * state), re-derived here and checked against Mesa's own vertex colours
 * by tests/test_mesa_vertex.c.  Where Mesa departs from the written spec
 * the reference follows Mesa, because that is what the student sees; each
 * departure is one of the SL_REF_* notes below and has a test:
 *
 *   - specular uses the Blinn half vector (n.h)^s, h = l + (0,0,1) for a
 *     distant viewer or l - normalize(P) for a local one, and is 0 where
 *     n.l <= 0 (the spec's f_i);
 *   - shininess 0: the specular factor is 1 where n.l > 0 ("degenerate
 *     LIT") - unless the light is attenuated or a spotlight, where Mesa's
 *     program raises n.l to the power n.l instead: (n.l)^(n.l);
 *   - the spot cone test is strict: -l.s > cos(cutoff), with cos(cutoff)
 *     rounded to float as Mesa stores it, so a point exactly on the cone's
 *     edge is dark (the spec says >=);
 *   - spot and distance attenuation apply to positional lights only;
 *   - a normal component below FLT_MIN (a denormal) is flushed to 0, as
 *     llvmpipe's vertex shader does;
 *   - a positional light at the vertex itself (q = 0) has no direction:
 *     Mesa normalizes the zero vector to NaN, which gives no diffuse and
 *     no specular (the light's ambient stays), and when the light is
 *     attenuated or a spot the NaN attenuation makes the colour white
 *     (llvmpipe's clamp turns NaN into 1); the reference does the same;
 *   - GL_NORMALIZE as Mesa's float DP3/RSQ/MUL: a normal whose squares
 *     underflow float (shorter than ~1e-19) is scaled by infinity, one
 *     whose squares overflow (longer than ~1e19) by 0;
 *   - a NaN colour channel clamps to 1 (measured on llvmpipe).
 *
 * Found while measuring, and not the reference's business: Mesa 22.3 can
 * miss a glColor given before glBegin for GL_COLOR_MATERIAL once glMaterial
 * has set the tracked property again; a glColor per vertex always works
 * (test_mesa_vertex.mesa_color_material_needs_color_per_vertex).
 *
 * Colours are RGBA, clamped to [0,1] at the end as GL clamps vertex
 * colours; alpha is the material's diffuse alpha.
 */
#ifndef SHADING_REFERENCE_H
#define SHADING_REFERENCE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "shading/image.h"
#include "shading/scene.h"

/* The contract's modelview (render.h): glRotatef(rot_x, 1,0,0), then
 * glRotatef(rot_y, 0,1,0), then glScalef(scale), as a column-major
 * matrix in double. */
void sl_reference_modelview(double rot_x, double rot_y, const float scale[3], double m[16]);

/* The eye-space normal GL lights with, for an object-space normal n under
 * the modelview m: n times the inverse of m's upper 3x3 (the inverse
 * transpose, spec 2.11.3), then GL_RESCALE_NORMAL's factor or
 * GL_NORMALIZE as the scene says; denormal components flushed to 0 first.
 * The result is not unit length unless the scene normalizes. */
void sl_reference_eye_normal(const sl_scene *s, const double m[16], const float n[3],
                             double out[3]);

/* The colour GL computes for one vertex: eye-space position pos (w = 1)
 * and eye-space normal n as GL holds them (not renormalized here; pass
 * the result of sl_reference_eye_normal).  back: the vertex belongs to a
 * back-facing polygon; with two-sided lighting GL then lights it with -n
 * and the back material (the lab sets front and back alike).  The colour
 * for color material and for lighting off is scene->color. */
void sl_reference_vertex_color(const sl_scene *s, const double pos[3], const double n[3], bool back,
                               double out[4]);

/* A colour in [0,1] to 8 bits as GL's unorm conversion rounds it:
 * floor(c * 255 + 0.5). */
uint8_t sl_reference_to_u8(double c);

/* True when the scene has a reference: it shows the sphere (not the fan
 * of slides 33-38) under a scale with no zero component.  The reference
 * and error views draw other scenes as they are. */
bool sl_reference_supports(const sl_scene *s);

/* The per-pixel reference image of the scene's sphere (scaled by
 * scene->scale, an ellipsoid when the scale is not uniform) under the
 * contract's view for a w x h image (sl_view_ortho's glOrtho, then the
 * rotations): a ray through each pixel centre, the nearest surface point,
 * its exact normal through sl_reference_eye_normal, lit per pixel by
 * sl_reference_vertex_color - Phong shading (slide 48).  Background black.
 * out is allocated here (top row first, as image.h wants).  coverage, if
 * not NULL, receives w * h bytes, top row first: 1 where the surface
 * covers the pixel centre.  False with a reason for a bad size or a scene
 * that has no sphere (the fan of slides 33-38). */
bool sl_reference_image(const sl_scene *s, double rot_x, double rot_y, int w, int h,
                        sl_image *out, uint8_t *coverage, char *err, size_t errlen);

/* How far an image is from the reference, in 8-bit levels:
 *   rmse, max, psnr   over every pixel and channel of the image;
 *   interior_*        over pixels covered in both images and at least
 *                     SL_ERROR_INTERIOR_MARGIN pixels (Chebyshev) from
 *                     either silhouette: the shading error alone;
 *   silhouette_px     pixels covered in one image and not the other: the
 *                     coverage error (flat facets lie inside the sphere).
 * psnr is 20 log10(255 / rmse), infinite for identical images. */
#define SL_ERROR_INTERIOR_MARGIN 2

typedef struct sl_error_figures {
    double rmse;
    int max;
    double psnr;
    double interior_rmse;
    int interior_max;
    long interior_px;
    long silhouette_px;
    long covered_px;  /* covered in the reference */
} sl_error_figures;

/* Pure function of two images of one size and their coverage masks (w * h
 * bytes each, nonzero = covered, same row order as the images).  False
 * with a reason when the sizes differ. */
bool sl_error_measure(const sl_image *img, const uint8_t *img_cov, const sl_image *ref,
                      const uint8_t *ref_cov, sl_error_figures *out, char *err, size_t errlen);

/* The error view's colour scale: |image - reference|, the largest channel
 * difference of a pixel, mapped black -> red -> yellow -> white ("hot")
 * over 0 to SL_HEAT_SCALE_LEVELS levels; larger errors saturate to white.
 * A fixed scale, so the same colour means the same error in every mode
 * side by side.  Pixels whose coverage differs are drawn in cyan
 * (coverage error, not shading error). */
#define SL_HEAT_SCALE_LEVELS 128
void sl_heat_color(int levels, uint8_t rgb[3]);
extern const uint8_t sl_heat_coverage_rgb[3];

/* Writes the heat map of img against ref into out (allocated here, same
 * size), with the colour-scale bar along the right edge: SL_HEAT_BAR_PX
 * wide, 0 at the bottom to SL_HEAT_SCALE_LEVELS at the top, a white tick
 * every 32 levels.  Masks as for sl_error_measure. */
#define SL_HEAT_BAR_PX 12
bool sl_heat_map(const sl_image *img, const uint8_t *img_cov, const sl_image *ref,
                 const uint8_t *ref_cov, sl_image *out, char *err, size_t errlen);

#endif
