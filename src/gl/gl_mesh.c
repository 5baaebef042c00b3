/* gl_mesh.c - a mesh's GL copy along each draw path (see gl_mesh.h). */
#include "gl/gl_mesh.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <stdint.h>
#include <string.h>

#include "gl/gl_entry.h"

_Static_assert(sizeof(GLuint) == sizeof(unsigned int), "sl_gl_mesh keeps GLuint as unsigned int");
_Static_assert(sizeof(GLsizei) == sizeof(int), "sl_gl_mesh keeps GLsizei as int");

/* The cached mesh's vertices in index order, one glNormal + glVertex each:
 * what the display list records, and the immediate path of a given mesh. */
static void emit_mesh(const sl_mesh *m)
{
    glBegin(GL_TRIANGLES);
    for (size_t i = 0; i < (size_t)m->triangle_count * 3; i++) {
        size_t v = 3 * (size_t)m->indices[i];
        glNormal3fv(&m->normals[v]);
        glVertex3fv(&m->positions[v]);
    }
    glEnd();
}

static void draw_arrays(const sl_mesh *m)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m->positions);
    glNormalPointer(GL_FLOAT, 0, m->normals);
    glDrawElements(GL_TRIANGLES, (GLsizei)(m->triangle_count * 3), GL_UNSIGNED_INT, m->indices);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void upload_vbo(sl_gl_mesh *g, const sl_mesh *m)
{
    ptrdiff_t vbytes = (ptrdiff_t)m->vertex_count * 3 * (ptrdiff_t)sizeof(float);
    sl_gl_gen_buffers(1, &g->vbo[0]);
    sl_gl_bind_buffer(GL_ARRAY_BUFFER, g->vbo[0]);
    sl_gl_buffer_data(GL_ARRAY_BUFFER, vbytes, m->positions, GL_STATIC_DRAW);
    /* A smooth sphere's normals are its positions (mesh.h): one buffer. */
    if (m->normals != m->positions) {
        sl_gl_gen_buffers(1, &g->vbo[1]);
        sl_gl_bind_buffer(GL_ARRAY_BUFFER, g->vbo[1]);
        sl_gl_buffer_data(GL_ARRAY_BUFFER, vbytes, m->normals, GL_STATIC_DRAW);
    }
    sl_gl_gen_buffers(1, &g->vbo[2]);
    sl_gl_bind_buffer(GL_ELEMENT_ARRAY_BUFFER, g->vbo[2]);
    sl_gl_buffer_data(GL_ELEMENT_ARRAY_BUFFER,
                 (ptrdiff_t)m->triangle_count * 3 * (ptrdiff_t)sizeof(uint32_t), m->indices,
                 GL_STATIC_DRAW);
    sl_gl_bind_buffer(GL_ARRAY_BUFFER, 0);
    sl_gl_bind_buffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    g->index_count = (GLsizei)(m->triangle_count * 3);
}

static void draw_vbo(const sl_gl_mesh *g)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    sl_gl_bind_buffer(GL_ARRAY_BUFFER, g->vbo[0]);
    glVertexPointer(3, GL_FLOAT, 0, NULL);
    if (g->vbo[1])
        sl_gl_bind_buffer(GL_ARRAY_BUFFER, g->vbo[1]);
    glNormalPointer(GL_FLOAT, 0, NULL);
    sl_gl_bind_buffer(GL_ELEMENT_ARRAY_BUFFER, g->vbo[2]);
    glDrawElements(GL_TRIANGLES, g->index_count, GL_UNSIGNED_INT, NULL);
    sl_gl_bind_buffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    sl_gl_bind_buffer(GL_ARRAY_BUFFER, 0);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

bool sl_gl_mesh_draw_compiled(const sl_gl_mesh *g, sl_draw_path path)
{
    if (path == SL_DRAW_DLIST && g->list) {
        glCallList(g->list);
        return true;
    }
    if (path == SL_DRAW_VBO && g->vbo[0]) {
        draw_vbo(g);
        return true;
    }
    return false;
}

void sl_gl_mesh_draw(sl_gl_mesh *g, const sl_mesh *m, sl_draw_path path)
{
    switch (path) {
    case SL_DRAW_DLIST:
        if (!g->list) {
            g->list = glGenLists(1);
            glNewList(g->list, GL_COMPILE);
            emit_mesh(m);
            glEndList();
        }
        glCallList(g->list);
        break;
    case SL_DRAW_VBO:
        /* A driver without buffer objects (gl_entry.h): the same arrays
         * from client memory, the same picture. */
        if (!sl_gl_has_buffers()) {
            draw_arrays(m);
            break;
        }
        if (!g->vbo[0])
            upload_vbo(g, m);
        draw_vbo(g);
        break;
    case SL_DRAW_IMMEDIATE:
        emit_mesh(m);
        break;
    default:
        draw_arrays(m);
        break;
    }
}

void sl_gl_mesh_release(sl_gl_mesh *g)
{
    if (g->list)
        glDeleteLists(g->list, 1);
    for (int i = 0; i < 3; i++)
        if (g->vbo[i])
            sl_gl_delete_buffers(1, &g->vbo[i]);
    memset(g, 0, sizeof *g);
}
