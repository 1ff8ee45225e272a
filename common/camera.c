#include "camera.h"

#include <math.h>

void bl_camera_init(bl_camera *c, const float eye[3], const float look[3], float aspect)
{
    glm_vec3_copy((float *)eye, c->eye);
    glm_vec3_copy((float *)look, c->look);
    glm_vec3_copy((vec3){0, 1, 0}, c->up);
    c->fovy_degrees = 60.0f;
    c->aspect = aspect;
    c->near_plane = 0.05f;
    c->far_plane = 60.0f;
    bl_camera_update(c);
}

void bl_camera_update(bl_camera *c)
{
    vec3 dir;
    glm_vec3_sub(c->look, c->eye, dir);
    /* Looking straight up or down: any up vector not parallel to the view will do. */
    vec3 up = {0, 1, 0};
    if (glm_vec3_norm(dir) > 0 && fabsf(glm_vec3_dot(dir, up)) > 0.9999f * glm_vec3_norm(dir))
        glm_vec3_copy((vec3){0, 0, -1}, up);
    glm_vec3_copy(up, c->up);
    glm_lookat(c->eye, c->look, c->up, c->view);
    glm_perspective(glm_rad(c->fovy_degrees), c->aspect, c->near_plane, c->far_plane, c->projection);
    glm_mat4_mul(c->projection, c->view, c->view_projection);
}

void bl_camera_orbit(bl_camera *c, float yaw, float pitch, float zoom)
{
    vec3 offset;
    glm_vec3_sub(c->eye, c->look, offset);
    float r = glm_vec3_norm(offset) * zoom;
    if (r < 0.1f)
        r = 0.1f;
    float az = atan2f(offset[0], offset[2]) - yaw;
    float el = asinf(glm_clamp(offset[1] / glm_vec3_norm(offset), -1.0f, 1.0f)) + pitch;
    el = glm_clamp(el, -1.5f, 1.5f);
    c->eye[0] = c->look[0] + r * cosf(el) * sinf(az);
    c->eye[1] = c->look[1] + r * sinf(el);
    c->eye[2] = c->look[2] + r * cosf(el) * cosf(az);
    bl_camera_update(c);
}
