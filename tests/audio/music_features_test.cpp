#include "dancepro/audio/music_features.hpp"

#include <gtest/gtest.h>

#include "dancepro/audio/clip_normalization.hpp"
#include "dancepro/audio/decibels.hpp"
#include "dancepro/audio/resample.hpp"
#include "dancepro/io/error.hpp"
#include "golden_cases.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::audio {
namespace {

Audio click_song() { return test::golden_input(test::golden_case("synth_click120")); }  // 3 s

TEST(AuthorsCutLength, IsTheFloatTruncationOfTheAuthorsPython) {
  EXPECT_EQ(authors_cut_length(492, 60, 44100), 735 * 492 - 1);  // DESIGN §5.2 step 2
  EXPECT_EQ(authors_cut_length(720, 60, 44100), 735 * 720);
  int short_by_one = 0;
  for (std::int64_t f = 400; f < 3000; ++f) {
    const std::int64_t cut = authors_cut_length(f, 60, 44100);
    ASSERT_TRUE(cut == 735 * f || cut == 735 * f - 1) << f;
    short_by_one += cut == 735 * f - 1;
  }
  EXPECT_EQ(short_by_one, 217);
}

TEST(AuthorsCutLength, GivesTheFrameDeficitsDesignStates) {
  // DESIGN §5.2 step 4: n = F for F ≤ 736, F − 1 / F − 2 / F − 3 for 737–1472 / 1473–2208 /
  // 2209–2944, and the float cut also gives F − 3 at F = 2208.
  const StftOptions official = stft_options(official_preset());
  for (std::int64_t f = 400; f <= 2944; ++f) {
    const std::int64_t n = stft_frame_count(authors_cut_length(f, 60, 44100), official);
    std::int64_t deficit = f <= 736 ? 0 : f <= 1472 ? 1 : f <= 2208 ? 2 : 3;
    if (f == 2208) deficit = 3;
    ASSERT_EQ(f - n, deficit) << "F = " << f;
  }
}

Spectrogram numbered_columns(Eigen::Index n) {
  Spectrogram s(2, n);
  for (Eigen::Index t = 0; t < n; ++t) s.col(t).setConstant(static_cast<float>(t));
  return s;
}

std::vector<float> first_row(const Spectrogram& s) { return {s.row(0).begin(), s.row(0).end()}; }

TEST(RepeatTailToLength, CutsOrAppendsTheLastColumnsOnce) {
  EXPECT_EQ(first_row(repeat_tail_to_length(numbered_columns(5), 3)), (std::vector<float>{0, 1, 2}));
  EXPECT_EQ(first_row(repeat_tail_to_length(numbered_columns(5), 7)),
            (std::vector<float>{0, 1, 2, 3, 4, 3, 4}));
  EXPECT_EQ(first_row(repeat_tail_to_length(numbered_columns(5), 5)), (std::vector<float>{0, 1, 2, 3, 4}));
}

TEST(RepeatTailToLength, RepeatsTheRuleWhenTheTailIsLongerThanTheSpectrogram) {
  // 3 → 6 (all of it appended) → 8 (the last two of those).
  EXPECT_EQ(first_row(repeat_tail_to_length(numbered_columns(3), 8)),
            (std::vector<float>{0, 1, 2, 0, 1, 2, 1, 2}));
}

TEST(DanceFeatures, OfficialClipRepeatsTheTailWhenTheSongIsShort) {
  DANCEPRO_REQUIRE_DECODER();
  // 3 s of audio give 180 official frames; a 200-frame dance gets the last 20 columns again.
  const Spectrogram f = music_features_for_dance(click_song(), official_preset(), 200);
  ASSERT_EQ(f.rows(), 80);
  ASSERT_EQ(f.cols(), 200);
  EXPECT_EQ(f.rightCols(20), f.middleCols(160, 20));
  // Tolerance: normalised values lie in [−1, 1]; the clip's mean was removed with numpy's
  // pairwise float32 mean (⌈log2 16000⌉ + 1 roundings), and Eigen's float32 sum of the 16,000
  // results runs in 4 lanes of 4,000 terms: γ_4000 at the mean |value| ≤ 1.
  EXPECT_NEAR(f.mean(), 0.0, dancepro::test::rounding_bound(1.0, {15, 4000}));
}

TEST(DanceFeatures, OfficialClipIsTheMelOfTheCutSignalThenDbAndNormalisation) {
  DANCEPRO_REQUIRE_DECODER();
  const Audio song = click_song();
  const FeaturePreset official = official_preset();
  const std::int64_t frames = 150;
  const std::int64_t cut = authors_cut_length(frames, 60, 44100);
  const Audio head{std::vector<float>(song.samples.begin(), song.samples.begin() + cut), 44100};
  const Spectrogram mel = preset_mel(head, official);  // 1 + 110250/736 = 150 columns
  ASSERT_EQ(mel.cols(), frames);
  EXPECT_EQ(music_features_for_dance(song, official, frames),
            normalize_clip(amplitude_to_db(mel, 1.0, 1e-5, 80.0)));
}

TEST(DanceFeatures, ExactClipOfTheWholeSongIsItsNormalisedDb) {
  DANCEPRO_REQUIRE_DECODER();
  // mBR0's exact dB is stored whole: the clip for a dance as long as the song (3241 frames) is
  // librosa's dB normalised over the clip.
  const test::GoldenCase c = test::golden_case("mBR0");
  const Spectrogram golden_db = test::read_golden_matrix(c.json["exact"]["arrays"]["db"]["file"]);
  const Spectrogram f = music_features_for_dance(test::golden_input(c), exact_preset(), golden_db.cols());
  const double range = golden_db.maxCoeff() - golden_db.minCoeff();
  // Tolerance from the dB parity requirement ε = 0.01 dB: 4ε / range (clip_normalization_test).
  EXPECT_LE((f - normalize_clip(golden_db)).cwiseAbs().maxCoeff(), 4 * 0.01 / range);
}

TEST(DanceFeatures, ExactClipColumnTIsStftFrameTOfTheWholeSong) {
  DANCEPRO_REQUIRE_DECODER();
  // A shorter dance keeps the song's first frames — computed on the whole signal, so the last
  // column still sees the audio after it — with dB and normalisation over the clip.
  const Audio song = click_song();
  const FeaturePreset exact = exact_preset();
  const Spectrogram mel = preset_mel(song, exact);
  EXPECT_EQ(music_features_for_dance(song, exact, 100),
            normalize_clip(power_to_db(mel.leftCols(100), 1.0, 1e-10, 80.0)));
}

TEST(DanceFeatures, ExactClipContinuesAsSilencePastTheSongsEnd) {
  DANCEPRO_REQUIRE_DECODER();
  const Spectrogram f = music_features_for_dance(click_song(), exact_preset(), 250);  // song: 181
  ASSERT_EQ(f.cols(), 250);
  EXPECT_EQ(f.rightCols(69), Spectrogram::Constant(80, 69, f.minCoeff()));
}

TEST(DanceFeatures, SongsAtOtherRatesAreResampledFirst) {
  DANCEPRO_REQUIRE_DECODER();
  if (!have_resampler()) GTEST_SKIP() << "built with DANCEPRO_WITH_SOXR=OFF";
  // The chirp (100 Hz–16 kHz) taken to 48 kHz and back is the same music: the loud bands agree.
  const Audio chirp = test::golden_input(test::golden_case("synth_chirp"));
  const Audio at48k = resample(chirp, 48000);
  const FeaturePreset exact = exact_preset();
  const Spectrogram reference = preset_mel(chirp, exact);
  const Spectrogram converted = preset_mel(at48k, exact);
  ASSERT_EQ(converted.cols(), reference.cols());
  // Not a rounding tolerance: soxr's HQ filter passes 0.91 of the band with ≤ 0.01 dB ripple
  // and its transition band is what differs between the two rates' STFT bins; 1% of a band's
  // power at bands within 20 dB of the peak (0.04 dB) bounds both.
  const float loud = 1e-2f * reference.maxCoeff();
  for (Eigen::Index t = 0; t < reference.cols(); ++t)
    for (Eigen::Index b = 0; b < reference.rows(); ++b)
      if (reference(b, t) > loud) {
        ASSERT_NEAR(converted(b, t), reference(b, t), 1e-2 * reference(b, t)) << b << ", " << t;
      }
}

TEST(DanceFeatures, RejectsADanceWithoutFrames) {
  const Audio song{std::vector<float>(44100, 0.1f), 44100};
  EXPECT_THROW(music_features_for_dance(song, exact_preset(), 0), Error);
}

}  // namespace
}  // namespace dancepro::audio
