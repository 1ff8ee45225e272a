// The room's ordinary surfaces: texture times (ambient + diffuse) of one point light, per pixel.
// u_mirror is applied after lighting, so a reflected object keeps the light it has in the room;
// BL_CLIP_DISTANCE(dot(u_clip_plane, world)) lets a reflection clip at its mirror (gl_ClipDistance[0]).
uniform mat4 u_view_projection;
uniform mat4 u_model;
uniform mat4 u_mirror;
uniform vec4 u_clip_plane;
uniform vec3 u_light;
uniform float u_ambient;
uniform float u_alpha;
uniform vec4 u_tint;
uniform sampler2D u_texture;

BL_CLIP_VARYING // the clip distance, where the GLSL has no gl_ClipDistance (shader.c)
#ifdef VERTEX_SHADER
in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;
in vec4 a_color;
out vec3 v_world;
out vec3 v_normal;
out vec2 v_texcoord;
out vec4 v_color;
void main()
{
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world = world.xyz;
    v_normal = mat3(u_model) * a_normal; // models are rigid: no inverse transpose needed
    v_texcoord = a_texcoord;
    v_color = a_color;
    BL_CLIP_DISTANCE(dot(u_clip_plane, world));
    gl_Position = BL_JITTERED(u_view_projection * (u_mirror * world));
}
#endif

#ifdef FRAGMENT_SHADER
in vec3 v_world;
in vec3 v_normal;
in vec2 v_texcoord;
in vec4 v_color;
out vec4 frag_color;
void main()
{
    BL_CLIP_FRAGMENT();
    vec3 to_light = u_light - v_world;
    float d = length(to_light);
    float lambert = d > 0.0 ? max(dot(normalize(v_normal), to_light / d), 0.0) : 1.0;
    float light = u_ambient + (1.0 - u_ambient) * lambert * 1.8 / (1.0 + 0.08 * d * d);
    vec4 texel = BL_TEXTURE(u_texture, v_texcoord) * v_color * u_tint;
    frag_color = vec4(min(texel.rgb * light, vec3(1.0)), texel.a * u_alpha);
}
#endif
