/*
 * lab.h - the lab's state and its key handler: no GL, no GLUT.
 *
 * The key handler is a pure function: state + key -> state, plus what the
 * front end should do (redraw, save a screenshot, quit).  The GLUT
 * callbacks only translate GLUT's arguments into an sl_key and carry out
 * the returned action; shading-render applies the same handler to --keys,
 * so a window after any key sequence equals the headless image.
 */
#ifndef SHADING_LAB_H
#define SHADING_LAB_H

#include <stdbool.h>
#include <stddef.h>

#include "shading/scene.h"

/* Slide 68's three modes, then the two views of issue 5 (reference.h). */
typedef enum sl_mode {
    SL_MODE_FLAT = 0,     /* the 20 faces, face normals, GL_FLAT */
    SL_MODE_INTERPOLATE,  /* the 20 faces, sphere normals, GL_SMOOTH (Gouraud) */
    SL_MODE_SUBDIVIDE,    /* bisected depth times onto the sphere, GL_SMOOTH */
    SL_MODE_REFERENCE,    /* the exact sphere lit per pixel (Phong, slide 48) */
    SL_MODE_ERROR,        /* |compared mode - reference| as a heat map */
    SL_MODE_COUNT
} sl_mode;

/* True for the modes that draw the icosahedron (flat, interpolate,
 * subdivide): the ones the error view can compare. */
bool sl_mode_is_geometry(sl_mode m);

const char *sl_mode_name(sl_mode m);
/* false for an unknown name. */
bool sl_mode_parse(const char *name, sl_mode *out);
/* "flat, interpolate, subdivide", for messages. */
const char *sl_mode_list(void);

/* Degrees an arrow key turns the model (DESIGN.md). */
#define SL_LAB_ROTATE_STEP 5.0f
/* Deepest depth + reaches interactively: depth 8 (1.3 M triangles) still
 * draws in well under a second with llvmpipe; deeper depths can be asked
 * for with --depth (up to SL_MESH_MAX_DEPTH). */
#define SL_LAB_MAX_DEPTH 8
#define SL_LAB_DEFAULT_DEPTH 2

typedef struct sl_lab {
    sl_mode mode;
    int depth;       /* used by subdivide; kept while other modes show */
    int max_depth;   /* what + may reach */
    float rot_x;     /* degrees in [0, 360), about x, applied first */
    float rot_y;     /* degrees in [0, 360), about y */
    bool line;       /* glPolygonMode GL_LINE instead of GL_FILL */
    bool hud;        /* the window's overlay: not part of the image */
    bool help;
    bool compare;    /* side-by-side viewports of every mode */
    bool error_hud;  /* e: the window's HUD adds the error figures against the
                        reference (reference.h); not part of the image */
    sl_mode compared; /* the geometry mode the error view measures: the one
                         the user left to enter reference or error mode;
                         subdivide to start with */
    sl_scene scene;  /* lights and material: keys may change them */
    sl_scene start_scene; /* what r returns to (the --scene given) */
    /* Issue 4's keys (lab_lights.c). */
    bool glcalls;    /* g: the window's panel of the frame's GL calls */
    bool gizmo;      /* z: the light gizmo drawn over the picture */
    int light_setup; /* l / L: index into lab_lights.c's light set-ups, -1 none yet */
    int material;    /* t / T: index into materials.h's presets, -1 none yet */
    int norm_case;   /* o: the normalization lesson's case, 0 = no scaling */
} sl_lab;

/* Keys: printable keys are their ASCII code; GLUT's special keys are
 * mapped above 255. */
enum {
    SL_KEY_ESC = 27,
    SL_KEY_LEFT = 256,
    SL_KEY_RIGHT,
    SL_KEY_UP,
    SL_KEY_DOWN,
    SL_KEY_SHIFT_LEFT, /* Shift+arrows move light 0 (<s-left> ... in --keys) */
    SL_KEY_SHIFT_RIGHT,
    SL_KEY_SHIFT_UP,
    SL_KEY_SHIFT_DOWN,
};

/* Issue 4's keys for lights and materials (lab_lights.c): l / L cycle the
 * light set-ups (one per light type), t / T the material presets, a/A d/D
 * x/X raise / lower light 0's ambient, diffuse and specular (a/A the
 * global ambient when light 0 is off), n / N the shininess, Shift+arrows
 * move light 0, o cycles the normalization lesson, g shows the GL calls,
 * z the light gizmo.  Every value stays within GL's valid range.  True
 * when the key is one of these; *message is static text or NULL. */
bool sl_lab_lights_key(sl_lab *lab, int key, const char **message);
/* Steps of those keys. */
#define SL_LAB_INTENSITY_STEP 0.05f
#define SL_LAB_SHININESS_STEP 4.0f
#define SL_LAB_LIGHT_MOVE_STEP 0.25f
#define SL_LAB_LIGHT_MOVE_MAX 10.0f

enum sl_action_flags {
    SL_ACT_NONE = 0,
    SL_ACT_REDRAW = 1 << 0,
    SL_ACT_SAVE = 1 << 1,
    SL_ACT_QUIT = 1 << 2,
};

typedef struct sl_action {
    unsigned flags;
    const char *message; /* for the HUD, or NULL; static storage */
} sl_action;

/* The state the lab starts in and r returns to, with the lecture scene. */
void sl_lab_init(sl_lab *lab);
/* Sets the scene shown and the one r returns to. */
void sl_lab_set_scene(sl_lab *lab, const sl_scene *scene);
/* Applies one key; unknown keys change nothing and return SL_ACT_NONE. */
sl_action sl_lab_key(sl_lab *lab, int key);

/* One row of the key table: every key sl_lab_key knows, in the order the
 * help overlay lists them.  Keys that do the same thing share the text of
 * `what` (the overlay folds such rows into one line).  This table is the
 * only list of keys outside the handler's switch: tests/window/
 * test_lab_keys.c fails when a key is handled but missing here. */
typedef struct sl_key_info {
    int key;          /* the code sl_lab_key takes */
    const char *name; /* as a person types it: "+", "Left", "Esc" */
    const char *what; /* what it does, a few words */
} sl_key_info;

/* The key table and its length. */
const sl_key_info *sl_lab_keys(size_t *count);

/* Brings an angle into [0, 360). */
float sl_wrap_degrees(float deg);

/* --keys: parses a key sequence into codes.  Printable characters stand
 * for themselves; <left> <right> <up> <down> <esc> <space> <lt> (for '<')
 * name the others.  Returns the count, or -1 with a reason naming the bad
 * token. */
int sl_keys_parse(const char *seq, int *keys, int max_keys, char *err, size_t errlen);

#endif
