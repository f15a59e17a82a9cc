#include "dancepro/motion/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "dancepro/motion/rotations.hpp"
#include "kinematics_fixtures.hpp"

namespace dancepro::motion {
namespace {

constexpr double kPi = std::numbers::pi;

// Root → A (offset x̂) → B (offset 2ŷ).
Skeleton chain() {
  return test::make_skeleton(
      {"Root", "A", "B"}, {-1, 0, 1},
      {Eigen::Vector3d(5, 5, 5), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 2, 0)});
}

TEST(ForwardKinematics, ChainsOffsetsThroughParentRotations) {
  // Root turned 90° about z: A lands at root + ŷ. A turned 90° about x: B's offset 2ŷ becomes 2ẑ
  // in A's parent frame, then the root's z turn leaves ẑ alone.
  const std::vector<Eigen::Quaterniond> local = {
      axis_rotation(2, kPi / 2), axis_rotation(0, kPi / 2), Eigen::Quaterniond::Identity()};
  std::vector<Eigen::Vector3d> positions(3);
  std::vector<Eigen::Quaterniond> global(3);
  forward_kinematics(chain(), local, Eigen::Vector3d(10, 0, 0), positions, global);
  // Tolerance: quarter turns have components cos(π/4) = sin(π/4), rounded; a 2-joint chain of
  // positions ≤ 10.3: two joints' roundings at 10.3 (angles: two products at 1).
  const double tolerance = test::position_tolerance(10.3, 2);
  EXPECT_LT((positions[0] - Eigen::Vector3d(10, 0, 0)).norm(), tolerance);  // the offset is not used
  EXPECT_LT((positions[1] - Eigen::Vector3d(10, 1, 0)).norm(), tolerance);
  EXPECT_LT((positions[2] - Eigen::Vector3d(10, 1, 2)).norm(), tolerance);
  EXPECT_LT(test::rotation_angle(global[2], local[0] * local[1]), test::angle_tolerance(2));
}

TEST(ForwardKinematics, RootRelativeRemovesOnlyTheTranslation) {
  const Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 50);
  const auto global = global_positions(motion);
  const auto relative = root_relative_positions(motion);
  for (int t = 0; t < motion.frames; ++t) {
    for (int j = 0; j < motion.joint_count(); ++j) {
      const std::size_t i = static_cast<std::size_t>(t) * motion.joint_count() + j;
      // Tolerance: the same chain, with and without the root added (two roundings at ≤ 44);
      // the FK bound covers it.
      EXPECT_LT((global[i] - motion.root_positions[t] - relative[i]).norm(), test::position_tolerance());
    }
  }
}

TEST(ForwardKinematics, KeepsBoneLengthsOnASharedDance) {
  const Motion motion = test::load_motion(test::first_shared_dance());
  const auto positions = global_positions(motion);
  const int n = motion.joint_count();
  for (int t = 0; t < motion.frames; t += 7) {
    for (int j = 1; j < n; ++j) {
      const double length =
          (positions[t * n + j] - positions[t * n + motion.skeleton.parents[j]]).norm();
      // Tolerance: two FK positions' rounding (their difference is one rotated offset).
      EXPECT_NEAR(length, motion.skeleton.offsets[j].norm(), test::position_tolerance());
    }
  }
}

TEST(ForwardKinematics, AsStoredEqualsNormalisedForUnitQuaternions) {
  const Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 100);
  // Tolerance: two FKs of the same unit quaternions (one normalises them first, moving each by
  // an ulp).
  EXPECT_LT(test::max_distance(global_positions(motion, QuaternionMatrix::AsStored),
                               global_positions(motion, QuaternionMatrix::Normalised)),
            test::position_tolerance());
}

TEST(ForwardKinematics, AsStoredReproducesTheAuthorsNonRigidBones) {
  // A quaternion of norm √0.3 at A: B's offset becomes (0.3·R + 0.7·I)·offset, while the
  // normalised FK keeps the bone rigid.
  const Eigen::Quaterniond unit_q = quaternion_from_euler({0.4, -0.9, 1.3}, EulerOrder::ZYX);
  Eigen::Quaterniond shrunk = unit_q;
  shrunk.coeffs() *= std::sqrt(0.3);
  Motion motion;
  motion.skeleton = chain();
  motion.frames = 1;
  motion.rotations = {Eigen::Quaterniond::Identity(), shrunk, Eigen::Quaterniond::Identity()};
  motion.root_positions = {Eigen::Vector3d::Zero()};
  const Eigen::Vector3d offset(0, 2, 0);
  const Eigen::Vector3d expected =
      Eigen::Vector3d(1, 0, 0) +
      (0.3 * unit_q.toRotationMatrix() + 0.7 * Eigen::Matrix3d::Identity()) * offset;
  // Tolerance: a 3-joint chain of positions ≤ 3, Eigen's matrix and quaternion forms rounding
  // differently.
  EXPECT_LT((global_positions(motion, QuaternionMatrix::AsStored)[2] - expected).norm(), test::position_tolerance(3, 3));
  EXPECT_LT((global_positions(motion)[2] - (Eigen::Vector3d(1, 0, 0) + unit_q * offset)).norm(),
            test::position_tolerance(3, 3));
}

TEST(ForwardKinematics, RestPoseAddsTheOffsets) {
  const auto rest = rest_positions(chain());
  EXPECT_EQ(rest[0], Eigen::Vector3d::Zero());
  EXPECT_EQ(rest[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(rest[2], Eigen::Vector3d(1, 2, 0));
}

}  // namespace
}  // namespace dancepro::motion
