#include "dancepro/audio/feature_preset.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::audio {
namespace {

std::filesystem::path config_dir() { return dancepro::test::source_dir() / "configs" / "audio"; }

std::string values_of(FeaturePreset preset) { return io::dump_config(feature_preset_schema(preset), false); }

TEST(FeaturePreset, ShippedConfigsAreTheBuiltInPresets) {
  EXPECT_EQ(values_of(load_feature_preset((config_dir() / "exact.yaml").string())), values_of(exact_preset()));
  EXPECT_EQ(values_of(load_feature_preset((config_dir() / "official.yaml").string())),
            values_of(official_preset()));
}

TEST(FeaturePreset, NamesSelectTheBuiltInPresets) {
  EXPECT_EQ(values_of(load_feature_preset("exact")), values_of(exact_preset()));
  EXPECT_EQ(values_of(load_feature_preset("official")), values_of(official_preset()));
}

TEST(FeaturePreset, ExactHopIsOneMotionFrame) {
  const FeaturePreset exact = exact_preset();
  EXPECT_EQ(preset_hop(exact), 735);
  const StftOptions stft = stft_options(exact);
  EXPECT_EQ(stft.n_fft, 2048);
  EXPECT_EQ(stft.padding, Padding::Zero);
  FeaturePreset thirty = exact;
  thirty.fps = 30;
  EXPECT_EQ(preset_hop(thirty), 1470);
}

TEST(FeaturePreset, OfficialIsTheAuthorsLibrosa081Call) {
  const FeaturePreset official = official_preset();
  EXPECT_EQ(preset_hop(official), 736);
  EXPECT_EQ(stft_options(official).n_fft, 1024);
  EXPECT_EQ(stft_options(official).padding, Padding::Reflect);
  EXPECT_EQ(official.db.scale, "amplitude");
  EXPECT_EQ(official.db.amin, 1e-5);
  EXPECT_EQ(official.clip.rule, "authors");
  const MelOptions mel = mel_options(official);
  EXPECT_EQ(mel.n_mels, 80);
  EXPECT_EQ(mel.scale, MelScale::Slaney);
  EXPECT_EQ(mel.norm, MelNorm::Slaney);
}

TEST(FeaturePreset, OverridesApplyOnTopOfThePreset) {
  const std::vector<std::string> overrides = {"mel.scale=htk", "beats.tightness=400", "onset.aggregate=median"};
  const FeaturePreset p = load_feature_preset("official", overrides);
  EXPECT_EQ(mel_options(p).scale, MelScale::Htk);
  EXPECT_EQ(beat_options(p).tightness, 400);
  EXPECT_EQ(onset_options(p).aggregate, OnsetAggregate::Median);
  EXPECT_EQ(preset_hop(p), 736);
}

TEST(FeaturePreset, RejectsAHopThatIsNotAWholeNumberOfSamples) {
  const std::vector<std::string> overrides = {"fps=59.94"};
  try {
    load_feature_preset("exact", overrides);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("stft.hop"), std::string::npos) << e.what();
  }
  const std::vector<std::string> explicit_hop = {"fps=59.94", "stft.hop=736"};
  EXPECT_EQ(preset_hop(load_feature_preset("exact", explicit_hop)), 736);
}

TEST(FeaturePreset, RejectsValuesOutOfRangeNamingTheField) {
  for (const std::string bad : {"mel.fmax=30000", "mel.n_mels=0", "db.amin=0", "sample_rate=-1",
                                "beats.tightness=0", "onset.lag=0"}) {
    const std::vector<std::string> overrides = {bad};
    try {
      load_feature_preset("exact", overrides);
      ADD_FAILURE() << bad << ": no error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(bad.substr(0, bad.find('='))), std::string::npos) << e.what();
    }
  }
}

TEST(FeaturePreset, RejectsUnknownKeysAndChoices) {
  const auto path = dancepro::test::output_dir("preset") / "bad.yaml";
  std::ofstream(path) << "stft:\n  n_fft: 1024\n  window: hamming\n";
  EXPECT_THROW(load_feature_preset(path.string()), Error);
  const std::vector<std::string> overrides = {"stft.padding=wrap"};
  EXPECT_THROW(load_feature_preset("exact", overrides), Error);
}

}  // namespace
}  // namespace dancepro::audio
