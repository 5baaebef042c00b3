/* draw_path.c - the draw paths' names (see draw_path.h). */
#include "core/geom/draw_path.h"

#include <string.h>

static const char *const draw_names[SL_DRAW_COUNT] = {"immediate", "dlist", "arrays", "vbo",
                                                       "auto"};

const char *sl_draw_name(sl_draw_path p)
{
    return p >= 0 && p < SL_DRAW_COUNT ? draw_names[p] : "?";
}

bool sl_draw_parse(const char *name, sl_draw_path *out)
{
    for (int i = 0; i < SL_DRAW_COUNT; i++) {
        if (strcmp(name, draw_names[i]) == 0) {
            *out = (sl_draw_path)i;
            return true;
        }
    }
    return false;
}
