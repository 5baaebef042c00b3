/*
 * state.h - the lab's state: no GL, no GLUT.
 *
 * One struct in two parts: sl_state, everything the picture depends on (a
 * screenshot, --keys, a scene file and a saved state fix all of it), and
 * sl_overlays, what the window lays over or around the picture (HUD, help,
 * GL-call panel, gizmo, error figures, the compare layout).  Reset is one
 * assignment: the picture returns to the start state, the overlays stay as
 * they are.
 */
#ifndef SHADING_STATE_H
#define SHADING_STATE_H

#include <stdbool.h>
#include <stddef.h>

#include "core/scene/camera.h"
#include "core/geom/draw_path.h"
#include "core/geom/mesh_variants.h"
#include "core/state/mode.h"
#include "core/scene/scene.h"

/* Degrees an arrow key turns the model (docs/design.md). */
#define SL_LAB_ROTATE_STEP 5.0f
/* Deepest depth + reaches interactively: depth 8 (1.3 M triangles) still
 * draws in well under a second with llvmpipe; deeper depths can be asked
 * for with --depth (up to SL_MESH_MAX_DEPTH). */
#define SL_LAB_MAX_DEPTH 8
#define SL_LAB_DEFAULT_DEPTH 2

/* What the picture depends on. */
typedef struct sl_state {
    sl_mode mode;
    sl_mode compared;  /* the geometry mode the error view measures: the one
                          the user left to enter reference or error mode;
                          subdivide to start with */
    int depth;         /* used by subdivide; kept while other modes show */
    float rot_x;       /* degrees in [0, 360), about x, applied first */
    float rot_y;       /* degrees in [0, 360), about y */
    bool line;         /* glPolygonMode GL_LINE instead of GL_FILL */
    sl_draw_path path; /* how the mesh goes to GL (draw_path.h) */
    sl_camera camera;  /* projection and orbit (camera.h); home is all zero */
    sl_scene scene;    /* lights and material: keys may change them */
    int light_setup;   /* l / L: index into lab_lights.c's light set-ups, -1 none yet */
    int material;      /* t / T: index into materials.h's presets, -1 none yet */
    int norm_case;     /* o: the normalization lesson's case, 0 = no scaling */
    int light_sel;     /* j: the light the spot, attenuation, w and on/off keys change */
    int tour_step;     /* PgDn / PgUp: the guided tour's step shown (tour.h), 1-based;
                          0 off the tour.  Here, not in the window, so --keys replays it */
    sl_normals normals;         /* V: the geometry modes' vertex normals; 0 the mode's */
    sl_solid solid;             /* S: the solid the sphere is made from; 0 the icosahedron */
    sl_subdivision subdivision; /* M: midpoints pushed onto the sphere (0) or not */
} sl_state;

/* A number of the GL-call panel (panel.h): which field (kind 0: none
 * selected), the light it belongs to and its channel.  A field, not a
 * position in the text: the selection stays on its number when keys add
 * or remove lines above it. */
typedef struct sl_panel_sel {
    int kind;    /* panel.h's sl_panel_kind */
    int light;   /* light index of a light's field */
    int channel; /* component of a vector: 0..3 */
} sl_panel_sel;

/* Which cells the compare view shows (compare_cells.h). */
typedef enum sl_compare_set {
    SL_COMPARE_MODES = 0, /* every mode */
    SL_COMPARE_VIEWER,    /* the local viewer off and on */
    SL_COMPARE_NORMALIZE, /* the seven normalization cases of slides 43-45 */
    SL_COMPARE_SHADING,   /* slide 49: flat, Gouraud and Phong on the same sphere */
    SL_COMPARE_SET_COUNT
} sl_compare_set;

/* What the window shows over or around the picture.  The compare layout
 * is here too: it arranges the modes of one state, and r keeps it. */
typedef struct sl_overlays {
    bool hud;       /* the figures in the corner */
    bool help;      /* the key list */
    bool compare;   /* cells side by side: the compare set's */
    sl_compare_set compare_set; /* C cycles it */
    bool error_hud; /* the HUD adds the error figures against the reference */
    bool glcalls;   /* the panel of the frame's GL calls */
    bool gizmo;     /* the light gizmo over the picture */
    bool light_orbit; /* O: light 0 circles the sphere on a timer (the window's) */
    bool plate;     /* the material plate instead of the picture (plate.h) */
    sl_panel_sel panel; /* the panel's selected number (Tab), or kind 0 */
    int text_scale; /* HUD, help and panel text: 1-4 (--text-scale, >), 0 follows the
                       window's size (hud.h) */
    int exercise;   /* the exercise shown (exercise.h), 1-based; 0 none.  r keeps it: r
                       returns the picture to the exercise's start */
    int exercise_hints; /* its hints shown so far (H) */
} sl_overlays;

struct sl_tour;

/* Room for a composed key message: the HUD's line (SL_HUD_TEXT_MAX, 160)
 * and a little more, which the HUD wraps. */
#define SL_LAB_SAID_MAX 192
/* Key codes: printable ASCII and the special keys below, with room. */
#define SL_LAB_KEY_CODES 512

typedef struct sl_lab {
    sl_state s;        /* the picture */
    sl_state start;    /* what r returns to: the defaults with the flags' scene and path,
                          or the tour step last shown (tour.h) */
    sl_overlays ov;
    int max_depth;     /* what + may reach */
    const struct sl_tour *tour; /* what PgDn / PgUp walk (tour.h): loaded once by the
                                   front end (--tour), not owned here; NULL without one */
    const struct sl_exercises *exercises; /* what ',' '.' H walk (exercise.h): --exercise's,
                                             not owned here; NULL without one */
    char said[SL_LAB_SAID_MAX]; /* a key's message that names its values ("light 2: ..."):
                                   sl_action.message may point here until the next key */
    unsigned char told[SL_LAB_KEY_CODES / 8]; /* the unbound keys already named once */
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
    SL_KEY_PAGE_DOWN, /* the guided tour's next / previous step (<pgdn> <pgup>) */
    SL_KEY_PAGE_UP,
    SL_KEY_SHIFT_TAB, /* <s-tab>: the panel's previous number (Tab is 9: <tab>) */
    SL_KEY_CTRL_LEFT, /* Ctrl+arrows (and Shift+drag) turn the model by 1 degree */
    SL_KEY_CTRL_RIGHT, /* (<c-left> ... in --keys) */
    SL_KEY_CTRL_UP,
    SL_KEY_CTRL_DOWN,
};
#define SL_KEY_TAB 9

/* Steps of the light and material keys (lab_lights.c). */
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
    const char *message; /* for the HUD, or NULL; static storage or the lab's `said` */
} sl_action;

/* The state the lab starts in and r returns to, with the lecture scene. */
void sl_lab_init(sl_lab *lab);
/* Sets the scene shown and the one r returns to. */
void sl_lab_set_scene(sl_lab *lab, const sl_scene *scene);
/* Sets the draw path used now and after r. */
void sl_lab_set_path(sl_lab *lab, sl_draw_path path);
/* Brings an angle into [0, 360). */
float sl_wrap_degrees(float deg);

#endif
