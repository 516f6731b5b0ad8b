// Loading models in tests: a load that fails fails the test where it is.
#pragma once

#include <string>

#include "TestUtil.h"
#include "skeleton/model/SkeletalModel.h"

namespace skeltest {

inline void loadFile(SkeletalModel& model, const std::string& path) {
    skel::Diagnostic d;
    ASSERT_TRUE(model.loadSkeleton(path.c_str(), &d)) << d.str();
}

inline void loadText(SkeletalModel& model, const std::string& text) {
    skel::Diagnostic d;
    ASSERT_TRUE(model.loadSkeletonFromText(text, "test.skel", &d)) << d.str();
}

}  // namespace skeltest
