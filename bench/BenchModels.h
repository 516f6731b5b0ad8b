// Skeletons the benchmarks generate: many human figures under one root, a
// chain, and a motion-capture figure with a clip. Text and models are made in
// memory, the same every run.
#pragma once

#include <string>

#include "skeleton/formats/SkelData.h"
#include "skeleton/model/Clip.h"

namespace skelbench {

// `figures` copies of the 13-joint human figure under one root joint, spread
// on a grid so that rendered joints do not all overlap.
std::string humanCrowd(int figures);

// A chain of n joints.
std::string chain(int n);

// The hierarchy of ../shared/bvh/cmu_01_01_zyx.bvh (38 joints, 7 of them End
// Sites; the root with Xposition Yposition Zposition Zrotation Yrotation
// Xrotation, every other joint Zrotation Yrotation Xrotation: 96 channels)
// with a clip of the same size, 2,752 frames at 120 Hz, of smooth made-up
// motion. For SkeletalModel::loadSkeletonData.
struct Motion {
    skel::SkelData data;
    skel::Clip clip;
};
Motion cmuShapedMotion();

// Number of joints in humanCrowd(figures).
inline int crowdJoints(int figures) {
    return 1 + 13 * figures;
}

}  // namespace skelbench
