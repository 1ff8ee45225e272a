/* Fresnel reflectance of a smooth dielectric surface (water), pure C without GL.
 *
 * cos_i is the cosine of the angle of incidence, measured from the surface normal on the side the
 * light (or the eye) is on; n is the ratio of refractive indices, far side over near side (1.333
 * looking from air into water, 1 / 1.333 looking up from under the water). */
#ifndef FRESNEL_H
#define FRESNEL_H

#include <stdbool.h>

#define FRESNEL_WATER 1.333f

/* Reflectance at normal incidence, ((n - 1) / (n + 1))^2: 0.0204 for water. */
float fresnel_r0(float n);
/* The exact unpolarised reflectance (Rs + Rp) / 2; 1 past the critical angle (n < 1) and at
 * grazing incidence. cos_i is clamped into [0, 1], so no input gives NaN but a NaN itself. */
float fresnel_exact(float cos_i, float n);
/* The s- and p-polarised parts (Rp is 0 at Brewster's angle, atan(n)). */
float fresnel_s(float cos_i, float n);
float fresnel_p(float cos_i, float n);
/* Schlick's approximation R0 + (1 - R0)(1 - cos_i)^5. */
float fresnel_schlick(float cos_i, float n);

/* The cosine of the angle of incidence at point p of a plane with unit normal, seen from eye, and
 * the index ratio that applies on the eye's side: n from above (the normal's side), 1 / n from
 * below. An eye exactly at p (no direction) counts as looking along the normal: cos 1. */
float fresnel_view_cosine(const float eye[3], const float p[3], const float normal[3], float n, float *n_seen);

/* Refraction by Snell's law exactly, for a point under a flat horizontal surface (y = surface_y)
 * seen from an eye above it: the point where the ray from point to eye crosses the surface, bending
 * so that n sin(angle in the water) = sin(angle in the air), solved by bisection (in double; the
 * condition is monotonic along the line between the two feet). An eye straight above the point
 * sees it through the surface point straight above it; a point at or above the surface is its own
 * crossing. False (out left as the point itself) when the eye is not above the surface or an input
 * is not finite. */
bool fresnel_refraction_point(const float eye[3], const float point[3], float surface_y, float n, float out[3]);
/* Where the eye sees point: on the ray from the eye through the crossing (its place on the screen is
 * exact), 1 / n as far beyond it as the point is (the apparent depth of a point seen straight down,
 * which keeps the order of points along each ray for the depth test). */
bool fresnel_apparent_point(const float eye[3], const float point[3], float surface_y, float n, float out[3]);

#endif
