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
