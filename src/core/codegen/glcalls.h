/*
 * glcalls.h - the GL calls a frame makes, as C text with their current
 * values (no GL: a pure text generator).
 *
 * Nate Robins' tutors show, beside the picture, the calls that make it;
 * the lab does the same in the window's GL-call panel, and
 * shading-render --export-c writes the same calls into a standalone C
 * program (export_c.c).  One generator serves both, so the panel never
 * shows a call the program would not make.
 *
 * The text follows the lecture's style (slides 4, 20-28, 66-67): an array
 * named after the light and the parameter, then the call that takes it:
 *     GLfloat light0_position[] = {-1.0, 1.0, 1.0, 0.0};
 *     glLightfv(GL_LIGHT0, GL_POSITION, light0_position);
 * Each enabled light's colours and position and the whole material are
 * always written; a light's spot and attenuation parameters, the light
 * model's local viewer and two-side flags are written only when they
 * differ from GL's initial value, since in a fresh context such a call
 * changes nothing.  Numbers are the shortest decimal that reads back as
 * the same float, so the exported program draws the same image.
 */
#ifndef SHADING_GLCALLS_H
#define SHADING_GLCALLS_H

#include <stdbool.h>
#include <stddef.h>

#include "core/state/calls.h"
#include "core/state/frame.h"
#include "os/printf.h"

/* The fields behind the numbers the live panel (panel.h) can edit: the
 * generator records each with its kind (sl_panel_sel.kind). */
typedef enum sl_panel_kind {
    SL_PK_NONE = 0,
    SL_PK_LIGHT_AMBIENT, /* light's fields: sel.light, channel 0-3 */
    SL_PK_LIGHT_DIFFUSE,
    SL_PK_LIGHT_SPECULAR,
    SL_PK_LIGHT_POSITION,
    SL_PK_SPOT_DIRECTION, /* channel 0-2 */
    SL_PK_SPOT_CUTOFF,
    SL_PK_SPOT_EXPONENT,
    SL_PK_ATTENUATION,    /* channel 0-2: constant, linear, quadratic */
    SL_PK_MODEL_AMBIENT,  /* channel 0-3 */
    SL_PK_COLOR,
    SL_PK_MAT_AMBIENT,
    SL_PK_MAT_DIFFUSE,
    SL_PK_MAT_SPECULAR,
    SL_PK_MAT_EMISSION,
    SL_PK_SHININESS,
    SL_PK_ROT_X,
    SL_PK_ROT_Y,
    SL_PK_DEPTH,
    SL_PK_CAM_PITCH,      /* the camera's orbit: glRotatef(pitch, 1,0,0) */
    SL_PK_CAM_YAW,        /* glRotatef(yaw, 0,-1,0) */
    SL_PK_COUNT
} sl_panel_kind;

/* An editable number of the live panel (panel.h): its bytes [start,
 * end) in the text and the state field behind it. */
typedef struct sl_glcalls_span {
    size_t start, end;
    sl_panel_sel field;
} sl_glcalls_span;
typedef struct sl_glcalls_spans {
    sl_glcalls_span *v;
    size_t n, cap;
    bool failed; /* out of memory: the list is incomplete */
} sl_glcalls_spans;

/* A growing string.  After an allocation failure it stops growing and
 * `failed` is set; the text so far stays valid.  The live panel sets the
 * last two fields; {0} (the export, the read-only panel) leaves them off. */
typedef struct sl_text_buf {
    char *s;
    size_t len, cap;
    bool failed;
    sl_glcalls_spans *spans; /* when set, editable numbers are recorded here */
    bool every_call;         /* write light parameters equal to GL's initial values too */
} sl_text_buf;

SL_PRINTF(2, 3)
void sl_text_buf_printf(sl_text_buf *b, const char *fmt, ...);
void sl_text_buf_free(sl_text_buf *b);

/* The shortest decimal that reads back (as a C double literal converted
 * to float) to exactly v, with ".0" added to whole numbers: "0.2", "1.0",
 * "-1.5", "1e-05" (decimal.h's sl_decimal_float).  buf needs 32 bytes;
 * returns buf. */
const char *sl_glcalls_float(float v, char buf[32]);

/* The calls the text is written from: the frame's list (calls.h) for a
 * w x h viewport at the origin, built as the renderer builds it but
 * fetching no mesh.  False only for a list that overflows. */
bool sl_glcalls_list(const sl_frame *f, int w, int h, sl_calls *c);

/* The state part of a list, one statement per line, each line starting
 * with `indent`: the light model, each enabled light's colours, spot and
 * attenuation, the material and colour material (or the glColor when
 * lighting is off), shade model, polygon mode, GL_NORMALIZE /
 * GL_RESCALE_NORMAL, the depth test and culling.  The calls the list
 * marks for no reader (calls.h's sl_call_show) are left out. */
void sl_glcalls_state(sl_text_buf *b, const sl_calls *c, const char *indent);

/* The modelview part, in camera.h's order: glLoadIdentity, the eye-frame
 * lights' GL_POSITION (and GL_SPOT_DIRECTION), the camera, the
 * world-frame lights, glRotatef(rot_x) about x and glRotatef(rot_y)
 * about y (slides 43-45), the model-frame lights, the clip plane of the
 * cut-open sphere, then glScalef when the scale is not 1.  by_name
 * writes the four angles as the exported program's variables rot_x,
 * rot_y, yaw and pitch instead of their values. */
void sl_glcalls_modelview(sl_text_buf *b, const sl_calls *c, const char *indent, bool by_name);

/* The whole panel: the list's projection, state, clear and modelview,
 * and a line naming what is drawn (the sphere's triangles, or the fan).  Returns a
 * malloc'd string (free it), or NULL when memory runs out. */
char *sl_glcalls_panel(const sl_frame *f, int w, int h);
/* The live panel's text (panel.h): the same calls, but every parameter of
 * an enabled light written even where it is GL's initial value (so that
 * it can be edited), the depth of a subdivided sphere (subdivided: the
 * mode bisects) on the glBegin line, and each editable number's bytes
 * recorded in spans (cleared by the caller; free spans->v).  NULL when
 * memory runs out. */
char *sl_glcalls_panel_live(const sl_frame *f, int w, int h, bool subdivided,
                            sl_glcalls_spans *spans);

/* GL's name of a colour-material mode: "GL_DIFFUSE", ... ("" for off). */
const char *sl_glcalls_cm_name(int color_material);

#endif
