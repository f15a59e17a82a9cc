#include "dancepro/motion/motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/rotations.hpp"
#include "kinematics_fixtures.hpp"

namespace dancepro::motion {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

// A root with positions and ZYX rotations, a joint with XZY rotations and position channels, a
// joint with one rotation channel. Two frames.
const char* const kMixedChannels =
    "HIERARCHY\n"
    "ROOT Root\n{\n  OFFSET 1 2 3\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation "
    "Xrotation\n"
    "  JOINT Mid\n  {\n    OFFSET 0 1 0\n"
    "    CHANNELS 6 Xposition Yposition Zposition Xrotation Zrotation Yrotation\n"
    "    JOINT Tip\n    {\n      OFFSET 0 2 0\n      CHANNELS 1 Yrotation\n"
    "      End Site\n      {\n        OFFSET 0 1 0\n      }\n    }\n  }\n}\n"
    "MOTION\nFrames: 2\nFrame Time: 0.008333333\n"
    "10 20 30 30 -40 50 0 1 0 10 20 30 45\n"
    "11 21 31 170 80 -175 0 1 0 -120 60 170 -170\n";

TEST(MotionFromBvh, ZyxChannelsGiveQzQyQx) {
  const BvhFile bvh = read_bvh(test::first_shared_dance());
  const Motion motion = motion_from_bvh(bvh);
  ASSERT_EQ(motion.frames, bvh.frame_count);
  ASSERT_EQ(motion.joint_count(), 27);
  for (const int t : {0, 17, motion.frames - 1}) {
    for (const int j : {0, 3, 19}) {
      const double* v = bvh.frame(t).data() + bvh.channel_offset(j) + (j == 0 ? 3 : 0);
      const Eigen::Quaterniond expected =
          Eigen::AngleAxisd(v[0] * kDegree, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(v[1] * kDegree, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(v[2] * kDegree, Eigen::Vector3d::UnitX());
      // Tolerance: three axis rotations (degrees to radians, sin and cos of the half angles)
      // and two products, in two orders of evaluation: 3 conversion steps at unit components.
      EXPECT_LT((motion.rotation(t, j).coeffs() - expected.coeffs()).norm(), test::angle_tolerance(3));
    }
  }
}

TEST(MotionFromBvh, RootTrackAndRateComeFromTheFile) {
  const Motion motion = motion_from_bvh(parse_bvh(kMixedChannels));
  // Tolerance from the file: Frame Time 0.008333333 is 1/120 to 9 decimals (±0.5e-9 s), so the
  // rate is 120 within 120² · 0.5e-9 ≈ 7.2e-6 (and one division's rounding).
  EXPECT_NEAR(motion.fps, 120, 120.0 * 120.0 * 0.5e-9 + test::rounding_bound(120, {1}, test::kFloat64Roundoff));
  EXPECT_EQ(motion.root_positions[0], Eigen::Vector3d(10, 20, 30));
  EXPECT_EQ(motion.root_positions[1], Eigen::Vector3d(11, 21, 31));
}

// A static reference root above the hips, which carry the dancer's track in their own position
// channels over an unrelated OFFSET; a leg without position channels. Two frames.
const char* const kReferenceRoot =
    "HIERARCHY\n"
    "ROOT Reference\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Hips\n  {\n    OFFSET 7 8 9\n"
    "    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "    JOINT Leg\n    {\n      OFFSET 0 -4 0\n      CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "      End Site\n      {\n        OFFSET 0 0 0\n      }\n    }\n  }\n}\n"
    "MOTION\nFrames: 2\nFrame Time: 0.0333333\n"
    "0 0 0 0 0 0 1 90 -3 0 0 0 0 0 0\n"
    "0 0 0 0 0 0 2 88 -1 90 0 0 0 0 0\n";

TEST(MotionFromBvh, PositionChannelsOfOtherJointsAreTheirTranslations) {
  const Motion motion = motion_from_bvh(parse_bvh(kReferenceRoot));
  ASSERT_EQ(motion.translations.size(), 6u);
  EXPECT_EQ(motion.root_positions[1], Eigen::Vector3d::Zero());
  EXPECT_EQ(motion.offsets(0)[1], Eigen::Vector3d(1, 90, -3));  // the channels replace the OFFSET
  EXPECT_EQ(motion.offsets(1)[1], Eigen::Vector3d(2, 88, -1));
  EXPECT_EQ(motion.offsets(1)[2], Eigen::Vector3d(0, -4, 0));  // no channels: the OFFSET
  std::vector<Eigen::Vector3d> p(3);
  forward_kinematics(motion, 1, p);
  EXPECT_EQ(p[1], Eigen::Vector3d(2, 88, -1));
  // The hips turned 90° about z: the leg's (0, −4, 0) points along +x. One rotation's rounding.
  EXPECT_LT((p[2] - Eigen::Vector3d(6, 88, -1)).norm(), test::angle_tolerance(2) * 4);
  EXPECT_EQ(global_positions(motion)[4], p[1]);
}

TEST(BvhFromMotion, WritesTheTranslationsBackIntoThePositionChannels) {
  const BvhFile layout = parse_bvh(kReferenceRoot);
  Motion motion = motion_from_bvh(layout);
  motion.translations[motion.index(1, 1)] = Eigen::Vector3d(5, 80, 4);
  const BvhFile written = bvh_from_motion(motion, layout);
  EXPECT_EQ(written.frame(0)[6], 1);
  EXPECT_EQ(written.frame(1)[6], 5);
  EXPECT_EQ(written.frame(1)[7], 80);
  EXPECT_EQ(written.frame(1)[8], 4);
  EXPECT_EQ(motion_from_bvh(written).offsets(1)[1], Eigen::Vector3d(5, 80, 4));
}

TEST(MotionFromBvh, AnyChannelOrderIsTheProductInFileOrder) {
  const Motion motion = motion_from_bvh(parse_bvh(kMixedChannels));
  const Eigen::Quaterniond mid =
      quaternion_from_euler(Eigen::Vector3d(10, 20, 30) * kDegree, EulerOrder::XZY);
  // Tolerance: the same three axis rotations composed in another order of evaluation.
  EXPECT_LT((motion.rotation(0, 1).coeffs() - mid.coeffs()).norm(), test::angle_tolerance(3));
  const Eigen::Quaterniond tip = axis_rotation(1, 45 * kDegree);
  EXPECT_LT((motion.rotation(0, 2).coeffs() - tip.coeffs()).norm(), test::angle_tolerance(3));
}

TEST(MotionFromBvh, RejectsSeveralRoots) {
  BvhFile bvh = parse_bvh(kMixedChannels);
  bvh.joints[1].parent = -1;
  EXPECT_THROW(motion_from_bvh(bvh), Error);
}

TEST(BvhFromMotion, RoundTripKeepsEverySharedDance) {
  for (const auto& path : test::shared_dance_paths()) {
    SCOPED_TRACE(path.filename().string());
    const BvhFile original = read_bvh(path);
    const Motion motion = motion_from_bvh(original);
    const BvhFile written = bvh_from_motion(motion, original);
    EXPECT_EQ(written.frame_count, original.frame_count);
    EXPECT_DOUBLE_EQ(written.frame_time, original.frame_time);
    const Motion again = motion_from_bvh(written);
    double worst = 0;
    for (std::size_t i = 0; i < motion.rotations.size(); ++i) {
      worst = std::max(worst, test::rotation_angle(motion.rotations[i], again.rotations[i]));
    }
    // Tolerance: quaternion → Euler (atan2, asin) → quaternion, each ≤ 3 steps of unit
    // components' rounding; near gimbal lock the split of the outer angles is ill-conditioned
    // but the rotation they compose is not.
    EXPECT_LT(worst, test::angle_tolerance(6));
    EXPECT_EQ(again.root_positions, motion.root_positions);
  }
}

TEST(BvhFromMotion, WritesContinuousAnglesAcrossTheWrap) {
  // A turn about z through ±180°: the written Zrotation keeps increasing instead of jumping.
  BvhFile layout = parse_bvh(kMixedChannels);
  Motion motion = motion_from_bvh(layout);
  motion.frames = 40;
  motion.rotations.assign(40 * 3, Eigen::Quaterniond::Identity());
  motion.root_positions.assign(40, Eigen::Vector3d::Zero());
  for (int t = 0; t < 40; ++t) motion.rotation(t, 0) = axis_rotation(2, (150.0 + 2 * t) * kDegree);
  const BvhFile written = bvh_from_motion(motion, layout);
  for (int t = 0; t < 40; ++t) {
    // Tolerance: an angle through a quaternion and back (degrees: 180/π times the radians'
    // rounding), ≤ 6 steps at 1, times 180/π, at angles ≤ 230°.
    const double degrees = test::angle_tolerance(6) * 180 / std::numbers::pi * 4;
    EXPECT_NEAR(written.frame(t)[3], 150.0 + 2 * t, degrees) << "frame " << t;  // Zrotation
    EXPECT_NEAR(written.frame(t)[4], 0, degrees);
    EXPECT_NEAR(written.frame(t)[5], 0, degrees);
  }
}

TEST(BvhFromMotion, KeepsPartialRotationChannelsAndRestOffsets) {
  const BvhFile layout = parse_bvh(kMixedChannels);
  const Motion motion = motion_from_bvh(layout);
  const BvhFile written = bvh_from_motion(motion, layout);
  for (int t = 0; t < 2; ++t) {
    // Mid's position channels hold what the file keyed there (its rest offset).
    EXPECT_EQ(written.frame(t)[6], 0);
    EXPECT_EQ(written.frame(t)[7], 1);
    EXPECT_EQ(written.frame(t)[8], 0);
  }
  // Tip's single Yrotation comes back, turned by 360° where that is nearer the previous frame.
  // Tolerances: as above, an angle through a quaternion and back, in degrees.
  const double degrees = test::angle_tolerance(6) * 180 / std::numbers::pi * 4;
  EXPECT_NEAR(written.frame(0)[12], 45, degrees);
  EXPECT_NEAR(written.frame(1)[12], 190, degrees);
  const Motion again = motion_from_bvh(written);
  for (std::size_t i = 0; i < motion.rotations.size(); ++i) {
    EXPECT_LT(test::rotation_angle(motion.rotations[i], again.rotations[i]), test::angle_tolerance(6));
  }
}

TEST(BvhFromMotion, RejectsTheLayoutOfAnotherSkeleton) {
  const BvhFile layout = parse_bvh(kMixedChannels);
  const Motion motion = test::load_motion(test::first_shared_dance());
  EXPECT_THROW(bvh_from_motion(motion, layout), Error);
  std::string text = kMixedChannels;
  text.replace(text.find("JOINT Tip"), 9, "JOINT Toe");
  EXPECT_THROW(bvh_from_motion(motion_from_bvh(layout), parse_bvh(text)), Error);
}

}  // namespace
}  // namespace dancepro::motion
