// Mesh: the sphere drawn at each joint and the cylinder drawn for each bone
// (the core's Shapes.h: plain vertex and index arrays, no GL), and the level
// of detail the renderer picks for them.
#pragma once

#include <array>

#include "skeleton/model/Shapes.h"

namespace skel::render {

// The joint sphere and bone cylinder are the core's (skeleton/model/Shapes.h),
// which the glTF writer shares.
using Vertex = skel::MeshVertex;
using skel::makeCylinder;
using skel::makeSphere;
using skel::MeshData;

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
