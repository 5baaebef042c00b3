/* state.c - the lab's state (see state.h). */
#include "core/state/state.h"

#include <math.h>
#include <string.h>

void sl_lab_init(sl_lab *lab)
{
    memset(lab, 0, sizeof *lab);
    sl_state *s = &lab->s;
    s->mode = SL_MODE_FLAT;
    s->compared = SL_MODE_SUBDIVIDE;
    s->depth = SL_LAB_DEFAULT_DEPTH;
    s->path = SL_DRAW_DEFAULT;
    s->light_setup = -1;
    s->material = -1;
    sl_scene_preset("lecture", &s->scene);
    lab->start = lab->s;
    lab->max_depth = SL_LAB_MAX_DEPTH;
    lab->ov.hud = true;
}

void sl_lab_set_scene(sl_lab *lab, const sl_scene *scene)
{
    lab->s.scene = *scene;
    lab->start.scene = *scene;
}

void sl_lab_set_path(sl_lab *lab, sl_draw_path path)
{
    lab->s.path = path;
    lab->start.path = path;
}

float sl_wrap_degrees(float deg)
{
    if (!isfinite(deg))
        return 0.0f;
    float r = fmodf(deg, 360.0f);
    if (r < 0.0f)
        r += 360.0f;
    /* fmodf of a tiny negative number plus 360 rounds to 360 itself. */
    return r >= 360.0f ? 0.0f : r;
}

