/*
 * vec.h - the few vector operations the lab needs beyond cglm, guarded.
 *
 * CONVENTIONS (for every math and mesh header of the lab):
 *   - right-handed coordinates, y up, the viewer looks down -z;
 *   - matrices are column-major, as GL and cglm store them;
 *   - angles are radians, except at GL's own API (glRotatef, GL_SPOT_CUTOFF),
 *     which wants degrees;
 *   - front faces are counter-clockwise seen from outside (GL's default);
 *   - normals handed to GL are unit length.
 *
 * Why not cglm's glm_vec3_normalize: Debian's cglm 0.8.8 checks only for a
 * norm of exactly 0, so a denormal vector divides to infinity, a tiny one
 * (1e-20) squares to 0 and a huge one (1e30) squares to infinity.  These
 * functions scale by the largest component first when the plain formula
 * would lose range, and report a vector that has no direction.
 */
#ifndef SHADING_VEC_H
#define SHADING_VEC_H

#include <math.h>
#include <stdbool.h>

/* Normalizes v in place.  Returns false, leaving v = (0,0,0), when v has
 * no direction (zero, or a NaN/infinite component).  For vectors whose
 * squared length is a normal float this is exactly the lecture's
 * normalize (slide 56): sqrt of the float sum of squares, then divide, so
 * meshes built here are bit-identical to the slides' recursion. */
bool sl_vec3_normalize(float v[3]);
/* Same, writing into dest, which may alias v (cglm's _to convention). */
bool sl_vec3_normalize_to(const float v[3], float dest[3]);

/* The same guard in double precision, for references and measurements. */
bool sl_dvec3_normalize(double v[3]);
/* sl_dvec3_normalize itself, inline for a loop that runs per pixel
 * (reference.c's fast image): one body, so both give the same bits.  The
 * largest magnitude is taken with comparisons, not fmax: of finite
 * non-negative values they pick the same one without a call. */
static inline bool sl_dvec3_normalize_inline(double v[3])
{
    if (!isfinite(v[0]) || !isfinite(v[1]) || !isfinite(v[2])) {
        v[0] = v[1] = v[2] = 0.0;
        return false;
    }
    double a = fabs(v[0]), b = fabs(v[1]), c = fabs(v[2]);
    double bc = b > c ? b : c, m = a > bc ? a : bc;
    if (m == 0.0) {
        v[0] = v[1] = v[2] = 0.0;
        return false;
    }
    double x = v[0] / m, y = v[1] / m, z = v[2] / m;
    double d = sqrt(x * x + y * y + z * z);
    v[0] = x / d;
    v[1] = y / d;
    v[2] = z / d;
    return true;
}

/* Unit normal of the triangle (a, b, c), counter-clockwise front, computed
 * as on slide 55: (a - b) x (b - c), normalized.  Returns false with
 * dest = 0 for a degenerate (zero-area or collinear) triangle. */
bool sl_face_normal(const float a[3], const float b[3], const float c[3], float dest[3]);
bool sl_dface_normal(const double a[3], const double b[3], const double c[3], double dest[3]);

/* The angle between two vectors in radians, as atan2(|a x b|, a.b): unlike
 * acos of a dot product it keeps full precision for tiny and near-pi
 * angles and needs no unit inputs.  0 when either vector is zero. */
double sl_dangle(const double a[3], const double b[3]);

#endif
