/*
 * image.h - RGB images, PNG files and the golden-image comparison.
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

/* Reads an 8-bit RGB PNG; other formats (grey, palette, 16 bit, alpha) are
 * converted to 8-bit RGB, alpha dropped.  A truncated or non-PNG file fails
 * with a reason, never a crash (libpng's longjmp is caught). */
bool sl_png_read(const char *path, sl_image *out, char *err, size_t errlen);
/* Reads a PNG from memory (same rules), for the fuzzers and tests. */
bool sl_png_read_mem(const uint8_t *data, size_t size, sl_image *out, char *err, size_t errlen);
/* Writes an 8-bit RGB PNG atomically: a temporary file in the same
 * directory, then rename(2).  On failure the destination is untouched and
 * no temporary file is left behind. */
bool sl_png_write(const char *path, const sl_image *img, char *err, size_t errlen);

/* The golden comparison of DESIGN.md: a pixel is bad when any channel
 * differs by more than SL_CMP_CHANNEL_TOL; the comparison fails when bad
 * pixels exceed SL_CMP_BAD_BUDGET or any 3x3 block is all bad. */
#define SL_CMP_CHANNEL_TOL 2
#define SL_CMP_BAD_BUDGET 16

typedef enum sl_cmp_verdict {
    SL_CMP_EXACT = 0, /* decoded pixels identical */
    SL_CMP_DRIFT,     /* differs, but within the tolerance and budget */
    SL_CMP_FAIL,      /* differs beyond tolerance (or sizes differ) */
} sl_cmp_verdict;

typedef struct sl_cmp_result {
    sl_cmp_verdict verdict;
    bool size_mismatch;
    int max_diff;          /* largest channel difference, 0..255 */
    double rmse;           /* over all channels, in 8-bit levels */
    long bad_pixels;       /* pixels with a channel beyond the tolerance */
    bool bad_block;        /* some 3x3 block is bad in all 9 pixels */
    uint64_t hash_actual;  /* FNV-1a 64 of the decoded pixels */
    uint64_t hash_expected;
} sl_cmp_result;

/* Compares two images; never fails (a size mismatch is a FAIL verdict). */
sl_cmp_result sl_image_compare(const sl_image *actual, const sl_image *expected);
/* Same, with an explicit per-channel tolerance and bad-pixel budget. */
sl_cmp_result sl_image_compare_tol(const sl_image *actual, const sl_image *expected,
                                   int channel_tol, long bad_budget);
const char *sl_cmp_verdict_name(sl_cmp_verdict v); /* "exact" "drift" "fail" */

/* Amplified difference image: each channel |a-b| * gain, clamped, and bad
 * pixels (beyond tol) marked in pure red so a person sees where.  Images
 * must be the same size (false otherwise). */
bool sl_image_diff(const sl_image *a, const sl_image *b, int gain, int tol, sl_image *out,
                   char *err, size_t errlen);

uint64_t sl_image_hash(const sl_image *img);

#endif
