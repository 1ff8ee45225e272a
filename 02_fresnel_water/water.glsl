// The water surface: black, alpha = 1 - F, so the blend leaves F times the reflection drawn before.
// u_fresnel 0: F was computed per vertex on the CPU (a_color.a holds 1 - F); 1: Schlick per pixel;
// 2: exact Fresnel per pixel.
uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform vec3 u_normal;
uniform float u_n;
uniform int u_fresnel;

#ifdef VERTEX_SHADER
in vec3 a_position;
in vec4 a_color;
out vec3 v_world;
out float v_alpha;
void main()
{
    v_world = a_position;
    v_alpha = a_color.a;
    gl_Position = BL_JITTERED(u_view_projection * vec4(a_position, 1.0));
}
#endif

#ifdef FRAGMENT_SHADER
in vec3 v_world;
in float v_alpha;
out vec4 frag_color;

float fresnel_exact(float c, float n)
{
    float sin2_t = (1.0 - c * c) / (n * n);
    if (sin2_t >= 1.0)
        return 1.0;
    float cos_t = sqrt(1.0 - sin2_t);
    float rs = (c - n * cos_t) / (c + n * cos_t);
    float rp = (n * c - cos_t) / (n * c + cos_t);
    return 0.5 * (rs * rs + rp * rp);
}

float fresnel_schlick(float c, float n)
{
    float r0 = (n - 1.0) / (n + 1.0);
    r0 *= r0;
    float m = 1.0 - c;
    return r0 + (1.0 - r0) * m * m * m * m * m;
}

void main()
{
    float alpha = v_alpha;
    if (u_fresnel != 0) {
        vec3 v = u_eye - v_world;
        float len = length(v);
        float c = len > 0.0 ? clamp(dot(v, u_normal) / len, 0.0, 1.0) : 1.0;
        alpha = 1.0 - (u_fresnel == 1 ? fresnel_schlick(c, u_n) : fresnel_exact(c, u_n));
    }
    frag_color = vec4(0.0, 0.0, 0.0, alpha);
}
#endif
