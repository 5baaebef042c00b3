/* camera.c - the contract's camera and light frames (see camera.h). */
#include "core/scene/camera.h"

#include <string.h>

static const char *const projections[] = {"ortho", "perspective"};
static const char *const frames[] = {"world", "eye", "model"};

const char *sl_projection_name(sl_projection p)
{
    return p == SL_PROJ_PERSPECTIVE ? projections[1] : projections[0];
}

bool sl_projection_parse(const char *s, sl_projection *out)
{
    for (int i = 0; i < 2; i++)
        if (strcmp(s, projections[i]) == 0) {
            *out = (sl_projection)i;
            return true;
        }
    return false;
}

const char *sl_light_frame_name(sl_light_frame f)
{
    return f >= 0 && f <= SL_LIGHT_FRAME_MODEL ? frames[f] : "?";
}

bool sl_light_frame_parse(const char *s, sl_light_frame *out)
{
    for (int i = 0; i <= SL_LIGHT_FRAME_MODEL; i++)
        if (strcmp(s, frames[i]) == 0) {
            *out = (sl_light_frame)i;
            return true;
        }
    return false;
}

void sl_camera_projection(const sl_camera *c, int w, int h, double out[6])
{
    if (h < 1)
        h = 1;
    if (w < 1)
        w = 1;
    double a = (double)w / (double)h;
    double half = SL_CAMERA_HALF_VIEW;
    if (c && c->projection == SL_PROJ_PERSPECTIVE)
        half *= SL_CAMERA_NEAR / SL_CAMERA_DISTANCE; /* similar triangles to the near plane */
    double sx = half, sy = half;
    if (w >= h)
        sx = half * a;
    else
        sy = half / a;
    out[0] = -sx;
    out[1] = sx;
    out[2] = -sy;
    out[3] = sy;
    out[4] = SL_CAMERA_NEAR;
    out[5] = SL_CAMERA_FAR;
}

void sl_camera_view(const sl_camera *c, mat4 view)
{
    glm_mat4_identity(view);
    glm_translate(view, (vec3){0.0f, 0.0f, -(float)SL_CAMERA_DISTANCE});
    glm_rotate(view, glm_rad(c->pitch), (vec3){1.0f, 0.0f, 0.0f});
    glm_rotate(view, glm_rad(-c->yaw), (vec3){0.0f, 1.0f, 0.0f});
}

void sl_camera_model(float rot_x, float rot_y, const float scale[3], mat4 model)
{
    glm_mat4_identity(model);
    glm_rotate(model, glm_rad(rot_x), (vec3){1.0f, 0.0f, 0.0f});
    glm_rotate(model, glm_rad(rot_y), (vec3){0.0f, 1.0f, 0.0f});
    if (scale)
        glm_scale(model, (vec3){scale[0], scale[1], scale[2]});
}

void sl_camera_light_matrix(const sl_camera *c, float rot_x, float rot_y, sl_light_frame f,
                            mat4 out)
{
    glm_mat4_identity(out);
    if (f == SL_LIGHT_FRAME_EYE)
        return;
    sl_camera_view(c, out);
    if (f == SL_LIGHT_FRAME_MODEL) {
        mat4 m;
        sl_camera_model(rot_x, rot_y, NULL, m);
        glm_mat4_mul(out, m, out);
    }
}

void sl_camera_light_eye(const sl_camera *c, float rot_x, float rot_y, const sl_light *l,
                         float position[4], float spot_direction[3])
{
    mat4 m;
    sl_camera_light_matrix(c, rot_x, rot_y, l->frame, m);
    vec4 p = {l->position[0], l->position[1], l->position[2], l->position[3]};
    vec4 e;
    glm_mat4_mulv(m, p, e);
    memcpy(position, e, 4 * sizeof(float));
    mat3 r;
    glm_mat4_pick3(m, r);
    vec3 d = {l->spot_direction[0], l->spot_direction[1], l->spot_direction[2]}, ed;
    glm_mat3_mulv(r, d, ed);
    memcpy(spot_direction, ed, 3 * sizeof(float));
}

void sl_light_as_drawn(const sl_camera *c, float rot_x, float rot_y, const sl_light *l,
                       sl_light *out)
{
    *out = *l;
    sl_camera_light_eye(c, rot_x, rot_y, l, out->position, out->spot_direction);
    /* The view's push back to z = -6 undone: relative to the centre. */
    out->position[2] += (float)SL_CAMERA_DISTANCE * out->position[3];
    out->frame = SL_LIGHT_FRAME_EYE;
}

void sl_camera_eye_world(const sl_camera *c, vec3 out)
{
    mat4 m;
    glm_mat4_identity(m);
    glm_rotate(m, glm_rad(c->yaw), (vec3){0.0f, 1.0f, 0.0f});
    glm_rotate(m, glm_rad(-c->pitch), (vec3){1.0f, 0.0f, 0.0f});
    vec4 home = {0.0f, 0.0f, (float)SL_CAMERA_DISTANCE, 1.0f}, e;
    glm_mat4_mulv(m, home, e);
    glm_vec3_copy(e, out);
}

bool sl_camera_at_home(const sl_camera *c)
{
    return c->yaw == 0.0f && c->pitch == 0.0f;
}
