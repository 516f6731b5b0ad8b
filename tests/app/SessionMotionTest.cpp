// The session's motion beyond one frame: an edit over the range changes the
// frames of the range and its eases only and is one undo step, in order with
// the pose steps; keys animate a figure from scratch; the clip operations
// undo.
#include <cstring>
#include <functional>

#include "TestUtil.h"
#include "app/Session.h"

using skel::app::Session;

namespace {

Session cmuSession() {
    Session s;
    EXPECT_TRUE(s.openSkeleton(skeltest::bvhPath("cmu_01_01_zyx.bvh")));
    return s;
}

bool sameFrame(const skel::Clip& a, const skel::Clip& b, int f) {
    return std::memcmp(a.frame(f), b.frame(f), sizeof(float) * a.channelCount) == 0;
}

}  // namespace

TEST(SessionRange, ARangeEditChangesTheRangeAndItsEasesOnlyAndUndoes) {
    Session s = cmuSession();
    const skel::Clip original = s.model().clip();
    const int elbow = s.model().findJoint("LeftForeArm");
    s.player().seek(300);
    s.setEases(10, 5);
    s.setRange(250, 350);
    const glm::vec3 a = s.model().jointAngles(elbow);
    ASSERT_TRUE(s.setJoint(elbow, a + glm::vec3(30.0f, 0.0f, 0.0f)));
    const skel::Clip edited = s.model().clip();
    for (int f = 0; f < original.frameCount; ++f) {
        const bool changed = !sameFrame(original, edited, f);
        ASSERT_EQ(changed, f >= 240 && f <= 355) << "frame " << f;
    }
    EXPECT_EQ(s.history().undoSteps(), 0u) << "one clip step, no pose step";
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(s.model().clip().values, original.values);
    ASSERT_TRUE(s.redo());
    EXPECT_EQ(s.model().clip().values, edited.values);
}

TEST(SessionRange, ADragOverTheRangeIsOneStepAndAsTheLastValueSays) {
    Session drag = cmuSession(), once = cmuSession();
    const int knee = drag.model().findJoint("RightLeg");
    for (Session* s : {&drag, &once}) {
        s->player().seek(100);
        s->setRange(90, 120);
    }
    const glm::vec3 a = drag.model().jointAngles(knee);
    drag.beginEdit();
    for (int k = 1; k <= 5; ++k) {
        drag.editJoint(knee, a + glm::vec3(4.0f * static_cast<float>(k), 0.0f, 0.0f));
    }
    drag.endEdit();
    ASSERT_TRUE(once.setJoint(knee, a + glm::vec3(20.0f, 0.0f, 0.0f)));
    EXPECT_EQ(drag.model().clip().values, once.model().clip().values);
    ASSERT_TRUE(drag.undo());
    EXPECT_FALSE(drag.undo());
}

TEST(SessionRange, PoseStepsAndRangeStepsUndoInTheOrderMade) {
    Session s = cmuSession();
    const skel::Clip original = s.model().clip();
    s.player().seek(10);
    ASSERT_TRUE(s.setJoint(3, s.model().jointAngles(3) + glm::vec3(5.0f)));  // Frame 10 only.
    const skel::Clip one = s.model().clip();
    s.player().seek(500);
    s.setRange(450, 550);
    ASSERT_TRUE(s.setJoint(3, s.model().jointAngles(3) + glm::vec3(5.0f)));
    const skel::Clip two = s.model().clip();
    s.clearRange();
    s.player().seek(900);
    ASSERT_TRUE(s.setJoint(3, s.model().jointAngles(3) + glm::vec3(5.0f)));
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(s.model().clip().values, two.values);
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(s.model().clip().values, one.values);
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(s.model().clip().values, original.values);
    EXPECT_FALSE(s.undo());
    ASSERT_TRUE(s.redo());
    ASSERT_TRUE(s.redo());
    EXPECT_EQ(s.model().clip().values, two.values);
}

TEST(SessionRange, WithoutARangeAnEditIsTheFrameOnly) {
    Session s = cmuSession();
    const skel::Clip original = s.model().clip();
    s.player().seek(42);
    ASSERT_TRUE(s.setJoint(5, s.model().jointAngles(5) + glm::vec3(0.0f, 0.0f, 12.0f)));
    for (int f = 0; f < original.frameCount; ++f) {
        ASSERT_EQ(sameFrame(original, s.model().clip(), f), f != 42) << f;
    }
}

TEST(SessionRange, KeysAnimateAFigureWithoutMotionAndSaveAsBvh) {
    Session s;
    ASSERT_TRUE(s.openSkeleton(skeltest::dataPath("human.skel")));
    ASSERT_TRUE(s.setJoint(2, {-60.0f, 0.0f, 0.0f}));
    ASSERT_TRUE(s.keyPose()) << s.message();
    ASSERT_TRUE(s.player().hasClip());
    EXPECT_EQ(s.player().frames(), skel::app::kNewClipFrames);
    const int hip = s.model().findJoint("joint2");
    EXPECT_EQ(s.model().jointAngles(hip), glm::vec3(-60.0f, 0.0f, 0.0f)) << "the pose keyed";
    s.player().seek(20);
    ASSERT_TRUE(s.setJoint(hip, {20.0f, 0.0f, 0.0f}));
    ASSERT_TRUE(s.keyPose()) << s.message();
    EXPECT_EQ(s.motionEdits().keys.keys().size(), 2u);
    s.player().seek(10);
    s.showFrame();
    EXPECT_NEAR(s.model().jointAngles(hip).x, -20.0f, 1e-3) << "halfway by slerp";
    const std::string out = skeltest::tmpPath("keys.bvh");
    ASSERT_TRUE(s.saveMotion(out)) << s.message();
    SkeletalModel saved;
    ASSERT_TRUE(saved.loadSkeleton(out.c_str()));
    EXPECT_EQ(saved.clip().frameCount, skel::app::kNewClipFrames);
    // Moving the second key to frame 40 moves the halfway point to 20.
    ASSERT_TRUE(s.moveKey(20, 40));
    s.player().seek(20);
    s.showFrame();
    EXPECT_NEAR(s.model().jointAngles(hip).x, -20.0f, 1e-3);
    ASSERT_TRUE(s.deleteKey(40));
    s.player().seek(50);
    s.showFrame();
    EXPECT_NEAR(s.model().jointAngles(hip).x, -60.0f, 1e-3) << "one key left: held";
    ASSERT_TRUE(s.undo());  // The deletion.
    EXPECT_EQ(s.motionEdits().keys.keys().size(), 2u);
}

TEST(SessionRange, ClipOperationsEachUndo) {
    Session s = cmuSession();
    const skel::Clip original = s.model().clip();
    ASSERT_TRUE(s.reverseMotion());
    EXPECT_TRUE(sameFrame(s.model().clip(), original, 0) == false);
    s.setRange(100, 199);
    ASSERT_TRUE(s.trimToRange());
    EXPECT_EQ(s.player().frames(), 100);
    EXPECT_FALSE(s.motionEdits().range);
    ASSERT_TRUE(s.resampleMotion(60.0));
    EXPECT_EQ(s.player().frames(), 50);
    EXPECT_FALSE(s.resampleMotion(0.0));
    EXPECT_TRUE(s.messageIsError());
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(s.player().frames(), 100);
    ASSERT_TRUE(s.undo());
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(s.model().clip().values, original.values);
    EXPECT_EQ(s.player().frames(), original.frameCount);
    EXPECT_FALSE(s.trimToRange()) << "no range";
}

// What the window samples from the clip (trails, footprints) is redone when
// clipVersion moves: it moves with every change of the clip's frames, made
// or undone, and not when only the frame shown does; editing() is on
// between beginEdit and endEdit.
TEST(SessionRange, TheClipVersionMovesWithTheClipNotTheFrame) {
    Session s = cmuSession();
    const int knee = s.model().findJoint("RightLeg");
    const auto check = [&](const char* what, const std::function<void()>& act) {
        const std::vector<float> before = s.model().clip().values;
        const std::uint64_t version = s.clipVersion();
        act();
        const bool changed = s.model().clip().values != before;
        EXPECT_EQ(s.clipVersion() != version, changed) << what;
    };
    check("seek", [&] { s.player().seek(500), s.showFrame(); });
    check("play", [&] { s.player().play(), s.player().advance(0.5), s.showFrame(); });
    check("pause", [&] { s.player().pause(), s.showFrame(); });
    check("a frame's pose", [&] { s.setJoint(knee, glm::vec3(25.0f, 0.0f, 0.0f)); });
    check("undo", [&] { s.undo(); });
    check("redo", [&] { s.redo(); });
    check("a drag over a range", [&] {
        s.setRange(400, 600);
        s.beginEdit();
        EXPECT_TRUE(s.editing());
        s.editJoint(knee, glm::vec3(40.0f, 0.0f, 0.0f));
        s.endEdit();
        EXPECT_FALSE(s.editing());
    });
    check("reverse", [&] { s.reverseMotion(); });
    check("undo the reverse", [&] { s.undo(); });
    check("trim", [&] { s.trimToRange(); });
    const std::uint64_t opened = s.clipVersion();
    ASSERT_TRUE(s.openSkeleton(skeltest::bvhPath("cmu_01_01_zyx.bvh")));
    EXPECT_NE(s.clipVersion(), opened) << "a skeleton opened";
}
