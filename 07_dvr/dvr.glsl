// 07_dvr. MODE (with the names of dvr.h's DVR_MODE_LIST) MODE_BICUBIC: the bicubic
// (Catmull-Rom) upscale; MODE_FLAT: a flat colour (the cursor); MODE_LOAD: a load pass (eight
// texture reads per pixel, of a white texture: it costs, it changes nothing). (MODE_BILINEAR, a
// bilinear upscale in a shader, is kept for comparison: the scaling blit is faster.)
uniform sampler2D u_source;   // the copied frame; the rendered region is its (0, 0)..(u_region)
uniform vec2 u_region;        // the resized viewport, pixels
uniform vec2 u_output;        // the output, pixels
uniform vec4 u_colour;

#ifdef VERTEX_SHADER
layout(location = 0) in vec2 a_xy;
void main()
{
    gl_Position = BL_JITTERED(vec4(a_xy, 0.0, 1.0));
}
#endif

#ifdef FRAGMENT_SHADER
out vec4 frag_color;

// The region's texel at integer coordinates, clamped to the region (nothing outside leaks in).
vec4 texel(vec2 p)
{
    return texelFetch(u_source, ivec2(clamp(p, vec2(0.0), u_region - 1.0)), 0);
}

vec4 catmull_rom(vec2 p)
{
    vec2 base = floor(p - 0.5), f = p - 0.5 - base;
    vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f));
    vec2 w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
    vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f));
    vec2 w3 = f * f * (-0.5 + 0.5 * f);
    vec4 sum = vec4(0.0);
    for (int j = 0; j < 4; j++) {
        float wy = j == 0 ? w0.y : j == 1 ? w1.y : j == 2 ? w2.y : w3.y;
        for (int i = 0; i < 4; i++) {
            float wx = i == 0 ? w0.x : i == 1 ? w1.x : i == 2 ? w2.x : w3.x;
            sum += wx * wy * texel(base + vec2(float(i) - 1.0, float(j) - 1.0));
        }
    }
    return sum;
}

void main()
{
    if (MODE == MODE_FLAT) {
        frag_color = u_colour;
        return;
    }
    if (MODE == MODE_LOAD) { // a load pass: eight texture reads per pixel, as a small post-process filter makes
        vec2 p = gl_FragCoord.xy / 16.0;
        vec4 sum = vec4(0.0);
        for (int i = 0; i < 8; i++)
            sum += texture(u_source, p + vec2(0.37, 0.61) * float(i));
        frag_color = sum / 8.0;
        return;
    }
    // The output pixel's centre, in region texels: the region spans the whole output.
    vec2 p = gl_FragCoord.xy * u_region / u_output;
    if (MODE == MODE_BILINEAR) {
        frag_color = texture(u_source, p / u_region); // bilinear, clamped at the texture's edge
    } else {
        frag_color = clamp(catmull_rom(p), 0.0, 1.0); // Catmull-Rom overshoots at edges: clamp
    }
}
#endif
