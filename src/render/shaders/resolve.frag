#version 330 core
// The multisample resolve: each pixel is the mean of its samples, the box
// filter glBlitFramebuffer applies. (Done in a shader because llvmpipe's blit
// compiles its own shaders afresh in every process, ~50 ms; this program's
// compiled code comes from Mesa's shader cache.) RenderTarget defines
// SAMPLES, the frame's sample count, after the #version line: a constant
// loop unrolls, which llvmpipe runs in half the time of one over a uniform.
uniform sampler2DMS u_color;
uniform ivec2 u_origin;  // Where the frame's corner lands in the target.
out vec4 o_color;
void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy) - u_origin;
    vec4 sum = vec4(0.0);
    for (int i = 0; i < SAMPLES; ++i) {
        sum += texelFetch(u_color, pixel, i);
    }
    o_color = sum / float(SAMPLES);
}
