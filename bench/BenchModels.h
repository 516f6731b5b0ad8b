// Skeletons the benchmarks generate: many human figures under one root, a
// star, a chain. Text and models are made in memory, the same every run.
#pragma once

#include <string>

namespace skelbench {

// `figures` copies of the 13-joint human figure under one root joint, spread
// on a grid so that rendered joints do not all overlap.
std::string humanCrowd(int figures);

// One root with n - 1 children.
std::string star(int n);

// A chain of n joints.
std::string chain(int n);

// Number of joints in humanCrowd(figures).
inline int crowdJoints(int figures) {
    return 1 + 13 * figures;
}

}  // namespace skelbench
