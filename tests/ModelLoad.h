// Loading models in tests: a load that fails fails the test where it is.
#pragma once

#include <string>

#include "TestUtil.h"
#include "skeleton/model/SkeletalModel.h"

namespace skeltest {

#ifdef SKELETON_SHARED_BVH_DIR
// A real BVH file of ../shared/bvh/.
inline std::string bvhPath(const std::string& name) {
    return std::string(SKELETON_SHARED_BVH_DIR) + "/" + name;
}
#endif

inline void loadFile(SkeletalModel& model, const std::string& path) {
    skel::Diagnostic d;
    ASSERT_TRUE(model.loadSkeleton(path.c_str(), &d)) << d.str();
}

inline void loadText(SkeletalModel& model, const std::string& text) {
    skel::Diagnostic d;
    ASSERT_TRUE(model.loadSkeletonFromText(text, "test.skel", &d)) << d.str();
}

}  // namespace skeltest
