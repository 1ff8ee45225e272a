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
#include "pixel_parts.h"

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
/* One bump-mapped surface: its mesh as built, and a copy whose colours (Lz, and in green and blue
 * the shift itself, for the variants that read h at both coordinates in one pass) and texture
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
/* For a pixel's history of the emboss passes: at surface point p (on one of the count surfaces),
 * Lz and the shift (Ls, Lt) in texels, interpolated from its triangle's vertices as the passes get
 * them, the 8-bit height map (size x size, as uploaded) at (s, t) and at the shifted (s, t) with
 * bilinear filtering, and k (h - h'); how many parts (0: p is on no surface). ray_next: the rays
 * from eye through the next pixels right and down, for the texels a pixel covers: above 1, GL reads a
 * smaller mipmap than the base level these heights come from, and the parts say so. */
int emboss_pixel_parts(const emboss_surface *surfaces, int count, const float *heights, int size, const float light[3],
                       float bump_scale, float shift_texels, const float eye[3], const float ray_next[2][3],
                       const float p[3], bl_pixel_part *parts);

/* The passes, in the order they run (a method runs some of them, in this order): the emboss is
 * lz, bump, bump_shifted, texture; the article's variants replace its first passes. */
typedef enum {
    EMBOSS_PASS_LZ,                    /* Lz as the vertex colour: replace, depth LESS with writes */
    EMBOSS_PASS_BUMP,                  /* + k h(s, t): (one, one) */
    EMBOSS_PASS_LZ_PLUS_BUMP,          /* two_pass: Lz + k h in one pass, the texture environment's add: replace */
    EMBOSS_PASS_COMBINE,               /* multitexture: Lz + k h - k h' on two texture units (GL_COMBINE): replace */
    EMBOSS_PASS_HALF_BUMP,             /* no_subtract: (1 - k + k h) / 2: replace */
    EMBOSS_PASS_HALF_INVERTED_SHIFTED, /* no_subtract: + k (1 - h') / 2, the inverted height: (one, one) */
    EMBOSS_PASS_BUMP_SHIFTED,          /* - k h(s + Ls, t + Lt): (one, one), reverse subtract */
    EMBOSS_PASS_TEXTURE,               /* x 2 T: (dst_color, src_color) */
    EMBOSS_PASS_LIT_TEXTURE,           /* no_subtract: x 2 min(1, 2 T Lz): (dst_color, src_color) */
    EMBOSS_PASS_PER_PIXEL,             /* 2 T max(0, L.N') per pixel, one pass: the normal map or Blinn's */
    EMBOSS_PASS_COUNT
} emboss_pass;
/* Each method's passes, as bl_method_info masks. */
#define EMBOSS_BIT(pass) (1u << (pass))
#define EMBOSS_PASSES_EMBOSS                                                                                           \
    (EMBOSS_BIT(EMBOSS_PASS_LZ) | EMBOSS_BIT(EMBOSS_PASS_BUMP) | EMBOSS_BIT(EMBOSS_PASS_BUMP_SHIFTED) |                \
     EMBOSS_BIT(EMBOSS_PASS_TEXTURE))
#define EMBOSS_PASSES_TWO_PASS                                                                                         \
    (EMBOSS_BIT(EMBOSS_PASS_LZ_PLUS_BUMP) | EMBOSS_BIT(EMBOSS_PASS_BUMP_SHIFTED) | EMBOSS_BIT(EMBOSS_PASS_TEXTURE))
#define EMBOSS_PASSES_MULTITEXTURE (EMBOSS_BIT(EMBOSS_PASS_COMBINE) | EMBOSS_BIT(EMBOSS_PASS_TEXTURE))
#define EMBOSS_PASSES_NO_SUBTRACT                                                                                      \
    (EMBOSS_BIT(EMBOSS_PASS_HALF_BUMP) | EMBOSS_BIT(EMBOSS_PASS_HALF_INVERTED_SHIFTED) |                               \
     EMBOSS_BIT(EMBOSS_PASS_LIT_TEXTURE))

/* The programs of bump.glsl, one per mode. surface_glsl: where T comes from, or NULL for a 2D
 * texture at (s, t). Another module's T (06's slices) defines
 * `vec3 surface_texture(vec2 st, vec3 world)` with its uniforms, T on unit 0, and binds it in the
 * view's bind_texture. */
// clang-format off: a mode a line
#define EMBOSS_MODE_LIST(X)                                                                                            \
    X(LZ)                                                                                                              \
    X(HEIGHT)                                                                                                          \
    X(HEIGHT_SHIFTED)                                                                                                  \
    X(TEXTURE)                                                                                                         \
    X(NORMALMAP)                                                                                                       \
    X(BLINN)                                                                                                           \
    X(LZ_PLUS_HEIGHT)                                                                                                  \
    X(COMBINE)                                                                                                         \
    X(HALF_HEIGHT)                                                                                                     \
    X(HALF_INVERTED_SHIFTED)                                                                                           \
    X(LIT_TEXTURE)
// clang-format on
#define EMBOSS_MODE(name) EMBOSS_MODE_##name,
enum { EMBOSS_MODE_LIST(EMBOSS_MODE) EMBOSS_MODE_COUNT };
typedef struct emboss_programs {
    GLuint program[EMBOSS_MODE_COUNT];
} emboss_programs;
bool emboss_programs_init(emboss_programs *p, const char *surface_glsl);
void emboss_programs_cleanup(emboss_programs *p);

typedef struct emboss_view {
    const float *view_projection; /* 16 */
    const float *light;           /* 3: the light's position */
    float bump_scale;             /* k */
    float texel, shift_texels;    /* one texel of the height map; the shift at grazing light, in texels */
    bool gpu;                     /* Lz and the shift computed in the vertex shader (else the CPU's copy) */
    bool blinn;                   /* the per-pixel pass: Blinn's normal from the heights (else the normal map) */
    GLuint heights, normals;      /* the height map (R8, or R32F for Blinn) and the normal map */
    /* NULL: T is each surface's 2D texture. Else called with the pass's program bound, instead of
     * binding T: it binds T and sets its uniforms, or (the texture pass) binds a program of its own
     * that draws T alone, as 99 draws the slices with 06's texgen. */
    void (*bind_texture)(GLuint program, emboss_pass pass, const void *ctx);
    const void *texture_ctx;
} emboss_view;

/* Pass pass of every surface, with the GL state the article describes written here, right before
 * the draw (see emboss.c): the last three emboss passes draw the same triangles again, testing
 * LEQUAL against the first's depth without writing it, and keep the first's alpha of 1. */
void emboss_draw_pass(const emboss_programs *p, emboss_pass pass, const emboss_view *v, const emboss_surface *surfaces,
                      int count);

#endif
