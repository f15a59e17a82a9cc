#include "dancepro/augment/motion_beats.hpp"

#include <gtest/gtest.h>

#include "dancepro/io/error.hpp"

namespace dancepro::augment {
namespace {

// One joint moving along x, reversing at the given frames (a triangle wave), and a second joint
// that drifts steadily (never turns), so the minimum over joints is the first joint's.
std::vector<Eigen::Vector3d> bouncing(int frames, const std::vector<int>& turns) {
  std::vector<Eigen::Vector3d> x;
  double position = 0, direction = 1;
  for (int t = 0; t < frames; ++t) {
    for (int turn : turns)
      if (t == turn) direction = -direction;
    position += direction;
    x.emplace_back(position, 0, 0);
    x.emplace_back(0, t, 0);
  }
  return x;
}

TEST(MotionBeats, ABeatIsOneFrameAfterTheTurn) {
  // x_99 is the peak: the steps u_98 = x_99 − x_98 and u_99 = x_100 − x_99 point opposite ways,
  // so m_98 = −1, and m'_100 = m_98 makes frame 100 the beat.
  const auto x = bouncing(300, {100, 200});
  EXPECT_EQ(motion_beats(x, 300, 2), (std::vector<int>{0, 100, 200, 299}));
}

TEST(MotionBeats, TurnsCloserThanTheGapAreThinned) {
  const auto x = bouncing(300, {100, 140, 200});
  EXPECT_EQ(motion_beats(x, 300, 2), (std::vector<int>{0, 100, 200, 299}));
}

TEST(MotionBeats, ALastBeatNearTheEndIsReplacedByTheEnd) {
  const auto x = bouncing(300, {100, 250});
  EXPECT_EQ(motion_beats(x, 300, 2), (std::vector<int>{0, 100, 299}));
}

TEST(MotionBeats, AStandingJointPreventsABeat) {
  auto x = bouncing(300, {100});
  x[2 * 100 + 1] = x[2 * 99 + 1];  // the second joint stands still from frame 99 to 100
  EXPECT_EQ(motion_beats(x, 300, 2), (std::vector<int>{0, 299}));
}

TEST(MotionBeats, ThresholdDecidesWhatCountsAsATurn) {
  const auto x = bouncing(300, {100});
  EXPECT_EQ(motion_beats(x, 300, 2, {.threshold = -1.0, .min_gap = 60}), (std::vector<int>{0, 299}));
}

TEST(MotionBeats, RejectsFewerThanFourFrames) {
  const auto x = bouncing(3, {});
  EXPECT_THROW(motion_beats(x, 3, 2), Error);
}

}  // namespace
}  // namespace dancepro::augment
