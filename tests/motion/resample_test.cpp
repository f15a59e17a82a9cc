#include "dancepro/motion/resample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/rotations.hpp"
#include "kinematics_fixtures.hpp"

namespace dancepro::motion {
namespace {

TEST(Resample, HalvingTheRateKeepsEveryOtherFrame) {
  Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 101);
  motion.fps = 120;
  const Motion half = resample(motion, 60);
  EXPECT_EQ(half.fps, 60);
  ASSERT_EQ(half.frames, 51);
  for (int i = 0; i < half.frames; ++i) {
    EXPECT_TRUE(
        std::equal(half.frame(i).begin(), half.frame(i).end(), motion.frame(2 * i).begin()));
    EXPECT_EQ(half.root_positions[i], motion.root_positions[2 * i]);
  }
}

TEST(Resample, DoublingThenHalvingIsTheIdentity) {
  // The file's Frame Time 0.016667 (59.9988 fps) counts as 60.
  const Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 80);
  ASSERT_NE(motion.fps, 60.0);
  const Motion doubled = resample(motion, 120);
  EXPECT_EQ(doubled.frames, 159);
  const Motion back = resample(doubled, 60);
  EXPECT_EQ(back.frames, motion.frames);
  EXPECT_EQ(back.rotations, motion.rotations);
  EXPECT_EQ(back.root_positions, motion.root_positions);
}

TEST(Retime, WholeSourceFramesAreCopiesAndOthersSlerpBetweenTheirNeighbours) {
  const Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 40);
  const std::vector<double> source = {3, 3, 2.5, 39, 50, -2};  // repeats, backwards, past both ends
  const Motion out = retime(motion, source);
  ASSERT_EQ(out.frames, 6);
  EXPECT_EQ(out.fps, motion.fps);
  EXPECT_TRUE(std::equal(out.frame(0).begin(), out.frame(0).end(), motion.frame(3).begin()));
  EXPECT_TRUE(std::equal(out.frame(1).begin(), out.frame(1).end(), motion.frame(3).begin()));
  EXPECT_TRUE(std::equal(out.frame(4).begin(), out.frame(4).end(), motion.frame(39).begin()));  // clamped
  EXPECT_TRUE(std::equal(out.frame(5).begin(), out.frame(5).end(), motion.frame(0).begin()));
  for (int j = 0; j < motion.joint_count(); ++j) {
    const Eigen::Quaterniond expected = motion.rotation(2, j).slerp(0.5, motion.rotation(3, j));
    EXPECT_LT(out.rotation(2, j).angularDistance(expected), 1e-12);
  }
  EXPECT_EQ(out.root_positions[2], 0.5 * (motion.root_positions[2] + motion.root_positions[3]));
  EXPECT_THROW(retime(motion, std::vector<double>{std::nan("")}), Error);
}

TEST(Retime, JointTranslationsAreCopiedOrInterpolatedLikeTheRootTrack) {
  Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 4);
  motion.translations.resize(motion.rotations.size());
  for (int t = 0; t < motion.frames; ++t)
    for (int j = 0; j < motion.joint_count(); ++j)
      motion.translations[motion.index(t, j)] = motion.skeleton.offsets[j] + Eigen::Vector3d(t, 2 * t, -t);
  const Motion out = retime(motion, std::vector<double>{1, 2.25});
  ASSERT_EQ(out.translations.size(), 2 * static_cast<std::size_t>(motion.joint_count()));
  for (int j = 0; j < motion.joint_count(); ++j) {
    EXPECT_EQ(out.offsets(0)[j], motion.offsets(1)[j]);
    EXPECT_EQ(out.offsets(1)[j], 0.75 * motion.offsets(2)[j] + 0.25 * motion.offsets(3)[j]);
  }
  EXPECT_TRUE(retime(test::first_frames(test::load_motion(test::first_shared_dance()), 4), std::vector<double>{1.5})
                  .translations.empty());
}

TEST(Resample, TheStepSnapsToWholeRatios) {
  EXPECT_EQ(resample_step(1 / 0.016667, 60), 1.0);
  EXPECT_EQ(resample_step(120, 60), 2.0);
  EXPECT_EQ(resample_step(30, 60), 0.5);
  EXPECT_DOUBLE_EQ(resample_step(50, 60), 50.0 / 60);
  EXPECT_THROW(resample_step(0, 60), Error);
}

TEST(Resample, InBetweenFramesSlerpAlongTheShorterArc) {
  // Two frames 40° apart about y, the second stored as the antipodal quaternion: the midpoint
  // is the 20° rotation, unit length (a component lerp would shrink toward zero).
  Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 2);
  const double degree = std::numbers::pi / 180;
  for (int j = 0; j < motion.joint_count(); ++j) {
    motion.rotation(0, j) = axis_rotation(1, 10 * degree);
    motion.rotation(1, j) = axis_rotation(1, 50 * degree);
    motion.rotation(1, j).coeffs() *= -1;
  }
  motion.root_positions = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 4, -6)};
  const Motion doubled = resample(motion, 120);
  ASSERT_EQ(doubled.frames, 3);
  for (int j = 0; j < motion.joint_count(); ++j) {
    // Tolerances: slerp of two unit quaternions (a dot product, an acos, two sines and their
    // quotients, a sum) is unit and at 30° within ≤ 3 steps of rounding at 1.
    EXPECT_NEAR(doubled.rotation(1, j).norm(), 1, test::angle_tolerance(3));
    EXPECT_LT(test::rotation_angle(doubled.rotation(1, j), axis_rotation(1, 30 * degree)), test::angle_tolerance(3));
  }
  EXPECT_EQ(doubled.root_positions[1], Eigen::Vector3d(1, 2, -3));
}

TEST(Resample, UnevenRatesCoverTheSameTime) {
  Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 100);
  motion.fps = 50;
  const Motion out = resample(motion, 60);
  EXPECT_EQ(out.frames, 119);  // ⌊99 · 60/50⌋ + 1: the last output frame is input time 98.33
  EXPECT_EQ(out.frame(0)[3], motion.frame(0)[3]);
  EXPECT_EQ(out.frame(6)[3], motion.frame(5)[3]);  // 6 · 50/60 = 5 exactly
}

TEST(Resample, RejectsNonPositiveRatesAndEmptyMotions) {
  const Motion motion = test::first_frames(test::load_motion(test::first_shared_dance()), 4);
  EXPECT_THROW(resample(motion, 0), Error);
  EXPECT_THROW(resample(motion, -60), Error);
  EXPECT_THROW(resample(test::first_frames(motion, 0), 60), Error);
}

}  // namespace
}  // namespace dancepro::motion
