// Lines: the view's guides (ground grid, world axes, each joint's local axes)
// as plain coloured line segments in world space, made with no GL.
#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace skel::render {

struct LineVertex {
    glm::vec3 position;
    glm::vec3 color;
};

// Pairs of vertices, one segment each.
using LineList = std::vector<LineVertex>;

// A square grid on the ground plane: the plane where coordinate `up` (1: y,
// 2: z) equals `height`, centred under `centre`, `cells` cells of `spacing`
// a side: 2 * (cells + 1) segments.
void appendGrid(LineList& out, glm::vec3 centre, float height, int cells, float spacing,
                int up = 1);

// The world axes at the origin, x red, y green, z blue: 3 segments.
void appendAxes(LineList& out, float length);

// Each joint's local x, y, z axes at its world matrix: 3 segments per joint.
void appendJointAxes(LineList& out, const glm::mat4* joints, std::size_t count, float length);

}  // namespace skel::render
