#include "texture.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define STB_PERLIN_IMPLEMENTATION
#include <stb/stb_perlin.h>

bl_pixels bl_pixels_new(int width, int height)
{
    bl_pixels p = {width, height, calloc((size_t)width * (size_t)height, 4)};
    if (!p.rgba)
        p.width = p.height = 0;
    return p;
}

void bl_pixels_free(bl_pixels *p)
{
    free(p->rgba);
    *p = (bl_pixels){0};
}

static uint8_t to_byte(float v)
{
    v = v < 0 ? 0 : v > 1 ? 1 : v;
    return (uint8_t)lrintf(v * 255.0f);
}

static void put(bl_pixels *p, int x, int y, const float c[4])
{
    uint8_t *d = p->rgba + ((size_t)y * p->width + x) * 4;
    for (int k = 0; k < 4; k++)
        d[k] = to_byte(c[k]);
}

static void mix(const float a[4], const float b[4], float t, float out[4])
{
    for (int k = 0; k < 4; k++)
        out[k] = a[k] + (b[k] - a[k]) * t;
}

#ifdef __EMSCRIPTEN__
/* WebGL 2 converts no texels: an 8-bit format takes bytes only, and it has no swizzle. So floats
 * become bytes here, rounded as GL rounds them, and one gray channel becomes (v, v, v, 1) in the
 * RGBA format of the same depth (what the swizzle shows natively). */
static GLenum rgba_of(GLenum format)
{
    return format == GL_R8 ? GL_RGBA8 : format == GL_R16F ? GL_RGBA16F : format == GL_R32F ? GL_RGBA32F : format;
}

void bl_tex_image_floats(GLenum target, int level, GLenum format, int width, int height, int depth, GLenum source,
                         const float *values)
{
    size_t n = (size_t)width * (size_t)height * (size_t)depth;
    bool bytes = format == GL_RGBA8 || format == GL_R8;
    void *texels = values ? malloc(n * 4 * (bytes ? 1 : sizeof(float))) : NULL;
    for (size_t i = 0; texels && i < n; i++)
        for (int c = 0; c < 4; c++) {
            float v = source == GL_RED ? (c == 3 ? 1.0f : values[i]) : values[4 * i + (size_t)c];
            if (bytes)
                ((unsigned char *)texels)[4 * i + (size_t)c] = (unsigned char)lrintf(255.0f * (v < 0   ? 0
                                                                                               : v > 1 ? 1
                                                                                                       : v));
            else
                ((float *)texels)[4 * i + (size_t)c] = v;
        }
    GLenum type = bytes ? GL_UNSIGNED_BYTE : GL_FLOAT;
    if (target == GL_TEXTURE_2D)
        glTexImage2D(target, level, (GLint)rgba_of(format), width, height, 0, GL_RGBA, type, texels);
    else
        glTexImage3D(target, level, (GLint)rgba_of(format), width, height, depth, 0, GL_RGBA, type, texels);
    free(texels);
}

static void swizzle_gray(GLenum target) { (void)target; } /* expanded on upload instead */
#else
void bl_tex_image_floats(GLenum target, int level, GLenum format, int width, int height, int depth, GLenum source,
                         const float *values)
{
    if (target == GL_TEXTURE_2D)
        glTexImage2D(target, level, (GLint)format, width, height, 0, source, GL_FLOAT, values);
    else
        glTexImage3D(target, level, (GLint)format, width, height, depth, 0, source, GL_FLOAT, values);
}

static void swizzle_gray(GLenum target)
{
    const GLint swizzle[4] = {GL_RED, GL_RED, GL_RED, GL_ONE};
    glTexParameteriv(target, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
}
#endif

/* The mipmap levels below level 0, each the 2x2 box average of the one above (an odd side's last
 * texel counts twice), uploaded as floats for GL to convert as it converts level 0. Made here rather
 * than by glGenerateMipmap: llvmpipe generates mipmaps by drawing, which compiles a shader for each
 * texture format on first use and made a quarter of a second of 99's start-up. */
static void upload_mipmaps(GLenum target, GLenum format, GLenum source, int width, int height, int layers,
                           const float *level0)
{
    int channels = source == GL_RED ? 1 : 4;
    const float *above = level0;
    float *owned = NULL;
    for (int level = 1; width > 1 || height > 1; level++) {
        int w = width > 1 ? width / 2 : 1, h = height > 1 ? height / 2 : 1;
        float *below = malloc((size_t)w * (size_t)h * (size_t)layers * (size_t)channels * sizeof *below);
        if (!below)
            break; /* the texture keeps the levels it has (GL_TEXTURE_MAX_LEVEL below) */
        for (int l = 0; l < layers; l++)
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++)
                    for (int c = 0; c < channels; c++) {
                        int x0 = 2 * x < width ? 2 * x : width - 1, x1 = 2 * x + 1 < width ? 2 * x + 1 : width - 1;
                        int y0 = 2 * y < height ? 2 * y : height - 1, y1 = 2 * y + 1 < height ? 2 * y + 1 : height - 1;
#define AT(xx, yy)                                                                                                     \
    above[((((size_t)l * (size_t)height) + (size_t)(yy)) * (size_t)width + (size_t)(xx)) * (size_t)channels + (size_t)c]
                        below[(((size_t)l * (size_t)h + (size_t)y) * (size_t)w + (size_t)x) * (size_t)channels +
                              (size_t)c] = 0.25f * (AT(x0, y0) + AT(x1, y0) + AT(x0, y1) + AT(x1, y1));
#undef AT
                    }
        bl_tex_image_floats(target, level, format, w, h, layers, source, below);
        free(owned);
        above = owned = below, width = w, height = h;
        glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, level);
    }
    free(owned);
}

/* Level 0 as floats: the bytes of an RGBA8 image as k / 255. */
static float *floats_of_bytes(const unsigned char *bytes, size_t count)
{
    float *f = malloc(count * sizeof *f);
    for (size_t i = 0; f && i < count; i++)
        f[i] = bytes[i] / 255.0f;
    return f;
}

/* Every mipmapped texture and every sampler the kit makes, so that a supersampled frame can read
 * them all at its samples' footprint: GL_TEXTURE_LOD_BIAS on each (natively; WebGL 2 has no such
 * parameter, and its shaders pass the bias in the call: BL_TEXTURE). A sampler keeps a bias of its
 * own too (03's --texture-bias), to which the frame's is added. */
enum { REGISTERED_MAX = 256 };
static struct {
    GLenum target; /* 0: a sampler */
    GLuint id;
    float own_bias;
} registered[REGISTERED_MAX];
static int registered_count;
static float frame_bias; /* bl_texture_set_frame_lod_bias's */

static void apply_bias(int i)
{
#ifndef __EMSCRIPTEN__
    float bias = registered[i].own_bias + frame_bias;
    if (registered[i].target) {
        glBindTexture(registered[i].target, registered[i].id);
        glTexParameterf(registered[i].target, GL_TEXTURE_LOD_BIAS, bias);
    } else {
        glSamplerParameterf(registered[i].id, GL_TEXTURE_LOD_BIAS, bias);
    }
#else
    (void)i, (void)frame_bias; /* no such parameter on the page: BL_TEXTURE passes the bias */
#endif
}

static void remember(GLenum target, GLuint id)
{
    for (int i = 0; i < registered_count; i++)
        if (registered[i].id == id && registered[i].target == target) { /* an id given again */
            registered[i].own_bias = 0;
            apply_bias(i);
            return;
        }
    if (registered_count == REGISTERED_MAX)
        return; /* beyond the table: read at the pixel's footprint (the suite makes some 40) */
    registered[registered_count].target = target;
    registered[registered_count].id = id;
    registered[registered_count].own_bias = 0;
    apply_bias(registered_count++);
}

#ifdef __EMSCRIPTEN__
void bl_texture_set_frame_lod_bias(float bias)
{
    (void)bias; /* the page's BL_TEXTURE passes it in the call (shader.c) */
}
#else
void bl_texture_set_frame_lod_bias(float bias)
{
    if (bias == frame_bias)
        return;
    frame_bias = bias;
    GLint bound2d = 0, bound_array = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound2d);
    glGetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &bound_array);
    int kept = 0;
    for (int i = 0; i < registered_count; i++) {
        /* One deleted since (modules delete their own textures) is forgotten: its id may be another
         * texture's by now, of another target. */
        bool alive = registered[i].target ? glIsTexture(registered[i].id) : glIsSampler(registered[i].id);
        if (!alive)
            continue;
        registered[kept++] = registered[i];
        apply_bias(kept - 1);
    }
    registered_count = kept;
    while (glGetError() != GL_NO_ERROR)
        ; /* an id of another target, bound to this one: nothing to bias there */
    glBindTexture(GL_TEXTURE_2D, (GLuint)bound2d);
    glBindTexture(GL_TEXTURE_2D_ARRAY, (GLuint)bound_array);
}
#endif

bool bl_texture_sampler_bias_supported(void)
{
#ifdef __EMSCRIPTEN__
    return false;
#else
    return true;
#endif
}

void bl_texture_sampler_bias(GLuint sampler, float own_bias)
{
    for (int i = 0; i < registered_count; i++)
        if (!registered[i].target && registered[i].id == sampler) {
            registered[i].own_bias = own_bias;
            apply_bias(i);
        }
}

/* A mipmapped, linearly filtered 2D texture of the given texels. */
static GLuint texture_2d(int width, int height, const void *texels, GLenum format, GLenum source, GLenum type,
                         GLenum wrap)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    char label[64];
    snprintf(label, sizeof label, "texture %dx%d", width, height);
    bl_gl_label(GL_TEXTURE, tex, label);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    float *bytes_as_floats =
        type == GL_UNSIGNED_BYTE ? floats_of_bytes(texels, (size_t)width * (size_t)height * 4) : NULL;
    if (type == GL_UNSIGNED_BYTE)
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)format, width, height, 0, source, type, texels);
    else
        bl_tex_image_floats(GL_TEXTURE_2D, 0, format, width, height, 1, source, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    if (type != GL_UNSIGNED_BYTE || bytes_as_floats)
        upload_mipmaps(GL_TEXTURE_2D, format, source, width, height, 1, bytes_as_floats ? bytes_as_floats : texels);
    free(bytes_as_floats);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wrap);
    remember(GL_TEXTURE_2D, tex);
    return tex;
}

GLuint bl_texture_from_pixels(const bl_pixels *p, GLenum wrap)
{
    return texture_2d(p->width, p->height, p->rgba, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, wrap);
}

GLuint bl_texture_gray(int width, int height, const float *values, GLenum format, GLenum wrap)
{
    GLuint tex = texture_2d(width, height, values, format, GL_RED, GL_FLOAT, wrap);
    swizzle_gray(GL_TEXTURE_2D);
    return tex;
}

GLuint bl_texture_rgba_floats(int width, int height, const float *values, GLenum format, GLenum wrap)
{
    return texture_2d(width, height, values, format, GL_RGBA, GL_FLOAT, wrap);
}

/* A mipmapped, trilinear 2D array texture of float texels (source GL_RED or GL_RGBA). */
static GLuint texture_array(int width, int height, int layers, const float *values, GLenum format, GLenum source,
                            GLenum wrap)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D_ARRAY, tex);
    char label[64];
    snprintf(label, sizeof label, "texture array %dx%dx%d", width, height, layers);
    bl_gl_label(GL_TEXTURE, tex, label);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    /* Floats go in as they are; GL converts to the internal format (clamping and rounding for R8). */
    bl_tex_image_floats(GL_TEXTURE_2D_ARRAY, 0, format, width, height, layers, source, values);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
    upload_mipmaps(GL_TEXTURE_2D_ARRAY, format, source, width, height, layers, values); /* each layer its own */
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, (GLint)wrap);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, (GLint)wrap);
    remember(GL_TEXTURE_2D_ARRAY, tex);
    return tex;
}

GLuint bl_texture_array_gray(int width, int height, int layers, const float *values, GLenum format)
{
    GLuint tex = texture_array(width, height, layers, values, format, GL_RED, GL_CLAMP_TO_EDGE);
    swizzle_gray(GL_TEXTURE_2D_ARRAY);
    return tex;
}

GLuint bl_texture_array_rgba(int width, int height, int layers, const float *values, GLenum format, GLenum wrap)
{
    return texture_array(width, height, layers, values, format, GL_RGBA, wrap);
}

GLuint bl_texture_procedural(void (*fill)(bl_pixels *))
{
    bl_pixels p = bl_pixels_new(128, 128);
    fill(&p);
    GLuint t = bl_texture_from_pixels(&p, GL_REPEAT);
    bl_pixels_free(&p);
    return t;
}

/* The most anisotropy the GL filters with (EXT or ARB texture_filter_anisotropic), or 1 without. */
static float gl_most_anisotropy(void)
{
    float most = 1;
    while (glGetError() != GL_NO_ERROR)
        ;
    glGetFloatv(0x84FF /* GL_MAX_TEXTURE_MAX_ANISOTROPY */, &most);
    return glGetError() == GL_NO_ERROR && most > 1 ? most : 1; /* without the extension: INVALID_ENUM */
}

GLuint bl_texture_sampler(float most, float *got)
{
    float gl_most = most > 1 ? gl_most_anisotropy() : 1;
    GLuint sampler;
    glGenSamplers(1, &sampler);
    glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_T, GL_REPEAT);
    *got = most < gl_most ? most : gl_most;
    if (*got > 1)
        glSamplerParameterf(sampler, 0x84FE /* GL_TEXTURE_MAX_ANISOTROPY */, *got);
    remember(0, sampler);
    return sampler;
}

GLuint bl_texture_anisotropic_sampler(float most, float *got)
{
    *got = 1;
    return gl_most_anisotropy() > 1 ? bl_texture_sampler(most, got) : 0;
}

GLuint bl_texture_solid(const float rgba[4])
{
    bl_pixels p = bl_pixels_new(1, 1);
    put(&p, 0, 0, rgba);
    GLuint tex = bl_texture_from_pixels(&p, GL_REPEAT);
    bl_pixels_free(&p);
    return tex;
}

/* Tileable turbulence: stb_perlin wraps at the given period. */
static float turbulence(float x, float y, float z, int period, int seed)
{
    float sum = 0, amp = 1, freq = 1;
    for (int o = 0; o < 5; o++) {
        int w = period * (int)freq;
        sum += amp * fabsf(stb_perlin_noise3_wrap_nonpow2(x * freq, y * freq, z, w, w, 0, (unsigned char)seed));
        amp *= 0.5f, freq *= 2;
    }
    return sum;
}

void bl_fill_marble(bl_pixels *p, const float a[4], const float b[4], float scale, int seed)
{
    int period = (int)scale < 1 ? 1 : (int)scale;
    for (int y = 0; y < p->height; y++)
        for (int x = 0; x < p->width; x++) {
            float u = (float)x / (float)p->width * (float)period, v = (float)y / (float)p->height * (float)period;
            float t = 0.5f + 0.5f * sinf((u + 2.5f * turbulence(u, v, 0.5f, period, seed)) * 3.14159265f);
            float c[4];
            mix(a, b, powf(t, 3.0f), c);
            put(p, x, y, c);
        }
}

void bl_fill_tiles(bl_pixels *p, int tiles, const float a[4], const float b[4], const float grout[4], int seed)
{
    bl_fill_marble(p, a, b, 2.0f * (float)tiles, seed);
    int tile_w = p->width / tiles, tile_h = p->height / tiles;
    for (int y = 0; y < p->height; y++)
        for (int x = 0; x < p->width; x++) {
            int tx = x % tile_w, ty = y % tile_h;
            if (tx < 2 || ty < 2 || tx >= tile_w - 1 || ty >= tile_h - 1) {
                put(p, x, y, grout);
                continue;
            }
            /* checker tint: alternate tiles a little darker */
            if (((x / tile_w) + (y / tile_h)) % 2) {
                uint8_t *d = p->rgba + ((size_t)y * p->width + x) * 4;
                for (int k = 0; k < 3; k++)
                    d[k] = (uint8_t)(d[k] * 7 / 8);
            }
        }
}

void bl_fill_noise(bl_pixels *p, const float rgba[4], float amplitude, float scale, int seed)
{
    int period = (int)scale < 1 ? 1 : (int)scale;
    for (int y = 0; y < p->height; y++)
        for (int x = 0; x < p->width; x++) {
            float u = (float)x / (float)p->width * (float)period, v = (float)y / (float)p->height * (float)period;
            float n = stb_perlin_fbm_noise3(u, v, 0.25f * (float)seed, 2.0f, 0.5f, 4);
            float c[4] = {rgba[0] + amplitude * n, rgba[1] + amplitude * n, rgba[2] + amplitude * n, rgba[3]};
            put(p, x, y, c);
        }
}

void bl_fill_stripes(bl_pixels *p, int stripes, const float a[4], const float b[4])
{
    for (int y = 0; y < p->height; y++)
        for (int x = 0; x < p->width; x++) {
            float s = (float)x / (float)p->width * (float)stripes;
            float f = s - floorf(s);
            float t = 0.5f + 0.5f * tanhf(8.0f * sinf(2.0f * 3.14159265f * f));
            float c[4];
            mix(a, b, t, c);
            put(p, x, y, c);
        }
}

void bl_fill_border(bl_pixels *p, int width, const float rgba[4])
{
    for (int y = 0; y < p->height; y++)
        for (int x = 0; x < p->width; x++)
            if (x < width || y < width || x >= p->width - width || y >= p->height - width)
                put(p, x, y, rgba);
}
