/*
 * provoking.h - the colour GL gives a flat triangle: the lighting equation
 * (reference.h) at its provoking vertex, the last one (GL 2.1, 2.14.7).
 * For the browser, whose WebGL has no flat interpolation: its executor
 * draws each triangle of a GL_FLAT frame in this colour, unlit
 * (calls_run.h), so the picture is GL's.
 */
#ifndef SHADING_PROVOKING_H
#define SHADING_PROVOKING_H

#include "core/geom/mesh.h"
#include "core/state/frame.h"

/* Into rgba (4 floats per triangle of m) the colour each triangle of m
 * takes under f's lit scene, camera and rotation: its last vertex's
 * position and normal lit as GL lights them (with Mesa's departures, the
 * picture the page is held to), front or back by the triangle's winding
 * seen from the eye. */
void sl_provoking_colors(const sl_frame *f, const sl_mesh *m, float *rgba);

#endif
