// HUD text: stb_easy_font quads as triangles, positions in pixels from the top left.
uniform vec2 u_viewport;
uniform vec4 u_color;

#ifdef VERTEX_SHADER
layout(location = 0) in vec2 a_position;
void main()
{
    vec2 ndc = a_position / u_viewport * 2.0 - 1.0;
    gl_Position = BL_JITTERED(vec4(ndc.x, -ndc.y, 0.0, 1.0));
}
#endif

#ifdef FRAGMENT_SHADER
out vec4 frag_color;
void main() { frag_color = u_color; }
#endif
