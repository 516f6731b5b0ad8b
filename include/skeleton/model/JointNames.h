// JointNames: the one lookup of a joint by its name, for the model, .pose
// files and the `c` prompt alike.
#pragma once

#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

namespace skel {

// Which joints carry a name: `first` is the lowest index with it (-1: none),
// `second` the next one when the name is not unique (-1: it is unique).
struct NameMatch {
    int first = -1;
    int second = -1;

    bool found() const { return first >= 0; }
    bool unique() const { return first >= 0 && second < 0; }
};

// The names of joints 0..n-1, sorted once so that each lookup is O(log n).
// It keeps views: the names must outlive it.
class JointNames {
  public:
    JointNames() = default;
    explicit JointNames(std::vector<std::string_view> names);

    NameMatch find(std::string_view name) const;
    std::size_t size() const { return m_sorted.size(); }

  private:
    std::vector<std::pair<std::string_view, int>> m_sorted;  // (name, index), by name then index.
};

}  // namespace skel
