/* Light lobes added to a per-vertex local light (the GL_ADD texture environment), then multiplied
 * into the textured frame: the pools of light a light map gives, plus a light that moves.
 *
 * The lobe geometry is the room's surfaces again, split into portions (floor, ceiling, side
 * walls, back wall, picture), each with its own colour that fades up and down in its own phase.
 * The lobe texture is one layer per surface, addressed as 03_lightmap's light maps are. */
#ifndef LOBES_H
#define LOBES_H

#include <stdbool.h>
#include "mesh.h"
#include "room.h"

enum { LOBE_PORTIONS = 5 };

/* --- pure C --- */
/* The local light at a vertex: ambient + diffuse of a point light with soft distance falloff,
 * each channel in [0, 1.05]; the same on every call for the same input, finite for finite input
 * (a vertex at the light gets the ambient only). */
void lobes_vertex_light(const float position[3], const float normal[3], const float light[3], float out[3]);
/* Where the light is at time t: circling the room under the ceiling. */
void lobes_light_position(double t, float out[3]);
/* Portion k's fade at time t, in [0, 1]: 0.5 + 0.5 sin(2 pi t / 4 + 2 pi k / LOBE_PORTIONS), a 4 s
 * cycle with the portions' peaks spread evenly over it. */
double lobes_portion_fade(int portion, double t);
/* Portion k's lobe colour at time t, times gain: its hue times its fade. */
void lobes_portion_colour(int portion, double t, float gain, float out[3]);
/* Portion k's name: floor, ceiling, side walls, back wall, picture. */
extern const char *const lobes_portion_names[LOBE_PORTIONS];
/* The lobe texture's value at p on a surface: the sum of count Gaussian pools placed on it by a
 * fixed pseudo-random sequence (surface and index seed it), unclamped. */
float lobes_texel(int surface, int count, const float p[3], const float n[3]);

/* --- GL --- */
/* The lobes' programs, one a mode: what a lobe pass draws (lobes.glsl reads MODE == MODE_ADD):
 * ADD, min(1, vertex light + lobe * colour), GL_ADD, clamped; LOBE_ONLY, lobe * colour
 * (modulate_first's first multiply); VERTEX_ONLY, the vertex light (its second); SINGLE, base
 * texture * min(1, vertex light + lobe * colour) in one pass; FLOAT, base texture * (vertex light +
 * lobe * colour), no clamp, float lobes; BLEND_ENV, vertex light (1 - lobe) + colour * lobe,
 * GL_BLEND's environment, the fade its colour. */
#define LOBES_MODE_LIST(X) X(ADD) X(LOBE_ONLY) X(VERTEX_ONLY) X(SINGLE) X(FLOAT) X(BLEND_ENV)
#define LOBES_MODE(name) LOBES_##name,
typedef enum { LOBES_MODE_LIST(LOBES_MODE) LOBES_MODE_COUNT } lobes_mode;

typedef struct lobes {
    bl_mesh_data data[LOBE_PORTIONS];
    bl_mesh mesh[LOBE_PORTIONS]; /* dynamic: the vertex light lives in the colours */
    const bl_room *room;
    GLuint program[LOBES_MODE_COUNT], texture8, texture_float; /* a program per lobes_mode */
} lobes;

/* count lobes per surface; textures of size x size per surface, 8-bit (clamps) and float. */
bool lobes_init(lobes *l, const bl_room *room, int count, int size);
void lobes_cleanup(lobes *l);
/* Per frame, on the CPU: every vertex's local light from the light's position. */
void lobes_update(lobes *l, const float light[3]);

/* Draws the portions in the mask (bit k: portion k; LOBES_ALL) with their colours at time t, with
 * the state mode needs, written there: LOBES_ADD, LOBE_ONLY and VERTEX_ONLY are multiplied into the
 * frame, glBlendFunc(GL_DST_COLOR, GL_ZERO), over the base's depth as 03's light map is (LEQUAL,
 * polygon offset); LOBES_SINGLE and LOBES_FLOAT replace, depth LESS with writes. */
enum { LOBES_ALL = (1u << LOBE_PORTIONS) - 1, LOBES_CEILING = 1u << 1 };
void lobes_draw(const lobes *l, const float view_projection[16], lobes_mode mode, double t, float gain,
                unsigned portions);

#endif
