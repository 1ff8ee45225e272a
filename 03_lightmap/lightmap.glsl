// 03_lightmap's surfaces. MODE_BASE: the base texture alone (pass base); MODE_LIGHT: the light map
// alone, the source the multiply blend multiplies into the frame (pass lightmap); MODE_SINGLE: base
// times light map in one pass (singlepass); MODE_SINGLE_2X: min(1, 2 base light) in one pass
// (singlepass_2x). MODE and the names are defined when the program is built (lightmap.h's
// LIGHTMAP_MODE_LIST): one program per mode, so the compiler drops the other modes' work, which a
// uniform branch would not on llvmpipe.
uniform mat4 u_view_projection;
uniform sampler2D u_texture;
uniform sampler2DArray u_lightmap;

#ifdef VERTEX_SHADER
in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;
out vec2 v_texcoord;
out vec2 v_lightmap;
flat out float v_layer;
void main()
{
    vec3 c = lightmap_coord(a_position, a_normal);
    v_texcoord = a_texcoord;
    v_lightmap = c.xy;
    v_layer = c.z;
    gl_Position = BL_JITTERED(u_view_projection * vec4(a_position, 1.0));
}
#endif

#ifdef FRAGMENT_SHADER
in vec2 v_texcoord;
in vec2 v_lightmap;
flat in float v_layer;
out vec4 frag_color;
void main()
{
    vec3 base = BL_TEXTURE(u_texture, v_texcoord).rgb;
    float light = BL_TEXTURE(u_lightmap, vec3(v_lightmap, v_layer)).r;
    vec3 c = MODE == MODE_BASE     ? base
           : MODE == MODE_LIGHT    ? vec3(light)
           : MODE == MODE_SINGLE   ? base * light
           : min(vec3(1.0), 2.0 * base * light);
    frag_color = vec4(c, 1.0);
}
#endif
