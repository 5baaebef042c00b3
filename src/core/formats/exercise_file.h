/*
 * exercise_file.h - exercise files read and checked (no GL).
 */
#ifndef SHADING_EXERCISE_FILE_H
#define SHADING_EXERCISE_FILE_H

#include <stddef.h>
#include "core/lab/exercise.h"

/* Loads and checks an exercise file (exercise_file.c); NULL with a
 * one-line reason (naming the file and the line) on any error.  Free with
 * sl_exercises_free. */
sl_exercises *sl_exercises_load_file(const char *path, char *err, size_t errlen);
/* The same from text in memory; `file` names it in messages and its
 * directory is where a relative scene path is looked for. */
sl_exercises *sl_exercises_load_text(const char *file, const char *text, size_t len, char *err,
                                     size_t errlen);

#endif
