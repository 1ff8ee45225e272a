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
#include "mesh.h"
#include "pixel_parts.h"

enum { TEXGEN_MAX_SLICES = 4 };

/* --- pure C --- */
/* The plane at time 0 and its speed in r per second, as 06 has them by default and 99 uses them. */
#define TEXGEN_DEFAULT_PLANE                                                                                           \
    {                                                                                                                  \
        0.2, 0.6, 0, 0                                                                                                 \
    }
#define TEXGEN_DEFAULT_SPEED 0.1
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
/* For a pixel's history: r at the surface point p (the shader's plane, in float, as the shader
 * computes it) and the weight of each of the n slices there; how many parts. */
int texgen_pixel_parts(const float plane[4], int n, bool repeat, const float p[3], bl_pixel_part *parts);

/* Checks that the slices can make one 3D texture: the same size and channel count (names[i] is
 * slice i's file name, for the message). False with a one-line message naming the file. */
bool texgen_check_slices(const bl_image *slices, int n, const char *const *names, char *err, size_t errlen);
/* The slices as RGBA floats, slice after slice, rows bottom to top (grey, grey+alpha and RGB are
 * widened; a missing alpha is 1). NULL when out of memory. */
float *texgen_rgba_volume(const bl_image *slices, int n);

/* Reads the slices (count of them, or the four shipped ones in <prefix>/share/06_texture3d/ when
 * count is 0), checks them and returns their RGBA volume; NULL with a one-line reason naming the
 * file. */
float *texgen_load_slices(const char *const *paths, int count, int *width, int *height, int *slices, char *err,
                          size_t errlen);
/* The --slices option of every sample that shows the slices (06, 99): the same words, the same
 * checks. value is a bl_paths. */
#define TEXGEN_SLICES_OPTION(value)                                                                                    \
    BL_PATHS("--slices", "A [B C D]",                                                                                  \
             "the slices, 1 to 4 PNG, EXR or JPEG images of one size and channel count "                               \
             "(default: the shipped four)",                                                                            \
             value, TEXGEN_MAX_SLICES)

/* --- GL --- */
/* Checks the volume fits this context's 3D textures (GL_MAX_3D_TEXTURE_SIZE); false with a
 * one-line reason naming the limit. */
bool texgen_check_size(int width, int height, int depth, char *err, size_t errlen);
/* A 3D texture of the volume: RGBA8 or RGBA32F, linear, no mipmaps (they would average the slices
 * too), s and t repeating, r repeating or clamped. */
GLuint texgen_texture_3d(const float *volume, int width, int height, int depth, GLenum format, bool repeat);
/* The slices as a 2D array texture (RGBA8, s and t repeating), each slice mipmapped on its own, which
 * a 3D texture cannot be without mixing the slices (each of its levels halves r as well): the
 * modern way, two fetches blended by r in the shader (TEXGEN_DRAW_MODE_ARRAY). mipmaps false: level 0
 * alone (GL_LINEAR), filtered as the 3D texture is. */
GLuint texgen_texture_array(const float *volume, int width, int height, int depth, bool mipmaps);
/* Slice k of the volume as a 2D texture (RGBA8, linear, repeating), for the multipass method. */
GLuint texgen_texture_slice(const float *volume, int width, int height, int k);

/* The slices as 3D textures, RGBA8 (the technique's) and RGBA32F (the reference's): read and checked
 * by texgen_load_slices (count 0: the shipped four), checked against this GL's 3D texture size,
 * r repeating or clamped. False with a one-line reason in err. keep: the RGBA float volume is left
 * in v->data for the caller (to free), else freed. */
typedef struct texgen_volume {
    GLuint texture8, texture_float;
    int width, height, slices;
    float *data;
} texgen_volume;
bool texgen_volume_load(texgen_volume *v, const char *const *paths, int count, bool repeat, bool keep, char *err,
                        size_t errlen);
void texgen_volume_cleanup(texgen_volume *v);

/* The programs of texture3d.glsl, one per mode: built once, used by every sample that draws the
 * slices. */
/* 3D: the technique, the 3D texture at (s, t, r), r from the plane per vertex; SLICE: one slice of the
 * multipass method, times its per-vertex hat weight; REFERENCE: r per fragment (bind a float volume);
 * LIT: 3D times 2 (ambient + diffuse), clamped, a reflected embossed copy; ARRAY: the 2D array
 * texture, the two slices nearest r blended by the hat of r; LIT_ARRAY: LIT's light on the
 * mipmapped array, a copy seen small. texture3d.glsl reads MODE == MODE_ARRAY. */
#define TEXGEN_DRAW_MODE_LIST(X) X(3D) X(SLICE) X(REFERENCE) X(LIT) X(ARRAY) X(LIT_ARRAY)
#define TEXGEN_DRAW_MODE(name) TEXGEN_DRAW_MODE_##name,
typedef enum { TEXGEN_DRAW_MODE_LIST(TEXGEN_DRAW_MODE) TEXGEN_DRAW_MODE_COUNT } texgen_draw_mode;
typedef struct texgen_programs {
    GLuint program[TEXGEN_DRAW_MODE_COUNT];
    /* The 2D array read through anisotropic filtering: each fetch the average of up to 16 trilinear
     * ones along the pixel's footprint, where a slanted surface stretches it (EXT_texture_filter_
     * anisotropic, in every Mesa and WebGL 2 here; 0 where the GL has none: plain mipmaps then). */
    GLuint anisotropic;
    float max_anisotropy;
} texgen_programs;
bool texgen_programs_init(texgen_programs *p);
void texgen_programs_cleanup(texgen_programs *p);

/* What a draw of the slices needs; NULL pointers mean none (no mirror, no clip plane). */
typedef struct texgen_view {
    const float *view_projection; /* 16 */
    const float *mirror;          /* 16, applied after texgen and lighting (a reflection) */
    const float *clip_plane;      /* 4: with GL_CLIP_DISTANCE0 enabled, keeps dot(plane, p) >= 0 */
    const float *plane;           /* 4: the texgen plane, as texgen_shader_plane gives it */
    const float *light;           /* 3: TEXGEN_DRAW_MODE_LIT's light */
    int slice, slices;            /* TEXGEN_DRAW_MODE_SLICE: which, of how many */
    bool repeat, shaded;          /* r repeats (else clamps); 06's fixed shading */
    bool anisotropic;             /* TEXGEN_DRAW_MODE_ARRAY: through the anisotropic sampler */
} texgen_view;
/* The slices as another module's surface texture T (05's emboss programs, for 99): the GLSL of
 * surface_texture(st, world), the volume at (s, t, r) with r from the plane per fragment, and what
 * binds it in such a program (the volume on unit 0). */
extern const char texgen_surface_glsl[];
void texgen_bind_surface(GLuint program, const float plane[4], GLuint volume);

/* Binds mode's program with every uniform set, the volume on unit 0 (for TEXGEN_DRAW_MODE_ARRAY and
 * TEXGEN_DRAW_MODE_LIT_ARRAY: the array texture, on unit 2) and a slice on unit 1. */
void texgen_use(const texgen_programs *p, texgen_draw_mode mode, const texgen_view *v, GLuint volume, GLuint slice);
/* 06's passes: the mesh drawn through mode's program (texgen_use) with the state the pass needs,
 * written there: the one-pass methods and the first slice replace (depth LESS with writes); every
 * later slice of the multipass method adds onto the same pixels, (GL_ONE, GL_ONE), LEQUAL. */
void texgen_draw_pass(const texgen_programs *p, texgen_draw_mode mode, const texgen_view *v, GLuint volume,
                      GLuint slice, const bl_mesh *mesh);

#endif
