/* mode.c - the table of view modes (see mode.h). */
#include "core/state/mode.h"

#include <stdio.h>
#include <string.h>

#include "core/math/parse.h"

static const sl_mode_info modes[SL_MODE_COUNT] = {
    [SL_MODE_FLAT] = {"flat", '1', "flat: face normals", SL_VIEW_GEOMETRY, true, false},
    [SL_MODE_INTERPOLATE] = {"interpolate", '2', "interpolate: Gouraud", SL_VIEW_GEOMETRY, false,
                             false},
    [SL_MODE_SUBDIVIDE] = {"subdivide", '3', "subdivide: depth d", SL_VIEW_GEOMETRY, false, true},
    [SL_MODE_REFERENCE] = {"reference", '4', "reference: per-pixel Phong", SL_VIEW_REFERENCE,
                           false, false},
    [SL_MODE_ERROR] = {"error", '5', "error: heat map vs Phong", SL_VIEW_ERROR, false,
                       false},
    /* Not a cell of the compare view's modes set: a sixth cell fills the
     * 2x3 grid, and at 300x300 no room is left for the HUD's first line
     * (hud.the_hud_shows_at_every_size); its cell is the compare view's
     * to place. */
    [SL_MODE_FACETED] = {"faceted", '6', "faceted: flat at depth d", SL_VIEW_GEOMETRY, true,
                         true, true},
};

const sl_mode_info *sl_mode_at(sl_mode m)
{
    return m >= 0 && m < SL_MODE_COUNT ? &modes[m] : NULL;
}

bool sl_mode_is_geometry(sl_mode m)
{
    const sl_mode_info *i = sl_mode_at(m);
    return i && i->view == SL_VIEW_GEOMETRY;
}

const char *sl_mode_name(sl_mode m)
{
    const sl_mode_info *i = sl_mode_at(m);
    return i ? i->name : "?";
}

bool sl_mode_parse(const char *name, sl_mode *out)
{
    for (int i = 0; i < SL_MODE_COUNT; i++) {
        if (strcmp(name, modes[i].name) == 0) {
            *out = (sl_mode)i;
            return true;
        }
    }
    return false;
}

static const char *mode_name(int i)
{
    return modes[i].name;
}

const char *sl_mode_list(char *buf, size_t size)
{
    return sl_list_names(buf, size, SL_MODE_COUNT, mode_name);
}

const char *sl_mode_geometry_list(char *buf, size_t size)
{
    int n = 0, k = 0;
    for (int i = 0; i < SL_MODE_COUNT; i++)
        n += sl_mode_is_geometry((sl_mode)i);
    size_t len = 0;
    if (size)
        buf[0] = '\0';
    for (int i = 0; i < SL_MODE_COUNT && len < size; i++) {
        if (!sl_mode_is_geometry((sl_mode)i))
            continue;
        const char *sep = k == 0 ? "" : k == n - 1 ? " or " : ", ";
        len += (size_t)snprintf(buf + len, size - len, "%s%s", sep, modes[i].name);
        k++;
    }
    return buf;
}

bool sl_mode_for_key(int key, sl_mode *out)
{
    for (int i = 0; i < SL_MODE_COUNT; i++) {
        if (modes[i].key == key) {
            *out = (sl_mode)i;
            return true;
        }
    }
    return false;
}
