#include "fresnel.h"

#include <math.h>

float fresnel_r0(float n)
{
    float r = (n - 1.0f) / (n + 1.0f);
    return r * r;
}

static float clamp01(float x) { return x < 0.0f ? 0.0f : x > 1.0f ? 1.0f : x; }

/* cos of the refracted angle from Snell's law; negative when the light is totally reflected. */
static float cos_transmitted(float cos_i, float n)
{
    float sin2_t = (1.0f - cos_i * cos_i) / (n * n);
    return sin2_t >= 1.0f ? -1.0f : sqrtf(1.0f - sin2_t);
}

float fresnel_s(float cos_i, float n)
{
    cos_i = clamp01(cos_i);
    float cos_t = cos_transmitted(cos_i, n);
    if (cos_t < 0.0f)
        return 1.0f;
    float r = (cos_i - n * cos_t) / (cos_i + n * cos_t); /* denominator > 0: cos_t > 0 here */
    return r * r;
}

float fresnel_p(float cos_i, float n)
{
    cos_i = clamp01(cos_i);
    float cos_t = cos_transmitted(cos_i, n);
    if (cos_t < 0.0f)
        return 1.0f;
    float r = (n * cos_i - cos_t) / (n * cos_i + cos_t);
    return r * r;
}

float fresnel_exact(float cos_i, float n) { return 0.5f * (fresnel_s(cos_i, n) + fresnel_p(cos_i, n)); }

float fresnel_schlick(float cos_i, float n)
{
    float r0 = fresnel_r0(n), m = 1.0f - clamp01(cos_i);
    return r0 + (1.0f - r0) * m * m * m * m * m;
}

float fresnel_view_cosine(const float eye[3], const float p[3], const float normal[3], float n, float *n_seen)
{
    float v[3] = {eye[0] - p[0], eye[1] - p[1], eye[2] - p[2]};
    float len = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    float c = len > 0.0f ? (v[0] * normal[0] + v[1] * normal[1] + v[2] * normal[2]) / len : 1.0f;
    if (!(len > 0.0f) || !isfinite(c))
        c = 1.0f; /* the eye at the point itself (or coordinates so large the length overflowed) */
    *n_seen = c >= 0.0f ? n : 1.0f / n;
    return clamp01(fabsf(c));
}

static bool finite3(const float v[3]) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

bool fresnel_refraction_point(const float eye[3], const float point[3], float surface_y, float n, float out[3])
{
    out[0] = point[0], out[1] = point[1], out[2] = point[2];
    if (!finite3(eye) || !finite3(point) || !isfinite(surface_y) || !(n > 0) || !isfinite(n))
        return false;
    double he = (double)eye[1] - surface_y, hp = (double)surface_y - point[1];
    if (!(he > 0))
        return false; /* the eye at or under the surface: no ray from above */
    out[1] = surface_y;
    if (!(hp > 0))
        return true; /* at or above the surface: no bending */
    double dx = (double)eye[0] - point[0], dz = (double)eye[2] - point[2], d = sqrt(dx * dx + dz * dz);
    if (!(d > 0)) {
        out[0] = point[0], out[2] = point[2]; /* straight above: the vertical ray */
        return true;
    }
    /* x from the point's foot towards the eye's: n x / |(x, hp)| - (d - x) / |(d - x, he)| rises from
     * -d / |(d, he)| < 0 at x = 0 to n d / |(d, hp)| > 0 at x = d. */
    double lo = 0, hi = d;
    for (int k = 0; k < 80 && hi - lo > 1e-12 * d; k++) {
        double x = 0.5 * (lo + hi);
        double f = n * x / sqrt(x * x + hp * hp) - (d - x) / sqrt((d - x) * (d - x) + he * he);
        if (f < 0)
            lo = x;
        else
            hi = x;
    }
    double x = 0.5 * (lo + hi);
    out[0] = (float)(point[0] + dx / d * x);
    out[2] = (float)(point[2] + dz / d * x);
    return true;
}

bool fresnel_apparent_point(const float eye[3], const float point[3], float surface_y, float n, float out[3])
{
    float s[3];
    bool ok = fresnel_refraction_point(eye, point, surface_y, n, s);
    out[0] = point[0], out[1] = point[1], out[2] = point[2];
    if (!ok)
        return false;
    double ray[3] = {(double)s[0] - eye[0], (double)s[1] - eye[1], (double)s[2] - eye[2]};
    double len = sqrt(ray[0] * ray[0] + ray[1] * ray[1] + ray[2] * ray[2]);
    double beyond = sqrt(((double)point[0] - s[0]) * (point[0] - s[0]) + ((double)point[1] - s[1]) * (point[1] - s[1]) +
                         ((double)point[2] - s[2]) * (point[2] - s[2]));
    if (!(len > 0))
        return true; /* the eye on the surface point itself: nothing to extend */
    for (int k = 0; k < 3; k++)
        out[k] = (float)(s[k] + ray[k] / len * beyond / n);
    return true;
}
