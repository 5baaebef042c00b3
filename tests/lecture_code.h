/* lecture_code.h - the lecture's own program (slides 52-67), transcribed
 * so the tests can check that the lab draws what the slides draw. */
#ifndef LECTURE_CODE_H
#define LECTURE_CODE_H

enum { LECTURE_FLAT, LECTURE_INTERPOLATE, LECTURE_SUBDIVIDE };

/* Draws one frame in the current context, w x h, in the contract's view
 * with slides 66-67's lights.  printed_faces != 0 uses slide 53's face
 * table exactly as printed (face 2 = {4,9,5}, wound inward); 0 uses it
 * with that one face turned round. */
void lecture_display(int mode, int depth, float rot_x, float rot_y, int w, int h, int printed_faces);

#endif
