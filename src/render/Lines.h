// Lines: the view's guides (ground grid, world axes, each joint's local axes)
// as plain coloured line segments in world space, made with no GL.
#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "skeleton/model/Bounds.h"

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

// The ground a figure stands on, in its model units: the plane where
// coordinate `up` (1: y, 2: z) equals `height`, wide enough for `extent`
// (the largest side of what the figure moves over), its cells a tenth of
// the assignment's unit after a fit of `scale`.
struct Ground {
    int up = 1;
    float height = 0.0f;
    float extent = 1.0f;
    float scale = 1.0f;
};

// The ground of a clip whose joints' box over every frame is `clip` and now
// is `now`: under the lowest joint of either, as wide as the larger box.
// The window and skeleton-cli render both draw this one.
Ground groundUnder(const Bounds& clip, const Bounds& now, float fitScale, int up);

// The ground's grid under `centre`: whole cells, so that its lines stay
// still in the world as the centre moves, enough of them (20 to 400 a side)
// to cover `extent` from wherever the centre is, just under `height` so
// that feet on the ground are never cut by it. Nothing for a scale that is
// not positive and finite.
void appendGround(LineList& out, const Ground& ground, const glm::vec3& centre);

// The world axes at the origin, x red, y green, z blue: 3 segments.
void appendAxes(LineList& out, float length);

// Each joint's local x, y, z axes at its world matrix: 3 segments per joint.
void appendJointAxes(LineList& out, const glm::mat4* joints, std::size_t count, float length);

}  // namespace skel::render
