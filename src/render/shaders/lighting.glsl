#version 330 core
// The shading every skeleton fragment shader shares; the renderer puts this
// file in front of bone.frag, tube.frag and sphere.frag.
//
// Blinn-Phong with a headlight: a directional light fixed to the camera,
// slightly above and left of the eye, so shapes read as 3-D from any angle.
const vec3 kLight = normalize(vec3(-0.3, 0.4, 1.0));  // view space
const float kAmbient = 0.3;
const float kDiffuse = 0.7;
const float kSpecular = 0.25;
const float kShininess = 40.0;

// Colour of a surface point of colour `base` at view-space position
// `viewPos` with normal `n`.
vec3 shade(vec3 n, vec3 viewPos, vec3 base) {
    n = normalize(n);
    vec3 v = normalize(-viewPos);
    if (dot(n, v) < 0.0) {
        n = -n;
    }
    vec3 h = normalize(kLight + v);
    float diffuse = max(dot(n, kLight), 0.0);
    float specular = pow(max(dot(n, h), 0.0), kShininess);
    vec3 c = base * (kAmbient + kDiffuse * diffuse) + vec3(kSpecular * specular);
    return min(c, vec3(1.0));
}
