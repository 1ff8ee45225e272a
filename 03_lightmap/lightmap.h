/* Light maps: lighting richer than per-vertex lighting, by multiplying an already textured frame
 * with a light-map texture drawn on a second, simpler set of geometry.
 *
 * The room's six surfaces (floor, ceiling, four walls) each have a light map, one layer of a 2D
 * array texture, addressed by the surface's own frame: a point p = origin + s u + t v of the
 * surface has light-map coordinates (s, t). Both the detailed base geometry and the simple
 * light-map geometry derive (s, t) from their positions this way, so they agree wherever they
 * overlap, however each is tessellated. 04_lightmap_add reuses all of it. */
#ifndef LIGHTMAP_H
#define LIGHTMAP_H

#include <stdbool.h>
#include "mesh.h"
#include "room.h"

enum {
    LIGHTMAP_FLOOR,
    LIGHTMAP_CEILING,
    LIGHTMAP_WALL_WEST,
    LIGHTMAP_WALL_EAST,
    LIGHTMAP_WALL_BACK,
    LIGHTMAP_WALL_FRONT,
    LIGHTMAP_SURFACES
};

/* A surface: the points origin + s u + t v, s and t in [0, 1], facing normal (into the room). */
typedef struct lightmap_surface {
    float origin[3], u[3], v[3], normal[3];
} lightmap_surface;

/* --- pure C --- */
void lightmap_room_surface(int surface, lightmap_surface *out);
void lightmap_surface_point(const lightmap_surface *s, float si, float ti, float out[3]);
/* The surface a normal belongs to (its dominant axis and sign), as the shader decides it. */
int lightmap_surface_of(const float normal[3]);

/* A spotlight: full intensity inside cos_inner, none outside cos_outer, smooth between. */
typedef struct lightmap_spot {
    float position[3], direction[3]; /* direction: unit */
    float cos_outer, cos_inner, intensity;
} lightmap_spot;

/* Aims a spot from position at target; false when they coincide, a value is not finite, or the
 * angles are not 0 <= inner < outer < 90 degrees. */
bool lightmap_spot_aim(lightmap_spot *s, const float position[3], const float target[3], float outer_degrees,
                       float inner_degrees, float intensity);
/* Irradiance at p with unit normal n: intensity cos(incidence) cone / (d^2 + 0.25); 0 behind the
 * surface, outside the cone, or at the lamp itself. Never NaN for finite input. */
float lightmap_spot_irradiance(const lightmap_spot *s, const float p[3], const float n[3]);
float lightmap_irradiance(float ambient, const lightmap_spot *spots, int count, const float p[3], const float n[3]);
/* The bumplogo room's three spots from the ceiling: on the picture, the left wall and the floor. */
enum { LIGHTMAP_ROOM_SPOTS = 3 };
void lightmap_room_spots(lightmap_spot out[LIGHTMAP_ROOM_SPOTS]);

/* Bakes one value per texel centre of every surface: size x size x LIGHTMAP_SURFACES floats,
 * layer by layer, rows bottom to top (s along a row); NULL when out of memory. */
typedef float (*lightmap_texel_fn)(int surface, const float p[3], const float n[3], void *user);
float *lightmap_bake(int size, lightmap_texel_fn texel, void *user);

/* --- GL --- */
/* The room's light maps as a texture array (R8, size x size a surface): its three spots over an
 * ambient of 0.12, baked; 0 when out of memory. */
GLuint lightmap_room_texture(int size);
/* Binds program (lightmap_program's) for a view: the base texture on unit 0, the light maps on 1. */
GLuint lightmap_use(GLuint program, const float view_projection[16], GLuint lightmaps);
/* The base texture's filter for the next draws: sampler on its unit (its own LOD bias and
 * anisotropy set), or 0 for the texture's own trilinear filter. */
void lightmap_texture_filter(GLuint sampler);
/* The simple set, built from the outline of the detailed one: for each surface, a fan from its
 * centre to the base vertices that lie on its border, at their exact positions, and no others.
 * Far fewer triangles than the base; and because both sets trace the same border through the
 * same vertices, they rasterise to exactly the same pixels, which a coarser grid of the same
 * rectangle would not (its straight edge and the base's many-vertex edge snap differently by a
 * subpixel, and a pixel on a corner would take the neighbouring surface's light). */
bl_mesh_data lightmap_outline_mesh(const bl_mesh_data *const *base, int count);
/* The naive simple set, for comparison: one quad per surface. */
bl_mesh_data lightmap_quads_mesh(void);
/* The room's surfaces of the base pass: floor, ceiling, walls and the picture; parts is a mask of
 * (1 << BL_ROOM_...) bits, LIGHTMAP_ROOM_ALL for all of them (99 light-maps the walls only). */
#define LIGHTMAP_ROOM_ALL                                                                                              \
    ((1u << BL_ROOM_FLOOR) | (1u << BL_ROOM_CEILING) | (1u << BL_ROOM_SIDE_WALLS) | (1u << BL_ROOM_BACK_WALL) |        \
     (1u << BL_ROOM_OPENING))
/* That outline for those of the room's surfaces in parts. */
bl_mesh_data lightmap_room_outline(const bl_room *room, unsigned parts);
/* lightmap.glsl for one mode (LIGHTMAP_BASE ...) with its surface frames set; 0 on failure (the log
 * is printed). */
#define LIGHTMAP_MODE_LIST(X) X(BASE) X(LIGHT) X(SINGLE) X(SINGLE_2X)
#define LIGHTMAP_MODE(name) LIGHTMAP_##name,
enum { LIGHTMAP_MODE_LIST(LIGHTMAP_MODE) LIGHTMAP_MODE_COUNT };
GLuint lightmap_program(int mode);
/* Every mode's program, in program[mode]; false if one fails. */
bool lightmap_programs_init(GLuint program[LIGHTMAP_MODE_COUNT]);
void lightmap_programs_cleanup(GLuint program[LIGHTMAP_MODE_COUNT]);
/* surface.glsl, to put before a shader of one's own (bl_program's defines) that calls
 * lightmap_coord(); then lightmap_set_surfaces() on the program. */
const char *lightmap_surface_source(void);
/* Loads the surface frames into a program whose source starts with surface.glsl. */
void lightmap_set_surfaces(GLuint program);
/* Those surfaces in parts, through a program with u_texture on unit 0. */
void lightmap_draw_room_surfaces(const bl_room *room, GLuint program, unsigned parts);

typedef enum { LIGHTMAP_DEPTH_OFFSET, LIGHTMAP_DEPTH_LEQUAL, LIGHTMAP_DEPTH_LESS } lightmap_depth_fix;
/* The multiply pass: the light set drawn through the bound program (lightmap_use) with
 * (GL_DST_COLOR, GL_ZERO), or doubled (GL_DST_COLOR, GL_SRC_COLOR); depth writes off and the depth
 * test that lets coplanar geometry of another tessellation through (LIGHTMAP_DEPTH_OFFSET, the fix;
 * the other two show the fighting it fixes). */
void lightmap_draw_multiply(const bl_mesh *light_set, bool doubled, lightmap_depth_fix fix);

#endif
