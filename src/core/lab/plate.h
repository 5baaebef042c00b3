/*
 * plate.h - the material plate: every material preset (materials.h) as a
 * labelled sphere in a grid, like the Red Book's teapots.c plate, lit by
 * the lab's current lights (no GL here: the layout and the pick;
 * plate_draw.h draws it).
 *
 * shading-render --materials -o plate.png draws it, P shows it in the
 * window, and a click on a sphere picks that material.  A pick is the t
 * key pressed until the material is the one clicked (sl_plate_choose), so
 * --keys replays it as that many t presses (sl_plate_choose_keys).
 *
 * Where the presets' names cannot all be whole in one grid (at 400x300,
 * 32 names of up to 15 characters), the plate takes pages, as the help
 * does: P shows the next page, and after the last one closes the plate.
 * The page is the window's, like the help's (lab_window.h), so --keys
 * replays P as the lab's toggle; shading-render draws page 1 and says so.
 */
#ifndef SHADING_PLATE_H
#define SHADING_PLATE_H

#include <stdbool.h>
#include <stddef.h>

#include "core/state/frame.h"
#include "core/state/state.h"

#define SL_PLATE_MAX 64
#define SL_PLATE_LABEL_MAX 32

/* One preset's cell, window pixels with the origin bottom-left. */
typedef struct sl_plate_cell {
    int x, y, w, h;    /* the cell */
    int sx, sy, ss;    /* the sphere's square viewport inside it */
    int lx, ly;        /* the label's baseline-left */
    char label[SL_PLATE_LABEL_MAX]; /* the preset's name, cut to the cell's width */
    int material;      /* the preset it shows (materials.h) */
} sl_plate_cell;

typedef struct sl_plate_layout {
    int w, h;              /* the drawable */
    int cols, rows;
    int char_w, line_h, descent; /* the label font's cell and baseline */
    int count;             /* the cells of this page */
    int page, pages;       /* this page, from 0, and how many the presets take */
    sl_plate_cell cells[SL_PLATE_MAX];
} sl_plate_layout;

/* Page `page` (from 0, clamped to the last) of the grid for a w x h
 * drawable, its bottom `bottom` rows left free (the window's HUD: see
 * SL_PLATE_HUD_LINES), and a label font of char_w x line_h cells (descent
 * rows below the baseline): the fewest pages on which every label is whole and every
 * sphere two label bands across, each page the column count with the
 * largest spheres; when even one preset a page cannot have that (a tiny
 * drawable), one page of the largest spheres with labels cut to their
 * cells. */
void sl_plate_layout_make(int w, int h, int bottom, int char_w, int line_h, int descent,
                          int page, sl_plate_layout *out);
/* The label font's cell at a text scale (sl_text_scale): the built-in
 * one (textbox.h: 8 x 13 pixels, 3 rows below the baseline) times the
 * scale, rounded up, so that at 1280x960 the names are the HUD's size
 * and not 13 pixels on a projector; at scale 1 the cell itself. */
void sl_plate_font(float scale, int *char_w, int *line_h, int *descent);
/* The HUD lines the window keeps below the plate's grid (the mode line,
 * the frame time and a key's message): at 400x300 they had only the gaps
 * between the spheres, and wrapped there a word a line. */
#define SL_PLATE_HUD_LINES 3
/* Those lines' rows at a text scale, the `bottom` the window passes to
 * sl_plate_layout_make when its HUD shows (textbox.h's metrics). */
int sl_plate_hud_rows(float scale);
/* "plate page 2/3: P next" ("P closes" on the last page) for page `page`
 * (from 0) of `pages`, what the window says of a plate in pages. */
void sl_plate_page_text(int page, int pages, char *buf, size_t len);
/* The preset whose cell holds window pixel (x, y) (origin bottom-left;
 * from GLUT's mouse y: h - 1 - y).  False between or outside cells. */
bool sl_plate_pick(const sl_plate_layout *l, int x, int y, int *material);

/* Picks preset i as the t key would: t pressed until the material is i
 * (at most once round the list).  Returns t's action. */
sl_action sl_plate_choose(sl_lab *lab, int material);
/* How many t presses sl_plate_choose(lab, i) makes, for --keys. */
int sl_plate_choose_keys(const sl_lab *lab, int material);

/* What cell `material` of the plate draws: the lab's scene with that
 * material, as a smooth sphere (subdivide, depth at least
 * SL_PLATE_MIN_DEPTH: flat 20-face icosahedra hid what a material does)
 * and lit by the highlight scene's light when no light of the scene has a
 * specular colour (under the lecture's, chrome and silver read as matte
 * grey).  scene is filled and the frame points at it. */
#define SL_PLATE_MIN_DEPTH 3
sl_frame sl_plate_frame(const sl_lab *lab, int material, sl_scene *scene);
/* True when the plate lights its spheres with the highlight scene's light. */
bool sl_plate_borrows_light(const sl_lab *lab);

/* P: shows or hides the plate (sl_overlays.plate). */
sl_action sl_key_plate(sl_lab *lab, int key);

#endif
