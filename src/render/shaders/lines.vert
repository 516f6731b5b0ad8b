#version 330 core
// Coloured guide lines (grid, axes) in world space.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_color;
uniform mat4 u_modelView;
uniform mat4 u_projection;
out vec3 v_color;
void main() {
    v_color = a_color;
    gl_Position = u_projection * (u_modelView * vec4(a_position, 1.0));
}
