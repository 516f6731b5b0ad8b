#version 330 core
// Bones whose ends lie inside their joints' spheres (whenever joints are
// drawn): the open tube, ray-cast on one quad per bone. Seen from the eye, a
// tube's outline is two straight lines, where the eye's two tangent planes
// touch it. The quad is the strip between those two lines, cut at the tube's
// ends, so its edges are the outline itself: 4x MSAA anti-aliases them as it
// would a mesh's, with no slices to choose and four vertices a bone. tube.frag
// finds each pixel's point on the tube.
layout(location = 0) in vec2 a_corner;    // (+-1, +-1): x across the tube, y along it
layout(location = 2) in mat4 a_instance;  // the bone's matrix (boneMatList)
layout(location = 6) in vec3 a_colour;  // the instance's colour (highlight included)

uniform mat4 u_modelView;  // camera view * the mouse's model matrix
uniform mat4 u_projection;
uniform float u_boneWidth;  // scales the bone's radius (1 / the figure's fit scale)

out vec3 v_viewPos;           // this point of the quad, view space
flat out vec3 v_center;       // the tube's centre, view space
flat out vec3 v_axis;         // its unit axis
flat out float v_halfLength;  // half its length
flat out float v_radius;
flat out vec3 v_colour;

void main() {
    // A bone matrix is a rotation times scale(r, r, length), then the
    // translation to the bone's midpoint; the view zooms uniformly.
    mat4 bone = a_instance;
    bone[0] *= u_boneWidth;
    bone[1] *= u_boneWidth;
    mat4 mv = u_modelView * bone;
    vec3 c = mv[3].xyz;
    vec3 along = mv[2].xyz;  // from the parent joint to the child
    float len = length(along);
    float r = length(mv[0].xyz);
    vec3 a = along / max(len, 1e-30);
    // The eye (the origin) relative to the axis line, across the axis.
    vec3 e = dot(c, a) * a - c;
    float l = length(e);
    v_center = c;
    v_axis = a;
    v_halfLength = 0.5 * len;
    v_radius = r;
    v_colour = a_colour;
    if (!(len > 0.0) || !(l > r * 1.0001)) {
        // A zero-length bone, or the eye inside the tube's line: only the
        // inside of the tube could be seen, and that is not drawn.
        v_viewPos = vec3(0.0);
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
        return;
    }
    // In the plane across the axis, the tangents from the eye at distance l
    // touch the circle of radius r at (r^2 / l) towards the eye and
    // r sqrt(1 - r^2 / l^2) to either side.
    vec3 w = e / l;
    vec3 side = cross(a, w);
    float k = r / l;
    vec3 p = c + (0.5 * a_corner.y) * along + (r * k) * w +
             (a_corner.x * r * sqrt(1.0 - k * k)) * side;
    v_viewPos = p;
    gl_Position = u_projection * vec4(p, 1.0);
}
