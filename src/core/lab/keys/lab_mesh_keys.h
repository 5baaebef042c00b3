/*
 * lab_mesh_keys.h - the handlers of the keys that change how the sphere's
 * mesh is made (rows of lab.c's key table; mesh_variants.h builds them):
 *   V   the vertex normals: the mode's -> face -> average -> sphere
 *       (slides 46-47: averaging the faces' normals, against the exact
 *       sphere's and the faces' own)
 *   M   the midpoints: pushed onto the sphere -> left on the faces
 *       (slides 60-61: bisection alone keeps the solid's silhouette) ->
 *       adaptive: pushed, but split only where the picture's error is,
 *       for the view (mesh_adaptive.h: model only what the scene needs)
 *   S   the solid subdivided: icosahedron -> octahedron -> tetrahedron
 *       (why the lecture starts from the icosahedron)
 * Each says what it did, or why the picture cannot change (the reference
 * is the exact sphere, the fan has no mesh, depth 0 has no midpoints).
 */
#ifndef SHADING_LAB_MESH_KEYS_H
#define SHADING_LAB_MESH_KEYS_H

#include "core/state/state.h"

sl_action sl_key_normals(sl_lab *lab, int key);     /* V */
sl_action sl_key_subdivision(sl_lab *lab, int key); /* M */
sl_action sl_key_solid(sl_lab *lab, int key);       /* S */

#endif
