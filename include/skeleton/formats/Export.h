// Export: a loaded model as the records a BVH file is written from
// (BvhFile.h's formatBvh).
#pragma once

#include "skeleton/formats/SkelData.h"
#include "skeleton/model/Clip.h"

class SkeletalModel;

namespace skel {

enum class ExportMotion {
    kAsLoaded,     // A BVH model's clip exactly as read; a .skel model's current pose.
    kCurrentPose,  // One frame: the current pose (translations and rotations).
};

// The model's joints in depth-first order from the root, children in file
// order (a BVH model's own order), with their names, channels and rest
// offsets, and its motion. A .skel model gets BVH's usual layout: the root
// six channels (its offset becomes its position channels, over an OFFSET of
// 0 0 0, so that readers which add positions to OFFSET agree), every other
// joint Zrotation Yrotation Xrotation. Frame time: the clip's, or 1/30 s.
void exportRecords(const SkeletalModel& model, ExportMotion motion, SkelData& data, Clip& clip);

}  // namespace skel
