/* Textures: upload helpers and procedural images (stb_perlin), RGBA8 rows bottom to top. */
#ifndef BL_TEXTURE_H
#define BL_TEXTURE_H

#include <stdbool.h>
#include <stdint.h>
#include "gl.h"

typedef struct bl_pixels {
    int width, height;
    uint8_t *rgba; /* width * height * 4 */
} bl_pixels;

bl_pixels bl_pixels_new(int width, int height);
void bl_pixels_free(bl_pixels *p);

/* Mipmapped, trilinear, wrap = GL_REPEAT or GL_CLAMP_TO_EDGE. */
GLuint bl_texture_from_pixels(const bl_pixels *p, GLenum wrap);
GLuint bl_texture_solid(const float rgba[4]);
/* A sampler object for repeating, mipmapped textures, trilinear, and anisotropic up to most texels
 * along a footprint's long axis where the GL can (*got says how many: 1, trilinear alone). */
GLuint bl_texture_sampler(float most, float *got);
/* A sampler object for repeating, mipmapped textures that filters anisotropically (EXT or ARB
 * texture_filter_anisotropic), up to most texels along a footprint's long axis, or the GL's own most
 * where that is less; *got says how many. 0 (and *got 1) where the GL has no such filter. */
GLuint bl_texture_anisotropic_sampler(float most, float *got);
/* A sampler's own LOD bias (GL_TEXTURE_LOD_BIAS, natively), to which a supersampled frame's is added. */
void bl_texture_sampler_bias(GLuint sampler, float own_bias);
/* False where a sampler has no LOD bias parameter (WebGL 2). */
bool bl_texture_sampler_bias_supported(void);
/* Every mipmapped texture and sampler the kit made reads at bias levels finer (-log2 N while a frame
 * is sampled N x N times a pixel: each sample at its own footprint; 0 otherwise). Natively this is
 * each one's GL_TEXTURE_LOD_BIAS; WebGL 2 has none, and the shaders' BL_TEXTURE passes it instead. */
void bl_texture_set_frame_lod_bias(float bias);
/* A 128 x 128 repeating texture that fill paints (one of the bl_fill_ functions, or a sample's). */
GLuint bl_texture_procedural(void (*fill)(bl_pixels *));

/* A single-channel 2D texture of width x height floats (rows bottom to top), stored as format
 * (GL_R8 clamps and rounds, GL_R16F, GL_R32F), read as (r, r, r, 1): mipmapped, trilinear. */
/* glTexImage2D (target GL_TEXTURE_2D, depth 1) or glTexImage3D of float texels (source GL_RED or
 * GL_RGBA) into any internal format, converted as GL converts them (clamped and rounded into 8-bit
 * formats); in WebGL 2, which converts nothing, converted first. */
void bl_tex_image_floats(GLenum target, int level, GLenum format, int width, int height, int depth, GLenum source,
                         const float *values);
GLuint bl_texture_gray(int width, int height, const float *values, GLenum format, GLenum wrap);
/* RGBA floats (4 per texel) as GL_RGBA8 (clamped, rounded) or float: for data such as normal maps. */
GLuint bl_texture_rgba_floats(int width, int height, const float *values, GLenum format, GLenum wrap);

/* A single-channel 2D array texture (layers of width x height floats, rows bottom to top) stored as
 * format (GL_R8, GL_R16F or GL_R32F; R8 clamps to [0, 1] and rounds), read as (r, r, r, 1):
 * mipmapped, trilinear, clamped to the edge. */
GLuint bl_texture_array_gray(int width, int height, int layers, const float *values, GLenum format);
/* The same of RGBA floats (4 per texel, layer after layer), each layer mipmapped on its own. */
GLuint bl_texture_array_rgba(int width, int height, int layers, const float *values, GLenum format, GLenum wrap);

/* Perlin turbulence veins between two colours ("marble"); scale = features across the image. */
void bl_fill_marble(bl_pixels *p, const float a[4], const float b[4], float scale, int seed);
/* Square tiles with grout lines and a per-tile tint, marble inside. */
void bl_fill_tiles(bl_pixels *p, int tiles, const float a[4], const float b[4], const float grout[4], int seed);
/* Brushed noise around one colour: for plaster, metal, glass. */
void bl_fill_noise(bl_pixels *p, const float rgba[4], float amplitude, float scale, int seed);
/* Stripes along s with a soft edge (the logo's bands). */
void bl_fill_stripes(bl_pixels *p, int stripes, const float a[4], const float b[4]);
/* A frame border of the given width in pixels over whatever the image holds. */
void bl_fill_border(bl_pixels *p, int width, const float rgba[4]);

#endif
