/*
 * png.h - PNG files: any PNG read as 8-bit RGB, 8-bit RGB written.
 *
 * Conventions as in image.h: false on failure with a one-line reason in
 * err that names the file, never a print, exit or abort.
 */
#ifndef SHADING_PNG_H
#define SHADING_PNG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/image/image.h"

/* Reads an 8-bit RGB PNG; other formats (grey, palette, 16 bit, alpha) are
 * converted to 8-bit RGB, alpha dropped.  A truncated or non-PNG file fails
 * with a reason, never a crash (libpng's longjmp is caught). */
bool sl_png_read(const char *path, sl_image *out, char *err, size_t errlen);
/* Reads a PNG from memory (same rules), for the fuzzers and tests. */
bool sl_png_read_mem(const uint8_t *data, size_t size, sl_image *out, char *err, size_t errlen);
/* Writes an 8-bit RGB PNG through sl_write_file (file_write.h): atomically
 * for a file (a temporary file in the target's directory, then rename(2);
 * on failure the destination is untouched and no temporary file is left),
 * in place for "-" (standard output), a FIFO or a character device.  A
 * caller that needs to tell bad input from a runtime failure asks
 * sl_write_check first. */
bool sl_png_write(const char *path, const sl_image *img, char *err, size_t errlen);

#endif
