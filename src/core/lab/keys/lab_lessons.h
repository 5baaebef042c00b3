/*
 * lab_lessons.h - the handlers of the keys for the lecture's switches and
 * the camera (rows of lab.c's key table):
 *   v        orthographic / perspective camera (camera.h: glOrtho or
 *            glFrustum, the eye 6 units from the centre)
 *   [ ]      orbit the camera about y (yaw), { } about x (pitch)
 *   f        every light's frame: world -> eye -> model (slides 3, 20)
 *   i        GL_LIGHTING on / off (slide 18)
 *   j        select the next light; J switches the selected light on / off
 *   y Y      its spot cutoff up / down (slides 13-14, 24); 90 <-> 180 ends the cone
 *   u U      its spot exponent up / down
 *   b B      turn its spot direction about y
 *   k        its attenuation coefficients: the next of a few (slides 8-9)
 *   w        its w: point (1) <-> directional (0) (slides 22-23)
 *   E        the material's emission on / off
 *   W        the sphere cut open by a clip plane, then two-sided lighting
 *   O        light 0 in motion: it circles the sphere about the y axis on
 *            the window's timer, SL_LAB_ORBIT_DEG_PER_S whatever the frame
 *            rate (shading-render --light-angle A puts it at one angle)
 * Each keeps every value in GL's range and says in its message what it
 * did, or why the picture cannot change.
 */
#ifndef SHADING_LAB_LESSONS_H
#define SHADING_LAB_LESSONS_H

#include "core/state/state.h"

/* Degrees a camera key orbits, a spot key turns or widens. */
#define SL_LAB_ORBIT_STEP 5.0f
#define SL_LAB_CUTOFF_STEP 5.0f
#define SL_LAB_EXPONENT_STEP 8.0f
#define SL_LAB_SPOT_TURN_STEP 15.0f

sl_action sl_key_projection(sl_lab *lab, int key);   /* v */
sl_action sl_key_orbit(sl_lab *lab, int key);        /* [ ] { } */
sl_action sl_key_light_frame(sl_lab *lab, int key);  /* f */
sl_action sl_key_lighting(sl_lab *lab, int key);     /* i */
sl_action sl_key_select_light(sl_lab *lab, int key); /* j */
sl_action sl_key_toggle_light(sl_lab *lab, int key); /* J */
sl_action sl_key_spot_cutoff(sl_lab *lab, int key);  /* y Y */
sl_action sl_key_spot_exponent(sl_lab *lab, int key); /* u U */
sl_action sl_key_spot_turn(sl_lab *lab, int key);    /* b B */
sl_action sl_key_attenuation(sl_lab *lab, int key);  /* k */
sl_action sl_key_w(sl_lab *lab, int key);            /* w */
sl_action sl_key_emission(sl_lab *lab, int key);     /* E */
sl_action sl_key_cut_open(sl_lab *lab, int key);     /* W */
sl_action sl_key_back_material(sl_lab *lab, int key); /* K */
sl_action sl_key_light_orbit(sl_lab *lab, int key);  /* O */

/* Degrees a second light 0 circles while O is on: a turn in 12 s, slow
 * enough to watch Gouraud's highlight jump from vertex to vertex at a low
 * depth and glide when subdivided. */
#define SL_LAB_ORBIT_DEG_PER_S 30.0
/* Turns light 0's position (and spot direction) by degrees about the y
 * axis, in double, keeping w: a directional light turns its direction, a
 * point light circles the sphere's centre at its distance.  The angle a
 * frame turns is the time since the last one times the rate, so the speed
 * does not depend on the frame rate. */
void sl_lab_turn_light(sl_lab *lab, double degrees);

#endif
