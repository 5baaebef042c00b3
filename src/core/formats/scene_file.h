/*
 * scene_file.h - scene files: the lights, material and model of scene.h
 * read from INI (no GL); state_file.h loads them with their [view].
 */
#ifndef SHADING_SCENE_FILE_H
#define SHADING_SCENE_FILE_H

#include <stdbool.h>
#include <stddef.h>
#include "core/scene/scene.h"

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

/* A scene file is a screenful of text; a megabyte is a mistake. */
#define SL_SCENE_FILE_MAX_BYTES (1u << 20)

/* A section whose keys another module reads: [view] is the lab's state
 * (state_file.c), which knows the scene, so the scene file cannot know it
 * in return.  key_count is at most 64. */
typedef struct sl_scene_section {
    const char *name; /* without brackets: "view" */
    int (*key_count)(void);
    const char *(*key_name)(int k);
    bool (*read)(int k, const char *value, void *ctx, char *why, size_t whylen);
    void *ctx;
} sl_scene_section;

/* Parses and validates a scene file's text; `file` names it in messages
 * and gives the scene its name.  `extra` (may be NULL) reads one more
 * section.  False (out untouched) on any error. */
bool sl_scene_file_parse(const char *file, const char *text, size_t len,
                         const sl_scene_section *extra, sl_scene *out, char *err, size_t errlen);


#endif
