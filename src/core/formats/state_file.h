/*
 * state_file.h - the lab's whole state as a scene file, and back (no GL).
 *
 * `s` in the window and `shading-render --save-state FILE.ini` write the
 * state as a scene file (scene.h's format): every light that is on (and
 * one that is off but holds values other than GL's, marked enabled =
 * false), the material, the [model] section, and a [view] section with
 * the rest of the picture's state: mode, depth, rotation, polygon mode,
 * draw path, the key cycles' positions, the overlays that show in the
 * image and the image's size.  A state saved while an exercise shows
 * (exercise.h) names it: `exercise = ID`, the key `shading-render
 * --exercise FILE --check STATE.ini` grades by; a file without it (one
 * saved before the key, or outside an exercise) reads as ever and is
 * graded against every exercise.  The id is not applied to a lab
 * (sl_view_apply): the exercises are the command line's.  `--scene FILE.ini` reopens it exactly:
 * every float is printed as the shortest decimal that reads back as the
 * same float (decimal.h), so the state read back equals the state saved
 * bit for bit and the image is the same byte for byte.
 *
 * [view]'s keys are the picture's fields (fields.h: a new piece of picture
 * state is a row there, and the parser, the writer and the messages
 * follow) between three of the file's own: name, size and exercise.  A
 * [view] value is checked as it is read, with the same "FILE:LINE: [view]
 * key 'k' = v: expected ..." message as any other key (scene_file.c
 * formats it).
 */
#ifndef SHADING_STATE_FILE_H
#define SHADING_STATE_FILE_H

#include <stdbool.h>
#include <stddef.h>

#include "core/lab/exercise.h"
#include "core/image/file_write.h"
#include "core/state/state.h"
#include "core/scene/scene.h"

/* What a [view] section says.  Only the fields of the keys it gives are
 * set; sl_view_apply copies those, and only those, into a lab. */
typedef struct sl_view {
    sl_state s;                      /* the state fields [view] names */
    sl_overlays ov;                  /* compare, gizmo, plate: they show in the image */
    int width, height;               /* size: the image's pixels */
    char scene_name[SL_SCENE_NAME_MAX]; /* name: the scene's name (the HUD, --stats) */
    char exercise[SL_EXERCISE_ID_MAX + 1]; /* exercise: the id of the exercise the state
                                              answers (exercise.h), "" when none */
    unsigned long long given;        /* bit k: row k of the table was given */
} sl_view;

/* Most [view] keys the table may hold (bits of `given`). */
#define SL_VIEW_MAX_KEYS 64

/* An empty view: no key given. */
void sl_view_clear(sl_view *v);
/* True when the view gives key (a [view] key name). */
bool sl_view_gives(const sl_view *v, const char *key);
/* Copies the keys the view gives into the lab: the state fields into
 * lab->s (the draw path also into lab->start, as --draw does; a depth past
 * lab->max_depth raises it, as --depth does) and the overlays into lab->ov.
 * The scene, the size and the name are the caller's (cli.c). */
void sl_view_apply(const sl_view *v, sl_lab *lab);

/* The table, for the parser (the loaders below), the docs and the tests. */
int sl_view_key_count(void);
/* The name of key k ("mode"), or NULL past the end. */
const char *sl_view_key_name(int k);
/* What key k takes, for messages and docs: "fill or line". */
const char *sl_view_key_expected(int k);
/* Reads a value of key k into v and marks it given; false with the
 * reason ("expected fill or line", "'x' is not a number: ...") in why,
 * v unchanged. */
bool sl_view_key_read(int k, const char *value, sl_view *v, char *why, size_t whylen);

/* Scene files with their [view] (scene_file.h says the format; these read
 * [view] through this module's table).  --scene: a preset name, or else a
 * scene file path, parsed and validated before anything is drawn. */
bool sl_scene_resolve(const char *name_or_path, sl_scene *out, char *err, size_t errlen);
/* A scene file; false (out untouched) with a one-line reason. */
bool sl_scene_load_file(const char *path, sl_scene *out, char *err, size_t errlen);
/* The same from text in memory; `file` names it in messages. */
bool sl_scene_load_text(const char *file, const char *text, size_t len, sl_scene *out, char *err,
                        size_t errlen);
/* The same two, also returning what the file's [view] section says
 * (view may be NULL, untouched on any error).  The scene functions above
 * read [view] too, check it and keep only its name. */
bool sl_scene_load_file_view(const char *path, sl_scene *out, sl_view *view, char *err,
                             size_t errlen);
bool sl_scene_load_text_view(const char *file, const char *text, size_t len, sl_scene *out,
                             sl_view *view, char *err, size_t errlen);
/* sl_scene_resolve with the file's [view] (cleared for a preset). */
bool sl_scene_resolve_view(const char *name_or_path, sl_scene *out, sl_view *view,
                           char *err, size_t errlen);

/* The lab's state as scene-file text, [view] first, for an image of
 * width x height (0 x 0: no size key).  Returns a malloc'd string (free
 * it), or NULL when memory runs out. */
char *sl_state_text(const sl_lab *lab, int width, int height);

/* Writes sl_state_text to path through file_write.h's atomic writer: a
 * failure leaves path as it was, with a one-line reason in err and its
 * kind in fail (may be NULL; bad input exit 2, runtime exit 1). */
bool sl_state_save(const char *path, const sl_lab *lab, int width, int height,
                   sl_write_fail *fail, char *err, size_t errlen);

#endif
