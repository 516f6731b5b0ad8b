// Bones: the open tube a quad from tube.vert stands for (lighting.glsl goes
// first). Each pixel's view ray is intersected with the tube's cylinder; the
// hit gives the normal and the depth.
centroid in vec3 v_viewPos;
flat in vec3 v_center;
flat in vec3 v_axis;
flat in float v_halfLength;
flat in float v_radius;
flat in vec3 v_colour;

uniform mat4 u_projection;

out vec4 o_color;

vec3 across(vec3 v) {
    return v - dot(v, v_axis) * v_axis;
}

void main() {
    // The ray is the points (1 + u) p, from the eye through this point p of
    // the quad, which lies within a radius of the tube: solving for u around
    // p rather than for the distance from the eye keeps the quadratic's terms
    // the size of the tube, with no cancellation when the bone is far away.
    vec3 p = v_viewPos;
    vec3 q = across(p - v_center);
    vec3 d = across(p);
    float qa = dot(d, d);
    float qb = dot(q, d);
    float qc = dot(q, q) - v_radius * v_radius;
    // A pixel whose centre is a hair outside the outline (its samples inside
    // are what MSAA covers) takes the outline's point.
    float disc = max(qb * qb - qa * qc, 0.0);
    vec3 hit = p * (1.0 + (-qb - sqrt(disc)) / max(qa, 1e-30));
    float s = dot(hit - v_center, v_axis);
    if (abs(s) > v_halfLength) {
        discard;  // Past an end of the tube: inside that joint's sphere.
    }
    vec4 clip = u_projection * vec4(hit, 1.0);
    gl_FragDepth = 0.5 + 0.5 * clip.z / clip.w;
    o_color = vec4(shade(hit - v_center - s * v_axis, hit, v_colour), 1.0);
}
