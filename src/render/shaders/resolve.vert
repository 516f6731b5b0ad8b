#version 330 core
// One triangle that covers the whole viewport: vertices 0, 1, 2 are at
// (-1,-1), (3,-1) and (-1,3). No vertex buffer.
void main() {
    vec2 corner = vec2(float((gl_VertexID & 1) << 2), float((gl_VertexID & 2) << 1)) - 1.0;
    gl_Position = vec4(corner, 0.0, 1.0);
}
