/*
 * camera.h - the camera of docs/design.md's contract and the three frames a
 * light can be set in (no GL: plain matrices, so the renderer, the GL-call
 * text, the reference and the gizmo all use the same numbers).
 *
 * CONVENTIONS: right-handed, column-major 4x4 matrices (cglm's mat4, as
 * glLoadMatrixf wants), angles in degrees as glRotatef takes them.  The
 * camera sits at (0,0,6), looks at the origin with +y up, and orbits the
 * origin: its world position is Ry(yaw) Rx(-pitch) (0,0,6), so a positive
 * yaw swings it towards +x and a positive pitch lifts it above the sphere.
 * In GL calls the view is
 *     glLoadIdentity();                  <- eye-frame lights are set here
 *     glTranslatef(0, 0, -6);
 *     glRotatef(pitch, 1, 0, 0);
 *     glRotatef(yaw, 0, -1, 0);          <- world-frame lights here
 *     glRotatef(rot_x, 1, 0, 0);
 *     glRotatef(rot_y, 0, 1, 0);         <- model-frame lights here
 *     glScalef(sx, sy, sz);
 * Slides 3 and 20: "light positions will be transformed by the modelview
 * matrix": where glLightfv(GL_POSITION) stands in that list is the frame.
 */
#ifndef SHADING_CAMERA_H
#define SHADING_CAMERA_H

#include <cglm/cglm.h>
#include <stdbool.h>

#include "core/scene/scene.h"

#define SL_CAMERA_DISTANCE 6.0
#define SL_CAMERA_NEAR 1.0
#define SL_CAMERA_FAR 20.0
/* Half the height shown in the plane through the origin: +-1.5 (docs/design.md). */
#define SL_CAMERA_HALF_VIEW 1.5

typedef enum sl_projection {
    SL_PROJ_ORTHO = 0,   /* glOrtho: the lecture's view */
    SL_PROJ_PERSPECTIVE, /* glFrustum with fovy = 2 atan(1.5/6) = 28.07 degrees */
} sl_projection;

typedef struct sl_camera {
    sl_projection projection;
    float yaw, pitch; /* degrees, [0, 360) */
} sl_camera;

/* "ortho" / "perspective"; parse is false for anything else. */
const char *sl_projection_name(sl_projection p);
bool sl_projection_parse(const char *s, sl_projection *out);
/* "eye" / "world" / "model". */
const char *sl_light_frame_name(sl_light_frame f);
bool sl_light_frame_parse(const char *s, sl_light_frame *out);

/* The projection for a w x h viewport as six numbers (l, r, b, t, n, f)
 * for glOrtho or glFrustum.  The shorter side shows +-1.5 in the plane
 * through the origin in both projections: at the near plane that is
 * 1.5 * near / 6 for the frustum.  A zero size is taken as 1. */
void sl_camera_projection(const sl_camera *c, int w, int h, double out[6]);
/* World to eye: the camera transform above. */
void sl_camera_view(const sl_camera *c, mat4 view);
/* Model to world: the model's rotation and scale. */
void sl_camera_model(float rot_x, float rot_y, const float scale[3], mat4 model);
/* The matrix in force where a light of that frame is set (eye: identity,
 * world: view, model: view * rotation, without the scale: lights are set
 * before glScalef). */
void sl_camera_light_matrix(const sl_camera *c, float rot_x, float rot_y, sl_light_frame f,
                            mat4 out);
/* A light's position and spot direction in eye coordinates, as GL stores
 * them after glLightfv (position by the matrix, direction by its upper
 * 3x3: OpenGL 2.1 section 2.14.1). */
void sl_camera_light_eye(const sl_camera *c, float rot_x, float rot_y, const sl_light *l,
                         float position[4], float spot_direction[3]);
/* The light as the renderer draws it: its position and spot direction
 * after its frame's matrix, relative to the sphere's centre (which is at
 * (0,0,-6) in the eye frame whatever the orbit), along the eye frame's
 * axes.  So a model-frame light is turned by the model's rotation and the
 * orbit, a world light by the orbit, and an eye light stays where it is
 * relative to the viewer (6 units further from the sphere than the same
 * numbers in the world frame).  The gizmo and the overlays' keep-out read
 * this, not the scene's numbers. */
void sl_light_as_drawn(const sl_camera *c, float rot_x, float rot_y, const sl_light *l,
                       sl_light *out);
/* The camera's position in world coordinates. */
void sl_camera_eye_world(const sl_camera *c, vec3 out);
/* True at home: yaw and pitch 0 (either projection). */
bool sl_camera_at_home(const sl_camera *c);

#endif
