// The long check of music_features over the 60 songs of the full AIST++ set (DESIGN §3.2):
// its own executable, ctest label `long`, skipped when the set is absent.
#include <gtest/gtest.h>

#include "dancepro/audio/music_features.hpp"
#include "golden_cases.hpp"
#include "support/test_paths.hpp"

namespace dancepro::audio {
namespace {

TEST(FullSet, EverySongGivesFiniteFeaturesUnderBothPresets) {
  DANCEPRO_REQUIRE_FULL_DATA();
  DANCEPRO_REQUIRE_DECODER();
  int songs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dancepro::test::full_data_dir() / "music")) {
    if (entry.path().extension() != ".mp3") continue;
    const Audio song = decode_audio(entry.path());
    ASSERT_EQ(song.sample_rate, 44100) << entry.path();
    const auto frames = static_cast<std::int64_t>(song.samples.size() / 735);  // a dance as long as the song
    for (const FeaturePreset& preset : {exact_preset(), official_preset()}) {
      const Spectrogram f = music_features_for_dance(song, preset, frames);
      ASSERT_EQ(f.cols(), frames) << entry.path() << " " << preset.name;
      ASSERT_TRUE(f.allFinite()) << entry.path() << " " << preset.name;
      EXPECT_GT(f.maxCoeff() - f.minCoeff(), 0.5f) << entry.path() << " " << preset.name;
    }
    ++songs;
  }
  EXPECT_EQ(songs, 60);
}

}  // namespace
}  // namespace dancepro::audio
