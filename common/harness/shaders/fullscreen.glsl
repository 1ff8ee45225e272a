// The vertex shader of the harness's full-screen passes (given to each program before its own
// source): one triangle over the viewport, three vertices from gl_VertexID, no buffers.
#ifdef VERTEX_SHADER
void main()
{
    vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID & 2) * 2 - 1);
    gl_Position = BL_JITTERED(vec4(p, 0.0, 1.0));
}
#endif
