/*
 * mode.h - the lab's view modes as one table (no GL).
 *
 * A mode is a row: its name (--mode, --stats, the HUD), the key that picks
 * it, its help text, and how it is drawn: as GL geometry (which mesh, which
 * normals) or computed per pixel (the reference and the error heat map).
 * Everything that lists or draws modes (the key handler, the help, the
 * compare view, sl_frame_for, --mode's parser and its messages) reads this
 * table, so adding a mode is an enum value and a row; a mode drawn in a new
 * way also needs its drawing function.
 */
#ifndef SHADING_MODE_H
#define SHADING_MODE_H

#include <stdbool.h>
#include <stddef.h>

/* Slide 68's three modes, then the two per-pixel views (slides 47-49),
 * then slide 49's faceted sphere: flat shading at subdivide's depth (last,
 * so the keys 1-6 follow the order). */
typedef enum sl_mode {
    SL_MODE_FLAT = 0,     /* the 20 faces, face normals, GL_FLAT */
    SL_MODE_INTERPOLATE,  /* the 20 faces, sphere normals, GL_SMOOTH (Gouraud) */
    SL_MODE_SUBDIVIDE,    /* bisected depth times onto the sphere, GL_SMOOTH */
    SL_MODE_REFERENCE,    /* the exact sphere lit per pixel (Phong, slide 48) */
    SL_MODE_ERROR,        /* |compared mode - reference| as a heat map */
    SL_MODE_FACETED,      /* subdivided as subdivide, face normals, GL_FLAT (slide 49) */
    SL_MODE_COUNT
} sl_mode;

/* How a mode's picture is made. */
typedef enum sl_frame_view {
    SL_VIEW_GEOMETRY = 0, /* the mesh through GL */
    SL_VIEW_REFERENCE,    /* the exact sphere lit per pixel (Phong) */
    SL_VIEW_ERROR,        /* heat map of |compared geometry - reference| */
} sl_frame_view;

typedef struct sl_mode_info {
    const char *name;   /* "flat": --mode, --stats, the HUD, the compare labels */
    int key;            /* the key that picks it: '1' ... */
    const char *help;   /* a few words for the help overlay and --help */
    sl_frame_view view;
    bool faceted;       /* geometry: face normals and GL_FLAT (slides 54-57) */
    bool subdivided;    /* geometry: bisected to the state's depth (slides 61-63) */
    bool not_compared;  /* left out of the compare view's modes set (compare_cells.h) */
} sl_mode_info;

/* The row of a mode (NULL outside [0, SL_MODE_COUNT)). */
const sl_mode_info *sl_mode_at(sl_mode m);
/* True for the modes drawn as GL geometry: the ones the error view can
 * compare. */
bool sl_mode_is_geometry(sl_mode m);
const char *sl_mode_name(sl_mode m);
/* false for an unknown name. */
bool sl_mode_parse(const char *name, sl_mode *out);
/* "flat, interpolate, subdivide, reference, error", for messages: written
 * into buf (SL_MODE_LIST_MAX bytes hold every name) and returned. */
#define SL_MODE_LIST_MAX 256
const char *sl_mode_list(char *buf, size_t size);
/* "flat, interpolate, subdivide or faceted": the geometry modes, the ones
 * the error view can measure, for messages (SL_MODE_LIST_MAX bytes). */
const char *sl_mode_geometry_list(char *buf, size_t size);
/* The mode a key picks; false when no mode has that key. */
bool sl_mode_for_key(int key, sl_mode *out);

#endif
