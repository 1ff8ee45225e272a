/* A 3D texture of 2D slices, blended by a texture-coordinate generation plane (texgen):
 * r = a x + b y + c z + d of the object's own coordinates (object-linear), the plane moved every
 * frame so the surface blends through the slices over time, in one texturing pass.
 *
 * Slice k of n is centred at r = (k + 0.5) / n, so linear filtering along r mixes each pair of
 * neighbours with the weights of a hat function: exactly what the multipass method reproduces
 * with 2D textures and per-vertex weights. */
#ifndef TEXGEN_H
#define TEXGEN_H

#include <stdbool.h>
#include <stddef.h>
#include "gl.h"
#include "image.h"

enum { TEXGEN_MAX_SLICES = 4 };

/* --- pure C --- */
/* r of a point. */
double texgen_r(const double plane[4], const float p[3]);
/* The plane at time t. repeat: the offset runs on, speed per second; clamp: it swings from -0.1 to
 * 1.1 and back (a triangle wave of the same speed), so the end slices are reached and held. */
void texgen_animate(const double base[4], double t, double speed, bool repeat, double out[4]);
/* What the shader gets, in float. With guard and repeat the offset is wrapped into [0, 1) first,
 * in double: r only matters modulo 1 then, and a float offset of 1e5 has no bits left for the
 * fraction (its steps are 1/128). */
void texgen_shader_plane(const double plane[4], bool guard, bool repeat, float out[4]);
/* The weight of slice k of n at r (the hat of linear filtering): 1 - |r n - (k + 1/2)|, at least 0,
 * the distance taken around the cycle for repeat, r clamped to the end slices' centres for clamp.
 * The weights of the n slices sum to 1 (n = 1: always 1). */
float texgen_slice_weight(float r, int k, int n, bool repeat);

/* Checks that the slices can make one 3D texture: the same size and channel count (names[i] is
 * slice i's file name, for the message). False with a one-line message naming the file. */
bool texgen_check_slices(const bl_image *slices, int n, const char *const *names, char *err, size_t errlen);
/* The slices as RGBA floats, slice after slice, rows bottom to top (grey, grey+alpha and RGB are
 * widened; a missing alpha is 1). NULL when out of memory. */
float *texgen_rgba_volume(const bl_image *slices, int n);

/* Reads the slices (paths->count of them, or the four shipped ones in <prefix>/share/06_texture3d/
 * when paths is NULL or empty), checks them and returns their RGBA volume; NULL with a one-line
 * reason naming the file. */
typedef struct bl_paths bl_paths;
float *texgen_load_slices(const bl_paths *paths, int *width, int *height, int *count, char *err, size_t errlen);

/* --- GL --- */
/* A 3D texture of the volume: RGBA8 or RGBA32F, linear, no mipmaps (they would average the slices
 * too), s and t repeating, r repeating or clamped. */
GLuint texgen_texture_3d(const float *volume, int width, int height, int depth, GLenum format, bool repeat);
/* Slice k of the volume as a 2D texture (RGBA8, linear, repeating), for the multipass method. */
GLuint texgen_texture_slice(const float *volume, int width, int height, int k);

#endif
