// SkelData: a validated joint hierarchy as plain records, whatever file it
// came from (.skel or BVH). SkeletalModel builds its Joint tree from one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "skeleton/model/Channels.h"

namespace skel {

// Limits for every skeleton file, named in the messages that enforce them.
inline constexpr std::size_t kMaxFileBytes = std::size_t{512} << 20;  // 512 MiB
inline constexpr std::size_t kMaxJoints = 5'000'000;
// Largest |coordinate| of an offset. With the depth limit it keeps every world
// position, bone length and matrix finite.
inline constexpr float kMaxCoordinate = 1e6f;
// Deepest joint allowed (the root has depth 0). The tree is walked
// recursively, as the assignment asks, so depth must have a bound.
inline constexpr int kMaxDepth = 16'384;

// Exactly one root, every joint reachable from it, depth within kMaxDepth.
// Index i is the i-th joint of the file (for BVH: ROOT, JOINT and End Site in
// the order written).
struct SkelData {
    std::vector<glm::vec3> offsets;  // Rest translation relative to the parent.
    std::vector<int> parents;        // -1 for the root.
    std::vector<int> lines;          // Source line of each joint (1-based).
    std::vector<int> depths;         // Edges from the root; the root has 0.
    int root = -1;
    int maxDepth = 0;
    // Empty for a .skel file, whose joints are named joint0, joint1, ... and
    // all have skelChannels(); otherwise one entry per joint.
    std::vector<std::string> names;
    std::vector<ChannelList> channels;
    std::vector<std::uint8_t> endSites;  // 1 for a BVH End Site.

    std::size_t size() const { return parents.size(); }
};

// The children of every joint of a parents array (index i = joint i, -1 for
// no parent), each joint's in index order: the one table the loaders, the
// model and the BVH writer walk the tree by. A parent outside 0..n-1 counts
// as none. Built in O(n), in two arrays whatever the tree's shape.
class ChildTable {
  public:
    // The children of one joint, as a range of joint indices.
    struct Row {
        const int* first;
        const int* last;
        const int* begin() const { return first; }
        const int* end() const { return last; }
        std::size_t size() const { return static_cast<std::size_t>(last - first); }
        bool empty() const { return first == last; }
    };

    explicit ChildTable(const std::vector<int>& parents);

    std::size_t jointCount() const { return m_start.size() - 1; }
    Row children(int joint) const {
        return {m_child.data() + m_start[joint], m_child.data() + m_start[joint + 1]};
    }

  private:
    std::vector<int> m_start;  // Joint j's children are m_child[m_start[j] .. m_start[j + 1]).
    std::vector<int> m_child;
};

}  // namespace skel
