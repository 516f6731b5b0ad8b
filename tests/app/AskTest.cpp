// Nothing is lost without asking: an action that would throw away unsaved
// changes waits for an answer; Cancel changes nothing at all, Discard does
// exactly the action asked for, and with nothing unsaved nothing asks.
#include "app/Ask.h"

#include <gtest/gtest.h>

#include "TestUtil.h"
#include "app/Session.h"

using skel::app::Ask;
using skel::app::Question;
using skel::app::Session;

namespace {

// Everything a question could disturb, to compare before and after.
struct Snapshot {
    std::vector<glm::mat4> joints;
    skel::Pose pose;
    std::size_t undo = 0, redo = 0;
    int selected = -1;
    bool unsaved = false;
    std::uint64_t version = 0, loads = 0;
    std::string source, message;
    std::vector<std::string> recent;

    explicit Snapshot(const Session& s)
        : joints(s.model().jointMatList),
          pose(s.model().pose()),
          undo(s.history().undoSteps()),
          redo(s.history().redoSteps()),
          selected(s.selected()),
          unsaved(s.unsaved()),
          version(s.version()),
          loads(s.loads()),
          source(s.model().sourceName()),
          message(s.message()),
          recent(s.recentFiles()) {}
    bool operator==(const Snapshot& o) const {
        return joints == o.joints && pose == o.pose && undo == o.undo && redo == o.redo &&
               selected == o.selected && unsaved == o.unsaved && version == o.version &&
               loads == o.loads && source == o.source && message == o.message && recent == o.recent;
    }
};

// The human, its joint 3 turned and selected: unsaved.
Session editedHuman() {
    Session s;
    EXPECT_TRUE(s.openSkeleton(skeltest::dataPath("human.skel")));
    EXPECT_TRUE(s.setJoint(3, {0, 0, 45}));
    s.select(3);
    EXPECT_TRUE(s.unsaved());
    return s;
}

}  // namespace

TEST(Ask, NothingUnsavedDoesTheActionAtOnce) {
    Ask ask;
    int done = 0;
    EXPECT_TRUE(ask.request(false, Question{"walk", "Open run.bvh"}, [&] { ++done; }));
    EXPECT_EQ(done, 1);
    EXPECT_FALSE(ask.pending());
    EXPECT_EQ(ask.asked(), 0u) << "nothing was asked";
    ask.discard();
    EXPECT_EQ(done, 1) << "nothing waits to be done again";
}

TEST(Ask, CancelDoesNothingAndDiscardDoesTheActionOnce) {
    for (const bool discard : {false, true}) {
        Ask ask;
        int done = 0;
        EXPECT_FALSE(ask.request(true, Question{"walk", "Open run.bvh"}, [&] { ++done; }));
        EXPECT_EQ(done, 0) << "asked first";
        ASSERT_TRUE(ask.pending());
        EXPECT_EQ(ask.asked(), 1u);
        EXPECT_EQ(ask.question().subject, "walk");
        if (discard) {
            ask.discard();
        } else {
            ask.cancel();
        }
        EXPECT_EQ(done, discard ? 1 : 0);
        EXPECT_FALSE(ask.pending());
        ask.discard();
        ask.cancel();
        EXPECT_EQ(done, discard ? 1 : 0) << "answered once only";
    }
}

TEST(Ask, ANewQuestionReplacesTheOneWaiting) {
    Ask ask;
    std::string done;
    ask.request(true, Question{"walk", "Open run.bvh"}, [&] { done += "open"; });
    ask.request(true, Question{"walk", "Quit"}, [&] { done += "quit"; });
    EXPECT_EQ(ask.question().action, "Quit");
    EXPECT_EQ(ask.asked(), 2u);
    ask.discard();
    EXPECT_EQ(done, "quit");
}

// The action may ask again (the next of several dropped files): the new
// question waits after it.
TEST(Ask, AnActionMayAskAQuestionOfItsOwn) {
    Ask ask;
    int done = 0;
    ask.request(true, Question{"walk", "Open a.bvh"}, [&] {
        ++done;
        ask.request(true, Question{"a", "Open b.bvh"}, [&] { done += 10; });
    });
    ask.discard();
    EXPECT_EQ(done, 1);
    ASSERT_TRUE(ask.pending());
    EXPECT_EQ(ask.question().action, "Open b.bvh");
    ask.discard();
    EXPECT_EQ(done, 11);
    EXPECT_FALSE(ask.pending());
}

TEST(Ask, TheWindowAndTheTerminalSayWhatWouldBeLost) {
    Ask ask;
    ask.request(true, Question{"walk", "Open run.bvh"}, [] {});
    EXPECT_EQ(ask.headline(), "walk has unsaved changes.");
    EXPECT_EQ(ask.discardLabel(), "Open run.bvh without saving");
    EXPECT_EQ(ask.terminalLine(),
              "Unsaved changes in walk: press Enter in the window to open run.bvh without "
              "saving, Esc to cancel.");
    EXPECT_EQ(skel::app::unsavedName(editedHuman()), "human");
}

TEST(Ask, OpeningOverUnsavedChangesAsksCancelKeepsEverythingDiscardOpens) {
    Session s = editedHuman();
    Ask ask;
    const Snapshot before(s);
    const std::string snake = skeltest::dataPath("snake.skel");
    openAsking(ask, s, {snake});
    ASSERT_TRUE(ask.pending());
    EXPECT_EQ(ask.question().subject, "human");
    EXPECT_EQ(ask.question().action, "Open snake.skel");
    EXPECT_TRUE(Snapshot(s) == before) << "asking changes nothing";
    ask.cancel();
    EXPECT_TRUE(Snapshot(s) == before) << "nor does Cancel";
    ASSERT_TRUE(s.undo()) << "the edit is still undoable";
    ASSERT_TRUE(s.redo());
    openSkeletonAsking(ask, s, snake);  // As a recent file.
    ASSERT_TRUE(ask.pending());
    ask.discard();
    EXPECT_EQ(s.model().sourceName(), snake);
    EXPECT_FALSE(s.unsaved());
    EXPECT_EQ(s.history().undoSteps(), 0u);
}

TEST(Ask, NoQuestionWithNothingUnsavedOrForPoseAndLimitsFiles) {
    Session s;
    ASSERT_TRUE(s.openSkeleton(skeltest::dataPath("human.skel")));
    Ask ask;
    openAsking(ask, s, {skeltest::dataPath("snake.skel")});
    EXPECT_FALSE(ask.pending());
    EXPECT_EQ(s.model().sourceName(), skeltest::dataPath("snake.skel")) << "opened at once";
    openSkeletonAsking(ask, s, skeltest::dataPath("human.skel"));
    EXPECT_FALSE(ask.pending());
    EXPECT_EQ(s.model().sourceName(), skeltest::dataPath("human.skel"));
    // Edited: a pose or a limits file is applied, undoably, and never asks.
    ASSERT_TRUE(s.setJoint(3, {0, 0, 45}));
    const std::string limits = skeltest::writeTmp("ask.limits", "joint10 x -90 0\n");
    openAsking(ask, s, {skeltest::dataPath("poses/human-kick.pose"), limits});
    EXPECT_FALSE(ask.pending());
    EXPECT_EQ(s.model().jointAngles(3), glm::vec3(-20, 0, -55));
    EXPECT_FALSE(s.limits().empty());
    EXPECT_EQ(s.history().undoSteps(), 2u);
    EXPECT_EQ(ask.asked(), 0u);
}

// Dropped files open in turn; the one that would replace an edited model
// asks: Cancel leaves the files before it applied and opens none after it,
// Discard opens it and goes on with the rest. (A pose file applied to a
// figure without a clip is saved in that file: the next one does not ask.)
TEST(Ask, SeveralFilesAskAtTheFirstThatWouldReplaceAnEditedModel) {
    const std::string limits = skeltest::writeTmp("drop.limits", "joint10 x -90 0\n");
    const std::string snake = skeltest::dataPath("snake.skel");
    const std::string coil = skeltest::dataPath("poses/snake-coil.pose");
    for (const bool discard : {false, true}) {
        Session s = editedHuman();
        Ask ask;
        openAsking(ask, s, {limits, snake, coil});
        ASSERT_TRUE(ask.pending());
        EXPECT_FALSE(s.limits().empty()) << "the file before it";
        const Snapshot asked(s);
        if (discard) {
            ask.discard();
            EXPECT_EQ(s.model().sourceName(), snake);
            EXPECT_EQ(s.history().undoSteps(), 1u) << "the coil pose after it";
        } else {
            ask.cancel();
            EXPECT_TRUE(Snapshot(s) == asked);
        }
        EXPECT_FALSE(ask.pending());
    }
}
