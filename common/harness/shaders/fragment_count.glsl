// The step-through's fragment count: a full-screen triangle of one value, drawn once for each n
// from 1 up where the stencil holds at least n (the stencil counted the pass's fragments), so a
// pixel keeps the value of the largest n: its count, over the scale the step-through reads it by.
uniform float u_value;
#ifdef FRAGMENT_SHADER
out vec4 frag_color;
void main()
{
    frag_color = vec4(u_value);
}
#endif
