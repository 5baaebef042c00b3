/* mouse.c - the mouse as keys (see mouse.h). */
#include "core/lab/mouse.h"

#include "core/state/state.h"

void sl_mouse_press(sl_mouse *m, sl_drag drag, int x, int y)
{
    m->drag = drag;
    m->x = x;
    m->y = y;
    m->acc_x = m->acc_y = 0;
}

void sl_mouse_release(sl_mouse *m)
{
    m->drag = SL_DRAG_NONE;
    m->acc_x = m->acc_y = 0;
}

/* Takes whole steps out of *acc (toward zero), a key each. */
static int steps(int *acc, int step, int plus, int minus, int *keys, int n, int max)
{
    while (*acc >= step && n < max) {
        keys[n++] = plus;
        *acc -= step;
    }
    while (*acc <= -step && n < max) {
        keys[n++] = minus;
        *acc += step;
    }
    return n;
}

int sl_mouse_move(sl_mouse *m, int x, int y, int *keys, int max)
{
    if (m->drag == SL_DRAG_NONE)
        return 0;
    m->acc_x += x - m->x;
    m->acc_y += y - m->y;
    m->x = x;
    m->y = y;
    if (max > SL_MOUSE_MAX_KEYS)
        max = SL_MOUSE_MAX_KEYS;
    int n = 0;
    switch (m->drag) {
    case SL_DRAG_TURN:
        /* Right turns +y like the Right key; down turns +x like Down, so
         * the front of the sphere follows the pointer. */
        n = steps(&m->acc_x, SL_MOUSE_TURN_PX, SL_KEY_RIGHT, SL_KEY_LEFT, keys, n, max);
        n = steps(&m->acc_y, SL_MOUSE_TURN_PX, SL_KEY_DOWN, SL_KEY_UP, keys, n, max);
        break;
    case SL_DRAG_TURN_FINE:
        n = steps(&m->acc_x, SL_MOUSE_FINE_PX, SL_KEY_CTRL_RIGHT, SL_KEY_CTRL_LEFT, keys, n, max);
        n = steps(&m->acc_y, SL_MOUSE_FINE_PX, SL_KEY_CTRL_DOWN, SL_KEY_CTRL_UP, keys, n, max);
        break;
    case SL_DRAG_LIGHT:
        /* The window's y grows down, the eye's up: down is Shift+Down. */
        n = steps(&m->acc_x, SL_MOUSE_LIGHT_PX, SL_KEY_SHIFT_RIGHT, SL_KEY_SHIFT_LEFT, keys, n,
                  max);
        n = steps(&m->acc_y, SL_MOUSE_LIGHT_PX, SL_KEY_SHIFT_DOWN, SL_KEY_SHIFT_UP, keys, n,
                  max);
        break;
    case SL_DRAG_ORBIT:
        /* Grab the scene and turn it, as the left drag turns the model:
         * dragging right swings the camera towards -x ([), down lifts it
         * above the sphere (}), so the picture moves with the hand. */
        n = steps(&m->acc_x, SL_MOUSE_TURN_PX, '[', ']', keys, n, max);
        n = steps(&m->acc_y, SL_MOUSE_TURN_PX, '}', '{', keys, n, max);
        break;
    default:
        m->acc_x = m->acc_y = 0;
        break;
    }
    return n;
}

int sl_mouse_wheel_key(int direction)
{
    return direction > 0 ? '+' : '-';
}
