// The viewer's animation clock: play, pause, step and loop, checked against exact arithmetic.
#include "app/viewer_clock.h"

#include <gtest/gtest.h>

namespace rtr::app {
namespace {

TEST(AnimationClock, PlaysAnAnimatedSceneFromTheStartTime) {
  AnimationClock c({0.0f, 2.0f}, 0.5);
  EXPECT_TRUE(c.playing());
  c.advance(0.25);
  EXPECT_DOUBLE_EQ(c.time(), 0.75);
}

TEST(AnimationClock, LoopsPastTheEnd) {
  AnimationClock c({1.0f, 3.0f}, 2.5);
  c.advance(1.0); // 3.5 -> 1.5
  EXPECT_NEAR(c.time(), 1.5, 1e-12);
  c.advance(4.25); // 5.75 -> 1 + fmod(4.75, 2) = 1.75
  EXPECT_NEAR(c.time(), 1.75, 1e-12);
}

TEST(AnimationClock, PausedTimeStandsStill) {
  AnimationClock c({0.0f, 2.0f}, 0.0);
  c.togglePlaying();
  c.advance(1.0);
  EXPECT_EQ(c.time(), 0.0);
  c.togglePlaying();
  c.advance(1.0);
  EXPECT_EQ(c.time(), 1.0);
}

TEST(AnimationClock, StepMovesByAThirtiethAndPauses) {
  AnimationClock c({0.0f, 2.0f}, 1.0);
  c.step(+1);
  EXPECT_FALSE(c.playing());
  EXPECT_DOUBLE_EQ(c.time(), 1.0 + 1.0 / 30.0);
  c.step(-3);
  EXPECT_NEAR(c.time(), 1.0 - 2.0 / 30.0, 1e-12);
  c.advance(1.0); // paused by the step
  EXPECT_NEAR(c.time(), 1.0 - 2.0 / 30.0, 1e-12);
}

TEST(AnimationClock, StillSceneDoesNotPlay) {
  AnimationClock c({0.0f, 0.0f}, 0.0);
  EXPECT_FALSE(c.animated());
  EXPECT_FALSE(c.playing());
  c.setPlaying(true);
  c.advance(5.0);
  EXPECT_EQ(c.time(), 0.0);
  c.set(0.7);
  EXPECT_DOUBLE_EQ(c.time(), 0.7);
}

} // namespace
} // namespace rtr::app
