#include "texgen.h"

#include "module.h"
#include "shader.h"
#include "texture.h"
#include "texture3d_shaders.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

double texgen_r(const double plane[4], const float p[3])
{
    return plane[0] * p[0] + plane[1] * p[1] + plane[2] * p[2] + plane[3];
}

void texgen_animate(const double base[4], double t, double speed, bool repeat, double out[4])
{
    memcpy(out, base, 4 * sizeof *out);
    if (repeat) {
        out[3] += speed * t;
        return;
    }
    /* Clamp: the offset swings over [-0.1, 1.1] and back, 2.4 long a round trip. */
    double phase = fmod(fabs(speed * t), 2.4);
    out[3] += (phase < 1.2 ? phase : 2.4 - phase) - 0.1;
}

void texgen_shader_plane(const double plane[4], bool guard, bool repeat, float out[4])
{
    double d = plane[3];
    if (guard && repeat && isfinite(d))
        d -= floor(d);
    for (int k = 0; k < 3; k++)
        out[k] = (float)plane[k];
    out[3] = (float)d;
}

float texgen_slice_weight(float r, int k, int n, bool repeat)
{
    if (n <= 1)
        return 1.0f;
    if (!isfinite(r))
        return k == 0 ? 1.0f : 0.0f;
    float u = r * (float)n - 0.5f; /* in slice units, slice k at u = k */
    float d;
    if (repeat) {
        d = fmodf(u - (float)k, (float)n);
        if (d < 0)
            d += (float)n;
        d = fminf(d, (float)n - d); /* around the cycle */
    } else {
        u = fminf(fmaxf(u, 0.0f), (float)(n - 1));
        d = fabsf(u - (float)k);
    }
    return fmaxf(0.0f, 1.0f - d);
}

int texgen_pixel_parts(const float plane[4], int n, bool repeat, const float p[3], bl_pixel_part *parts)
{
    float r = plane[0] * p[0] + plane[1] * p[1] + plane[2] * p[2] + plane[3];
    parts[0] = (bl_pixel_part){.name = "r", .value = r};
    int count = 1;
    for (int k = 0; k < n && count < BL_MAX_PARTS; k++) {
        parts[count] = (bl_pixel_part){.value = texgen_slice_weight(r, k, n, repeat)};
        snprintf(parts[count++].name, sizeof parts[0].name, "slice %d weight", k + 1);
    }
    return count;
}

bool texgen_check_slices(const bl_image *slices, int n, const char *const *names, char *err, size_t errlen)
{
    for (int i = 1; i < n; i++) {
        if (slices[i].width != slices[0].width || slices[i].height != slices[0].height) {
            snprintf(err, errlen, "%s: %dx%d, but %s is %dx%d (all slices must have one size)", names[i],
                     slices[i].width, slices[i].height, names[0], slices[0].width, slices[0].height);
            return false;
        }
        if (slices[i].channels != slices[0].channels) {
            snprintf(err, errlen, "%s: %d channels, but %s has %d (all slices must have as many)", names[i],
                     slices[i].channels, names[0], slices[0].channels);
            return false;
        }
    }
    return true;
}

float *texgen_rgba_volume(const bl_image *slices, int n)
{
    int w = slices[0].width, h = slices[0].height;
    float *v = malloc((size_t)w * (size_t)h * (size_t)n * 4 * sizeof *v);
    if (!v)
        return NULL;
    for (int k = 0; k < n; k++)
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                const float *src = bl_image_at(&slices[k], x, h - 1 - y); /* images run top to bottom */
                float *dst = v + (((size_t)k * (size_t)h + (size_t)y) * (size_t)w + (size_t)x) * 4;
                int c = slices[k].channels;
                float grey = src[0];
                dst[0] = c >= 3 ? src[0] : grey;
                dst[1] = c >= 3 ? src[1] : grey;
                dst[2] = c >= 3 ? src[2] : grey;
                dst[3] = c == 4 ? src[3] : c == 2 ? src[1] : 1.0f;
            }
    return v;
}

float *texgen_load_slices(const char *const *paths, int count, int *width, int *height, int *slices, char *err,
                          size_t errlen)
{
    char shipped[TEXGEN_MAX_SLICES][4096];
    const char *names[TEXGEN_MAX_SLICES] = {0};
    int n = count < TEXGEN_MAX_SLICES ? count : TEXGEN_MAX_SLICES;
    for (int i = 0; i < (n ? n : TEXGEN_MAX_SLICES); i++) {
        if (n) {
            names[i] = paths[i];
        } else {
            char rel[64];
            snprintf(rel, sizeof rel, "share/06_texture3d/slice_%d.png", i + 1);
            names[i] = bl_install_path(rel, shipped[i], sizeof shipped[i]) ? shipped[i] : "slice";
        }
    }
    n = n ? n : TEXGEN_MAX_SLICES;
    bl_image images[TEXGEN_MAX_SLICES] = {0};
    float *volume = NULL;
    bool ok = true;
    for (int i = 0; ok && i < n; i++)
        ok = bl_image_read(names[i], &images[i], err, errlen);
    if (ok && (ok = texgen_check_slices(images, n, names, err, errlen)) && !(volume = texgen_rgba_volume(images, n)))
        snprintf(err, errlen, "out of memory for the slices");
    *width = images[0].width, *height = images[0].height, *slices = n;
    for (int i = 0; i < n; i++)
        bl_image_free(&images[i]);
    return volume;
}

GLuint texgen_texture_3d(const float *volume, int width, int height, int depth, GLenum format, bool repeat)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_3D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    bl_tex_image_floats(GL_TEXTURE_3D, 0, format, width, height, depth, GL_RGBA, volume);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    return tex;
}

GLuint texgen_texture_array(const float *volume, int width, int height, int depth, bool mipmaps)
{
    GLuint texture = bl_texture_array_rgba(width, height, depth, volume, GL_RGBA8, GL_REPEAT);
    if (!mipmaps)
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR); /* still bound */
    return texture;
}

GLuint texgen_texture_slice(const float *volume, int width, int height, int k)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    bl_tex_image_floats(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 1, GL_RGBA,
                        volume + (size_t)k * (size_t)width * (size_t)height * 4);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return tex;
}

bool texgen_check_size(int width, int height, int depth, char *err, size_t errlen)
{
    GLint max = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max);
    if (width <= max && height <= max && depth <= max)
        return true;
    snprintf(err, errlen, "slices of %dx%d are larger than this GL's 3D textures (GL_MAX_3D_TEXTURE_SIZE %d)", width,
             height, (int)max);
    return false;
}

bool texgen_volume_load(texgen_volume *v, const char *const *paths, int count, bool repeat, bool keep, char *err,
                        size_t errlen)
{
    *v = (texgen_volume){0};
    float *data = texgen_load_slices(paths, count, &v->width, &v->height, &v->slices, err, errlen);
    if (!data || !texgen_check_size(v->width, v->height, v->slices, err, errlen)) {
        free(data);
        return false;
    }
    v->texture8 = texgen_texture_3d(data, v->width, v->height, v->slices, GL_RGBA8, repeat);
    v->texture_float = texgen_texture_3d(data, v->width, v->height, v->slices, GL_RGBA32F, repeat);
    if (keep)
        v->data = data;
    else
        free(data);
    return true;
}

void texgen_volume_cleanup(texgen_volume *v)
{
    GLuint t[] = {v->texture8, v->texture_float};
    glDeleteTextures(2, t);
    free(v->data);
    *v = (texgen_volume){0};
}

bool texgen_programs_init(texgen_programs *p)
{
    p->anisotropic = bl_texture_anisotropic_sampler(16, &p->max_anisotropy);
    static const char *const names[] = {TEXGEN_DRAW_MODE_LIST(BL_MODE_NAME)};
    return bl_programs_by_mode(p->program, TEXGEN_DRAW_MODE_COUNT, names, "06_texture3d/texture3d.glsl",
                               shader_texture3d, NULL);
}

const char texgen_surface_glsl[] = "#define SURFACE_TEXTURE\n"
                                   "uniform sampler3D u_texture;\n"
                                   "uniform vec4 u_plane; // r = dot(u_plane.xyz, world) + u_plane.w\n"
                                   "#ifdef FRAGMENT_SHADER\n"
                                   "vec3 surface_texture(vec2 st, vec3 world)\n"
                                   "{\n"
                                   "    vec3 str = vec3(st, dot(u_plane.xyz, world) + u_plane.w);\n"
                                   "    return BL_TEXTURE(u_texture, str).rgb;\n"
                                   "}\n"
                                   "#endif\n";

void texgen_bind_surface(GLuint program, const float plane[4], GLuint volume)
{
    bl_uniform_vec4(program, "u_plane", plane);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, volume);
}

void texgen_programs_cleanup(texgen_programs *p)
{
    bl_programs_delete(p->program, TEXGEN_DRAW_MODE_COUNT);
    if (p->anisotropic)
        glDeleteSamplers(1, &p->anisotropic);
    p->anisotropic = 0;
}

void texgen_use(const texgen_programs *p, texgen_draw_mode mode, const texgen_view *v, GLuint volume, GLuint slice)
{
    static const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, no_clip[4] = {0, 0, 0, 1},
                       no_light[3] = {0, 0, 0};
    GLuint program = p->program[mode];
    glUseProgram(program);
    bl_uniform_mat4(program, "u_view_projection", v->view_projection);
    bl_uniform_mat4(program, "u_mirror", v->mirror ? v->mirror : identity);
    bl_uniform_vec4(program, "u_clip_plane", v->clip_plane ? v->clip_plane : no_clip);
    bl_uniform_vec4(program, "u_plane", v->plane);
    bl_uniform_vec3(program, "u_light", v->light ? v->light : no_light);
    bl_uniform_int(program, "u_slice", v->slice);
    bl_uniform_int(program, "u_slices", v->slices);
    bl_uniform_int(program, "u_repeat", v->repeat);
    bl_uniform_int(program, "u_shaded", v->shaded);
    bl_uniform_int(program, "u_volume", 0);
    bl_uniform_int(program, "u_slice_texture", 1);
    bl_uniform_int(program, "u_array", 2);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, slice);
    bool array = mode == TEXGEN_DRAW_MODE_ARRAY || mode == TEXGEN_DRAW_MODE_LIT_ARRAY;
    glActiveTexture(array ? GL_TEXTURE2 : GL_TEXTURE0);
    glBindTexture(array ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_3D, volume);
    /* The array's own filtering (mipmaps), or the anisotropic sampler over it: a sampler object
     * bound to the unit overrides the texture's parameters until another is bound. */
    glBindSampler(2, array && v->anisotropic ? p->anisotropic : 0);
    glActiveTexture(GL_TEXTURE0);
}

void texgen_draw_pass(const texgen_programs *p, texgen_draw_mode mode, const texgen_view *v, GLuint volume,
                      GLuint slice, const bl_mesh *mesh)
{
    if (mode == TEXGEN_DRAW_MODE_SLICE && v->slice > 0) { /* slice k: + weight_k(r) slice_k, the same pixels */
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE, GL_ONE);
        glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_FALSE);
    } else { /* replace, and the depth the later slices test against */
        glDisable(GL_BLEND);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
    }
    texgen_use(p, mode, v, volume, slice);
    bl_mesh_draw(mesh);
    glDisable(GL_BLEND);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
}
