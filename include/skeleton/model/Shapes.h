// Shapes: the sphere drawn at each joint and the cylinder drawn for each
// bone, generated as plain vertex and index arrays (no GL), so that the
// renderer (src/render/Mesh.h) and the glTF writer (GltfExport.h) make the
// same figure, and both are tested by exact counts and by every vertex lying
// on the surface.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace skel {

struct MeshVertex {
    glm::vec3 position;
    glm::vec3 normal;  // Unit length, pointing out of the solid.
};

// Indexed triangles, counter-clockwise seen from outside (back faces cull).
struct MeshData {
    std::vector<MeshVertex> vertices;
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

}  // namespace skel
