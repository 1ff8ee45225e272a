// 04_lightmap_add's lobe passes (lobes.h, lobes_mode): the GL_ADD texture environment
// min(1, vertex light + lobe texel * lobe colour), its parts alone, the one-pass versions, and
// (MODE_BLEND_ENV) Performer 2.1's GL_BLEND environment, whose constant colour was the only fade it
// honoured. MODE: one program per lobes_mode, built with it and the names defined (see lightmap.glsl).
uniform mat4 u_view_projection;
uniform vec3 u_lobe_colour;
uniform sampler2D u_texture;
uniform sampler2DArray u_lobes;

#ifdef VERTEX_SHADER
in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;
in vec4 a_color;
out vec2 v_texcoord;
out vec2 v_lobe;
flat out float v_layer;
out vec3 v_light;
void main()
{
    vec3 c = lightmap_coord(a_position, a_normal);
    v_texcoord = a_texcoord;
    v_lobe = c.xy;
    v_layer = c.z;
    v_light = a_color.rgb; // the local light, computed per vertex on the CPU each frame
    gl_Position = BL_JITTERED(u_view_projection * vec4(a_position, 1.0));
}
#endif

#ifdef FRAGMENT_SHADER
in vec2 v_texcoord;
in vec2 v_lobe;
flat in float v_layer;
in vec3 v_light;
out vec4 frag_color;
void main()
{
    vec3 base = BL_TEXTURE(u_texture, v_texcoord).rgb;
    vec3 lobe = BL_TEXTURE(u_lobes, vec3(v_lobe, v_layer)).r * u_lobe_colour;
    vec3 c;
    if (MODE == MODE_ADD)
        c = v_light + lobe; // GL_ADD: the 8-bit target clamps it to 1 before the multiply blend, as GL_ADD's stage did
    else if (MODE == MODE_LOBE_ONLY)
        c = min(vec3(1.0), lobe);
    else if (MODE == MODE_VERTEX_ONLY)
        c = min(vec3(1.0), v_light);
    else if (MODE == MODE_BLEND_ENV) // GL_BLEND: Cv = Cf (1 - Ct) + Cc Ct, the environment colour Cc the fade
        c = min(vec3(1.0), v_light * (1.0 - BL_TEXTURE(u_lobes, vec3(v_lobe, v_layer)).r) + lobe);
    else if (MODE == MODE_SINGLE)
        c = base * min(vec3(1.0), v_light + lobe);
    else
        c = base * (v_light + lobe);               // float: nothing clamps
    frag_color = vec4(c, 1.0);
}
#endif
