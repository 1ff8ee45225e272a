/* A look-at camera with a perspective projection; orbits its target under the mouse. */
#ifndef BL_CAMERA_H
#define BL_CAMERA_H

#include <cglm/cglm.h>

typedef struct bl_camera {
    vec3 eye, look, up;
    float fovy_degrees, aspect, near_plane, far_plane;
    mat4 view, projection, view_projection; /* derived by bl_camera_update */
} bl_camera;

void bl_camera_init(bl_camera *c, const float eye[3], const float look[3], float aspect);
void bl_camera_update(bl_camera *c);
/* Orbit around look: yaw and pitch in radians (pitch kept short of the poles), zoom as a factor. */
void bl_camera_orbit(bl_camera *c, float yaw, float pitch, float zoom);

#endif
