#include "dancepro/motion/bone_directions.hpp"

#include <gtest/gtest.h>

#include "dancepro/io/error.hpp"
#include "kinematics_fixtures.hpp"

namespace dancepro::motion {
namespace {

BoneLengths unit_lengths() {
  BoneLengths lengths;
  lengths.fill(1.0);
  lengths[0] = 0;
  return lengths;
}

TEST(BoneDirections, ChannelThreeBMinusOnePlusAIsParentToChildOverLength) {
  std::vector<Eigen::Vector3d> positions(kCanonicalJointCount);
  for (int c = 0; c < kCanonicalJointCount; ++c) positions[c] = Eigen::Vector3d(c, c * c, -c);
  BoneLengths lengths = unit_lengths();
  lengths[14] = 2.0;  // left_fore_arm, from left_arm (13)
  const auto directions = bone_directions(positions, lengths);
  ASSERT_EQ(directions.size(), 20u);
  EXPECT_EQ(directions[14 - 1], Eigen::Vector3d(1, 14 * 14 - 13 * 13, -1) / 2.0);
  EXPECT_EQ(directions[13 - 1], Eigen::Vector3d(3, 13 * 13 - 100, -3));  // spine1 (10) → left_arm
  const double* channels = directions.data()->data();  // the 60 channels of frame 0
  EXPECT_EQ(channels[3 * (14 - 1) + 1], (14 * 14 - 13 * 13) / 2.0);
}

TEST(BoneDirections, AreUnitAndIgnoreTheRootTrackOnASharedDance) {
  const Motion motion = test::load_motion(test::first_shared_dance());
  const auto directions = bone_directions(motion, kAistppCanonicalJoints);
  ASSERT_EQ(directions.size(), static_cast<std::size_t>(motion.frames) * 20);
  // Tolerance: a direction is a difference of two FK positions over the bone's length, so it is
  // unit up to the FK's rounding over the shortest bone (the hand's, 0.75); the same for two
  // ways of computing it (kinematics_fixtures.hpp).
  const double tolerance = test::position_tolerance() / 0.75;
  for (const auto& d : directions) EXPECT_NEAR(d.norm(), 1.0, tolerance);
  const auto global = select_canonical(global_positions(motion), 27, kAistppCanonicalJoints);
  const auto from_global =
      bone_directions(global, canonical_bone_lengths(motion.skeleton, kAistppCanonicalJoints));
  EXPECT_LT(test::max_distance(directions, from_global), tolerance);
}

TEST(BoneDirections, AmateurQuaternionsGiveNonUnitDirections) {
  // DESIGN §5.1: with the authors' unnormalised FK, bones of short quaternions shrink.
  Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 1);
  motion.rotation(0, 19).coeffs() *= std::sqrt(0.5);  // LeftForeArm: moves the forearm bone (15)
  const auto as_stored =
      bone_directions(motion, kAistppCanonicalJoints, QuaternionMatrix::AsStored);
  const auto rigid = bone_directions(motion, kAistppCanonicalJoints);
  // Tolerances: as above, the FK's rounding over the shortest bone; a quaternion of norm √0.5
  // shrinks the bone by far more (to about 0.5 + 0.5 cos θ of its length) than 0.001.
  EXPECT_NEAR(rigid[15 - 1].norm(), 1.0, test::position_tolerance() / 0.75);
  EXPECT_LT(as_stored[15 - 1].norm(), 0.999);
  EXPECT_LT((as_stored[14 - 1] - rigid[14 - 1]).norm(), test::position_tolerance() / 0.75);  // the upper arm is untouched
}

TEST(BoneDirections, PositionsFromDirectionsInvertThemOnEverySharedDance) {
  for (const auto& path : test::shared_dance_paths()) {
    SCOPED_TRACE(path.filename().string());
    const Motion motion = test::load_motion(path);
    const BoneLengths lengths = canonical_bone_lengths(motion.skeleton, kAistppCanonicalJoints);
    const auto positions =
        select_canonical(root_relative_positions(motion), 27, kAistppCanonicalJoints);
    const auto rebuilt = positions_from_directions(bone_directions(positions, lengths), lengths);
    // Tolerance: each bone divided and multiplied by its length (2 roundings of ≤ 18 units), the
    // chain summed again (9 joints, 1 rounding each at ≤ 44): far inside one FK's bound.
    EXPECT_LT(test::max_distance(rebuilt, positions), test::position_tolerance());
  }
}

TEST(BoneDirections, GetGlbNormalisesAndCollapsesZeroBones) {
  std::vector<Eigen::Vector3d> directions(20, Eigen::Vector3d(0, 3, 0));
  directions[1 - 1] = Eigen::Vector3d::Zero();  // left_up_leg: collapses onto the hips
  BoneLengths lengths = unit_lengths();
  lengths[2] = 4;
  const auto positions = positions_from_directions(directions, lengths);
  EXPECT_EQ(positions[0], Eigen::Vector3d::Zero());
  EXPECT_EQ(positions[1], Eigen::Vector3d::Zero());
  EXPECT_EQ(positions[2], Eigen::Vector3d(0, 4, 0));  // normalised, then scaled by ℓ = 4
  EXPECT_EQ(positions[3], Eigen::Vector3d(0, 5, 0));
}

TEST(BoneDirections, RejectPartialFramesAndNonPositiveLengths) {
  const std::vector<Eigen::Vector3d> positions(kCanonicalJointCount + 1);
  EXPECT_THROW(bone_directions(positions, unit_lengths()), Error);
  BoneLengths lengths = unit_lengths();
  lengths[7] = 0;
  EXPECT_THROW(bone_directions(std::span(positions).first(21), lengths), Error);
  EXPECT_THROW(positions_from_directions(std::span(positions).first(19), unit_lengths()), Error);
}

}  // namespace
}  // namespace dancepro::motion
