// Undo/redo: steps, merging of continuous edits, redo cleared by new changes.
#include "app/PoseHistory.h"

#include "TestUtil.h"

using skel::Pose;
using skel::app::PoseHistory;

namespace {
Pose pose(float z) {
    return Pose{{glm::vec3(0), glm::vec3(0, 0, z)}};
}
}  // namespace

TEST(PoseHistory, UndoAndRedoStepThroughRecordedChanges) {
    PoseHistory h;
    Pose current = pose(0);
    h.record(current, pose(10));
    current = pose(10);
    h.record(current, pose(20));
    current = pose(20);
    ASSERT_TRUE(h.undo(current));
    EXPECT_EQ(current, pose(10));
    ASSERT_TRUE(h.undo(current));
    EXPECT_EQ(current, pose(0));
    EXPECT_FALSE(h.undo(current));
    ASSERT_TRUE(h.redo(current));
    EXPECT_EQ(current, pose(10));
    ASSERT_TRUE(h.redo(current));
    EXPECT_EQ(current, pose(20));
    EXPECT_FALSE(h.redo(current));
}

TEST(PoseHistory, AContinuousEditIsOneStep) {
    PoseHistory h;
    Pose current = pose(0);
    h.begin(current);
    for (int frame = 1; frame <= 60; ++frame) {
        current = pose(float(frame));
        h.begin(current);  // a second begin inside the gesture changes nothing
    }
    h.end(current);
    EXPECT_EQ(h.undoSteps(), 1u);
    ASSERT_TRUE(h.undo(current));
    EXPECT_EQ(current, pose(0));
}

TEST(PoseHistory, NoStepForNoChange) {
    PoseHistory h;
    h.record(pose(5), pose(5));
    h.begin(pose(5));
    h.end(pose(5));
    EXPECT_EQ(h.undoSteps(), 0u);
}

TEST(PoseHistory, ANewChangeClearsRedo) {
    PoseHistory h;
    Pose current = pose(10);
    h.record(pose(0), current);
    ASSERT_TRUE(h.undo(current));
    EXPECT_EQ(h.redoSteps(), 1u);
    h.record(current, pose(30));
    current = pose(30);
    EXPECT_EQ(h.redoSteps(), 0u);
    EXPECT_FALSE(h.redo(current));
    ASSERT_TRUE(h.undo(current));
    EXPECT_EQ(current, pose(0));
}

TEST(PoseHistory, BoundedInBytes) {
    PoseHistory h;
    // Poses of a million joints: 12 MB each; at most kMaxBytes are kept.
    const Pose big{std::vector<glm::vec3>(1'000'000, glm::vec3(1))};
    const Pose other{std::vector<glm::vec3>(1'000'000, glm::vec3(2))};
    for (int i = 0; i < 40; ++i) {
        h.record(i % 2 ? big : other, i % 2 ? other : big);
    }
    EXPECT_LE(h.undoSteps() * 12'000'000u, PoseHistory::kMaxBytes);
    EXPECT_GE(h.undoSteps(), 10u);
}
