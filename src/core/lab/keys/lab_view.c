/* lab_view.c - the window's own keys and --depth auto's following (see lab_view.h). */
#include "core/lab/keys/lab_view.h"

#include <stdio.h>
#include <string.h>

#include "core/geom/mesh.h"

static sl_action redraw(const char *message)
{
    sl_action a = {SL_ACT_REDRAW, message};
    return a;
}

sl_action sl_key_text_scale(sl_lab *lab, int key)
{
    (void)key;
    static const char *const said[SL_TEXT_SCALE_STEPS] = {
        "text scale: follows the window's size", "text scale 1 (--text-scale 1)",
        "text scale 2 (--text-scale 2)", "text scale 3 (--text-scale 3)",
        "text scale 4 (--text-scale 4)",
    };
    int *t = &lab->ov.text_scale;
    *t = *t < 0 || *t >= SL_TEXT_SCALE_STEPS - 1 ? 0 : *t + 1;
    return redraw(said[*t]);
}

sl_action sl_key_turn_fine(sl_lab *lab, int key)
{
    sl_state *s = &lab->s;
    switch (key) {
    case SL_KEY_CTRL_RIGHT: s->rot_y = sl_wrap_degrees(s->rot_y + SL_LAB_FINE_STEP); break;
    case SL_KEY_CTRL_LEFT: s->rot_y = sl_wrap_degrees(s->rot_y - SL_LAB_FINE_STEP); break;
    case SL_KEY_CTRL_DOWN: s->rot_x = sl_wrap_degrees(s->rot_x + SL_LAB_FINE_STEP); break;
    default: s->rot_x = sl_wrap_degrees(s->rot_x - SL_LAB_FINE_STEP); break;
    }
    return redraw(NULL);
}

bool sl_depth_follow_update(sl_depth_follow *f, sl_lab *lab, int key, int w, int h)
{
    if (key == 'r')
        f->on = f->start_on;
    else if (key == '+' || key == '=' || key == '-') {
        if (f->on)
            snprintf(f->reason, sizeof f->reason, "depth %d: + and - (auto off until r)",
                     lab->s.depth);
        f->on = false;
    }
    if (!f->on)
        return false;
    sl_depth_choice dc;
    sl_depth_auto(w, h, &lab->s.scene, SL_MESH_MAX_DEPTH, &dc);
    snprintf(f->reason, sizeof f->reason, "depth %d, %s", dc.depth, dc.reason);
    if (dc.depth > lab->max_depth)
        lab->max_depth = dc.depth;
    if (dc.depth == lab->s.depth)
        return false;
    lab->s.depth = dc.depth;
    return true;
}
