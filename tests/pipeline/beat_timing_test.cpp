// Per-beat timing on constructed dances whose answer is known.
#include "dancepro/pipeline/beat_timing.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::pipeline {
namespace {

TEST(BeatTiming, ADanceSixFramesLateOnEveryBeatIsOneHundredMillisecondsLate) {
  const std::vector<int> beats = {30, 60, 90, 120};
  std::vector<double> matched(150);
  for (std::size_t j = 0; j < matched.size(); ++j) matched[j] = static_cast<double>(j) + 6;  // performed 6 frames later
  const std::vector<int> late = {36, 66, 96, 126};
  const std::vector<int> on_time = {30, 60, 90, 120};
  const std::vector<BeatTiming> t = beat_timing(beats, matched, late, on_time, 60);
  ASSERT_EQ(t.size(), 4u);
  for (const BeatTiming& b : t) {
    EXPECT_DOUBLE_EQ(b.path_ms, 100);
    ASSERT_TRUE(b.before_ms && b.after_ms);
    EXPECT_DOUBLE_EQ(*b.before_ms, 100);
    EXPECT_DOUBLE_EQ(*b.after_ms, 0);
  }
  EXPECT_DOUBLE_EQ(t[1].time_s, 1.0);
  const TimingSummary before = summarize_timing(t, TimingColumn::Before);
  EXPECT_EQ(before.beats, 4);
  EXPECT_DOUBLE_EQ(before.mean_abs_ms, 100);
  EXPECT_DOUBLE_EQ(before.within_50ms, 0);
  EXPECT_DOUBLE_EQ(summarize_timing(t, TimingColumn::After).within_50ms, 1);
}

TEST(BeatTiming, AKinematicBeatFartherThanHalfABeatCountsAsNone) {
  // Beats every 30 frames: the window is 15 frames either side.
  const std::vector<int> beats = {30, 60};
  const std::vector<double> matched(90, 0.0);
  const std::vector<int> kinematic = {14, 76};  // 16 frames from either beat
  const std::vector<BeatTiming> t = beat_timing(beats, matched, kinematic, {}, 60);
  EXPECT_FALSE(t[0].before_ms);
  EXPECT_FALSE(t[1].before_ms);
  EXPECT_FALSE(t[0].after_ms);
  EXPECT_EQ(summarize_timing(t, TimingColumn::Before).beats, 0);
  // An early kinematic beat is negative.
  const std::vector<BeatTiming> early = beat_timing(beats, matched, std::vector<int>{27}, {}, 60);
  EXPECT_DOUBLE_EQ(*early[0].before_ms, -50);
}

TEST(BeatTiming, ABeatOutsideTheDanceIsAnError) {
  EXPECT_THROW(beat_timing(std::vector<int>{10}, std::vector<double>(5, 0.0), {}, {}, 60), Error);
}

}  // namespace
}  // namespace dancepro::pipeline
