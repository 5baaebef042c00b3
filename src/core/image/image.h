/*
 * image.h - the RGB image buffer every module passes around.  PNG files
 * are png.h's, the golden comparison golden.h's.
 *
 * Conventions: 8-bit RGB, rows stored top to bottom (as a PNG and a person
 * see them; GL's glReadPixels is bottom-up, the caller flips - see
 * sl_image_flip_rows).  Functions return false on failure and write a
 * one-line reason into err (naming the file and what was expected), in the
 * style of stb: no function prints, exits or aborts on bad input.
 */
#ifndef SHADING_IMAGE_H
#define SHADING_IMAGE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Largest image either front end will allocate: 16384 x 16384 (GL's usual
 * GL_MAX_VIEWPORT_DIMS) and 256 MiB of RGB.  Checked before allocating. */
#define SL_IMAGE_MAX_DIM 16384
#define SL_IMAGE_MAX_BYTES (256u * 1024u * 1024u)

typedef struct sl_image {
    int width;
    int height;
    uint8_t *pixels; /* width * height * 3 bytes, RGB, top row first */
} sl_image;

/* True when a width x height image is within the limits above; false
 * with the reason otherwise.  Allocates nothing: contexts check a size
 * with it before they make buffers of their own. */
bool sl_image_size_ok(int width, int height, char *err, size_t errlen);
/* Allocates a zeroed image; false (with a reason) past the limits above. */
bool sl_image_alloc(sl_image *img, int width, int height, char *err, size_t errlen);
void sl_image_free(sl_image *img);
/* Reverses the row order in place (GL bottom-up <-> PNG top-down). */
void sl_image_flip_rows(sl_image *img);

#endif
