/* Planar mirrors by reflecting geometry through a plane: the pure math (no GL), and the reflection
 * pass with every GL state it needs written where it draws. Reused by 02, 07 and 99. */
#ifndef MIRROR_H
#define MIRROR_H

#include <stdbool.h>
#include "camera.h"
#include "gl.h"
#include "mesh.h"
#include "room.h"
#include "target.h"

/* The plane n.x + d = 0 with |n| = 1; the mirror's reflecting side is where n.x + d > 0. */
typedef struct mirror_plane {
    float n[3];
    float d;
} mirror_plane;

/* The plane through point with normal (any length); false for a zero or non-finite normal. */
bool mirror_plane_through(const float normal[3], const float point[3], mirror_plane *out);
/* The plane a x + b y + c z + d = 0, normalised; false when (a, b, c) is zero or not finite. */
bool mirror_plane_from_equation(float a, float b, float c, float d, mirror_plane *out);
float mirror_signed_distance(const mirror_plane *p, const float point[3]);
/* True when the eye is on the reflecting side: from behind or exactly in the plane a mirror
 * shows nothing, and its reflection pass draws nothing. */
bool mirror_faces(const mirror_plane *p, const float eye[3]);

/* The reflection through the plane, column-major: upper 3x3 I - 2 n n^T, translation -2 d n.
 * Its determinant is -1 (it turns the winding of every triangle) and M * M = I. */
void mirror_matrix(const mirror_plane *p, float m[16]);
/* The point reflected through the plane (the eye of the reflected view). */
void mirror_point(const mirror_plane *p, const float point[3], float out[3]);
/* The plane as a clip plane (a, b, c, d) for gl_ClipDistance: keeps the reflecting side. */
void mirror_clip_plane(const mirror_plane *p, float out[4]);

/* "premirrored": the reflected geometry as data, built once. Vertices are mirrored and the
 * winding reversed, so front faces stay front faces and drawing needs no matrix or cull change. */
bl_mesh_data mirror_mesh(const bl_mesh_data *src, const mirror_plane *p);

/* --- GL: the reflection pass, as 01, 99 (and every room with a planar mirror) draw it --- */
/* How a reflection is kept inside its mirror. */
typedef enum {
    MIRROR_MASK_DEPTH,           /* the depth buffer alone: the real scene, drawn after, covers what
                                  * leaks outside the aperture (the technique) */
    MIRROR_PREMIRRORED,          /* the same, with geometry the caller built mirrored (mirror_mesh) */
    MIRROR_MASK_STENCIL,         /* only where the stencil holds the mirror's reference (the textbook) */
    MIRROR_MASK_STENCIL_CLIPPED, /* and clipped at the plane: nothing behind the mirror comes through */
} mirror_mask;

typedef struct mirror_reflection {
    const mirror_plane *plane;
    const float *eye; /* 3: the viewer, who must be on the reflecting side */
    mirror_mask mask;
    int stencil_ref;    /* the aperture's value in the stencil, for the stencil masks */
    const int *scissor; /* 4: the mirror's rectangle on the screen (x, y, w, h), or NULL */
} mirror_reflection;

/* What the caller's scene is drawn through: the mirror matrix (NULL for MIRROR_PREMIRRORED: the data
 * is mirrored already) and the clip plane to keep (NULL: no clipping). */
typedef struct mirror_view {
    const float *matrix;     /* 16 */
    const float *clip_plane; /* 4, for gl_ClipDistance[0] */
    const int *scissor;      /* as in the reflection */
} mirror_view;
typedef void mirror_draw_fn(const mirror_view *view, void *ctx);

/* The stencil methods' first step: draw_aperture's triangles write r->stencil_ref into the stencil
 * where they pass the depth test, and neither colour nor depth. False, drawing nothing, when the
 * eye is not on the reflecting side. */
bool mirror_mark_aperture(const mirror_reflection *r, void (*draw_aperture)(void *ctx), void *ctx);
/* The reflection: the scene drawn through the mirror matrix with its winding reversed (the matrix
 * turns every triangle over), masked as r->mask says. False, drawing nothing, when the eye is not on
 * the reflecting side: from behind, or in its plane, a mirror shows nothing. */
bool mirror_draw_reflection(const mirror_reflection *r, mirror_draw_fn *draw_scene, void *ctx);

/* render_to_texture, the way most engines do it: the reflection drawn into a texture of its own,
 * then the mirror's surface drawn with that texture by projective texturing. The texture covers
 * the mirror's screen rectangle, at scale times its size (1, or 0.5 for a texture of a quarter of
 * the texels). */
typedef struct mirror_texture {
    bl_target target; /* its colour texture (linear) and depth, made larger only when a rectangle needs it */
    int rect[4];      /* the rectangle it covers, in output pixels (x, y from the bottom left) */
    float scale;      /* texels an output pixel */
    bool drawn;       /* the reflection of this frame is in it */
    GLuint program;   /* mirror.glsl */
} mirror_texture;
bool mirror_texture_init(mirror_texture *t);
void mirror_texture_cleanup(mirror_texture *t);
/* The reflection into t: r's plane and eye (r->scissor: the mirror's screen rectangle, required),
 * the scene through the mirror matrix, clipped at the plane (nothing masks it in a texture of its
 * own), winding reversed; then target_fbo and its whole output_width x output_height viewport are
 * bound again. False, drawing nothing, when the mirror faces away or is not on the screen. */
bool mirror_draw_reflection_to_texture(const mirror_reflection *r, mirror_texture *t, float scale, GLuint target_fbo,
                                       int output_width, int output_height, mirror_draw_fn *draw_scene, void *ctx);
/* The mirror's surface (its aperture's mesh) with t's texture, replacing what is there; depth tested,
 * not written (the mirror's own surface, drawn next at the same depth, writes it). */
void mirror_draw_textured(const mirror_texture *t, const bl_mesh *aperture, const float view_projection[16],
                          int output_width, int output_height);

/* The mirrors' own surfaces over their reflections, blended by their alpha (the glass's sheen, the
 * floor's polish), the frame's alpha kept as it is. */
typedef struct mirror_surface {
    const bl_mesh *mesh;
    GLuint texture;
    const float *tint; /* 4, or NULL: white */
    float alpha;
} mirror_surface;
void mirror_draw_surfaces(const bl_lit *lit, const float view_projection[16], const float light[3],
                          const mirror_surface *surfaces, int count);

/* --- the shared room's two mirrors (01, 99): the floor and the back wall's opening --- */
enum { MIRROR_FLOOR, MIRROR_WALL, MIRROR_ROOM_COUNT };
typedef struct mirror_room {
    mirror_plane plane[MIRROR_ROOM_COUNT];
    int aperture[MIRROR_ROOM_COUNT];             /* the room part that is each mirror's surface */
    unsigned reflected_parts[MIRROR_ROOM_COUNT]; /* what each reflects: every part but its own plane */
    float alpha[MIRROR_ROOM_COUNT];              /* each surface's alpha over its reflection */
} mirror_room;
/* parts: the room parts that stand in the scene (01's crossing case leaves out the pedestal). */
void mirror_room_init(mirror_room *m, unsigned parts);

#endif
