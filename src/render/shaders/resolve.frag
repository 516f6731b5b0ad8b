#version 330 core
// The multisample resolve: each pixel is the mean of its samples, the box
// filter glBlitFramebuffer applies. (Done in a shader because llvmpipe's blit
// compiles its own shaders afresh in every process, ~50 ms; this program's
// compiled code comes from Mesa's shader cache.)
uniform sampler2DMS u_color;
uniform int u_samples;
out vec4 o_color;
void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 sum = vec4(0.0);
    for (int i = 0; i < u_samples; ++i) {
        sum += texelFetch(u_color, pixel, i);
    }
    o_color = sum / float(u_samples);
}
