/* mesh_draw.c - any mesh under the scene frame's state (see mesh_draw.h). */
#include "gl/mesh_draw.h"

#include <stdio.h>

#include "gl/render.h"

bool sl_render_mesh(const sl_frame *f, const sl_mesh *m, sl_gl_mesh *gl, int x, int y, int w,
                    int h, char *err, size_t errlen)
{
    if (!m || !m->positions || !m->normals || !m->indices) {
        snprintf(err, errlen, "sl_render_mesh: the mesh has no arrays");
        return false;
    }
    if (f->view != SL_VIEW_GEOMETRY) {
        snprintf(err, errlen, "sl_render_mesh draws geometry: expected a geometry frame");
        return false;
    }
    sl_render_begin(f, x, y, w, h);
    sl_gl_mesh_draw(gl, m, sl_render_path_for(f->path, m->triangle_count));
    sl_render_end();
    return true;
}
