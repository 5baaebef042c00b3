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
    sl_material material;        /* front (and back: the lab sets GL_FRONT_AND_BACK) */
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

/* Resolves --scene: a preset name, or else a scene file path.  The file
 * is parsed and validated before anything is drawn. */
bool sl_scene_resolve(const char *name_or_path, sl_scene *out, char *err, size_t errlen);

/* Scene files (scene_file.c, parsed with libinih): INI with sections
 * [model], [material] and [light0] .. [light7]; a light section that is
 * present turns that light on, a key left out keeps GL's default.  Keys:
 *   [model]     ambient (r g b a), local_viewer, two_side (true/false),
 *               color_material (off ambient diffuse ambient_and_diffuse
 *               specular emission), color (r g b a, the glColor),
 *               lighting (true/false), object (sphere fan),
 *               scale (x y z), normalize (off normalize rescale),
 *               shade (mode flat smooth), clip (true/false: the sphere cut
 *               open by a clip plane)
 *   [material]  preset (a name of materials.h, first), ambient, diffuse,
 *               specular, emission (r g b a), shininess (0-128)
 *   [lightN]    position (x y z w), ambient, diffuse, specular (r g b a),
 *               spot_direction (x y z), spot_cutoff (0-90 or 180),
 *               spot_exponent (0-128), attenuation (constant linear
 *               quadratic), light_frame (world eye model: where the
 *               position is set, camera.h), enabled (true/false, default
 *               true: a saved state keeps a light that is off but holds
 *               values of its own)
 *   [view]      the lab's state beyond the scene, as a saved state
 *               (state_file.h) writes it: name (the scene's name), mode
 *               (--mode's names), compared (flat interpolate subdivide),
 *               depth (0 to SL_MESH_MAX_DEPTH), rotate (X Y degrees),
 *               polygon (fill line), draw (immediate dlist arrays vbo),
 *               camera (ortho perspective), orbit (YAW PITCH degrees),
 *               light_setup and material (the l and t cycles' positions:
 *               a preset name or none), norm_case (o's case), light_sel
 *               (j's light), compare, gizmo, plate (true/false: what
 *               shows in the image), compare_set (C's cells), exercise
 *               (the id of the exercise the state answers), size (W H
 *               pixels).  --scene applies
 *               it where it stands among the flags: flags after it
 *               override the file.
 * ';' and '#' start comments.  Every value is checked as it is read; the
 * one-line message reads "FILE:LINE: [section] key 'k' = v: expected ...".
 * False (out untouched) on any error. */
bool sl_scene_load_file(const char *path, sl_scene *out, char *err, size_t errlen);
/* The same from text in memory; `file` names it in messages. */
bool sl_scene_load_text(const char *file, const char *text, size_t len, sl_scene *out, char *err,
                        size_t errlen);
/* The same two, also returning what the file's [view] section says
 * (state_file.h; view may be NULL, untouched on any error).  The scene
 * functions above read [view] too, check it and keep only its name. */
struct sl_view;
bool sl_scene_load_file_view(const char *path, sl_scene *out, struct sl_view *view, char *err,
                             size_t errlen);
bool sl_scene_load_text_view(const char *file, const char *text, size_t len, sl_scene *out,
                             struct sl_view *view, char *err, size_t errlen);
/* sl_scene_resolve with the file's [view] (cleared for a preset). */
bool sl_scene_resolve_view(const char *name_or_path, sl_scene *out, struct sl_view *view,
                           char *err, size_t errlen);
/* Reads exactly n finite numbers (within float range) separated by blanks
 * or commas, as every numeric key does; false with a reason that names
 * the bad token and says "expected n numbers (what)". */
bool sl_scene_parse_numbers(const char *value, float *out, int n, const char *what, char *why,
                            size_t whylen);

#endif
