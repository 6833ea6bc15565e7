// The motion player's play head (plugins/motion_player/MotionPlayback), driven by given
// seconds instead of a clock: Play moves it by the wall-clock time times the speed, a
// motion that loops wraps by the remainder, one that does not stops on its last frame,
// and the pose at the play head is the motion's there. The widget only measures the
// seconds (tests/gui/MotionPlayerTest.cpp checks that it plays and pauses), so these
// numbers are exact and do not depend on how fast the machine is.
#include <gtest/gtest.h>

#include <cmath>

#include "common/ShippedModel.h"
#include "motion_player/MotionPlayback.h"
#include "reconsim/io/MotionFile.h"
#include "reconsim/model/Units.h"

namespace reconsim::motion_player {
namespace {

using test::lower_limb;

// One second of the 1990 model's own coordinates (identity by name), in degrees.
const char* const kSmallMotion =
    "small\n"
    "inDegrees=yes\n"
    "endheader\n"
    "time\tknee_angle\thip_flexion\n"
    "0\t-10\t20\n"
    "0.5\t-20\t25\n"
    "1\t-30\t30\n";

MotionPlayback small_playback() {
  MotionPlayback playback;
  playback.open(parse_motion(kSmallMotion, "small.mot"), "small.mot", lower_limb());
  return playback;
}

TEST(MotionPlayback, OpensBoundAtTheFirstFrame) {
  const MotionPlayback playback = small_playback();
  ASSERT_TRUE(playback.hasMotion());
  EXPECT_TRUE(playback.bound()) << playback.bindError();
  EXPECT_EQ(playback.time(), 0.0);
  EXPECT_EQ(playback.startTime(), 0.0);
  EXPECT_EQ(playback.endTime(), 1.0);
  EXPECT_EQ(playback.frame(), 0u);
}

TEST(MotionPlayback, AdvanceMovesByTheSecondsTimesTheSpeed) {
  MotionPlayback playback = small_playback();
  playback.setSpeed(2.0);
  EXPECT_TRUE(playback.advance(0.125));
  EXPECT_EQ(playback.time(), 0.25);
  playback.setSpeed(0.5);
  EXPECT_TRUE(playback.advance(0.5));
  EXPECT_EQ(playback.time(), 0.5);
  EXPECT_EQ(playback.frame(), 1u);
  // Time never runs backwards, whatever a clock says.
  EXPECT_TRUE(playback.advance(-1.0));
  EXPECT_EQ(playback.time(), 0.5);
}

TEST(MotionPlayback, SpeedIsKeptInItsRange) {
  MotionPlayback playback = small_playback();
  playback.setSpeed(100.0);
  EXPECT_EQ(playback.speed(), MotionPlayback::kMaxSpeed);
  playback.setSpeed(0.0);
  EXPECT_EQ(playback.speed(), MotionPlayback::kMinSpeed);
  playback.setSpeed(std::nan(""));
  EXPECT_EQ(playback.speed(), MotionPlayback::kMinSpeed);
}

TEST(MotionPlayback, WithoutLoopItStopsOnTheLastFrame) {
  MotionPlayback playback = small_playback();
  playback.setLoop(false);
  playback.setSpeed(4.0);
  playback.seekFrame(1);
  // 0.5 s left, 0.125 s at 4x: the next 0.3 s runs past the end.
  EXPECT_FALSE(playback.advance(0.3));
  EXPECT_EQ(playback.time(), 1.0);
  EXPECT_EQ(playback.frame(), 2u);
}

TEST(MotionPlayback, WithLoopItWrapsByTheRemainder) {
  MotionPlayback playback = small_playback();
  playback.setLoop(true);
  playback.setSpeed(2.0);
  playback.seekFrame(1);
  // 0.5 + 2 x 0.375 = 1.25: a quarter second into the next cycle.
  EXPECT_TRUE(playback.advance(0.375));
  EXPECT_EQ(playback.time(), 0.25);
  // A stalled event loop may skip several cycles: 0.25 + 2 x 1.625 = 3.5, so 0.5.
  EXPECT_TRUE(playback.advance(1.625));
  EXPECT_EQ(playback.time(), 0.5);
}

TEST(MotionPlayback, TheLastFrameOfALoopIsReachedBeforeItWraps) {
  MotionPlayback playback = small_playback();
  playback.setLoop(true);
  playback.seekFrame(1);
  EXPECT_TRUE(playback.advance(0.5));
  EXPECT_EQ(playback.time(), 1.0);
}

TEST(MotionPlayback, AOneFrameMotionDoesNotPlay) {
  MotionPlayback playback;
  playback.open(parse_motion("one\ninDegrees=yes\nendheader\ntime\tknee_angle\n0\t-10\n", "one.mot"),
                "one.mot", lower_limb());
  EXPECT_FALSE(playback.advance(1.0));
  EXPECT_EQ(playback.time(), 0.0);
}

TEST(MotionPlayback, ThePoseIsTheMotionsAtThePlayHead) {
  const Model& model = lower_limb();
  MotionPlayback playback = small_playback();
  playback.setSpeed(1.0);
  ASSERT_TRUE(playback.advance(0.75));  // halfway between the second and third frames
  const State current(model);
  const auto pose = playback.pose(model, current);
  ASSERT_EQ(pose.size(), 2u);
  State expected(model);
  apply_motion_time(model, playback.motion(), playback.resolved(), 0.75, expected);
  for (const auto& [coordinate, value] : pose) {
    EXPECT_EQ(value, expected.q[coordinate]) << model.coordinates[coordinate].name;
  }
  // Linear between frames: the knee halfway from -20 to -30 degrees.
  const int knee = model.find_coordinate("knee_angle");
  EXPECT_NEAR(expected.q[knee], degrees_to_radians(-25.0), 1e-12);
}

}  // namespace
}  // namespace reconsim::motion_player
