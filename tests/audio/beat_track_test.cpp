#include "dancepro/audio/beat_track.hpp"

#include <gtest/gtest.h>

#include "dancepro/audio/music_features.hpp"
#include "dancepro/io/error.hpp"
#include "golden_cases.hpp"

namespace dancepro::audio {
namespace {

const BeatOptions kExactBeats{};  // start 120 bpm, tightness 100, trim

class BeatGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(BeatGolden, FromLibrosasEnvelopeTheBeatsAreLibrosas) {
  const test::GoldenCase c = test::golden_case(GetParam());
  const auto& exact = c.json["exact"];
  const BeatTrack beats =
      beat_track(test::read_golden_vector(exact["arrays"]["onset"]["file"]), 44100, 735, kExactBeats);
  // Exact on any CPU: the tempo is a tempogram bin's bpm (tempo_test.cpp) and the beats come
  // from our compiled dynamic programme on librosa's own envelope.
  EXPECT_DOUBLE_EQ(beats.tempo_bpm, exact["tempo_bpm"].get<double>());
  EXPECT_EQ(beats.beat_frames, test::read_golden_frames(exact["arrays"]["beats"]["file"]));
}

// The criterion for the whole chain from the decoded file: tempo within 1 bpm, and at
// least 95% of librosa's beats matched by one of ours within ±1 frame (and no more than 5% extra).
// A requirement, not a rounding bound: the envelope differs from librosa's within twice the dB
// parity (onset_test.cpp), which can move a beat by a frame where two frames' scores nearly tie.
TEST_P(BeatGolden, FromTheSongTheBeatsMatchLibrosaWithinAFrame) {
  DANCEPRO_REQUIRE_DECODER();
  const test::GoldenCase c = test::golden_case(GetParam());
  const auto& exact = c.json["exact"];
  const FeaturePreset preset = exact_preset();
  const BeatTrack beats = preset_beats(
      preset_onset(test::golden_input_db(c, preset), preset), preset);
  EXPECT_NEAR(beats.tempo_bpm, exact["tempo_bpm"].get<double>(), 1.0);
  const std::vector<std::int64_t> golden = test::read_golden_frames(exact["arrays"]["beats"]["file"]);
  std::size_t matched = 0;
  for (const std::int64_t g : golden)
    matched += std::any_of(beats.beat_frames.begin(), beats.beat_frames.end(),
                           [g](std::int64_t b) { return std::abs(b - g) <= 1; });
  EXPECT_GE(matched, 0.95 * golden.size());
  EXPECT_LE(beats.beat_frames.size(), 1.05 * golden.size());
}

INSTANTIATE_TEST_SUITE_P(Golden, BeatGolden, ::testing::ValuesIn(test::preset_case_names()),
                         test::CaseName());

TEST(BeatTrack, MedianOnsetVariantGivesLibrosasBeats) {
  const test::GoldenCase alt = test::golden_case("mBR0_alt");
  const auto& variant = alt.json["variants"]["onset_median"];
  const BeatTrack beats =
      beat_track(test::read_golden_vector(variant["arrays"]["onset"]["file"]), 44100, 735, kExactBeats);
  EXPECT_DOUBLE_EQ(beats.tempo_bpm, variant["tempo_bpm"].get<double>());
  EXPECT_EQ(beats.beat_frames, test::read_golden_frames(variant["arrays"]["beats"]["file"]));
}

std::vector<float> click_track(std::size_t frames, std::size_t period, std::size_t first) {
  std::vector<float> onset(frames, 0.0f);
  for (std::size_t t = first; t < frames; t += period) onset[t] = 1.0f;
  return onset;
}

TEST(BeatTrack, PutsABeatOnEveryClickOfARegularTrack) {
  const std::vector<float> onset = click_track(1200, 30, 7);  // 120 bpm at 60 frames/s: 40 clicks
  const BeatTrack beats = beat_track(onset, 44100, 735);
  EXPECT_DOUBLE_EQ(beats.tempo_bpm, 120.0);
  ASSERT_EQ(beats.beat_frames.size(), 40u);
  for (std::size_t i = 0; i + 1 < beats.beat_frames.size(); ++i)
    EXPECT_EQ(beats.beat_frames[i], 7 + 30 * static_cast<std::int64_t>(i)) << "beat " << i;
  // librosa's chain ends on the last frame (its cumulative score still rises there, 22 frames
  // past the last click) and steps back from it to 1176, where the smoothed score of the click
  // at 1177 minus a smaller period penalty wins; the end frame itself is then trimmed.
  EXPECT_EQ(beats.beat_frames.back(), 1176);
}

TEST(BeatTrack, UsesAGivenTempoInsteadOfEstimating) {
  BeatOptions o;
  o.bpm = 90.0;  // a period of 40 frames
  const BeatTrack beats = beat_track(click_track(1200, 40, 3), 44100, 735, o);
  EXPECT_EQ(beats.tempo_bpm, 90.0);
  for (std::size_t i = 1; i < beats.beat_frames.size(); ++i)
    EXPECT_EQ(beats.beat_frames[i] - beats.beat_frames[i - 1], 40);
}

TEST(BeatTrack, FindsNoBeatsWithoutOnsets) {
  const BeatTrack beats = beat_track(std::vector<float>(500, 0.0f), 44100, 735);
  EXPECT_EQ(beats.tempo_bpm, 0.0);
  EXPECT_TRUE(beats.beat_frames.empty());
}

TEST(BeatTrack, RejectsANonPositiveTightnessOrTempo) {
  const std::vector<float> onset = click_track(600, 30, 0);
  BeatOptions loose;
  loose.tightness = 0;
  EXPECT_THROW(beat_track(onset, 44100, 735, loose), Error);
  BeatOptions still;
  still.bpm = -5.0;
  EXPECT_THROW(beat_track(onset, 44100, 735, still), Error);
}

}  // namespace
}  // namespace dancepro::audio
