/*
 * error_map.h - how far an image is from the per-pixel reference
 * (reference.h): the error figures and the error view's heat map, from
 * one pass over the two images.  Pure functions of the pixels, no GL.
 */
#ifndef SHADING_ERROR_MAP_H
#define SHADING_ERROR_MAP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/image/image.h"
#include "core/light/row_pool.h"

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

/* The figures (fig) and the heat map (heat, allocated here) from one
 * pass over the two images; either may be NULL.  bottom_up: the rows are
 * glReadPixels' (bottom row first), which moves only the colour bar (its
 * 0 stays at the bottom of the picture); the figures do not depend on the
 * row order.  The rows are shared out over pool (NULL: this thread
 * alone); the figures and the map do not depend on its threads.  Masks
 * as for sl_error_measure. */
bool sl_error_pass(const sl_image *img, const uint8_t *img_cov, const sl_image *ref,
                   const uint8_t *ref_cov, bool bottom_up, sl_row_pool *pool,
                   sl_error_figures *fig, sl_image *heat, char *err, size_t errlen);

#endif
