// Joints: the sphere a quad from sphere.vert stands for (lighting.glsl goes
// first). Each pixel's view ray is intersected with the sphere; the hit gives
// the normal and the depth. The outline is anti-aliased by alpha-to-coverage:
// the alpha is how much of the pixel lies inside the outline, and the 4x MSAA
// target turns it into that share of the pixel's samples.
in vec3 v_viewPos;
flat in vec3 v_center;
flat in float v_radius;
flat in int v_instance;

uniform mat4 u_projection;

out vec4 o_color;

void main() {
    vec3 dir = normalize(v_viewPos);
    float b = dot(dir, v_center);
    vec3 toRay = dir * b - v_center;  // centre -> the ray's closest point
    // h > 0 inside the outline, 0 on it, and near it close to linear in
    // screen position, so h over the length of its screen gradient is the
    // signed distance to the outline in pixels.
    float h = v_radius * v_radius - dot(toRay, toRay);
    float pixels = h / max(length(vec2(dFdx(h), dFdy(h))), 1e-30);
    float coverage = clamp(0.5 + pixels, 0.0, 1.0);
    if (coverage <= 0.0) {
        discard;
    }
    vec3 hit = dir * (b - sqrt(max(h, 0.0)));
    vec4 clip = u_projection * vec4(hit, 1.0);
    gl_FragDepth = 0.5 + 0.5 * clip.z / clip.w;
    o_color = vec4(shade(hit - v_center, hit, v_instance), coverage);
}
