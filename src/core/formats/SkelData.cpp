#include "skeleton/formats/SkelData.h"

namespace skel {

ChildTable::ChildTable(const std::vector<int>& parents) {
    const int n = static_cast<int>(parents.size());
    const auto hasParent = [&](int i) { return parents[i] >= 0 && parents[i] < n; };
    // Count each joint's children, then turn the counts into where each row
    // starts, and fill the rows in index order.
    m_start.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int i = 0; i < n; ++i) {
        if (hasParent(i)) {
            ++m_start[parents[i] + 1];
        }
    }
    for (int i = 0; i < n; ++i) {
        m_start[i + 1] += m_start[i];
    }
    m_child.resize(static_cast<std::size_t>(m_start[n]));
    std::vector<int> fill(m_start.begin(), m_start.end() - 1);
    for (int i = 0; i < n; ++i) {
        if (hasParent(i)) {
            m_child[fill[parents[i]]++] = i;
        }
    }
}

}  // namespace skel
