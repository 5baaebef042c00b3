/*
 * scene.h - lights, material and light model as plain data (no GL).
 *
 * A scene holds exactly the state that glLightfv, glMaterialfv and
 * glLightModelfv take, with GL's own defaults where nothing is said, so
 * the renderer can hand it to GL field by field and the reference module
 * can evaluate the same numbers in double.  Colours are RGBA in [0,1] by
 * habit, though GL accepts any value; angles are degrees, as GL wants.
 */
#ifndef SHADING_SCENE_H
#define SHADING_SCENE_H

#include <stdbool.h>
#include <stddef.h>

/* GL guarantees at least 8 lights (GL_MAX_LIGHTS); the lab uses 8. */
#define SL_MAX_LIGHTS 8
#define SL_SCENE_NAME_MAX 64

typedef enum sl_color_material {
    SL_CM_OFF = 0,
    SL_CM_AMBIENT,
    SL_CM_DIFFUSE,
    SL_CM_AMBIENT_AND_DIFFUSE,
    SL_CM_SPECULAR,
    SL_CM_EMISSION,
} sl_color_material;

typedef enum sl_object {
    SL_OBJECT_SPHERE = 0, /* the icosahedron / subdivided sphere */
    SL_OBJECT_FAN,        /* slides 33-38: the colour-cycled fan, no lighting */
} sl_object;

typedef enum sl_normalize_mode {
    SL_NORMALIZE_OFF = 0, /* normals handed to GL as they are */
    SL_NORMALIZE_ON,      /* glEnable(GL_NORMALIZE) */
    SL_NORMALIZE_RESCALE, /* glEnable(GL_RESCALE_NORMAL): right for uniform scale only */
} sl_normalize_mode;

/* glShadeModel: normally the mode's (flat mode GL_FLAT, the others
 * GL_SMOOTH); a scene may fix it, for the fan of slides 33-38 and for
 * slide 59's sphere normals under GL_FLAT (the last vertex's normal). */
typedef enum sl_shade {
    SL_SHADE_FROM_MODE = 0,
    SL_SHADE_FLAT,
    SL_SHADE_SMOOTH,
} sl_shade;

/* True when a frame of this scene, in flat mode or not, uses GL_FLAT. */
#define SL_SHADE_IS_FLAT(scene, faceted)                                                 \
    ((scene)->shade == SL_SHADE_FLAT || ((scene)->shade == SL_SHADE_FROM_MODE && (faceted)))

/* Where glLightfv(GL_POSITION) is called (camera.h): before the camera
 * transform (eye: the light moves with the viewer), after it (world: fixed
 * in the scene, the default), or after the model's rotation (model: it
 * turns with the sphere).  Slides 3 and 20. */
typedef enum sl_light_frame {
    SL_LIGHT_FRAME_WORLD = 0,
    SL_LIGHT_FRAME_EYE,
    SL_LIGHT_FRAME_MODEL,
} sl_light_frame;

typedef struct sl_light {
    bool enabled;
    float ambient[4];
    float diffuse[4];
    float specular[4];
    float position[4];       /* in the light's frame (below): GL transforms it by the
                                modelview in force when it is set */
    sl_light_frame frame;
    float spot_direction[3];
    float spot_cutoff;       /* degrees, [0,90] or 180 (no spot) */
    float spot_exponent;     /* [0,128] */
    float attenuation[3];    /* constant, linear, quadratic; >= 0, not all 0 */
} sl_light;

typedef struct sl_material {
    float ambient[4];
    float diffuse[4];
    float specular[4];
    float emission[4];
    float shininess; /* [0,128] */
} sl_material;

typedef struct sl_scene {
    char name[SL_SCENE_NAME_MAX];
    bool lighting;               /* glEnable(GL_LIGHTING) */
    float model_ambient[4];      /* GL_LIGHT_MODEL_AMBIENT */
    bool local_viewer;           /* GL_LIGHT_MODEL_LOCAL_VIEWER */
    bool two_side;               /* GL_LIGHT_MODEL_TWO_SIDE */
    bool clip;                   /* glClipPlane(GL_CLIP_PLANE0) cuts the sphere open (the
                                    model's z > 0 half is removed), so its inside shows:
                                    lit with two_side, dark without */
    sl_color_material color_material;
    float color[4];              /* glColor4fv: used when color material is on or lighting off */
    sl_material material;        /* the front's, and the back's too unless back_own */
    bool back_own;               /* the back faces have a material of their own: back, set
                                    with GL_BACK (material with GL_FRONT); seen where back
                                    faces are lit, inside the cut-open sphere under
                                    two-sided lighting */
    sl_material back;
    sl_light lights[SL_MAX_LIGHTS];
    sl_object object;
    float scale[3];              /* model scale, for the normalization lesson */
    sl_normalize_mode normalize;
    sl_shade shade;              /* glShadeModel, or the mode's (the default) */
} sl_scene;

/* GL's initial state (OpenGL 2.1 tables 6.7-6.9), lighting on and every
 * light off: the base that presets and scene files build on. */
void sl_scene_gl_defaults(sl_scene *s);
/* GL's initial values of light i (light 0's diffuse and specular are white,
 * the others' black), enabled or not as GL starts: off. */
void sl_light_gl_defaults(sl_light *l, int index);
/* What kind of light GL makes of l: "directional" (w = 0, slides 22-23),
 * "spot" (a cutoff below 180, slide 24) or "point". */
const char *sl_light_kind(const sl_light *l);
/* True when every colour of l is zero: GL's lights 1-7 as they start
 * (slide 17), on or off they add nothing. */
bool sl_light_is_black(const sl_light *l);

/* Built-in presets, by name.  "lecture" is slides 66-67 exactly. */
int sl_scene_preset_count(void);
const char *sl_scene_preset_name(int i);
const char *sl_scene_preset_summary(int i);
bool sl_scene_preset(const char *name, sl_scene *out);
/* Writes a comma-separated list of the preset names into buf, for
 * messages, and returns buf. */
const char *sl_scene_preset_list(char *buf, size_t size);

/* Checks the values GL would reject (GL_INVALID_VALUE) or compute
 * nonsense from: cutoff outside [0,90] and not 180, exponent or shininess
 * outside [0,128], a negative attenuation factor, all three zero, a zero
 * spot direction, NaN or infinity anywhere.  The message names the light
 * and the field. */
bool sl_scene_validate(const sl_scene *s, char *err, size_t errlen);


#endif
