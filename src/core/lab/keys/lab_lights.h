/*
 * lab_lights.h - the handlers of the light and material keys (rows of
 * lab.c's key table): l / L cycle the light set-ups (one per light type),
 * t / T the material presets, a/A d/D x/X raise / lower light 0's ambient,
 * diffuse and specular (a/A the global ambient when light 0 is off), n / N
 * the shininess, F switches GL_LIGHT_MODEL_LOCAL_VIEWER (slide 7's v),
 * Shift+arrows move light 0, o cycles the normalization lesson.  Every value stays within GL's valid range, so no key sequence
 * reaches a state sl_scene_validate refuses.
 */
#ifndef SHADING_LAB_LIGHTS_H
#define SHADING_LAB_LIGHTS_H

#include "core/state/state.h"

sl_action sl_key_light_setup(sl_lab *lab, int key);   /* l L */
sl_action sl_key_material(sl_lab *lab, int key);      /* t T */
sl_action sl_key_ambient(sl_lab *lab, int key);       /* a A */
sl_action sl_key_diffuse_specular(sl_lab *lab, int key); /* d D x X */
sl_action sl_key_shininess(sl_lab *lab, int key);     /* n N */
sl_action sl_key_local_viewer(sl_lab *lab, int key);  /* F */
sl_action sl_key_move_light(sl_lab *lab, int key);    /* Shift+arrows */
sl_action sl_key_normalization(sl_lab *lab, int key); /* o */

/* The light set-ups l / L walk, by index (sl_state.light_setup): the
 * preset each one loads, NULL past the last (saved states name them). */
const char *sl_light_setup_name(int i);
/* Why the scene can show no highlight, with what would give it one, or
 * NULL when it can: the specular term is k_s L_s (n.h)^s (slide 19), zero
 * when the material's specular or every lit light's is.  The lecture's
 * scene has both at 0 (slides 66-67). */
const char *sl_no_specular(const sl_scene *s);
/* True when a light that is on has a specular colour (L_s of slide 19). */
bool sl_lights_have_specular(const sl_scene *s);
/* How many cases o walks (sl_state.norm_case is 0 to this - 1). */
int sl_norm_case_count(void);

#endif
