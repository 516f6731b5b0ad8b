// Bones with joints hidden: the closed cylinder mesh, shaded per fragment
// (lighting.glsl goes first).
in vec3 v_normal;
in vec3 v_viewPos;
flat in vec3 v_colour;

out vec4 o_color;

void main() {
    o_color = vec4(shade(v_normal, v_viewPos, v_colour), 1.0);
}
