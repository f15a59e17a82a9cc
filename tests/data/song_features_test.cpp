#include "dancepro/data/song_features.hpp"

#include <gtest/gtest.h>

#include "dancepro/audio/music_features.hpp"
#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::data {
namespace {

const audio::Audio& song() {
  static const audio::Audio a = audio::decode_audio(test::shared_dir() / "data/aistpp/music/mBR0.mp3");
  return a;
}

float max_difference(const std::vector<float>& a, const audio::Spectrogram& b, Eigen::Index columns) {
  float worst = 0;
  for (Eigen::Index t = 0; t < columns; ++t)
    for (int band = 0; band < kMelBands; ++band)
      worst = std::max(worst, std::abs(a[t * kMelBands + band] - b(band, t)));
  return worst;
}

// The exact preset: a dance's input cut from the song-level dB is the audio module's own, value
// for value. Exact on any CPU: both take the same STFT frames of the whole song (the same
// samples, pairs and FFT plans in one process), the same dB per value, the clip's floor
// (max − top_db, which dominates the song's) and the same normalisation.
TEST(SongFeatures, ExactPresetDanceInputEqualsTheAudioModules) {
  const audio::FeaturePreset preset = audio::exact_preset();
  const SongFeatures whole = song_features("mBR0", song(), preset);
  EXPECT_EQ(whole.values.size(), static_cast<std::size_t>(whole.frames) * kMelBands);
  for (const int frames : {480, 720, 1500}) {
    const auto mine = dance_music_features(whole, frames, preset);
    const auto reference = audio::music_features_for_dance(song(), preset, frames);
    ASSERT_EQ(reference.cols(), frames);
    EXPECT_EQ(max_difference(mine, reference, frames), 0.0f) << frames << " frames";
  }
}

// A dance longer than its song continues in silence, as music_features_for_dance does.
TEST(SongFeatures, PastTheSongsEndIsSilence) {
  const audio::FeaturePreset preset = audio::exact_preset();
  const SongFeatures whole = song_features("mBR0", song(), preset);
  const int frames = whole.frames + 200;
  // Exact, as above: the silent frames are the dB of zero power on both sides.
  EXPECT_EQ(max_difference(dance_music_features(whole, frames, preset),
                           audio::music_features_for_dance(song(), preset, frames), frames), 0.0f);
}

// The official preset cuts the signal itself: only the last column of the cut (and the copies
// the tail repetition makes of it) may differ; with the clip normalisation off, every other
// column is identical.
TEST(SongFeatures, OfficialPresetDiffersOnlyInTheCutsLastColumn) {
  audio::FeaturePreset preset = audio::official_preset();
  preset.clip.normalize = false;
  const SongFeatures whole = song_features("mBR0", song(), preset);
  const int frames = 600;  // ≤ 736: the cut has exactly `frames` columns, no tail repetition
  const auto mine = dance_music_features(whole, frames, preset);
  const auto reference = audio::music_features_for_dance(song(), preset, frames);
  // Frames go through the FFT in pairs (t, t + 1): columns before the cut's last pair see the
  // same samples in the same pairs, so they are identical on any CPU. The last pair's first
  // column shares its transform with the cut's last column, which sees other samples: the same
  // value up to that transform's float32 rounding, inside the dB parity requirement (0.01 dB,
  // audio/decibels_test.cpp) that holds against another FFT altogether.
  EXPECT_EQ(max_difference(mine, reference, frames - 2), 0.0f);
  float last_pair = 0;
  for (int band = 0; band < kMelBands; ++band)
    last_pair = std::max(last_pair, std::abs(mine[(frames - 2) * kMelBands + band] - reference(band, frames - 2)));
  EXPECT_LT(last_pair, 0.01f);
}

TEST(SongFeatures, RejectsAPresetWithAnotherBandCount) {
  audio::FeaturePreset preset = audio::exact_preset();
  preset.mel.n_mels = 64;
  EXPECT_THROW(song_features("mBR0", song(), preset), Error);
}

}  // namespace
}  // namespace dancepro::data
