// SkelFile: the .skel text format, parsed and validated into plain records.
//
// Format (one joint per line):   tx ty tz parent
//   - tx ty tz: the joint's translation relative to its parent (floats, any C
//     float syntax: `+1e-1`, `.5`, `1.`, `-0`); for the root, its world position.
//   - parent: zero-based index of the parent joint among the joint lines, or -1
//     for the one root. A parent may come after its child in the file.
//   - Fields are separated by spaces or tabs. Blank lines and `#` comments (to
//     the end of the line) are ignored; CRLF, a missing final newline and a
//     UTF-8 byte order mark are accepted.
//
// Parsing only produces records; SkeletalModel builds the Joint tree from them.
// Nothing here allocates without bound: the limits below are enforced and named
// in the error messages.
#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "skeleton/Diagnostic.h"

namespace skel {

inline constexpr std::size_t kMaxFileBytes = std::size_t{512} << 20;  // 512 MiB
inline constexpr std::size_t kMaxLineBytes = 4096;
inline constexpr std::size_t kMaxJoints = 5'000'000;
// Largest |coordinate| of an offset. With the depth limit it keeps every world
// position, bone length and matrix finite.
inline constexpr float kMaxCoordinate = 1e6f;
// Deepest joint allowed (the root has depth 0). The tree is walked
// recursively, as the assignment asks, so depth must have a bound.
inline constexpr int kMaxDepth = 16'384;

// A validated skeleton: exactly one root, every joint reachable from it, depth
// within kMaxDepth. Index i is the joint of the i-th joint line.
struct SkelData {
    std::vector<glm::vec3> offsets;  // Translation relative to the parent.
    std::vector<int> parents;        // -1 for the root.
    std::vector<int> lines;          // Source line of each joint (1-based).
    std::vector<int> depths;         // Edges from the root; the root has 0.
    int root = -1;
    int maxDepth = 0;

    std::size_t size() const { return parents.size(); }
};

// Parses and validates .skel text. On failure returns false, fills diag
// (file = fileName) and leaves `out` unspecified.
bool parseSkel(std::string_view text, std::string_view fileName, SkelData& out, Diagnostic& diag);

}  // namespace skel
