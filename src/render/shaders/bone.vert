#version 330 core
// Bones when joints are hidden, so that their end caps show: the closed unit
// cylinder mesh, instanced; a_instance is the bone's matrix from boneMatList.
// (With joints drawn, bones are ray-cast tubes, tube.vert, and joints are
// ray-cast spheres, sphere.vert.)
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in mat4 a_instance;  // locations 2..5
layout(location = 6) in vec3 a_colour;  // the instance's colour (highlight included)

uniform mat4 u_modelView;  // camera view * the mouse's model matrix
uniform mat4 u_projection;
uniform float u_boneWidth;  // scales the bone's radius (1 / the figure's fit scale)

out vec3 v_normal;
out vec3 v_viewPos;
flat out vec3 v_colour;

void main() {
    mat4 bone = a_instance;
    bone[0] *= u_boneWidth;
    bone[1] *= u_boneWidth;
    vec4 p = u_modelView * (bone * vec4(a_position, 1.0));
    // The instance matrices are a rotation times a diagonal scale, so the
    // inverse transpose is the matrix times scale^-2: no inverse per vertex.
    mat3 b = mat3(bone);
    vec3 s2 = vec3(dot(b[0], b[0]), dot(b[1], b[1]), dot(b[2], b[2]));
    v_normal = mat3(u_modelView) * (b * (a_normal / max(s2, vec3(1e-30))));
    v_viewPos = p.xyz;
    v_colour = a_colour;
    gl_Position = u_projection * p;
}
