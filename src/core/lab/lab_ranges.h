/*
 * lab_ranges.h - where the lab keeps a number that GL takes any value of:
 * the panel's keys and drags stop there (panel.h), and the grader fails
 * an allowed number set past it, which only a file edited by hand holds
 * (exercise_fields.h).  One table for both, so they cannot drift apart.
 */
#ifndef SHADING_LAB_RANGES_H
#define SHADING_LAB_RANGES_H

#include <stdbool.h>

/* The bounds for a panel kind (glcalls.h's sl_panel_kind) and channel: a
 * colour 0 to 1, a position -10 to 10 and its w 0 to 1, a spot direction
 * -10 to 10, an attenuation 0 to 10.  False for a number whose range is
 * GL's own (a cutoff, an exponent: the state file refuses it outside), an
 * angle, the depth, or no panel kind. */
bool sl_lab_number_bounds(int kind, int channel, double *lo, double *hi);

#endif
