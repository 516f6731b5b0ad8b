#include "skeleton/model/JointNames.h"

#include <algorithm>

namespace skel {

JointNames::JointNames(std::vector<std::string_view> names) {
    m_sorted.reserve(names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
        m_sorted.emplace_back(names[i], static_cast<int>(i));
    }
    std::sort(m_sorted.begin(), m_sorted.end());
}

NameMatch JointNames::find(std::string_view name) const {
    const auto hit = std::lower_bound(m_sorted.begin(), m_sorted.end(), std::make_pair(name, -1));
    NameMatch match;
    if (hit == m_sorted.end() || hit->first != name) {
        return match;
    }
    match.first = hit->second;
    if (hit + 1 != m_sorted.end() && (hit + 1)->first == name) {
        match.second = (hit + 1)->second;
    }
    return match;
}

}  // namespace skel
