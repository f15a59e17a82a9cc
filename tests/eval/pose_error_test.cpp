#include "dancepro/eval/pose_error.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

using Eigen::Vector3d;

// Two frames of three joints.
const std::vector<Vector3d> kPoses = {{0, 0, 0}, {1, 2, 3}, {-1, 0, 4},
                                      {0.5, 0, 0}, {1, 3, 3}, {-2, 1, 4}};
const std::vector<int> kAllJoints = {0, 1, 2};

std::vector<Vector3d> translated(std::vector<Vector3d> poses, const Vector3d& by) {
  for (auto& p : poses) p += by;
  return poses;
}

TEST(PoseError, IsZeroForIdenticalPoses) {
  EXPECT_EQ(pose_error(kPoses, kPoses, 3, kAllJoints), 0.0);
}

TEST(PoseError, AveragesTheEuclideanDistanceOverFramesAndJoints) {
  std::vector<Vector3d> other = kPoses;
  other[1] += Vector3d(3, 4, 0);  // frame 0, joint 1: distance 5
  other[5] += Vector3d(0, 0, 2);  // frame 1, joint 2: distance 2
  EXPECT_EQ(pose_error_per_frame(kPoses, other, 3, kAllJoints), (std::vector<double>{5.0 / 3, 2.0 / 3}));
  // Within 4 ulps (here and below): small binary fractions and one division or root at most.
  EXPECT_DOUBLE_EQ(pose_error(kPoses, other, 3, kAllJoints), 7.0 / 6);
}

TEST(PoseError, CountsOnlyTheSelectedJoints) {
  std::vector<Vector3d> other = kPoses;
  other[0] += Vector3d(10, 0, 0);  // joint 0 (a root) moved: invisible to the 1, 2 selection
  other[4] += Vector3d(0, 1, 0);
  const std::vector<int> non_root = {1, 2};
  EXPECT_DOUBLE_EQ(pose_error(kPoses, other, 3, non_root), 0.25);
}

TEST(PoseError, EqualsTheOffsetWhenOneMotionIsTranslated) {
  EXPECT_DOUBLE_EQ(pose_error(kPoses, translated(kPoses, Vector3d(3, 0, 4)), 3, kAllJoints), 5.0);
}

TEST(PoseError, IsUnchangedWhenBothMotionsAreTranslated) {
  std::vector<Vector3d> other = kPoses;
  other[2] += Vector3d(1, 1, 1);
  const Vector3d shift(-7, 2, 30);
  // Tolerance: the shift (≤ 31 units) rounds each coordinate once (u · 31 · 2 per difference),
  // and the distances' roots and mean a few times at ≤ 2: 1e-12 is above 6 · 1.1e-16 · 31.
  EXPECT_NEAR(pose_error(translated(kPoses, shift), translated(other, shift), 3, kAllJoints),
              pose_error(kPoses, other, 3, kAllJoints), 1e-12);
}

TEST(PoseError, RejectsMismatchedShapesAndBadJoints) {
  const std::vector<Vector3d> one_frame(kPoses.begin(), kPoses.begin() + 3);
  EXPECT_THROW(pose_error(kPoses, one_frame, 3, kAllJoints), Error);
  EXPECT_THROW(pose_error(kPoses, kPoses, 4, kAllJoints), Error);
  EXPECT_THROW(pose_error(kPoses, kPoses, 3, std::vector<int>{3}), Error);
  EXPECT_THROW(pose_error(kPoses, kPoses, 3, std::vector<int>{}), Error);
}

}  // namespace
}  // namespace dancepro::eval
