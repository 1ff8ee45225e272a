// 05_bumpmap. MODE_LZ: Lz, the diffuse term (pass lz); MODE_HEIGHT: k h(s, t) (pass bump);
// MODE_HEIGHT_SHIFTED: k h at the shifted coordinates (pass bump_shifted); MODE_TEXTURE: the texture
// (pass texture); MODE_NORMALMAP: per-pixel Lambert with the normal map (normalmap); MODE_BLINN:
// Blinn's bump mapping from the float heights (reference). The article's variants, each drawn from
// the CPU's copy (Lz in a_color.r, the shift in a_color.gb, the shifted coordinates in a_texcoord):
// MODE_LZ_PLUS_HEIGHT: Lz + k h, the texture environment's GL_ADD, clamped as it clamps
// (emboss_two_pass); MODE_COMBINE: Lz + k h - k h' on two texture units, GL_COMBINE's add then its
// GL_SUBTRACT, each stage clamped to [0, 1] (emboss_multitexture); emboss_no_subtract, additive
// blends only: MODE_HALF_HEIGHT: (1 - k + k h) / 2, MODE_HALF_INVERTED_SHIFTED: k (1 - h') / 2, the
// inverted shifted height, which sum to (1 + k (h - h')) / 2, and MODE_LIT_TEXTURE: the lit texture
// min(1, 2 T Lz) that multiplies it, doubled.
// u_gpu: the emboss shift computed here (emboss_gpu) instead of arriving from the CPU.
// MODE and the modes' names are defined when the program is built (emboss.h's EMBOSS_MODE_LIST), one
// program per mode: a constant lets the compiler drop the other modes' work, which a uniform would
// not (llvmpipe runs the whole shader).
// SURFACE_TEXTURE (defined or not): the surface's texture T comes from another module's
// surface_texture(st, world), defined before this file with its uniforms (06's slices, for 99),
// instead of a 2D texture at (s, t).
uniform mat4 u_view_projection;
uniform bool u_gpu;
uniform vec3 u_light;
uniform float u_bump_scale;
uniform float u_texel;       // one texel in texture coordinates
uniform float u_shift_texels;
uniform sampler2D u_heights;
#ifndef SURFACE_TEXTURE
uniform sampler2D u_texture;
#ifdef FRAGMENT_SHADER
vec3 surface_texture(vec2 st, vec3 world) { return BL_TEXTURE(u_texture, st).rgb; }
#endif
#endif
uniform sampler2D u_normals;

#ifdef VERTEX_SHADER
in vec3 a_position;
in vec3 a_normal;
in vec4 a_tangent;
in vec2 a_texcoord;
in vec4 a_color;
out vec3 v_world;
out vec3 v_normal;
out vec4 v_tangent;
out vec2 v_texcoord;
out vec2 v_shifted;
out float v_lz;

// emboss_vertex() of emboss.c, the same steps in the same order.
void emboss(out float lz, out vec2 shift)
{
    lz = 0.0;
    shift = vec2(0.0);
    vec3 l = u_light - a_position;
    float big = max(abs(l.x), max(abs(l.y), abs(l.z))); // a far light: a direction, no overflow
    if (!(big > 0.0))
        return;
    l = normalize(l / big);
    vec3 n = normalize(a_normal);
    float d = dot(l, n);
    if (!(d > 0.0))
        return;
    lz = d;
    vec3 t = a_tangent.xyz - n * dot(n, a_tangent.xyz);
    float tlen = length(t);
    if (tlen > 1e-6)
        t /= tlen;
    else
        t = normalize(cross(n, cross(abs(n.x) > 0.9 ? vec3(0, 1, 0) : vec3(1, 0, 0), n)));
    vec3 b = cross(n, t) * (a_tangent.w < 0.0 ? -1.0 : 1.0);
    float x = clamp(lz / 0.3, 0.0, 1.0);
    float k = u_texel * u_shift_texels * x * x * (3.0 - 2.0 * x);
    shift = vec2(dot(l, t), dot(l, b)) * k;
}

void main()
{
    v_world = a_position;
    v_normal = a_normal;
    v_tangent = a_tangent;
    v_texcoord = a_texcoord;
    v_shifted = a_texcoord;
    v_lz = a_color.r;
    // the vertex's own coordinates back
    if (MODE == MODE_LZ_PLUS_HEIGHT || MODE == MODE_COMBINE || MODE == MODE_HALF_HEIGHT || MODE == MODE_LIT_TEXTURE)
        v_texcoord = a_texcoord - a_color.gb;
    if (u_gpu) {
        vec2 shift;
        emboss(v_lz, shift);
        if (MODE == MODE_HEIGHT_SHIFTED)
            v_texcoord += shift;
    }
    gl_Position = BL_JITTERED(u_view_projection * vec4(a_position, 1.0));
}
#endif

#ifdef FRAGMENT_SHADER
in vec3 v_world;
in vec3 v_normal;
in vec4 v_tangent;
in vec2 v_texcoord;
in vec2 v_shifted;
in float v_lz;
out vec4 frag_color;

// The perturbed unit normal in world space from a tangent-space one.
vec3 to_world(vec3 tn)
{
    vec3 n = normalize(v_normal);
    vec3 t = v_tangent.xyz - n * dot(n, v_tangent.xyz);
    t = length(t) > 1e-6 ? normalize(t) : normalize(cross(n, cross(abs(n.x) > 0.9 ? vec3(0, 1, 0) : vec3(1, 0, 0), n)));
    vec3 b = cross(n, t) * (v_tangent.w < 0.0 ? -1.0 : 1.0);
    return normalize(tn.x * t + tn.y * b + tn.z * n);
}

float diffuse(vec3 n)
{
    vec3 l = u_light - v_world;
    float big = max(abs(l.x), max(abs(l.y), abs(l.z)));
    return big > 0.0 ? max(dot(n, normalize(l / big)), 0.0) : 0.0;
}

void main()
{
    vec3 texel = surface_texture(v_texcoord, v_world);
    vec3 c;
    if (MODE == MODE_LZ) {
        c = vec3(v_lz);
    } else if (MODE == MODE_HEIGHT || MODE == MODE_HEIGHT_SHIFTED) {
        c = vec3(u_bump_scale * BL_TEXTURE(u_heights, v_texcoord).r);
    } else if (MODE == MODE_TEXTURE) {
        c = texel;
    } else if (MODE == MODE_LZ_PLUS_HEIGHT) {
        c = vec3(min(1.0, v_lz + u_bump_scale * BL_TEXTURE(u_heights, v_texcoord).r));
    } else if (MODE == MODE_COMBINE) {
        float stage0 = min(1.0, v_lz + u_bump_scale * BL_TEXTURE(u_heights, v_texcoord).r);
        c = vec3(max(0.0, stage0 - u_bump_scale * BL_TEXTURE(u_heights, v_shifted).r));
    } else if (MODE == MODE_HALF_HEIGHT) {
        c = vec3(0.5 * (1.0 - u_bump_scale + u_bump_scale * BL_TEXTURE(u_heights, v_texcoord).r));
    } else if (MODE == MODE_HALF_INVERTED_SHIFTED) {
        c = vec3(0.5 * u_bump_scale * (1.0 - BL_TEXTURE(u_heights, v_shifted).r));
    } else if (MODE == MODE_LIT_TEXTURE) {
        c = min(vec3(1.0), 2.0 * texel * v_lz);
    } else if (MODE == MODE_NORMALMAP) {
        vec3 tn = BL_TEXTURE(u_normals, v_texcoord).xyz * 2.0 - 1.0; // filtered: renormalised below
        c = 2.0 * texel * diffuse(to_world(tn));
    } else {
        // Central differences of the float heights, one texel apart, then Blinn's normal.
        vec2 du = vec2(u_texel, 0.0), dv = vec2(0.0, u_texel);
        float ds = 0.5 * (BL_TEXTURE(u_heights, v_texcoord + du).r -
                          BL_TEXTURE(u_heights, v_texcoord - du).r);
        float dt = 0.5 * (BL_TEXTURE(u_heights, v_texcoord + dv).r -
                          BL_TEXTURE(u_heights, v_texcoord - dv).r);
        vec3 tn = normalize(vec3(-u_bump_scale * ds, -u_bump_scale * dt, 1.0));
        c = min(vec3(1.0), 2.0 * texel * diffuse(to_world(tn)));
    }
    frag_color = vec4(c, 1.0);
}
#endif
