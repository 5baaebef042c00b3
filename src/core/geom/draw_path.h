/*
 * draw_path.h - how the geometry reaches GL, by name.  Plain data (no GL),
 * so the command line in the core can parse --draw; render.c draws them.
 */
#ifndef SHADING_DRAW_PATH_H
#define SHADING_DRAW_PATH_H

#include <stdbool.h>

/* How the geometry reaches GL.  All paths send the same vertices in the
 * same order, so they draw the same image
 * (render.draw_paths_draw_the_same_image checks it). */
typedef enum sl_draw_path {
    SL_DRAW_IMMEDIATE = 0, /* slides 62-65: glBegin, recursing every frame */
    SL_DRAW_DLIST,         /* the cached mesh compiled once into a display list */
    SL_DRAW_ARRAYS,        /* client vertex arrays, glDrawElements on shared vertices */
    SL_DRAW_VBO,           /* the same from buffer objects (GL 1.5) */
    SL_DRAW_AUTO,          /* one of the above, picked per depth by measurement
                              (render.c: sl_render_path) */
    SL_DRAW_COUNT
} sl_draw_path;

/* The default: the renderer picks the path per depth (a display list is
 * the cheapest to draw but slow to compile deep, where buffer objects
 * win the first frame after a depth change). */
#define SL_DRAW_DEFAULT SL_DRAW_AUTO

const char *sl_draw_name(sl_draw_path p);
bool sl_draw_parse(const char *name, sl_draw_path *out);

#endif
