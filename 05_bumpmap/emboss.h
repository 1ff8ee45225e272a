/* Emboss bump mapping (Cabral's, the original demo's): the diffuse term L.N drawn as a vertex
 * colour, then a height map added and the same map, shifted towards the light by about a texel,
 * subtracted; the difference is the slope of the bumps along the light, which brightens the sides
 * that face it. A doubled modulate with the surface's texture finishes it:
 *
 *     frame = 2 T (Lz + k h(s, t) - k h(s + Ls, t + Lt))
 *
 * The height field is measured in texel widths times the bump scale k, so that to first order the
 * difference is k (dh/ds Ls + dh/dt Lt): exactly L.N' - L.N for Blinn's perturbed normal
 * N' = N - k (dh/ds T + dh/dt B), not renormalised. */
#ifndef EMBOSS_H
#define EMBOSS_H

#include <stdbool.h>
#include "mesh.h"

/* --- pure C: the per-vertex work of every frame --- */
typedef struct emboss_shift {
    float lz;       /* max(0, L.N), L the unit vector to the light */
    float shift[2]; /* (Ls, Lt) in texture coordinates */
} emboss_shift;

/* How much of the shift is kept as Lz goes to 0: 0 at Lz = 0, 1 from Lz = 0.3 on (smoothstep),
 * so the limb of an object, where the light grazes it, does not light up. */
float emboss_wind_down(float lz);
/* One vertex: position, unit normal, tangent (xyz along increasing s, w the handedness) and the
 * light's position; texel is one texel in texture coordinates, texels the shift's length in
 * texels at grazing light. Lz <= 0 (light behind or in the plane), a light at the vertex, or a
 * non-finite input give Lz 0 and no shift; a degenerate tangent falls back to an orthonormal
 * basis around the normal. Never NaN. */
void emboss_vertex(const float position[3], const float normal[3], const float tangent[4], const float light[3],
                   float texel, float texels, emboss_shift *out);

/* The bump pattern: rounded rivets in a grid of cells, heights in [0, 1], size x size (a power of
 * two), tiling. */
float *emboss_heights(int size);
/* The unit perturbed normal in tangent space at texel (x, y) of a height map (wrapping), from the
 * central differences of scale * heights: (-k dh/ds, -k dh/dt, 1) normalised. */
void emboss_tangent_normal(const float *heights, int size, float scale, int x, int y, float out[3]);

/* --- GL --- */
/* One bump-mapped surface: its mesh as built, and a copy whose colours (Lz) and texture
 * coordinates (shifted) the CPU rewrites every frame, the way the original sent them. */
typedef struct emboss_surface {
    bl_mesh_data data, shifted_data;
    bl_mesh mesh, shifted;
    GLuint texture;
} emboss_surface;

bool emboss_surface_init(emboss_surface *s, const bl_mesh_data *mesh, GLuint texture);
/* emboss_heights(size) as textures (repeating): R8 for the emboss passes, R32F for Blinn's reference. */
bool emboss_height_textures(int size, GLuint *heights8, GLuint *heights_float);
void emboss_surface_update(emboss_surface *s, const float light[3], float texel, float texels);
void emboss_surface_cleanup(emboss_surface *s);

typedef enum { EMBOSS_LZ, EMBOSS_BUMP, EMBOSS_BUMP_SHIFTED, EMBOSS_TEXTURE } emboss_pass;
/* The blend and depth of each pass, all of it set here: replace, depth LESS with writes; add
 * (one, one); reverse subtract (one, one); the doubling modulate (dst_color, src_color). The last
 * three test LEQUAL against the first's depth, without writing it. Alpha stays the first's 1. */
void emboss_begin_pass(emboss_pass pass);
void emboss_end_pass(void);

/* The programs of bump.glsl, one per mode. */
typedef enum {
    EMBOSS_DRAW_LZ,           /* Lz as the vertex colour (from the CPU, or computed with u_gpu) */
    EMBOSS_DRAW_HEIGHT,       /* k h(s, t) */
    EMBOSS_DRAW_HEIGHT_SHIFTED, /* k h at the shifted coordinates */
    EMBOSS_DRAW_TEXTURE,      /* T */
    EMBOSS_DRAW_NORMALMAP,    /* 2 T max(0, L.N') from a normal map, per pixel */
    EMBOSS_DRAW_BLINN,        /* 2 T max(0, L.N') from the float heights, renormalised: the reference */
    EMBOSS_DRAW_MODES
} emboss_draw_mode;
/* What each emboss pass draws with. */
emboss_draw_mode emboss_pass_mode(emboss_pass pass);

typedef struct emboss_programs {
    GLuint program[EMBOSS_DRAW_MODES];
    bool volume; /* T is a 3D texture of slices (06) */
} emboss_programs;
/* volume: T is 06's 3D texture at (s, t, r), r from the texgen plane per fragment. */
bool emboss_programs_init(emboss_programs *p, bool volume);
void emboss_programs_cleanup(emboss_programs *p);

typedef struct emboss_view {
    const float *view_projection; /* 16 */
    const float *light;           /* 3: the light's position */
    const float *plane;           /* 4: the texgen plane, for a 3D T */
    float bump_scale;             /* k */
    float texel, shift_texels;    /* one texel of the height map; the shift at grazing light, in texels */
    bool gpu;                     /* Lz and the shift computed in the vertex shader */
} emboss_view;
/* Binds mode's program with every uniform set: T on unit 0 (bind it, or pass it here), the heights
 * on unit 1, the normal map on unit 2. */
void emboss_use(const emboss_programs *p, emboss_draw_mode mode, const emboss_view *v, GLuint texture,
                GLuint heights, GLuint normals);

#endif
