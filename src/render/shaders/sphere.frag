// Joints: the sphere a quad from sphere.vert stands for (lighting.glsl goes
// first). Each pixel's view ray is intersected with the sphere; the hit gives
// the normal and the depth. The outline is anti-aliased by alpha-to-coverage:
// the alpha is the share of the pixel's 4 samples, at the framebuffer's own
// sample positions, that lie inside the outline, so the 4x MSAA target covers
// as many samples as it would for a mesh's edge in the same place.
in vec3 v_viewPos;
flat in vec3 v_center;
flat in float v_radius;
flat in vec3 v_colour;

uniform mat4 u_projection;
uniform vec4 u_sampleX;  // the 4 samples' offsets from the pixel centre,
uniform vec4 u_sampleY;  // in pixels (Renderer::setSamplePositions)

out vec4 o_color;

void main() {
    vec3 dir = normalize(v_viewPos);
    float b = dot(dir, v_center);
    vec3 toRay = dir * b - v_center;  // centre -> the ray's closest point
    // h > 0 inside the outline, 0 on it, and near it close to linear in
    // screen position, so at each sample it is h plus its screen gradient
    // times the sample's offset.
    float h = v_radius * v_radius - dot(toRay, toRay);
    vec2 slope = vec2(dFdx(h), dFdy(h));
    vec4 atSamples = h + slope.x * u_sampleX + slope.y * u_sampleY;
    float coverage = dot(step(0.0, atSamples), vec4(0.25));
    if (coverage <= 0.0) {
        discard;
    }
    vec3 hit = dir * (b - sqrt(max(h, 0.0)));
    vec4 clip = u_projection * vec4(hit, 1.0);
    gl_FragDepth = 0.5 + 0.5 * clip.z / clip.w;
    o_color = vec4(shade(hit - v_center, hit, v_colour), coverage);
}
