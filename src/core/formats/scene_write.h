/*
 * scene_write.h - a scene as the sections of a scene file ([model],
 * [material], [back_material] when the back faces have their own, a
 * [lightN] per light that is on or holds values of its own), every key
 * written, GL's defaults too, every float the shortest decimal that reads
 * back as the same float (decimal.h): scene_file.c reads it back bit for
 * bit.  The state file (state_file.h) writes [view] before it.
 */
#ifndef SHADING_SCENE_WRITE_H
#define SHADING_SCENE_WRITE_H

#include "core/codegen/glcalls.h"
#include "core/scene/scene.h"

/* Appends the scene's sections to b (its failed flag says when memory ran out). */
void sl_scene_write(sl_text_buf *b, const sl_scene *s);

#endif
