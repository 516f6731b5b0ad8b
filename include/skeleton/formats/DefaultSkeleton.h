// The built-in default skeleton: data/human.skel, embedded at build time so
// the programs work from any folder.
#pragma once

#include <string_view>

namespace skel {

// The .skel text of the 13-joint human figure.
std::string_view defaultSkeletonText();

// The name it is reported under in messages and window titles.
inline constexpr std::string_view kDefaultSkeletonName = "<built-in human.skel>";

}  // namespace skel
