#include "lobes.h"

#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lightmap.h"
#include "shader.h"
#include "texture.h"
#include "lobes_shaders.h"

void lobes_vertex_light(const float position[3], const float normal[3], const float light[3], float out[3])
{
    static const float ambient = 0.15f, colour[3] = {1.0f, 0.93f, 0.82f}; /* a warm lamp */
    vec3 to_light;
    glm_vec3_sub((float *)light, (float *)position, to_light);
    float d2 = glm_vec3_norm2(to_light), d = sqrtf(d2);
    float lambert = d > 0 ? glm_max(0.0f, glm_vec3_dot((float *)normal, to_light) / d) : 0.0f;
    float diffuse = 0.9f * lambert * 2.0f / (1.0f + 0.12f * d2);
    for (int k = 0; k < 3; k++)
        out[k] = ambient + colour[k] * glm_min(diffuse, 0.9f);
}

void lobes_light_position(double t, float out[3])
{
    out[0] = (float)(2.6 * cos(0.5 * t));
    out[1] = 2.3f;
    out[2] = (float)(2.6 * sin(0.5 * t));
}

const char *const lobes_portion_names[LOBE_PORTIONS] = {"floor", "ceiling", "side walls", "back wall", "picture"};

double lobes_portion_fade(int portion, double t)
{
    return 0.5 + 0.5 * sin(2 * GLM_PI * t / 4.0 + 2 * GLM_PI * portion / LOBE_PORTIONS);
}

void lobes_portion_colour(int portion, double t, float gain, float out[3])
{
    static const float hue[LOBE_PORTIONS][3] = {
        {1.0f, 0.75f, 0.35f}, /* floor: amber */
        {0.5f, 0.7f, 1.0f},   /* ceiling: sky */
        {0.4f, 1.0f, 0.6f},   /* side walls: green */
        {1.0f, 0.45f, 0.6f},  /* back wall: rose */
        {1.0f, 1.0f, 1.0f},   /* the picture: white */
    };
    double fade = lobes_portion_fade(portion, t);
    for (int k = 0; k < 3; k++)
        out[k] = gain * hue[portion][k] * (float)fade;
}

/* A small integer hash (splitmix32's finaliser) as a fixed pseudo-random sequence in [0, 1). */
static float hash01(uint32_t x)
{
    x += 0x9e3779b9u;
    x = (x ^ (x >> 16)) * 0x85ebca6bu;
    x = (x ^ (x >> 13)) * 0xc2b2ae35u;
    x ^= x >> 16;
    return (float)(x >> 8) / 16777216.0f;
}

float lobes_texel(int surface, int count, const float p[3], const float n[3])
{
    (void)n;
    lightmap_surface s;
    lightmap_room_surface(surface, &s);
    float sum = 0.0f;
    for (int i = 0; i < count; i++) {
        uint32_t seed = (uint32_t)(surface * 1000 + i) * 4u;
        float centre[3];
        lightmap_surface_point(&s, 0.1f + 0.8f * hash01(seed), 0.15f + 0.7f * hash01(seed + 1), centre);
        float radius = 0.35f + 0.5f * hash01(seed + 2), amplitude = 0.55f + 0.45f * hash01(seed + 3);
        float d2 = glm_vec3_distance2((float *)p, centre);
        sum += amplitude * expf(-d2 / (radius * radius));
    }
    return sum;
}

static const int portion_parts[LOBE_PORTIONS] = {BL_ROOM_FLOOR, BL_ROOM_CEILING, BL_ROOM_SIDE_WALLS, BL_ROOM_BACK_WALL,
                                                 BL_ROOM_OPENING};

static float bake_texel(int surface, const float p[3], const float n[3], void *user)
{
    return lobes_texel(surface, *(const int *)user, p, n);
}

bool lobes_init(lobes *l, const bl_room *room, int count, int size)
{
    memset(l, 0, sizeof *l);
    l->room = room;
    for (int k = 0; k < LOBE_PORTIONS; k++) {
        /* The lobe geometry is the base geometry itself, so the per-vertex light is the same
         * in one pass or two: what the portions add is their colour. */
        l->data[k] = bl_mesh_copy(&room->data[portion_parts[k]]);
        if (!l->data[k].vertex_count)
            return false;
        l->mesh[k] = bl_mesh_upload(&l->data[k], true);
    }
    float *values = lightmap_bake(size, bake_texel, &count);
    if (!values)
        return false;
    l->texture8 = bl_texture_array_gray(size, size, LIGHTMAP_SURFACES, values, GL_R8);
    l->texture_float = bl_texture_array_gray(size, size, LIGHTMAP_SURFACES, values, GL_R32F);
    free(values);
    static const char *const names[] = {LOBES_MODE_LIST(BL_MODE_NAME)};
    if (!bl_programs_by_mode(l->program, LOBES_MODE_COUNT, names, "04_lightmap_add/lobes.glsl", shader_lobes,
                             lightmap_surface_source()))
        return false;
    for (int mode = 0; mode < LOBES_MODE_COUNT; mode++)
        lightmap_set_surfaces(l->program[mode]);
    return true;
}

void lobes_cleanup(lobes *l)
{
    for (int k = 0; k < LOBE_PORTIONS; k++) {
        bl_mesh_destroy(&l->mesh[k]);
        bl_mesh_data_free(&l->data[k]);
    }
    GLuint textures[] = {l->texture8, l->texture_float};
    glDeleteTextures(2, textures);
    bl_programs_delete(l->program, LOBES_MODE_COUNT);
    memset(l, 0, sizeof *l);
}

void lobes_update(lobes *l, const float light[3])
{
    for (int k = 0; k < LOBE_PORTIONS; k++) {
        for (int i = 0; i < l->data[k].vertex_count; i++) {
            bl_vertex *v = &l->data[k].vertices[i];
            lobes_vertex_light(v->position, v->normal, light, v->color);
        }
        bl_mesh_update_vertices(&l->mesh[k], &l->data[k]);
    }
}

void lobes_draw(const lobes *l, const float view_projection[16], lobes_mode mode, double t, float gain,
                unsigned portions)
{
    if (mode == LOBES_SINGLE || mode == LOBES_FLOAT) { /* one pass: the lit surface itself */
        glDisable(GL_BLEND);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glDisable(GL_POLYGON_OFFSET_FILL);
    } else { /* multiplied into the frame, over the base pass's own depth (03's offset) */
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_DST_COLOR, GL_ZERO);
        glDepthMask(GL_FALSE);
        glDepthFunc(GL_LEQUAL);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(-1.0f, -1.0f);
    }
    GLuint p = l->program[mode];
    glUseProgram(p);
    bl_uniform_mat4(p, "u_view_projection", view_projection);
    bl_uniform_int(p, "u_texture", 0);
    bl_uniform_int(p, "u_lobes", 1);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D_ARRAY, mode == LOBES_FLOAT ? l->texture_float : l->texture8);
    glActiveTexture(GL_TEXTURE0);
    for (int k = 0; k < LOBE_PORTIONS; k++) {
        if (!(portions & (1u << k)))
            continue;
        float colour[3];
        lobes_portion_colour(k, t, gain, colour);
        bl_uniform_vec3(p, "u_lobe_colour", colour);
        glBindTexture(GL_TEXTURE_2D, l->room->texture[portion_parts[k]]);
        bl_mesh_draw(&l->mesh[k]);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}
