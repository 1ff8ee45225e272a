// 01_reflection's render_to_texture: a mirror's surface drawn with the texture its reflection was
// rendered into, by projective texturing: each fragment reads the texel its own point projects to
// through the camera, in the texture whose corner covers the mirror's screen rectangle's.
uniform mat4 u_view_projection;
uniform vec2 u_output;   // the output's size in pixels
uniform vec2 u_origin;   // the output pixel the texture's first texel covers (the rectangle's corner)
uniform vec2 u_texels;   // texels an output pixel: the texture's scale over its size
uniform sampler2D u_reflection;

#ifdef VERTEX_SHADER
in vec3 a_position;
out vec4 v_clip;
void main()
{
    vec4 clip = u_view_projection * vec4(a_position, 1.0);
    gl_Position = BL_JITTERED(clip);
    // Where the fragment will be, a supersampled frame's jitter included (the reflection's texture
    // was drawn jittered alike): the texel it reads is the one under it.
    v_clip = BL_JITTERED(clip);
}
#endif

#ifdef FRAGMENT_SHADER
in vec4 v_clip;
out vec4 frag_color;
void main()
{
    vec2 pixel = (v_clip.xy / v_clip.w * 0.5 + 0.5) * u_output; // the divide per fragment: projective
    frag_color = vec4(texture(u_reflection, (pixel - u_origin) * u_texels).rgb, 1.0);
}
#endif
