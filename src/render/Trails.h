// Trails and footprints: guide lines that show a motion over time (a
// joint's world path, and where the feet stood), built from the analysis
// room's positions and contacts with no GL in them. The renderer draws them
// in its line pass with the ground (Lines.h), in model units.
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "render/Lines.h"
#include "skeleton/analysis/ClipPositions.h"
#include "skeleton/analysis/Stats.h"

namespace skel::render {

// How much a trail's oldest point is blended towards the background.
inline constexpr float kTrailFade = 0.85f;

// The colour of the k-th trail (k from 0) of a picture, from a palette that
// repeats.
glm::vec3 trailColour(int k);

// Joint `joint`'s path through the frames of `positions` within `window`
// seconds of frame `current` (window <= 0: every frame), as one segment from
// each frame to the next: a polyline. Each segment is `colour` blended
// towards `background` by kTrailFade * its distance in time from the
// current frame over the largest distance the window holds: the path fades
// with age, before the frame and after it. Nothing for a joint or frame
// outside `positions`.
void appendTrail(LineList& out, const ClipPositions& positions, int joint, int current,
                 double window, const glm::vec3& colour, const glm::vec3& background);

// The footprints of `stats`' feet: for each contact interval, a ring of
// radius 0.03 S (the figure's size) on the ground (`ground`'s height, just
// above the grid) around the foot's mean position over the interval, with
// a cross in it while frame `current` is in the interval. The left foot's
// rings are red, the right's blue, a named foot's green; a ring whose
// interval does not hold `current` is blended half way to `background`.
void appendFootprints(LineList& out, const ClipPositions& positions, const MotionStats& stats,
                      const Ground& ground, int current, const glm::vec3& background);

}  // namespace skel::render
