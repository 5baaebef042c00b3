/*
 * reference.h - GL's fixed-function lighting equation in double precision,
 * a per-pixel (Phong-shaded, slide 48) reference image of the exact unit
 * sphere (the error figures and the heat map against it: error_map.h,
 * included here).  No GL in here: pixel_views.c draws the results.
 *
 * The equation is OpenGL 2.1 section 2.14.1, evaluated in double as the
 * specification writes it, and checked against Mesa's own vertex colours
 * (tests/test_mesa_vertex.c, tests/test_mesa_diff.c):
 *
 *   - specular uses the Blinn half vector (n.h)^s, h = l + (0,0,1) for a
 *     distant viewer or l - normalize(P) for a local one, and is 0 where
 *     n.l <= 0 (the spec's f_i);
 *   - shininess 0: the specular factor (n.h)^0 is 1 wherever n.l > 0, for
 *     every kind of light;
 *   - the spot factor (-l.s)^e inside the cone, 0 outside, multiplies
 *     every light, directional ones too (for w = 0, l is the light's own
 *     direction); a point exactly on the cone's edge (-l.s = cos(cutoff),
 *     the cosine exact at 0, 60 and 90 degrees) is inside;
 *   - distance attenuation applies to positional lights only.
 *
 * Where the specification leaves the result open, the reference does
 * what Mesa 22.3 (llvmpipe) was measured to do:
 *   - a normal component below FLT_MIN (a denormal) is flushed to 0;
 *   - a positional light at the vertex itself (q = 0) has no direction:
 *     Mesa normalizes the zero vector to NaN, which gives no diffuse and
 *     no specular (the light's ambient stays), and when the light is
 *     attenuated or a spot the NaN attenuation makes the colour white;
 *   - GL_NORMALIZE as Mesa's float DP3/RSQ/MUL: a normal whose squares
 *     underflow float (shorter than ~1e-19) is scaled by infinity, one
 *     whose squares overflow (longer than ~1e19) by 0;
 *   - a NaN colour channel clamps to 1.
 *
 * Where Mesa departs from the specification, the reference follows the
 * specification, and the departure is one of the SL_DEPARTURE_* below:
 * measured, listed in docs/accuracy.md with a test that asserts it, and
 * named as the driver's by sl_reference_departure, so the error view and
 * shading-render --error do not blame the shading for it.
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

#include "core/scene/camera.h"
#include "core/image/image.h"
#include "core/scene/scene.h"
#include "core/light/error_map.h"
#include "core/light/row_pool.h"

/* The contract's modelview (render.h): glRotatef(rot_x, 1,0,0), then
 * glRotatef(rot_y, 0,1,0), then glScalef(scale), as a column-major
 * matrix in double. */
void sl_reference_modelview(double rot_x, double rot_y, const float scale[3], double m[16]);

/* The contract's camera transform (camera.h) in double: world to eye,
 * glTranslatef(0, 0, -6), glRotatef(pitch, 1,0,0), glRotatef(yaw, 0,-1,0) (that
 * is, -yaw about +y). */
void sl_reference_view(const sl_camera *c, double v[16]);

/* The whole modelview of a frame: the view, then sl_reference_modelview. */
void sl_reference_modelview_camera(const sl_camera *c, double rot_x, double rot_y,
                                   const float scale[3], double m[16]);

/* The scene as GL holds it once the frame's lights are set: each light's
 * position by the matrix in force where its frame sets it (eye: the
 * identity, world: the view, model: the view and the rotation, before the
 * scale) and its spot direction by that matrix's upper 3x3 (spec 2.14.1,
 * computed in double, stored as GL stores them, in float), every light
 * then in the eye frame.  The vertex colour functions below take this. */
void sl_reference_eye_scene(const sl_scene *s, const sl_camera *c, double rot_x, double rot_y,
                            sl_scene *out);

/* The eye-space normal GL lights with, for an object-space normal n under
 * the modelview m: n times the inverse of m's upper 3x3 (the inverse
 * transpose, spec 2.11.3), then GL_RESCALE_NORMAL's factor or
 * GL_NORMALIZE as the scene says; denormal components flushed to 0 first.
 * The result is not unit length unless the scene normalizes. */
void sl_reference_eye_normal(const sl_scene *s, const double m[16], const float n[3],
                             double out[3]);

/* The colour GL computes for one vertex: eye-space position pos (w = 1)
 * and eye-space normal n as GL holds them, under a scene whose lights are
 * in eye coordinates (sl_reference_eye_scene) (not renormalized here; pass
 * the result of sl_reference_eye_normal).  back: the vertex belongs to a
 * back-facing polygon; with two-sided lighting GL then lights it with -n
 * and the back material (the lab sets front and back alike).  The colour
 * for color material and for lighting off is scene->color. */
void sl_reference_vertex_color(const sl_scene *s, const double pos[3], const double n[3], bool back,
                               double out[4]);

/* Mesa 22.3.6 (llvmpipe)'s departures from spec 2.14.1, one bit each:
 *   SL_DEPARTURE_SHININESS_0 "shininess-0-attenuated": with shininess 0,
 *     a light Mesa attenuates (any spotlight, directional ones included,
 *     or a positional light with attenuation other than (1,0,0)) gets the
 *     specular factor (n.l)^(n.l) where n.l > 0, not 1 (ffvertex_prog.c
 *     feeds n.l into LIT's exponent);
 *   SL_DEPARTURE_FLOAT_OVERFLOW "float-overflow": Mesa computes in float;
 *     a normal longer than 1 (no GL_NORMALIZE under a shrinking scale)
 *     takes (n.h)^s, or that times a large attenuation, past FLT_MAX:
 *     infinity, and infinity times 0 or plus minus infinity is NaN,
 *     which clamps to 1 (white where the exact arithmetic gives 0; the
 *     spec leaves float's range to the implementation);
 *   SL_DEPARTURE_SPOT_EDGE "spot-cone-edge": Mesa's cone test is strict
 *     against cos(cutoff) rounded to float, -l.s > cos, so a point exactly
 *     on the edge is dark (cutoff 0 lights nothing, not the axis; a 90
 *     degree cone with exponent 0 leaves its boundary plane dark). */
#define SL_DEPARTURE_SHININESS_0 (1u << 0)
#define SL_DEPARTURE_SPOT_EDGE (1u << 1)
#define SL_DEPARTURE_FLOAT_OVERFLOW (1u << 2)
#define SL_DEPARTURE_ALL \
    (SL_DEPARTURE_SHININESS_0 | SL_DEPARTURE_SPOT_EDGE | SL_DEPARTURE_FLOAT_OVERFLOW)

/* The same colour with the listed departures evaluated the driver's way
 * (departures: a mask of SL_DEPARTURE_*; 0 is sl_reference_vertex_color).
 * For tests that hold Mesa to the reference everywhere else, and to show
 * what the driver does; the reference image never uses it. */
void sl_reference_vertex_color_driver(const sl_scene *s, const double pos[3], const double n[3],
                                      bool back, unsigned departures, double out[4]);

/* A departure's short name ("shininess-0-attenuated") and its one-line
 * explanation for the HUD; NULL for anything but one SL_DEPARTURE_* bit. */
const char *sl_departure_name(unsigned departure);
const char *sl_departure_sentence(unsigned departure);

/* Pure function of the scene (no GL): the departures that can change
 * its picture under GL (a mask of SL_DEPARTURE_*, 0 for none).  Named:
 * shininess 0 with an attenuated or spot light that has a specular
 * colour; a largest |n|^s times attenuation, for the sphere's normals
 * under the scene's scale, past FLT_MAX; a directional spotlight whose
 * direction lies on its cone's
 * edge (within 1e-6 of cos(cutoff), where float can fall either way), so
 * the whole sphere is lit by the spec and dark in Mesa.  A positional
 * spotlight's edge is a curve no pixel centre meets in practice: not
 * named.  sl_reference_departure gives the sentence of the first (lowest
 * bit), sl_reference_departure_name its name, or NULL when there is none. */
unsigned sl_reference_departures(const sl_scene *s);
const char *sl_reference_departure(const sl_scene *s);
const char *sl_reference_departure_name(const sl_scene *s);

/* A colour in [0,1] to 8 bits as GL's unorm conversion rounds it:
 * floor(c * 255 + 0.5). */
uint8_t sl_reference_to_u8(double c);

/* True when the scene has a reference: it shows the sphere (not the fan
 * of slides 33-38) under a scale with no zero component.  Every light
 * frame, both projections, an orbit and the cut-open sphere are
 * evaluated.  The reference and error views draw other scenes as they
 * are. */
bool sl_reference_supports(const sl_scene *s);

/* The per-pixel reference image of the scene's sphere (scaled by
 * scene->scale, an ellipsoid when the scale is not uniform) under the
 * contract's view for a w x h image and camera c (sl_camera_projection,
 * then sl_reference_modelview_camera): a ray through each pixel centre
 * (parallel to the view axis for glOrtho, from the eye for glFrustum),
 * the nearest surface point the clip plane keeps (the cut-open sphere
 * shows its inside there, a back face, lit with -n under two-sided
 * lighting), its exact normal through sl_reference_eye_normal, lit per
 * pixel by sl_reference_vertex_color under sl_reference_eye_scene -
 * Phong shading (slide 48).  Background black.  out is allocated here
 * (top row first, as image.h wants).  coverage, if not NULL, receives
 * w * h bytes, top row first: 1 where the surface covers the pixel
 * centre.  False with a reason for a bad size or a scene that has no
 * sphere (the fan of slides 33-38).  sl_reference_image is the camera at
 * home, orthographic. */
bool sl_reference_image_camera(const sl_scene *s, const sl_camera *c, double rot_x, double rot_y,
                               int w, int h, sl_image *out, uint8_t *coverage, char *err,
                               size_t errlen);
bool sl_reference_image(const sl_scene *s, double rot_x, double rot_y, int w, int h,
                        sl_image *out, uint8_t *coverage, char *err, size_t errlen);

/* The same image over the rows of pool (NULL: the caller's thread alone;
 * the bytes do not depend on the threads), rows bottom-up when bottom_up
 * (glDrawPixels' order, image and coverage alike).  It is computed row by
 * row over the disc's span, with what does not change per pixel done
 * once per frame. */
bool sl_reference_image_rows(const sl_scene *s, const sl_camera *c, double rot_x, double rot_y,
                             int w, int h, sl_row_pool *pool, bool bottom_up, sl_image *out,
                             uint8_t *coverage, char *err, size_t errlen);

/* Where sl_reference_image_into writes a w x h picture, in the rows'
 * threads: rgb (3 w h bytes), cov (w h, or NULL) and rgba (4 w h, or
 * NULL: the same pixels with alpha 255, the form glDrawPixels takes
 * fastest on llvmpipe).  Every byte of rgb and cov is written, and of
 * rgba every byte inside the coverage's bounding rectangle (the part the
 * view draws, sl_view_cover_box) and perhaps more, so the buffers of an
 * earlier picture of the same size serve as they are: a frame then
 * touches no fresh page (a new 1280x960 reference's 10 MB of them cost
 * it page faults and TLB flushes, perf). */
typedef struct sl_reference_bufs {
    uint8_t *rgb, *cov, *rgba;
} sl_reference_bufs;

/* sl_reference_image_rows into the caller's buffers b. */
bool sl_reference_image_into(const sl_scene *s, const sl_camera *c, double rot_x, double rot_y,
                             int w, int h, sl_row_pool *pool, bool bottom_up,
                             const sl_reference_bufs *b, char *err, size_t errlen);

/* The same image computed the plain way, every pixel on its own through
 * sl_reference_vertex_color: the definition the fast image is held to,
 * byte for byte, in the tests.  About ten times slower. */
bool sl_reference_image_plain(const sl_scene *s, const sl_camera *c, double rot_x, double rot_y,
                              int w, int h, sl_image *out, uint8_t *coverage, char *err,
                              size_t errlen);

#endif
