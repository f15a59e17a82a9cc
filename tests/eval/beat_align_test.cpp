#include "dancepro/eval/beat_align.hpp"

#include <gtest/gtest.h>

#include "support/float_tolerance.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

using Eigen::Vector3d;

const std::vector<int> kRootOnly = {0};

// One joint swinging along x with a period of 40 frames. Its turning points are at
// t = 9.75 + 20k, between frames, so that the slowest step (into frame 10 + 20k) is unique.
std::vector<Vector3d> swing(int frames) {
  std::vector<Vector3d> p;
  for (int t = 0; t < frames; ++t) p.emplace_back(std::sin(2 * std::numbers::pi * (t + 0.25) / 40), 0, 0);
  return p;
}

// A joint moving 1 unit per frame along x, except for slow steps of `slow[k]` into frame `at[k]`.
std::vector<Vector3d> walk(int frames, const std::vector<int>& at, const std::vector<double>& slow) {
  std::vector<Vector3d> p = {Vector3d::Zero()};
  for (int t = 1; t < frames; ++t) {
    double step = 1.0;
    for (std::size_t k = 0; k < at.size(); ++k)
      if (at[k] == t) step = slow[k];
    p.push_back(p.back() + Vector3d(step, 0, 0));
  }
  return p;
}

TEST(GaussianFilterReflect, MatchesScipyGaussianFilter1d) {
  // scipy.ndimage.gaussian_filter1d([1, 2, 3, 4, 5], sigma) as its documentation prints it.
  const std::vector<double> x = {1, 2, 3, 4, 5};
  const std::vector<double> sigma1 = {1.42704095, 2.06782203, 3.0, 3.93217797, 4.57295905};
  const std::vector<double> sigma4 = {2.91948343, 2.95023502, 3.0, 3.04976498, 3.08051657};
  const auto y1 = gaussian_filter_reflect(x, 1.0);
  const auto y4 = gaussian_filter_reflect(x, 4.0);  // radius 16 > length: repeated reflection
  // Tolerance: scipy's documentation prints 8 decimals (±0.5e-8); our float64 filter of
  // values ≤ 5 rounds ~40 times (|error| ≤ 40 · 1.1e-16 · 5).
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(y1[i], sigma1[i], 1e-8);
    EXPECT_NEAR(y4[i], sigma4[i], 1e-8);
  }
}

TEST(MotionBeats, BailandoFindsTheTurningPointsOfASwing) {
  // Bailando's speed sample t is the step t → t+1: the slowest step into frame 10 + 20k is
  // sample 9 + 20k; smoothing keeps the minima within a frame of it.
  const auto beats = motion_beats(swing(200), 1, kRootOnly, BeatAlignVariant::Bailando);
  ASSERT_GE(beats.size(), 8u);
  for (const int b : beats) EXPECT_LE(std::abs((b - 9 + 10) % 20 - 10), 1) << b;
}

TEST(MotionBeats, AistFindsTheSlowestStepIntoEachTurningFrame) {
  const auto beats = motion_beats(swing(200), 1, kRootOnly, BeatAlignVariant::Aist);
  // The first turning frame, 10, is within 10 frames of e_0 = 0 and so is no minimum.
  EXPECT_EQ(beats, (std::vector<int>{30, 50, 70, 90, 110, 130, 150, 170, 190}));
}

TEST(MotionBeats, AistDropsAMinimumWithADeeperOneWithinTenFrames) {
  // Slow steps into frames 30 (0.125) and 35 (0.5): order 10 keeps only 30. (Steps are exact
  // binary fractions, so that the unit steps are exactly equal and never strict minima.)
  const auto p = walk(80, {30, 35}, {0.125, 0.5});
  EXPECT_EQ(motion_beats(p, 1, kRootOnly, BeatAlignVariant::Aist), (std::vector<int>{30}));
}

TEST(MotionBeats, AverageOrSumOverTheSelectedJointsOnly) {
  // Joint 1 holds still; selecting it alone leaves a constant speed and no minimum.
  std::vector<Vector3d> p;
  for (const auto& q : walk(80, {30}, {0.125})) {
    p.push_back(q);
    p.emplace_back(0, 0, 0);
  }
  EXPECT_EQ(motion_beats(p, 2, std::vector<int>{0}, BeatAlignVariant::Aist), (std::vector<int>{30}));
  EXPECT_TRUE(motion_beats(p, 2, std::vector<int>{1}, BeatAlignVariant::Aist).empty());
}

TEST(BeatAlignScore, IsOneWhenEveryMusicBeatHasAMotionBeat) {
  const std::vector<int> beats = {10, 40, 70};
  EXPECT_DOUBLE_EQ(beat_align_score(beats, beats, 100), 1.0);  // exp(0) = 1, a mean of ones
}

TEST(BeatAlignScore, DecaysAsAGaussianOfTheOffset) {
  const std::vector<int> music = {10, 40};
  const std::vector<int> motion = {13, 40};
  // σ = 3: an offset of 3 frames scores exp(−9/18).
  // Tolerance: the same exp and mean, perhaps another glibc exp variant (≤ 1 ulp): 4 roundings
  // at 1 in float64.
  EXPECT_NEAR(beat_align_score(music, motion, 100), (std::exp(-0.5) + 1.0) / 2,
              dancepro::test::reordering_bound(1.0, {4}, dancepro::test::kFloat64Roundoff));
}

TEST(BeatAlignScore, BailandoAveragesOverMusicBeatsAndAistOverMotionBeats) {
  const std::vector<int> music = {10};
  const std::vector<int> motion = {10, 40};
  EXPECT_DOUBLE_EQ(beat_align_score(music, motion, 100, BeatAlignVariant::Bailando), 1.0);
  // Tolerance: as above, 4 float64 roundings at 1.
  EXPECT_NEAR(beat_align_score(music, motion, 100, BeatAlignVariant::Aist), (1.0 + std::exp(-900.0 / 18)) / 2,
              dancepro::test::reordering_bound(1.0, {4}, dancepro::test::kFloat64Roundoff));
}

TEST(BeatAlignScore, BailandoIgnoresMusicBeatsPastTheSpeedSamples) {
  // 50 frames give 49 speed samples: a music beat at 49 or later is cut off.
  const std::vector<int> music = {10, 49, 80};
  const std::vector<int> motion = {10};
  EXPECT_DOUBLE_EQ(beat_align_score(music, motion, 50), 1.0);
}

TEST(BeatAlignScore, IsZeroWithoutMotionBeats) {
  const std::vector<int> music = {10};
  EXPECT_EQ(beat_align_score(music, std::vector<int>{}, 100, BeatAlignVariant::Bailando), 0.0);
  EXPECT_EQ(beat_align_score(music, std::vector<int>{}, 100, BeatAlignVariant::Aist), 0.0);
}

TEST(BeatAlignScore, BailandoRejectsADanceWithoutMusicBeats) {
  EXPECT_THROW(beat_align_score(std::vector<int>{120}, std::vector<int>{10}, 100), Error);
}

}  // namespace
}  // namespace dancepro::eval
