/*
 * mouse.h - what the mouse does, as keys (no GL, no GLUT).
 *
 * Every mouse action is a run of the key table's own keys, so that
 * shading-render --keys replays any state the mouse made:
 *   - left-drag turns the model: an arrow key per SL_MOUSE_TURN_PX pixels
 *     (5 degrees, so 1 degree per 2 pixels), right/left about y, down/up
 *     about x, as the arrows do;
 *   - Shift+left-drag turns it finely: a Ctrl+arrow key (1 degree) per
 *     SL_MOUSE_FINE_PX pixels;
 *   - right-drag moves light 0: a Shift+arrow key (0.25 units) per
 *     SL_MOUSE_LIGHT_PX pixels: in the view plane for a positional light,
 *     around the sphere for a directional one (its direction's x and y);
 *   - the wheel changes the depth: + away from the user, - toward;
 *   - middle-drag orbits the camera: a [ or ] (5 degrees of yaw) per
 *     SL_MOUSE_TURN_PX pixels across, a { or } (pitch) per as many down,
 *     so the picture follows the hand as with the left drag;
 * A drag keeps what is left under a step, so a drag of 27 pixels sends 2
 * keys and the next 3 pixels of the same drag the third.  Window
 * coordinates as GLUT gives them: y grows downward.
 */
#ifndef SHADING_MOUSE_H
#define SHADING_MOUSE_H

#include <stdbool.h>

#define SL_MOUSE_TURN_PX 10
#define SL_MOUSE_FINE_PX 10
#define SL_MOUSE_LIGHT_PX 10
/* Keys one motion event may send: a long jump is cut short rather than
 * flooding the handler (the rest of the step is kept). */
#define SL_MOUSE_MAX_KEYS 64

typedef enum sl_drag {
    SL_DRAG_NONE = 0,
    SL_DRAG_TURN,      /* left */
    SL_DRAG_TURN_FINE, /* Shift+left */
    SL_DRAG_LIGHT,     /* right */
    SL_DRAG_ORBIT,     /* middle: the camera's orbit keys */
} sl_drag;

typedef struct sl_mouse {
    sl_drag drag;
    int x, y;          /* the last position */
    int acc_x, acc_y;  /* pixels not yet sent as a key */
} sl_mouse;

/* A button went down at (x, y): the drag it starts. */
void sl_mouse_press(sl_mouse *m, sl_drag drag, int x, int y);
/* The pointer moved to (x, y) with the button held: writes the keys it
 * makes (at most max) and returns how many. */
int sl_mouse_move(sl_mouse *m, int x, int y, int *keys, int max);
void sl_mouse_release(sl_mouse *m);
/* One click of the wheel, up (+1, away from the user) or down (-1): the
 * key it sends. */
int sl_mouse_wheel_key(int direction);

#endif
