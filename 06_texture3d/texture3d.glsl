// 06_texture3d. MODE (defined when the program is built, with the names of texgen.h's
// TEXGEN_DRAW_MODE_LIST) MODE_3D: the technique, one pass through the 3D texture with r from the texgen
// plane; MODE_SLICE: one slice of the multipass method, as a 2D texture weighted by the hat of r per
// vertex; MODE_REFERENCE: r per fragment into a float 3D texture; MODE_LIT: MODE_3D lit by a point
// light, min(1, 2 T (a + (1 - a) max(0, L.N))) with the room's ambient a: the emboss's mean without
// its bumps, for the copies of an embossed object seen in a mirror (99), which mostly show the side
// the emboss (no ambient term) would leave black; MODE_ARRAY: the slices as a 2D array texture,
// mipmapped per slice: the two nearest r fetched and blended by r's hat weights; MODE_LIT_ARRAY:
// MODE_LIT's light on MODE_ARRAY's array, for a copy seen small, where the slices' fine lines would
// alias without mipmaps (99's reflections).
uniform mat4 u_view_projection;
uniform mat4 u_mirror;       // applied after texgen and lighting: a reflection keeps r and light
uniform vec4 u_clip_plane;   // gl_ClipDistance[0], for a reflection clipped at its mirror
uniform vec4 u_plane;        // r = dot(u_plane.xyz, position) + u_plane.w, object-linear
uniform int u_slice, u_slices;
uniform bool u_repeat;
uniform bool u_shaded;       // a fixed light, so the shape reads (99 uses the texture alone)
uniform vec3 u_light;        // MODE_LIT's light
uniform sampler3D u_volume;
uniform sampler2D u_slice_texture;
uniform sampler2DArray u_array;

BL_CLIP_VARYING // the clip distance, where the GLSL has no gl_ClipDistance (shader.c)
#ifdef VERTEX_SHADER
in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;
out float v_shade;           // a fixed light, only so the shape reads; the same factor for every method
out vec2 v_texcoord;
out vec3 v_object;
out float v_r;
out float v_weight;
out vec3 v_normal;

// texgen_slice_weight() of texgen.c
float slice_weight(float r, int k, int n, bool repeat)
{
    if (n <= 1)
        return 1.0;
    float u = r * float(n) - 0.5, d;
    if (repeat) {
        d = mod(u - float(k), float(n));
        d = min(d, float(n) - d);
    } else {
        d = abs(clamp(u, 0.0, float(n - 1)) - float(k));
    }
    return max(0.0, 1.0 - d);
}

void main()
{
    v_shade = u_shaded ? 0.45 + 0.55 * max(dot(normalize(a_normal), normalize(vec3(0.4, 0.8, 0.6))), 0.0) : 1.0;
    v_texcoord = a_texcoord;
    v_object = a_position;
    v_r = dot(u_plane.xyz, a_position) + u_plane.w;
    v_weight = MODE == MODE_SLICE ? slice_weight(v_r, u_slice, u_slices, u_repeat) : 1.0;
    v_normal = a_normal;
    BL_CLIP_DISTANCE(dot(u_clip_plane, vec4(a_position, 1.0)));
    gl_Position = BL_JITTERED(u_view_projection * (u_mirror * vec4(a_position, 1.0)));
}
#endif

#ifdef FRAGMENT_SHADER
in float v_shade;
in vec2 v_texcoord;
in vec3 v_object;
in float v_r;
in float v_weight;
in vec3 v_normal;
out vec4 frag_color;
// The slices at (s, t) and r: MODE_ARRAY's array, its two slices nearest r blended as the 3D texture's
// filter blends them (slice k centred at r = (k + 1/2) / n), else the 3D texture.
vec4 slices_at(vec2 st, float r)
{
    if (MODE != MODE_ARRAY && MODE != MODE_LIT_ARRAY)
        return BL_TEXTURE(u_volume, vec3(st, r));
    float n = float(u_slices), u = r * n - 0.5;
    u = u_repeat ? u : clamp(u, 0.0, n - 1.0);
    float k0 = floor(u), f = u - k0;
    float k1 = k0 + 1.0;
    k0 = u_repeat ? mod(k0, n) : k0;
    k1 = u_repeat ? mod(k1, n) : min(k1, n - 1.0);
    return mix(BL_TEXTURE(u_array, vec3(st, k0)), BL_TEXTURE(u_array, vec3(st, k1)), f);
}

void main()
{
    BL_CLIP_FRAGMENT();
    vec4 c;
    if (MODE == MODE_LIT || MODE == MODE_LIT_ARRAY) {
        vec3 l = u_light - v_object;
        float lambert = dot(l, l) > 0.0 ? max(dot(normalize(v_normal), normalize(l)), 0.0) : 0.0;
        const float ambient = 0.35; // bl_lit's
        c = slices_at(v_texcoord, v_r);
        frag_color = vec4(min(vec3(1.0), 2.0 * c.rgb * (ambient + (1.0 - ambient) * lambert)), c.a);
        return;
    }
    if (MODE == MODE_3D || MODE == MODE_ARRAY) {
        c = slices_at(v_texcoord, v_r);
    } else if (MODE == MODE_SLICE) {
        c = v_weight * BL_TEXTURE(u_slice_texture, v_texcoord);
    } else {
        c = BL_TEXTURE(u_volume, vec3(v_texcoord, dot(u_plane.xyz, v_object) + u_plane.w));
    }
    frag_color = vec4(c.rgb * v_shade, c.a);
}
#endif
