/* Planar mirrors by reflecting geometry through a plane: the pure math (no GL) and the few GL
 * state changes the technique needs. Reused by 02, 07 and 99. */
#ifndef MIRROR_H
#define MIRROR_H

#include <stdbool.h>
#include "camera.h"
#include "mesh.h"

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

/* Drawing through the matrix instead: the reflection turns the winding, so the front face is
 * clockwise while reflected geometry is drawn. */
void mirror_begin_reversed_winding(void);
void mirror_end_reversed_winding(void);

/* The textbook alternative: the mirror's aperture in the stencil buffer. */
void mirror_stencil_mark(int ref);  /* draws that follow write ref where they pass the depth test */
void mirror_stencil_only(int ref);  /* draws that follow land only where the stencil holds ref */
/* Marking alone: draws that follow write ref where they pass the depth test, and neither colour nor
 * depth; end restores both writes. */
void mirror_stencil_mark_aperture(int ref);
void mirror_stencil_end_aperture(void);

/* Drawing only where the mirror can be seen: the scissor on the screen rectangle (rect) of its
 * aperture's hull; false, and no scissor, when none of the aperture is on the viewport. */
bool mirror_begin_scissor(const float view_projection[16], const bl_hull aperture, const int viewport[4], int rect[4]);

/* The mirrors' own surfaces over their reflections: blended by their alpha (the glass's sheen, the
 * floor's polish), the frame's alpha kept as it is. */
void mirror_begin_surfaces(void);

#endif
