#version 330 core
// Joints as ray-cast spheres: one screen-facing quad per joint, just large
// enough to cover the sphere's outline, and sphere.frag finds where each
// pixel's view ray meets the sphere. Four vertices a joint at any size, and
// an outline that is exactly round however far one zooms in.
layout(location = 0) in vec2 a_corner;    // (+-1, +-1)
layout(location = 2) in mat4 a_instance;  // the joint's world matrix (jointMatList)
layout(location = 6) in vec3 a_colour;  // the instance's colour (highlight included)

uniform mat4 u_modelView;   // camera view * the mouse's model matrix
uniform mat4 u_projection;
uniform float u_radius;     // the sphere radius in model units
uniform float u_pixelSize;  // a pixel's height, in view units at distance 1

out vec3 v_viewPos;       // this point of the quad, view space
flat out vec3 v_center;   // the sphere's centre, view space
flat out float v_radius;  // and its radius
flat out vec3 v_colour;

void main() {
    mat4 mv = u_modelView * a_instance;
    vec3 c = mv[3].xyz;
    // Joint matrices are rigid and the view only zooms uniformly.
    float r = u_radius * length(mv[0].xyz);
    float d = length(c);
    vec3 w = c / max(d, 1e-30);  // from the eye towards the centre
    vec3 up = abs(w.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 u = normalize(cross(up, w));
    vec3 v = cross(w, u);
    // The cone of rays that touch the sphere cuts the plane through c facing
    // the eye in a circle of radius r d / sqrt(d^2 - r^2); the quad holds it,
    // with a pixel's margin for the anti-aliased edge (sphere.frag). From
    // inside the sphere nothing is drawn.
    float s = d > r * 1.0001 ? r * d / sqrt(d * d - r * r) : 0.0;
    float margin = s > 0.0 ? 1.5 * u_pixelSize * d : 0.0;
    vec3 p = c + (a_corner.x * u + a_corner.y * v) * (s + margin);
    v_viewPos = p;
    v_center = c;
    v_radius = r;
    v_colour = a_colour;
    gl_Position = u_projection * vec4(p, 1.0);
}
