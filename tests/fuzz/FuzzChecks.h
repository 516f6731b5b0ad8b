// The properties the fuzz targets check on every input, shared with the
// corpus test that replays every seed and every past crasher in the normal
// suite. A violated property prints what broke and aborts, which libFuzzer
// reports as a crash and gtest as a dead test.
#pragma once

#include <cstddef>
#include <cstdint>

namespace skelfuzz {

// A .skel text: either rejected with a FILE:LINE message that leaves an
// already-loaded model exactly as it was, or loaded with one joint per joint
// line and finite matrices of the right sizes; then a pose from the input's
// bytes reads back identically through a .pose text.
void checkSkelInput(const std::uint8_t* data, std::size_t size);

// A .pose text applied to the built-in human: either rejected with a message
// and no change at all, or applied with finite matrices, and written and read
// back identically.
void checkPoseInput(const std::uint8_t* data, std::size_t size);

// A BVH text: either rejected with a FILE:LINE:COL message naming a line of
// the input, leaving the records and clip passed in exactly as they were, or
// accepted with consistent records (one entry per joint, parents first, a
// clip of frameCount * channelCount finite values); then formatBvh and
// parseBvh give back the same records and bit-identical values. A BvhParser
// fed the text in pieces says the same as parseBvh of the whole text.
void checkBvhInput(const std::uint8_t* data, std::size_t size);

// A glTF file (.gltf text or .glb bytes; no file beside it is read): either
// rejected with a FILE: message, leaving the records and clip passed in
// exactly as they were, or accepted with consistent records (one entry per
// joint, parents first, six channels a joint, frameCount * channelCount
// finite values) that a model loads with finite matrices at any time.
void checkGltfInput(const std::uint8_t* data, std::size_t size);

// A .limits text for the built-in human: either rejected with a
// FILE:LINE:COL message (a line of the input, a column on it; no column for
// a line over the length limit) that leaves
// the limits passed in as they were, or accepted with a [min, max] per joint
// and axis, min <= max, each within [-360, 360] or unlimited; then an IK
// solve of the arm with them keeps every turned joint inside its limits.
void checkLimitsInput(const std::uint8_t* data, std::size_t size);

}  // namespace skelfuzz
