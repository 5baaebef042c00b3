/*
 * materials.h - named material presets: the lecture's and the classic
 * published tables (no GL).
 *
 * The stones, metals, plastics and rubbers come from two sources that
 * agree where they overlap.  The Red Book's teapots.c (the OpenGL
 * Programming Guide's example) draws 24 of them and gives shininess as a
 * fraction of 128 (shine * 128.0); the ten coloured plastics and rubbers
 * (cyan, green, red, white, yellow) are found there only.  McReynolds &
 * Blythe, "Advanced Graphics Programming Using OpenGL" (2005), and Nate
 * Robins' lightmaterial tutor give GL's shininess directly (brass
 * 27.8974, chrome 76.8) and add the polished metals and pewter.  Here
 * shininess is the GL value; each preset's source names where it is from.
 * Alpha is 1 everywhere: the lab draws opaque spheres, and a varying alpha
 * would change nothing on screen.
 */
#ifndef SHADING_MATERIALS_H
#define SHADING_MATERIALS_H

#include <stddef.h>

#include "core/scene/scene.h"

typedef struct sl_material_preset {
    const char *name;    /* lower case, words joined by '-': "polished-gold" */
    const char *source;  /* where the numbers come from, for --help and docs */
    sl_material material;
} sl_material_preset;

/* The presets in a fixed order: the lecture's first, then the table. */
int sl_material_count(void);
/* NULL when i is out of range. */
const sl_material_preset *sl_material_at(int i);
/* The index of a preset by name, or -1. */
int sl_material_find(const char *name);
/* Writes "name, name, ..." into buf (truncated to size) and returns buf. */
const char *sl_material_list(char *buf, size_t size);

#endif
