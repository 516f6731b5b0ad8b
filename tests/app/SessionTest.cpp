// The viewer's session: every change is undoable, and a failed load of any
// kind (panel, drop, prompt) leaves the model and pose exactly as they were.
#include "app/Session.h"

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
    EXPECT_NE(s.message().find("not a .skel, .bvh or .pose file"), std::string::npos);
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
