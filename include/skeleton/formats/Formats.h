// Formats: the message for a file whose content fits no format.
//
// Content decides which reader a skeleton file goes to (SkeletalModel.h):
// BVH (isBvhText), glTF (isGltfText), and .skel for everything else. When
// the content fits neither BVH nor glTF but the file's name says it is one
// (.bvh, or .gltf / .glb, in any case), the .skel reader's complaint would be
// beside the point; this names the format the extension promises and what
// the file's first line lacks instead.
#pragma once

#include <string_view>

#include "skeleton/formats/Diagnostic.h"

namespace skel {

// When `path`'s extension is .bvh, .gltf or .glb and `head` (the start of the
// text, at least its first line when it has one) is neither BVH nor glTF:
// fills diag (file = name; line 1, or none for an empty file) and returns
// true. Otherwise returns false and leaves diag alone.
bool contentFitsNoFormat(std::string_view path, std::string_view head, std::string_view name,
                         Diagnostic& diag);

}  // namespace skel
