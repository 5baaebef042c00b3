/*
 * tour_file.h - tour files read and checked (no GL).
 */
#ifndef SHADING_TOUR_FILE_H
#define SHADING_TOUR_FILE_H

#include <stddef.h>
#include "core/lab/tour.h"

/* Loads and checks a tour file (tour_file.c); NULL with a one-line reason (naming the
 * file and the line) on any error: a missing file, a bad value, no step.
 * Free with sl_tour_free. */
sl_tour *sl_tour_load_file(const char *path, char *err, size_t errlen);
/* The same from text in memory; `file` names it in messages and its
 * directory is where a relative scene path is looked for. */
sl_tour *sl_tour_load_text(const char *file, const char *text, size_t len, char *err,
                           size_t errlen);

#endif
