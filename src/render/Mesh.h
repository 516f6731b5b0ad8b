// Mesh: the sphere drawn at each joint and the cylinder drawn for each bone,
// generated as plain vertex and index arrays (no GL), so they are tested by
// exact counts and by every vertex lying on the surface.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace skel::render {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;  // Unit length, pointing out of the solid.
};

// Indexed triangles, counter-clockwise seen from outside (back faces cull).
struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
};

// Unit sphere (radius 1, centre at the origin) in `slices` around the z axis
// and `stacks` from pole to pole (slices >= 3, stacks >= 2).
// Vertices: (stacks + 1) * (slices + 1); triangles: 2 * slices * (stacks - 1).
MeshData makeSphere(int slices, int stacks);

// The assignment's unit cylinder: radius 1, height 1, centred at the origin,
// axis z (from z = -0.5 to z = 0.5), closed by two caps (slices >= 3).
// Vertices: 4 * slices + 6; triangles: 4 * slices.
MeshData makeCylinder(int slices);

// Detail that follows on-screen size: a circle of radius r pixels drawn as an
// n-gon strays r * (1 - cos(pi / n)) from the true outline. The renderer
// makes the bone cylinder at these slice counts, and each frame uses the
// coarsest one that keeps that error within kMaxOutlineErrorPx (under 4x
// MSAA, invisible).
inline constexpr std::array<int, 10> kSliceLevels{3, 4, 6, 8, 12, 16, 24, 36, 56, 80};
inline constexpr float kMaxOutlineErrorPx = 0.35f;

// Index into kSliceLevels for a circle of this radius in pixels.
int detailLevel(float radiusPixels);

}  // namespace skel::render
