// When the viewer draws: one pass per frame, another frame when a pass
// asks for it, and sleeping while nothing happens.
#include "app/FrameSchedule.h"

#include <gtest/gtest.h>

namespace {

using skel::app::FrameSchedule;

// Draws frames (one pass each) until none is due; how many it drew.
int drawUntilSettled(FrameSchedule& f, double now, bool changedInFirstPass = false) {
    int frames = 0;
    while (f.due(false) && frames < 10) {
        EXPECT_EQ(f.sleepSeconds(now, false), 0.0) << "a due frame is not slept for";
        f.begin(now);
        f.passBuilt(frames == 0 && changedInFirstPass);
        ++frames;
    }
    return frames;
}

TEST(FrameSchedule, TheFirstFrameIsDueAtOnce) {
    FrameSchedule f;
    EXPECT_TRUE(f.due(false));
    EXPECT_EQ(f.sleepSeconds(0.0, false), 0.0);
}

TEST(FrameSchedule, InputDrawsItsFrameAndOneMore) {
    FrameSchedule f;
    drawUntilSettled(f, 0.0);
    f.touch();
    EXPECT_EQ(drawUntilSettled(f, 1.0), 2);
    EXPECT_TRUE(f.settled());
}

TEST(FrameSchedule, APassThatChangesWhatThePanelShowsAsksForAnother) {
    FrameSchedule f;
    drawUntilSettled(f, 0.0);
    f.touch();
    f.begin(1.0);
    f.passBuilt(false);
    f.begin(1.0);       // The frame after input...
    f.passBuilt(true);  // ... changed the pose (an undo button).
    EXPECT_FALSE(f.settled());
    EXPECT_TRUE(f.due(false));
    f.begin(1.0);
    f.passBuilt(false);
    EXPECT_TRUE(f.settled());
    EXPECT_FALSE(f.due(false));
}

TEST(FrameSchedule, IdleItDrawsNothingAndWakesNowAndThen) {
    FrameSchedule f;
    drawUntilSettled(f, 0.0);
    EXPECT_FALSE(f.due(false));
    EXPECT_EQ(f.sleepSeconds(5.0, false), FrameSchedule::kIdleWakeSeconds);
}

TEST(FrameSchedule, PlayingAFrameIsDueAtTheFrameRate) {
    FrameSchedule f;
    drawUntilSettled(f, 0.0);
    EXPECT_TRUE(f.due(true));
    f.begin(2.0);
    f.passBuilt(false);
    EXPECT_NEAR(f.sleepSeconds(2.004, true), FrameSchedule::kPlaybackFrameSeconds - 0.004, 1e-9);
    EXPECT_EQ(f.sleepSeconds(2.5, true), 0.0) << "late: at once";
    f.touch();
    EXPECT_EQ(f.sleepSeconds(2.004, true), 0.0) << "input: at once";
}

}  // namespace
