// The limb extent and its ratios on tracks made by hand and from a validation dance.
#include "dancepro/pipeline/limb_amplitude.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "dancepro/io/error.hpp"
#include "feedback_dances.hpp"
#include "pipeline_fixtures.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::pipeline {
namespace {

// A track whose body stands still in the world's axes (left hip +x, spine1 +y) while the left
// wrist moves along `wrist` relative to the left shoulder.
CanonicalTrack standing_track(const std::vector<Eigen::Vector3d>& wrist) {
  CanonicalTrack track;
  track.frames = static_cast<int>(wrist.size());
  track.positions.assign(wrist.size() * motion::kCanonicalJointCount, Eigen::Vector3d::Zero());
  for (std::size_t t = 0; t < wrist.size(); ++t) {
    Eigen::Vector3d* p = &track.positions[t * motion::kCanonicalJointCount];
    p[1] = {1, 0, 0};     // left hip
    p[2] = {1, -4, 0};    // left knee
    p[3] = {1, -8, 0};    // left ankle
    p[5] = {-1, 0, 0};    // right hip
    p[10] = {0, 5, 0};    // spine1
    p[13] = {2, 5, 0};    // left shoulder
    p[15] = p[13] + wrist[t];
  }
  return track;
}

TEST(LimbAmplitude, TheExtentIsTheRmsDistanceFromTheMean) {
  // Wrist at ±(3, 4, 0) about (0, 0, 5): every distance from the mean is 5.
  const CanonicalTrack track = standing_track({{3, 4, 5}, {-3, -4, 5}, {3, 4, 5}, {-3, -4, 5}});
  const std::vector<Eigen::Vector3d> v = limb_vectors(track, kFeedbackLimbs[0]);
  EXPECT_DOUBLE_EQ(limb_extent(v, 0, 4), 5);
  EXPECT_EQ(limb_extent(v, 1, 2), 0);  // one frame does not move
  EXPECT_DOUBLE_EQ(leg_length(track), 8);
}

TEST(LimbAmplitude, TurningOrMovingTheWholeDanceChangesNoExtent) {
  const CanonicalTrack track = testing::aistpp_track(testing::val_inputs(0).bvh);
  CanonicalTrack turned = track;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (Eigen::Vector3d& p : turned.positions) p = r * p + Eigen::Vector3d(40, -3, 12);
  for (const FeedbackLimb& limb : kFeedbackLimbs) {
    const std::vector<Eigen::Vector3d> a = limb_vectors(track, limb), b = limb_vectors(turned, limb);
    // The turn and the shift err by a few roundings of the largest coordinate (≈ 60 units).
    EXPECT_NEAR(limb_extent(a, 0, track.frames), limb_extent(b, 0, track.frames),
                test::gamma_n(12, test::kFloat64Roundoff) * 100)
        << limb.key;
  }
}

TEST(LimbAmplitude, RatiosAreEnhancedOverInputPerIntervalAndOverall) {
  std::vector<Eigen::Vector3d> small, large;
  for (int t = 0; t < 60; ++t) {
    const double phase = 2 * std::numbers::pi * t / 20;
    small.push_back({std::cos(phase), std::sin(phase), 0});
    large.push_back({t < 30 ? 2 * std::cos(phase) : 0.5 * std::cos(phase), t < 30 ? 2 * std::sin(phase) : 0.5 * std::sin(phase), 0});
  }
  const std::vector<int> bounds = {0, 20, 40, 60};
  const std::vector<LimbAmplitude> limbs = limb_amplitudes(standing_track(small), standing_track(large), bounds, 0.08);
  ASSERT_EQ(limbs.size(), kFeedbackLimbs.size());
  const LimbAmplitude& arm = limbs[0];
  ASSERT_EQ(arm.intervals.size(), 3u);
  // A full circle of radius r, evenly sampled, has extent r; [20, 40) holds half a circle of
  // each radius. The sums over 20 frames err relatively by γ_20 each (means and squares): a
  // ratio by a few of them.
  const double relative = 8 * test::gamma_n(20, test::kFloat64Roundoff);
  EXPECT_NEAR(*arm.intervals[0].ratio, 2, 2 * relative);
  EXPECT_NEAR(*arm.intervals[2].ratio, 0.5, 0.5 * relative);
  double out = 0, in = 0;
  for (const AmplitudeInterval& i : arm.intervals) out += i.output_extent, in += i.input_extent;
  EXPECT_DOUBLE_EQ(*arm.ratio, out / in);
  // The other limbs stand still in both: no ratio.
  for (std::size_t l = 1; l < limbs.size(); ++l) {
    EXPECT_FALSE(limbs[l].ratio) << kFeedbackLimbs[l].key;
    for (const AmplitudeInterval& i : limbs[l].intervals) EXPECT_FALSE(i.ratio);
  }
}

TEST(LimbAmplitude, ALimbHeldStillInTheInputHasNoRatioThere) {
  std::vector<Eigen::Vector3d> held, moving;
  for (int t = 0; t < 40; ++t) {
    held.push_back({0, t < 20 ? 0.0 : std::sin(t), -3});
    moving.push_back({0, std::sin(t), -3});
  }
  const std::vector<LimbAmplitude> limbs =
      limb_amplitudes(standing_track(held), standing_track(moving), std::vector<int>{0, 20, 40}, 0.08);
  EXPECT_FALSE(limbs[0].intervals[0].ratio);
  ASSERT_TRUE(limbs[0].intervals[1].ratio);
  EXPECT_EQ(*limbs[0].intervals[1].ratio, 1);
}

TEST(LimbAmplitude, AnEnhancedLimbThatBarelyMovesHasASmallRatio) {
  // The dancer moves; the enhanced limb moves 1 % as much (a ratio, however small), or not at all
  // (none: 0 is no ratio the file can carry).
  std::vector<Eigen::Vector3d> moving, barely, frozen;
  for (int t = 0; t < 20; ++t) {
    moving.push_back({0, std::sin(t), -3});
    barely.push_back({0, 0.01 * std::sin(t), -3});
    frozen.push_back({0, 0, -3});
  }
  const std::vector<int> bounds = {0, 20};
  const std::vector<LimbAmplitude> small = limb_amplitudes(standing_track(moving), standing_track(barely), bounds, 0.08);
  ASSERT_TRUE(small[0].intervals[0].ratio);
  EXPECT_NEAR(*small[0].intervals[0].ratio, 0.01, 0.01 * 8 * test::gamma_n(20, test::kFloat64Roundoff));
  ASSERT_TRUE(small[0].ratio);
  const std::vector<LimbAmplitude> none = limb_amplitudes(standing_track(moving), standing_track(frozen), bounds, 0.08);
  EXPECT_FALSE(none[0].intervals[0].ratio);
  EXPECT_FALSE(none[0].ratio);
}

TEST(LimbAmplitude, TracksOfDifferentLengthsOrBadBoundsAreErrors) {
  const CanonicalTrack a = standing_track(std::vector<Eigen::Vector3d>(10, Eigen::Vector3d::Zero()));
  const CanonicalTrack b = standing_track(std::vector<Eigen::Vector3d>(11, Eigen::Vector3d::Zero()));
  EXPECT_THROW(limb_amplitudes(a, b, std::vector<int>{0, 10}, 0.1), Error);
  EXPECT_THROW(limb_amplitudes(a, a, std::vector<int>{0, 12}, 0.1), Error);
  EXPECT_THROW(limb_amplitudes(a, a, std::vector<int>{5, 5}, 0.1), Error);
}

}  // namespace
}  // namespace dancepro::pipeline
