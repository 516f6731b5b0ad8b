// The playback clock: wall-clock time times the speed, looping or stopping
// at the end, and paused on whole frames.
#include <gtest/gtest.h>

#include <random>

#include "app/Player.h"

using skel::app::Player;

namespace {

Player clip(int frames, double frameTime = 0.1) {
    Player p;
    p.setClip(frames, frameTime);
    return p;
}

}  // namespace

TEST(Player, StartsPausedOnTheFirstFrame) {
    Player p = clip(10);
    EXPECT_TRUE(p.hasClip());
    EXPECT_FALSE(p.playing());
    EXPECT_EQ(p.frame(), 0);
    p.advance(1.0);
    EXPECT_EQ(p.time(), 0.0);  // Paused: the wall clock does not move it.
}

TEST(Player, TimeIsTheWallClockTimesTheSpeed) {
    Player p = clip(100, 0.01);
    p.play();
    p.advance(0.25);
    EXPECT_DOUBLE_EQ(p.time(), 0.25);
    EXPECT_EQ(p.frame(), 25);
    p.setSpeed(2.0f);
    p.advance(0.1);
    EXPECT_DOUBLE_EQ(p.time(), 0.45);
    p.setSpeed(100.0f);
    EXPECT_EQ(p.speed(), Player::kMaxSpeed);
    p.setSpeed(0.0f);
    EXPECT_EQ(p.speed(), Player::kMinSpeed);
}

// However the same wall time is cut into frames - a fast window, a slow
// llvmpipe frame - the clip ends up at the same time.
TEST(Player, ASlowFrameSkipsAheadInsteadOfSlowingTheMotion) {
    std::mt19937 rng(30);
    for (int trial = 0; trial < 100; ++trial) {
        Player fast = clip(1000, 1.0 / 120.0), slow = clip(1000, 1.0 / 120.0);
        fast.setLoop(false);
        slow.setLoop(false);
        fast.play();
        slow.play();
        std::uniform_real_distribution<double> dt(0.0005, 0.2);
        double total = 0.0;
        while (total < 5.0) {
            const double d = dt(rng);
            slow.advance(d);
            for (int k = 0; k < 16; ++k) {
                fast.advance(d / 16);
            }
            total += d;
        }
        EXPECT_NEAR(fast.time(), slow.time(), 1e-9);
    }
    Player p = clip(1000, 0.01);
    p.play();
    p.advance(0.5);  // One frame that took half a second.
    EXPECT_EQ(p.frame(), 50);
}

TEST(Player, LoopingRunsFromTheLastFrameBackToTheFirst) {
    Player p = clip(10, 0.1);  // Frames at 0 .. 0.9 s; one period is 1 s.
    p.play();
    p.advance(0.9);
    EXPECT_EQ(p.frame(), 9);
    p.advance(0.2);
    EXPECT_TRUE(p.playing());
    EXPECT_NEAR(p.time(), 0.1, 1e-12);
    p.advance(3.0);
    EXPECT_NEAR(p.time(), 0.1, 1e-9);
}

TEST(Player, WithoutLoopingItStopsOnTheLastFrameAndPlayRestarts) {
    Player p = clip(10, 0.1);
    p.setLoop(false);
    p.play();
    p.advance(5.0);
    EXPECT_FALSE(p.playing());
    EXPECT_EQ(p.frame(), 9);
    EXPECT_NEAR(p.time(), 0.9, 1e-12);
    p.play();
    EXPECT_TRUE(p.playing());
    EXPECT_EQ(p.frame(), 0);
}

TEST(Player, PausingLandsOnTheNearestFrame) {
    Player p = clip(10, 0.1);
    p.play();
    p.advance(0.46);
    p.pause();
    EXPECT_EQ(p.frame(), 5);
    EXPECT_DOUBLE_EQ(p.time(), 0.5);
    p.play();
    p.advance(0.04);
    p.pause();
    EXPECT_EQ(p.frame(), 5);
}

TEST(Player, SeekingAndSteppingClampAndPause) {
    Player p = clip(10, 0.1);
    p.play();
    p.seek(7);
    EXPECT_FALSE(p.playing());
    EXPECT_EQ(p.frame(), 7);
    p.step(1);
    EXPECT_EQ(p.frame(), 8);
    p.step(10);
    EXPECT_EQ(p.frame(), 9);
    p.step(-3);
    EXPECT_EQ(p.frame(), 6);
    p.seek(-5);
    EXPECT_EQ(p.frame(), 0);
    p.seek(1 << 30);
    EXPECT_EQ(p.frame(), 9);
}

TEST(Player, NoClipOrOneFrameHasNothingToPlay) {
    Player none;
    none.play();
    EXPECT_FALSE(none.playing());
    EXPECT_FALSE(none.hasClip());
    Player one = clip(1);
    one.play();
    EXPECT_FALSE(one.playing());
    Player bad = clip(10, 0.0);
    EXPECT_FALSE(bad.hasClip());
    bad.seek(3);
    EXPECT_EQ(bad.frame(), 0);
    Player p = clip(10);
    p.play();
    p.advance(-1.0);
    p.advance(std::numeric_limits<double>::quiet_NaN());
    p.advance(std::numeric_limits<double>::infinity());
    EXPECT_EQ(p.time(), 0.0);
}

TEST(Player, FollowsAnotherClockWithoutPlaysRules) {
    Player p = clip(10, 0.1);  // 0 .. 0.9 s
    p.setLoop(false);
    p.follow(0.33, true);
    EXPECT_TRUE(p.playing());
    EXPECT_DOUBLE_EQ(p.time(), 0.33);  // Between frames while playing.
    p.follow(0.9, true);               // At the end of a clip that does not loop: still playing.
    EXPECT_TRUE(p.playing());
    p.follow(5.0, false);  // Clamped, and paused on a frame.
    EXPECT_FALSE(p.playing());
    EXPECT_EQ(p.frame(), 9);
    EXPECT_NEAR(p.time(), 0.9, 1e-12);
    p.follow(-1.0, false);
    EXPECT_EQ(p.time(), 0.0);
    p.follow(0.26, false);
    EXPECT_EQ(p.frame(), 3);
    EXPECT_NEAR(p.time(), 0.3, 1e-12);
    p.follow(std::numeric_limits<double>::quiet_NaN(), true);  // Nothing.
    EXPECT_FALSE(p.playing());
    EXPECT_EQ(p.frame(), 3);
    Player one = clip(1);
    one.follow(0.0, true);  // One frame: nothing to play.
    EXPECT_FALSE(one.playing());
}
