/*
 * exercise_fields.h - the graded fields of the state, by name (no GL).
 *
 * An exercise fixes everything its `allow` does not give the student
 * (docs/design.md, "Exercises and grading"): every field of sl_state the
 * picture depends on is a row here -- each light's numbers and switches,
 * the light frame, the model rotation, mode, depth, camera, orbit,
 * material, the back faces' own material and model settings.  The code panel's numbers keep their
 * panel kinds (glcalls.h's sl_panel_kind) as row numbers, so `allow`
 * speaks the panel's language; the switches keys change follow them.
 * Presentation is no row: the draw path, the overlays, the scene's name,
 * the key cycles' positions (their effects are rows) and the tour step.
 */
#ifndef SHADING_EXERCISE_FIELDS_H
#define SHADING_EXERCISE_FIELDS_H

#include <stdbool.h>
#include <stddef.h>

#include "core/codegen/glcalls.h"
#include "core/state/state.h"

/* The rows past the panel's numbers: switches and settings. */
enum {
    SL_XF_LIGHT_ENABLED = SL_PK_COUNT, /* lightN.enabled: glEnable(GL_LIGHTi) */
    SL_XF_LIGHT_FRAME,                 /* lightN.frame: eye, world or model */
    SL_XF_LIGHTING,                    /* glEnable(GL_LIGHTING) */
    SL_XF_LOCAL_VIEWER,
    SL_XF_TWO_SIDE,
    SL_XF_CLIP,
    SL_XF_COLOR_MATERIAL,
    SL_XF_SCALE,                       /* glScalef: x y z */
    SL_XF_NORMALIZE,
    SL_XF_SHADE,
    SL_XF_OBJECT,
    SL_XF_MODE,                        /* with `compared` where reference and error show it */
    SL_XF_POLYGON,
    SL_XF_PROJECTION,
    SL_XF_NORMALS,
    SL_XF_SOLID,
    SL_XF_SUBDIVISION,
    SL_XF_BACK_MATERIAL,               /* the back faces' own material (GL_BACK) on or off */
    SL_XF_BACK_AMBIENT,                /* its numbers: compared where either state has it */
    SL_XF_BACK_DIFFUSE,
    SL_XF_BACK_SPECULAR,
    SL_XF_BACK_EMISSION,
    SL_XF_BACK_SHININESS,
    SL_XF_COUNT
};

/* "light0.position.w", "light.specular", "depth", "lighting": false
 * when no row has this name (or its light or channel is out of range).
 * light -1 is every light, channel -1 every channel. */
bool sl_exercise_field_parse(const char *name, int *kind, int *light, int *channel);
/* A row's name for messages: "light0.position.x", "depth". */
const char *sl_exercise_field_name(int kind, int light, int channel, char *buf, size_t size);

/* One `allow` entry of an exercise (exercise.h): a row, with -1 for "any
 * light" and "any channel". */
typedef struct sl_exercise_allow {
    int kind;    /* a row: sl_panel_kind, or SL_XF_... */
    int light;   /* 0-7, or -1: every light */
    int channel; /* 0-3, or -1: every channel */
} sl_exercise_allow;

bool sl_exercise_fields_allow(const sl_exercise_allow *allow, int count, int kind,
                              int light, int channel);

/* The first field `allow` lists that s sets outside the lab's range, where
 * its keys and panel stop though GL takes any value (lab_ranges.h:
 * a colour 0 to 1, a position -10 to 10 and its w 0 to 1, ...): false when none, else true with "light0.specular.r
 * is 2: outside the lab's range 0 to 1, ..." in msg.  A hand-edited state
 * reached the target's picture by another product that way (material
 * specular 0.5 with light specular 2 in highlight). */
bool sl_exercise_fields_out_of_range(const sl_exercise_allow *allow, int count, const sl_state *s,
                                     char *msg, size_t size);

/* The first field `allow` does not list in which s differs from start:
 * false when there is none, else true with "locked in this exercise:
 * light0.position.x is -1000, the start has -1" in msg. */
bool sl_exercise_fields_locked(const sl_exercise_allow *allow, int count,
                               const sl_state *start, const sl_state *s, char *msg, size_t size);

/* The allowed fields in which s differs from target, without the
 * target's values: "depth: more than needed, light0.spot_exponent: not
 * yet" (a number past the target, away from the start, is "more than
 * needed"; one short of it or untouched "not yet"; one moved the other
 * way "the other way"; a field the target keeps at the start's value,
 * or a switch set otherwise, "not as in the target").  Returns how many
 * fields were named; msg is "" when none. */
int sl_exercise_fields_feedback(const sl_exercise_allow *allow, int count,
                                const sl_state *start, const sl_state *target, const sl_state *s,
                                char *msg, size_t size);

#endif
