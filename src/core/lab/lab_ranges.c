/* lab_ranges.c - where the lab keeps a number GL takes any value of (see
 * lab_ranges.h). */
#include "core/lab/lab_ranges.h"

#include "core/codegen/glcalls.h"

bool sl_lab_number_bounds(int kind, int channel, double *lo, double *hi)
{
    switch (kind) {
    case SL_PK_LIGHT_AMBIENT: case SL_PK_LIGHT_DIFFUSE: case SL_PK_LIGHT_SPECULAR:
    case SL_PK_MODEL_AMBIENT: case SL_PK_COLOR: case SL_PK_MAT_AMBIENT: case SL_PK_MAT_DIFFUSE:
    case SL_PK_MAT_SPECULAR: case SL_PK_MAT_EMISSION:
        *lo = 0.0, *hi = 1.0;
        return true;
    case SL_PK_LIGHT_POSITION:
        /* w: 0 a direction, 1 a point (slide 22). */
        *lo = channel == 3 ? 0.0 : -10.0, *hi = channel == 3 ? 1.0 : 10.0;
        return true;
    case SL_PK_SPOT_DIRECTION:
        *lo = -10.0, *hi = 10.0;
        return true;
    case SL_PK_ATTENUATION:
        *lo = 0.0, *hi = 10.0;
        return true;
    default:
        return false;
    }
}
