#include "dancepro/motion/motion_features.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "kinematics_fixtures.hpp"

namespace dancepro::motion {
namespace {

// Four frames in which only canonical joint 2 moves, along x then y.
std::vector<Eigen::Vector3d> four_frames() {
  std::vector<Eigen::Vector3d> positions(4 * kCanonicalJointCount, Eigen::Vector3d(1, 2, 3));
  const Eigen::Vector3d path[] = {{0, 0, 0}, {1, 0, 0}, {4, -2, 0}, {4, 0, 0}};
  for (int t = 0; t < 4; ++t) positions[t * kCanonicalJointCount + 2] = path[t];
  return positions;
}

double at(const std::vector<double>& f, int t, int j, int axis, int k) {
  return f[t * kMotionFeatureChannels + 6 * j + 2 * axis + k];
}

TEST(MotionFeatures, HandDerivedSequence) {
  // Joint 2: V_x = 1, 3, 0 and V_y = 0, 2, 2 for t = 1..3 (V_0 = V_1), max V = 3;
  // A_x = 0, 2, 3 and A_y = 0, 2, 0 for t = 1..3 (A_0 = A_1 = 0), max A = 3.
  const auto f = motion_features(four_frames());
  ASSERT_EQ(f.size(), 4u * kMotionFeatureChannels);
  const double vx[] = {1, 1, 3, 0}, vy[] = {0, 0, 2, 2}, ax[] = {0, 0, 2, 3}, ay[] = {0, 0, 2, 0};
  for (int t = 0; t < 4; ++t) {
    // Within 4 ulps: a difference of two positions and a division by the largest such, against
    // the same quotient formed by hand.
    EXPECT_DOUBLE_EQ(at(f, t, 2, 0, 0), vx[t] / 3) << t;
    EXPECT_DOUBLE_EQ(at(f, t, 2, 1, 0), vy[t] / 3) << t;
    EXPECT_DOUBLE_EQ(at(f, t, 2, 0, 1), ax[t] / 3) << t;
    EXPECT_DOUBLE_EQ(at(f, t, 2, 1, 1), ay[t] / 3) << t;
    EXPECT_EQ(at(f, t, 2, 2, 0), 0);
    EXPECT_EQ(at(f, t, 5, 0, 0), 0);  // a joint that does not move
  }
}

TEST(MotionFeatures, EachHalfPeaksAtOneOnASharedDance) {
  const Motion motion = test::load_motion(test::first_shared_dance());
  const auto f =
      motion_features(select_canonical(global_positions(motion), 27, kAistppCanonicalJoints));
  double max_v = 0, max_a = 0;
  for (std::size_t i = 0; i < f.size(); i += 2) {
    EXPECT_GE(f[i], 0);
    EXPECT_GE(f[i + 1], 0);
    max_v = std::max(max_v, f[i]);
    max_a = std::max(max_a, f[i + 1]);
  }
  EXPECT_EQ(max_v, 1.0);
  EXPECT_EQ(max_a, 1.0);
  // Frame 0 repeats frame 1's velocities; both have zero acceleration.
  for (int c = 0; c < kMotionFeatureChannels; c += 2) {
    EXPECT_EQ(f[c], f[kMotionFeatureChannels + c]);
    EXPECT_EQ(f[c + 1], 0);
    EXPECT_EQ(f[kMotionFeatureChannels + c + 1], 0);
  }
}

TEST(MotionFeatures, AMotionlessDanceGivesZeros) {
  const std::vector<Eigen::Vector3d> still(3 * kCanonicalJointCount, Eigen::Vector3d(1, 2, 3));
  const auto f = motion_features(still);
  EXPECT_TRUE(std::all_of(f.begin(), f.end(), [](double v) { return v == 0; }));
}

TEST(MotionFeatures, RejectsASingleFrameAndPartialFrames) {
  EXPECT_THROW(motion_features(std::vector<Eigen::Vector3d>(kCanonicalJointCount)), Error);
  EXPECT_THROW(motion_features(std::vector<Eigen::Vector3d>(2 * kCanonicalJointCount + 1)), Error);
}

}  // namespace
}  // namespace dancepro::motion
