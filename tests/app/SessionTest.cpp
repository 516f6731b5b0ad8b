// The viewer's session: every change is undoable, and a failed load of any
// kind (panel, drop, prompt) leaves the model and pose exactly as they were.
#include "app/Session.h"

#include "app/LabelLayout.h"
#include "app/SaveName.h"
#include "skeleton/formats/DefaultSkeleton.h"

#include "TestUtil.h"

using skel::app::Session;

namespace {

Session humanSession() {
    Session s;
    EXPECT_TRUE(s.openSkeleton(skeltest::dataPath("human.skel")));
    return s;
}

}  // namespace

TEST(Session, DroppedOrLoadedBadFilesChangeNothing) {
    Session s = humanSession();
    ASSERT_TRUE(s.setJoint(3, {10, 20, 30}));
    s.select(3);
    const auto joints = s.model().jointMatList;
    const auto pose = s.model().pose();
    const std::string badSkel = skeltest::writeTmp("bad.skel", "0 0 0 -1\n0 0 0 7\n");
    const std::string badPose = skeltest::writeTmp("bad.pose", "3 0 0 0\n99 0 0 0\n");
    const std::string other = skeltest::writeTmp("notes.txt", "hello\n");
    EXPECT_FALSE(s.openFile(badSkel));
    EXPECT_EQ(s.message(),
              badSkel + ":2: error: parent index 7 is out of range: the file has 2 joints (0..1)");
    EXPECT_TRUE(s.messageIsError());
    EXPECT_FALSE(s.openFile(badPose));
    EXPECT_NE(s.message().find(badPose + ":2: error: joint index 99"), std::string::npos);
    EXPECT_FALSE(s.openFile(other));
    EXPECT_NE(s.message().find("not a .skel, .bvh, .gltf, .glb, .pose or .limits file"),
              std::string::npos);
    EXPECT_FALSE(s.openFile(skeltest::tmpPath("missing.skel")));
    EXPECT_EQ(s.model().jointMatList, joints);
    EXPECT_EQ(s.model().pose(), pose);
    EXPECT_EQ(s.selected(), 3);
    EXPECT_EQ(s.history().undoSteps(), 1u);
}

TEST(Session, GoodFilesLoadAndPoseFilesAreUndoable) {
    Session s = humanSession();
    ASSERT_TRUE(s.openFile(skeltest::dataPath("poses/human-kick.pose")));
    EXPECT_EQ(s.model().jointAngles(3), glm::vec3(-20, 0, -55));
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(s.model().jointAngles(3), glm::vec3(0));
    ASSERT_TRUE(s.redo());
    EXPECT_EQ(s.model().jointAngles(4), glm::vec3(50, 0, 0));
    // A new skeleton starts a new history and clears the selection.
    s.select(2);
    ASSERT_TRUE(s.openFile(skeltest::dataPath("snake.skel")));
    EXPECT_EQ(s.model().jointCount(), 40u);
    EXPECT_EQ(s.selected(), -1);
    EXPECT_EQ(s.history().undoSteps(), 0u);
    // A dropped glTF file (here a node tree without buffers).
    const std::string gltf = skeltest::writeTmp(
        "figure.GLTF",
        R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [)"
        R"({"name": "hips", "children": [1]}, {"name": "knee", "translation": [0, -1, 0]}]})");
    ASSERT_TRUE(s.openFile(gltf)) << s.message();
    EXPECT_EQ(s.model().jointCount(), 2u);
    EXPECT_EQ(s.model().jointName(1), "knee");
}

TEST(Session, SliderGestureIsOneStepAndResetsAreSteps) {
    Session s = humanSession();
    s.beginEdit();
    for (int f = 1; f <= 30; ++f) {
        s.editJoint(9, {0, 0, -4.0f * static_cast<float>(f)});
    }
    s.endEdit();
    EXPECT_EQ(s.history().undoSteps(), 1u);
    s.resetAll();
    EXPECT_EQ(s.model().jointAngles(9), glm::vec3(0));
    EXPECT_EQ(s.history().undoSteps(), 2u);
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(s.model().jointAngles(9), glm::vec3(0, 0, -120));
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(s.model().jointAngles(9), glm::vec3(0));
    EXPECT_FALSE(s.undo());
}

TEST(Session, SavingIsAtomicAndReportsFailures) {
    Session s = humanSession();
    ASSERT_TRUE(s.setJoint(9, {0, 0, -90}));
    const std::string path = skeltest::tmpPath("saved.pose");
    ASSERT_TRUE(s.savePose(path));
    EXPECT_NE(skeltest::readAll(path).find("9 0 0 -90\n"), std::string::npos);
    EXPECT_FALSE(s.savePose(skeltest::tmpPath("no/dir/x.pose")));
    EXPECT_TRUE(s.messageIsError());
    EXPECT_NE(skeltest::readAll(path).find("9 0 0 -90\n"), std::string::npos);
}

TEST(Session, BadJointChangesNothing) {
    Session s = humanSession();
    EXPECT_FALSE(s.setJoint(13, {1, 2, 3}));
    EXPECT_FALSE(s.setJoint(2, {NAN, 0, 0}));
    EXPECT_EQ(s.history().undoSteps(), 0u);
    s.select(99);
    EXPECT_EQ(s.selected(), -1);
}

namespace {

Session cmuSession() {
    Session s;
    EXPECT_TRUE(s.openSkeleton(skeltest::bvhPath("cmu_01_01_zyx.bvh")));
    return s;
}

// A joint of the CMU figure with rotation channels (not the root).
constexpr int kArm = 20;

}  // namespace

TEST(SessionMotion, PlaybackMovesTheFigureAndPausingLandsOnAFrame) {
    Session s = cmuSession();
    ASSERT_TRUE(s.player().hasClip());
    EXPECT_EQ(s.player().frames(), s.model().clip().frameCount);
    EXPECT_NE(s.message().find("2752 frames"), std::string::npos) << s.message();
    const auto first = s.model().jointMatList;
    s.player().play();
    s.tick(1.0);
    EXPECT_NE(s.model().jointMatList, first);
    s.player().pause();
    s.showFrame();
    SkeletalModel reference;
    ASSERT_TRUE(reference.loadSkeleton(s.model().sourceName().c_str()));
    ASSERT_TRUE(reference.setFrame(s.player().frame()));
    EXPECT_EQ(s.model().jointMatList, reference.jointMatList);
    EXPECT_EQ(s.model().pose(), reference.pose());
}

TEST(SessionMotion, EditsGoIntoTheCurrentFrameAndUndoGoesBackToIt) {
    Session s = cmuSession();
    s.player().seek(100);
    s.showFrame();
    const glm::vec3 original = s.model().jointAngles(kArm);
    ASSERT_TRUE(s.setJoint(kArm, {10, 20, 30}));
    // Another frame, then back: the edit is part of the clip now.
    s.player().seek(500);
    s.showFrame();
    EXPECT_NE(s.model().jointAngles(kArm), glm::vec3(10, 20, 30));
    s.player().seek(100);
    s.showFrame();
    EXPECT_EQ(s.model().jointAngles(kArm), glm::vec3(10, 20, 30));
    // Undo from elsewhere goes back to frame 100 and restores it.
    s.player().seek(7);
    s.showFrame();
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(s.player().frame(), 100);
    EXPECT_EQ(s.model().jointAngles(kArm), original);
    s.player().seek(0);
    s.showFrame();
    ASSERT_TRUE(s.redo());
    EXPECT_EQ(s.player().frame(), 100);
    EXPECT_EQ(s.model().jointAngles(kArm), glm::vec3(10, 20, 30));
}

TEST(SessionMotion, AnEditWhilePlayingPausesOnAFrameFirst) {
    Session s = cmuSession();
    s.player().play();
    s.tick(0.517);
    s.beginEdit();
    EXPECT_FALSE(s.player().playing());
    const int frame = s.player().frame();
    s.editJoint(kArm, {1, 2, 3});
    s.editJoint(kArm, {4, 5, 6});
    s.endEdit();
    EXPECT_EQ(s.history().undoSteps(), 1u);
    s.player().seek(frame + 1);
    s.showFrame();
    s.player().seek(frame);
    s.showFrame();
    EXPECT_EQ(s.model().jointAngles(kArm), glm::vec3(4, 5, 6));
}

TEST(SessionMotion, SavedMotionHoldsTheEditsAndLoadsBack) {
    Session s = cmuSession();
    s.player().seek(42);
    s.showFrame();
    ASSERT_TRUE(s.setJoint(kArm, {11, -22, 33}));
    EXPECT_TRUE(s.unsaved());
    const std::string out = skeltest::tmpPath("session-edited.bvh");
    ASSERT_TRUE(s.saveMotion(out)) << s.message();
    EXPECT_FALSE(s.unsaved());
    SkeletalModel saved;
    skel::Diagnostic d;
    ASSERT_TRUE(saved.loadSkeleton(out.c_str(), &d)) << d.str();
    ASSERT_EQ(saved.clip().frameCount, s.model().clip().frameCount);
    EXPECT_EQ(saved.clip().values, s.model().clip().values);
    ASSERT_TRUE(saved.setFrame(42));
    EXPECT_EQ(saved.jointAngles(kArm), glm::vec3(11, -22, 33));
    // A .skel model saves its pose as one frame.
    Session h = humanSession();
    ASSERT_TRUE(h.setJoint(3, {0, 0, 45}));
    ASSERT_TRUE(h.saveMotion(skeltest::tmpPath("session-human.bvh")));
    SkeletalModel one;
    ASSERT_TRUE(one.loadSkeleton(skeltest::tmpPath("session-human.bvh").c_str()));
    EXPECT_EQ(one.clip().frameCount, 1);
    for (std::size_t j = 0; j < one.jointCount(); ++j) {
        EXPECT_TRUE(skeltest::near(one.jointMatList[j], h.model().jointMatList[j], 1e-5f));
    }
    EXPECT_FALSE(h.saveMotion(skeltest::tmpPath("no-such-dir/x.bvh")));
    EXPECT_TRUE(h.messageIsError());
}

TEST(SessionMotion, RecentFilesListTheLatestFirstWithoutRepeats) {
    Session s;
    const std::string human = skeltest::dataPath("human.skel");
    const std::string cmu = skeltest::bvhPath("cmu_01_01_zyx.bvh");
    ASSERT_TRUE(s.openSkeleton(human));
    ASSERT_TRUE(s.openSkeleton(cmu));
    ASSERT_TRUE(s.openSkeleton(human));
    EXPECT_FALSE(s.openSkeleton(skeltest::tmpPath("missing.skel")));
    ASSERT_EQ(s.recentFiles().size(), 2u);
    EXPECT_EQ(s.recentFiles()[0], human);
    EXPECT_EQ(s.recentFiles()[1], cmu);
    EXPECT_FALSE(s.player().hasClip());
}

// What Esc asks about: changes not in any file. A pose file applied to a
// figure without a clip is in one; applied to a clip's frame it edits the
// motion, which only Save motion saves.
TEST(SessionMotion, UnsavedMeansChangesThatNoFileHolds) {
    Session h = humanSession();
    EXPECT_FALSE(h.unsaved());
    ASSERT_TRUE(h.setJoint(3, {0, 0, 45}));
    EXPECT_TRUE(h.unsaved());
    ASSERT_TRUE(h.savePose(skeltest::tmpPath("unsaved.pose")));
    EXPECT_FALSE(h.unsaved());
    ASSERT_TRUE(h.setJoint(3, {0, 0, 40}));
    ASSERT_TRUE(h.openPose(skeltest::tmpPath("unsaved.pose")));
    EXPECT_FALSE(h.unsaved());
    Session c = cmuSession();
    ASSERT_TRUE(c.setJoint(kArm, {1, 2, 3}));
    ASSERT_TRUE(c.savePose(skeltest::tmpPath("unsaved-cmu.pose")));
    EXPECT_TRUE(c.unsaved()) << "the clip's edit is not in the pose file";
    ASSERT_TRUE(c.saveMotion(skeltest::tmpPath("unsaved-cmu.bvh")));
    EXPECT_FALSE(c.unsaved());
}

// A .limits file is for the open skeleton: a bad one changes nothing, a new
// skeleton clears them.
TEST(Session, LimitsFilesLoadAndANewSkeletonClearsThem) {
    Session s = humanSession();
    const std::string good = skeltest::writeTmp("arm.limits", "joint10 x -90 0\n");
    const std::string bad = skeltest::writeTmp("bad.limits", "joint10 x -90 0\njoint10 q 0 1\n");
    EXPECT_TRUE(s.limits().empty());
    ASSERT_TRUE(s.openFile(good)) << s.message();
    ASSERT_EQ(s.limits().max.size(), s.model().jointCount());
    EXPECT_EQ(s.limits().max[10].x, 0.0f);
    EXPECT_FALSE(s.openFile(bad));
    EXPECT_EQ(s.message().rfind(bad + ":2:9: error: axis 'q'", 0), 0u) << s.message();
    EXPECT_EQ(s.limits().max[10].x, 0.0f) << "the bad file changed the limits";
    ASSERT_TRUE(s.openSkeleton(skeltest::dataPath("human.skel")));
    EXPECT_TRUE(s.limits().empty());
}

// Save motion as suggests the opened file's stem in its folder; the
// built-in figure's is "human", in the current folder.
TEST(SaveName, TheStemInTheOpenedFilesFolder) {
    using skel::app::defaultMotionPath;
    EXPECT_EQ(defaultMotionPath(std::string(skel::kDefaultSkeletonName)), "human-edited.bvh");
    EXPECT_EQ(defaultMotionPath("walks/run.bvh"), "walks/run-edited.bvh");
    EXPECT_EQ(defaultMotionPath("/data/mocap/01_01.BVH"), "/data/mocap/01_01-edited.bvh");
    EXPECT_EQ(defaultMotionPath("human.skel"), "human-edited.bvh");
    EXPECT_EQ(defaultMotionPath("a.b/noext"), "a.b/noext-edited.bvh");
    EXPECT_EQ(defaultMotionPath(".hidden"), ".hidden-edited.bvh");
    EXPECT_EQ(defaultMotionPath("-"), "motion-edited.bvh");
    EXPECT_EQ(defaultMotionPath("<stdin>"), "motion-edited.bvh");
    EXPECT_EQ(defaultMotionPath("dir/-x.bvh"), "dir/motion-x-edited.bvh");
    EXPECT_EQ(defaultMotionPath("my <take>.bvh"), "my__take_-edited.bvh");
    // Every suggestion is a .bvh file that is not the opened one.
    for (const char* s : {"a.bvh", "x/y/z.bvh", "q.skel", "<built-in human.skel>"}) {
        const std::string p = defaultMotionPath(s);
        EXPECT_NE(p, s);
        EXPECT_EQ(p.substr(p.size() - 4), ".bvh") << p;
        EXPECT_EQ(p.find('<'), std::string::npos) << p;
    }
}

// A model opened from a path suggests a name in that path's folder.
TEST(SaveName, ASessionsModelNamesItsFolder) {
    Session s = humanSession();
    EXPECT_EQ(skel::app::defaultMotionPath(s.model().sourceName()),
              skeltest::dataPath("human-edited.bvh"));
}

// A new continuous change (a slider, a drag) clears what the last one said.
TEST(Session, ANewEditClearsTheStatusLine) {
    Session s = humanSession();
    ASSERT_TRUE(s.setJoint(3, {10, 0, 0}));
    ASSERT_TRUE(s.undo());
    EXPECT_FALSE(s.message().empty());
    s.beginEdit();
    EXPECT_EQ(s.message(), "");
    EXPECT_FALSE(s.messageIsError());
    s.editJoint(3, {20, 0, 0});
    s.endEdit();
    EXPECT_EQ(s.message(), "");
}

TEST(LabelLayout, ZeroIsShownWithoutASign) {
    EXPECT_EQ(std::signbit(skel::app::shownValue(-0.0f, 0.1f)), false);
    EXPECT_EQ(std::signbit(skel::app::shownValue(-0.04f, 0.1f)), false);
    EXPECT_EQ(skel::app::shownValue(-0.04f, 0.1f), 0.0f);
    EXPECT_EQ(skel::app::shownValue(-0.05f, 0.1f), -0.05f);
    EXPECT_EQ(skel::app::shownValue(12.5f, 0.1f), 12.5f);
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", skel::app::shownValue(-0.0001f, 0.1f));
    EXPECT_STREQ(text, "0.0");
}

// The window's --skin, --animation and --rate (Startup.cpp) reach the glTF
// reader through openSkeleton, as the CLI's do; a bad choice changes nothing.
TEST(Session, OpensAGltfFileByItsChoices) {
    Session s = humanSession();
    const std::string file = skeltest::gltfPath("RiggedSimple.gltf");
    skel::GltfOptions options;
    options.animation = "walk";
    EXPECT_FALSE(s.openSkeleton(file, options));
    EXPECT_NE(s.message().find("no animation is named 'walk'"), std::string::npos) << s.message();
    EXPECT_EQ(s.model().jointCount(), 13u);
    options.animation = "0";
    options.rate = 10;
    ASSERT_TRUE(s.openSkeleton(file, options)) << s.message();
    EXPECT_DOUBLE_EQ(s.model().clip().frameTime, 0.1);  // Uneven keys: at --rate.
    EXPECT_EQ(s.model().jointName(1), "node3");
}
