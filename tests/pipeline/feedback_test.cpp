// The dancer's feedback on constructed dances whose answer is known: a dance 6 frames late on
// every beat is 100 ms late at 60 fps and at 120 fps; an arm whose movement is scaled by 0.8 is
// told to move 1.25 times as much; passages, intervals and alignments by hand.
#include "dancepro/pipeline/feedback.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "feedback_dances.hpp"
#include "pipeline_fixtures.hpp"
#include "support/dancer_files.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::pipeline {
namespace {

using testing::aistpp_track;

constexpr int kLate = 6;  // frames at 60 fps: 100 ms

// The feedback of `input` against `output` (an AIST++ dance and what "enhance" made of it) on
// `beats`, with the alignment `matched` (m̂ per 60-fps music frame).
DanceFeedback feedback_of(const motion::BvhFile& input, const motion::BvhFile& output, const std::vector<int>& beats,
                          const std::vector<double>& matched) {
  const CanonicalTrack in = aistpp_track(input), out = aistpp_track(output);
  const std::vector<BeatTiming> timing = track_beat_timing(beats, matched, in, out);
  return dance_feedback({.music_beats = beats, .matched = matched, .beats = timing, .input = in, .output = out,
                         .duration_s = input.duration()});
}

// The original's isolated kinematic beats, away from the ends, where the smoothing of the speed
// sees the same frames in the late copy (σ = 5 frames, truncated at 4σ: 20 frames).
std::vector<int> on_time_beats(const motion::BvhFile& original) {
  const CanonicalTrack track = aistpp_track(original);
  return testing::isolated_kinematic_beats(track, 40, track.frames - 40, 2 * kLate);
}

// m̂ of a dance danced `late` frames after the music: music frame j is performed at input frame j + late.
std::vector<double> late_alignment(int frames, int late) {
  std::vector<double> matched(static_cast<std::size_t>(frames));
  for (int j = 0; j < frames; ++j) matched[static_cast<std::size_t>(j)] = std::min(j + late, frames - 1);
  return matched;
}

TEST(Feedback, ADanceSixFramesLateOnEveryBeatIsOneHundredMillisecondsLateBefore) {
  const motion::BvhFile& original = testing::val_inputs(0).bvh;
  const std::vector<int> beats = on_time_beats(original);
  ASSERT_GE(beats.size(), 4u);
  const DanceFeedback f = feedback_of(testing::delayed(original, kLate), original, beats,
                                      late_alignment(static_cast<int>(original.frame_count), kLate));
  ASSERT_EQ(f.beats.size(), beats.size());
  for (const FeedbackBeat& b : f.beats) {
    ASSERT_TRUE(b.before_ms && b.before_kinematic_ms && b.after_ms) << b.time_s;
    EXPECT_DOUBLE_EQ(*b.before_ms, 100) << b.time_s;            // the path
    EXPECT_DOUBLE_EQ(*b.before_kinematic_ms, 100) << b.time_s;  // the late copy's own beats
    EXPECT_EQ(*b.after_ms, 0) << b.time_s;                      // the original is on its beats
  }
  EXPECT_DOUBLE_EQ(f.before.mean_abs_ms, 100);
  EXPECT_EQ(f.before.within_50ms, 0);
  EXPECT_EQ(f.after.mean_abs_ms, 0);
  EXPECT_EQ(f.after.within_50ms, 1);
  // Late throughout: one passage, from the first beat to the last.
  ASSERT_EQ(f.worst_passages.size(), 1u);
  EXPECT_EQ(f.worst_passages[0].beats, static_cast<int>(beats.size()));
  EXPECT_DOUBLE_EQ(f.worst_passages[0].start_s, beats.front() / 60.0);
  EXPECT_DOUBLE_EQ(f.worst_passages[0].end_s, beats.back() / 60.0);
  EXPECT_DOUBLE_EQ(f.worst_passages[0].mean_abs_ms, 100);
}

TEST(Feedback, AmplitudeComparesTheSameMovementAlongThePath) {
  // The late copy performed along its alignment is the original again: every limb moves the same.
  const motion::BvhFile& original = testing::val_inputs(0).bvh;
  const std::vector<int> beats = on_time_beats(original);
  const DanceFeedback f = feedback_of(testing::delayed(original, kLate), original, beats,
                                      late_alignment(static_cast<int>(original.frame_count), kLate));
  ASSERT_EQ(f.limbs.size(), kFeedbackLimbs.size());
  for (const LimbAmplitude& limb : f.limbs) {
    ASSERT_EQ(limb.intervals.size(), beats.size() - 1);
    for (const AmplitudeInterval& interval : limb.intervals) {
      EXPECT_EQ(interval.input_extent, interval.output_extent) << kFeedbackLimbs[limb.limb].key << " " << interval.first;
      if (interval.ratio) {
        EXPECT_EQ(*interval.ratio, 1);
      }
    }
    ASSERT_TRUE(limb.ratio);
    EXPECT_EQ(*limb.ratio, 1);
  }
}

TEST(Feedback, A120FpsVersionGivesTheSameMilliseconds) {
  const motion::BvhFile& original = testing::val_inputs(0).bvh;
  const std::vector<int> beats = on_time_beats(original);
  const std::vector<double> matched = late_alignment(static_cast<int>(original.frame_count), kLate);
  const motion::BvhFile late = testing::delayed(original, kLate);
  const DanceFeedback at_60 = feedback_of(late, original, beats, matched);
  const DanceFeedback at_120 = feedback_of(test::at_rate(late, 120), test::at_rate(original, 120), beats, matched);
  ASSERT_EQ(at_120.beats.size(), at_60.beats.size());
  for (std::size_t i = 0; i < at_60.beats.size(); ++i) {
    EXPECT_EQ(at_120.beats[i].time_s, at_60.beats[i].time_s);
    EXPECT_EQ(at_120.beats[i].before_ms, at_60.beats[i].before_ms);
    EXPECT_EQ(at_120.beats[i].before_kinematic_ms, at_60.beats[i].before_kinematic_ms);
    EXPECT_EQ(at_120.beats[i].after_ms, at_60.beats[i].after_ms);
  }
  // Durations are frames × frame time: 2T − 1 frames at 120 fps are one 120-fps frame shorter
  // than T at 60, whose printed frame time (0.016667 s) is up to 5e-7 s off per frame.
  EXPECT_NEAR(at_120.duration_s, at_60.duration_s, 1.0 / 120 + 5e-7 * static_cast<double>(original.frame_count));
}

TEST(Feedback, AnArmWhoseMovementIsScaledBy08IsToldToMove125TimesAsMuch) {
  // The input's left arm below the shoulder is 0.8 of the original's, so the wrist's path about
  // the shoulder is too; the output is the original.
  const motion::BvhFile& original = testing::val_inputs(0).bvh;
  const motion::BvhFile small_arm = testing::limb_scaled(original, "LeftArm", 0.8);
  std::vector<int> beats;  // every half second
  for (int b = 0; b < original.frame_count; b += 30) beats.push_back(b);
  std::vector<double> identity(static_cast<std::size_t>(original.frame_count));
  for (std::size_t j = 0; j < identity.size(); ++j) identity[j] = static_cast<double>(j);
  const DanceFeedback f = feedback_of(small_arm, original, beats, identity);

  // Error bound: each FK position is a sum over a chain of ≈ 10 joints of rotated offsets, each
  // within γ_30 of its magnitude (3 × 3 products of rotations along the chain), so within
  // γ_30 · M of exact, M the largest |position|; the wrist-minus-shoulder vector and its turn into
  // the body frame at most double that, and an RMS extent (1-Lipschitz in the vectors) errs by no
  // more. The ratio of two extents ≥ E errs relatively by ≤ 2 · 2 · γ_30 · M / E.
  double largest = 0;
  for (const Eigen::Vector3d& p : aistpp_track(original).positions) largest = std::max(largest, p.norm());
  const LimbAmplitude& left_arm = f.limbs[0];
  ASSERT_EQ(kFeedbackLimbs[left_arm.limb].key, "left_arm");
  const double error_per_extent = 2 * test::gamma_n(30, test::kFloat64Roundoff) * largest;
  int told = 0;
  double input_sum = 0;
  for (const AmplitudeInterval& interval : left_arm.intervals) {
    input_sum += interval.input_extent;
    if (!interval.ratio) continue;
    ++told;
    const double tolerance = 1.25 * 2 * error_per_extent / interval.input_extent;
    EXPECT_NEAR(*interval.ratio, 1.25, tolerance) << interval.first;
  }
  EXPECT_GE(told, static_cast<int>(left_arm.intervals.size()) / 2);
  ASSERT_TRUE(left_arm.ratio);
  // The overall ratio of sums: each sum errs by ≤ n · error_per_extent.
  const auto n = static_cast<double>(left_arm.intervals.size());
  EXPECT_NEAR(*left_arm.ratio, 1.25, 1.25 * 2 * n * error_per_extent / input_sum);
  // The other limbs do not depend on the left arm's offsets: exactly the same movement.
  for (std::size_t l = 1; l < f.limbs.size(); ++l) {
    ASSERT_TRUE(f.limbs[l].ratio) << kFeedbackLimbs[l].key;
    EXPECT_EQ(*f.limbs[l].ratio, 1) << kFeedbackLimbs[l].key;
  }
}

FeedbackBeat beat_at(double time_s, std::optional<double> before_ms) {
  FeedbackBeat b;
  b.time_s = time_s;
  b.before_ms = before_ms;
  return b;
}

TEST(Feedback, WorstPassagesAreRunsOfBeatsOffByMoreThan50MsWorstFirst) {
  const std::vector<FeedbackBeat> beats = {
      beat_at(0.5, 60),  beat_at(1.0, -70),   beat_at(1.5, 10),  // run 1: 65 ms
      beat_at(2.0, 120), beat_at(2.5, std::nullopt), beat_at(3.0, 80),  // one beat each: slips, not passages
      beat_at(3.5, -90), beat_at(4.0, 100),  beat_at(4.5, 110), beat_at(5.0, 50),  // run 2: 95 ms (50 is within)
      beat_at(5.5, 55),  beat_at(6.0, 56),  // run 3: 55.5 ms
      beat_at(6.5, 0),   beat_at(7.0, 51),  beat_at(7.5, 52),  // run 4: 51.5 ms, the fourth: dropped
  };
  const std::vector<Passage> p = worst_passages(beats);
  ASSERT_EQ(p.size(), static_cast<std::size_t>(kMaxPassages));
  EXPECT_EQ(p[0].first_beat, 5);
  EXPECT_EQ(p[0].beats, 4);
  EXPECT_DOUBLE_EQ(p[0].mean_abs_ms, (80 + 90 + 100 + 110) / 4.0);
  EXPECT_EQ(p[0].start_s, 3.0);
  EXPECT_EQ(p[0].end_s, 4.5);
  EXPECT_EQ(p[1].first_beat, 0);
  EXPECT_DOUBLE_EQ(p[1].mean_abs_ms, 65);
  EXPECT_EQ(p[2].first_beat, 10);
  EXPECT_DOUBLE_EQ(p[2].mean_abs_ms, 55.5);
}

TEST(Feedback, BeatIntervalsAreTheBeatsInsideTheDanceOrTheWholeDance) {
  EXPECT_EQ(beat_intervals(std::vector<int>{-3, 10, 40, 70, 200}, 100), (std::vector<int>{10, 40, 70}));
  EXPECT_EQ(beat_intervals(std::vector<int>{40}, 100), (std::vector<int>{0, 100}));
  EXPECT_EQ(beat_intervals({}, 100), (std::vector<int>{0, 100}));
}

TEST(Feedback, MatchedFromAlignmentInvertsEnhancesAlignmentAt120Fps) {
  // enhance: alignment(i) = step · m̂(i / step), step = 2 at 120 fps.
  std::vector<double> matched(50);
  for (std::size_t j = 0; j < matched.size(); ++j) matched[j] = 3 + 0.9 * static_cast<double>(j);
  std::vector<double> alignment(99);
  for (std::size_t i = 0; i < alignment.size(); ++i) {
    const double s = static_cast<double>(i) / 2;
    const auto a = static_cast<std::size_t>(s);
    const double w = s - static_cast<double>(a);
    alignment[i] = 2 * (w == 0 ? matched[a] : (1 - w) * matched[a] + w * matched[a + 1]);
  }
  const std::vector<double> back = matched_from_alignment(alignment, 120, 50);
  for (std::size_t j = 0; j < matched.size(); ++j) EXPECT_DOUBLE_EQ(back[j], matched[j]) << j;
  EXPECT_EQ(matched_from_alignment(matched, 60, 50), matched);
}

TEST(Feedback, WithoutAPathThereIsNoBeforeOffset) {
  const motion::BvhFile& original = testing::val_inputs(0).bvh;
  const CanonicalTrack track = aistpp_track(original);
  const std::vector<int> beats = on_time_beats(original);
  std::vector<double> identity(static_cast<std::size_t>(track.frames));
  for (std::size_t j = 0; j < identity.size(); ++j) identity[j] = static_cast<double>(j);
  const std::vector<BeatTiming> timing = track_beat_timing(beats, identity, track, track);
  const DanceFeedback f = dance_feedback({.music_beats = beats, .matched = identity, .beats = timing, .input = track,
                                          .output = track, .duration_s = original.duration(), .path_timing = false});
  for (const FeedbackBeat& b : f.beats) {
    EXPECT_FALSE(b.before_ms);
    EXPECT_EQ(b.before_kinematic_ms, std::optional<double>(0));
  }
  EXPECT_EQ(f.before.beats, 0);
  EXPECT_TRUE(f.worst_passages.empty());
}

TEST(FeedbackOfAnEnhanceResult, CarriesTheResultsTimingAndAnIntervalPerBeatGap) {
  const testing::ValInputs& in = testing::val_inputs(0);
  const EnhanceResult result = testing::shipped_enhancer().enhance(in.bvh, "a.bvh", in.song, "a.mp3", {});
  const DanceFeedback f = dance_feedback(result, in.bvh);
  ASSERT_EQ(f.beats.size(), result.beats.size());
  for (std::size_t i = 0; i < f.beats.size(); ++i) {
    EXPECT_EQ(f.beats[i].before_ms, std::optional<double>(result.beats[i].path_ms));
    EXPECT_EQ(f.beats[i].before_kinematic_ms, result.beats[i].before_ms);
    EXPECT_EQ(f.beats[i].after_ms, result.beats[i].after_ms);
  }
  EXPECT_EQ(f.duration_s, result.dance_seconds);
  for (const LimbAmplitude& limb : f.limbs) {
    EXPECT_EQ(limb.intervals.size(), result.music_beats.size() - 1);
    if (limb.ratio) {
      EXPECT_GT(*limb.ratio, 0) << kFeedbackLimbs[limb.limb].key;
    }
    for (const AmplitudeInterval& i : limb.intervals) {
      if (i.ratio) {
        EXPECT_EQ(*i.ratio, i.output_extent / i.input_extent);
      }
    }
  }
}

}  // namespace
}  // namespace dancepro::pipeline
