/* vec.c - guarded normalize, face normals and robust angles (see vec.h). */
#include "core/math/vec.h"

#include <float.h>
#include <math.h>

static bool finite3f(const float v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

bool sl_vec3_normalize_to(const float v[3], float dest[3])
{
    if (!finite3f(v)) {
        dest[0] = dest[1] = dest[2] = 0.0f;
        return false;
    }
    /* Fast path, bit-identical to slide 56: the squared length is a normal,
     * finite float, so neither underflow nor overflow has touched it. */
    float s = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (s >= FLT_MIN && s <= FLT_MAX) {
        float d = sqrtf(s);
        dest[0] = v[0] / d;
        dest[1] = v[1] / d;
        dest[2] = v[2] / d;
        return true;
    }
    /* Slow path: scale by the largest magnitude first so the squares stay
     * in range (handles 1e-20, 1e30 and denormals alike). */
    float m = fmaxf(fabsf(v[0]), fmaxf(fabsf(v[1]), fabsf(v[2])));
    if (m == 0.0f) {
        dest[0] = dest[1] = dest[2] = 0.0f;
        return false;
    }
    /* Dividing in double keeps a denormal's few bits exact. */
    double x = (double)v[0] / m, y = (double)v[1] / m, z = (double)v[2] / m;
    double d = sqrt(x * x + y * y + z * z);
    dest[0] = (float)(x / d);
    dest[1] = (float)(y / d);
    dest[2] = (float)(z / d);
    return true;
}

bool sl_vec3_normalize(float v[3])
{
    return sl_vec3_normalize_to(v, v);
}

bool sl_dvec3_normalize(double v[3])
{
    return sl_dvec3_normalize_inline(v);
}

bool sl_face_normal(const float a[3], const float b[3], const float c[3], float dest[3])
{
    float d1[3], d2[3];
    for (int k = 0; k < 3; k++) {
        d1[k] = a[k] - b[k];
        d2[k] = b[k] - c[k];
    }
    float n[3] = {
        d1[1] * d2[2] - d1[2] * d2[1],
        d1[2] * d2[0] - d1[0] * d2[2],
        d1[0] * d2[1] - d1[1] * d2[0],
    };
    return sl_vec3_normalize_to(n, dest);
}

bool sl_dface_normal(const double a[3], const double b[3], const double c[3], double dest[3])
{
    double d1[3], d2[3];
    for (int k = 0; k < 3; k++) {
        d1[k] = a[k] - b[k];
        d2[k] = b[k] - c[k];
    }
    dest[0] = d1[1] * d2[2] - d1[2] * d2[1];
    dest[1] = d1[2] * d2[0] - d1[0] * d2[2];
    dest[2] = d1[0] * d2[1] - d1[1] * d2[0];
    return sl_dvec3_normalize(dest);
}

double sl_dangle(const double a[3], const double b[3])
{
    double c[3] = {
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    };
    double cross = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    if (cross == 0.0 && dot == 0.0)
        return 0.0;
    return atan2(cross, dot);
}
