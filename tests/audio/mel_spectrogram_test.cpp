#include "dancepro/audio/mel_spectrogram.hpp"

#include <gtest/gtest.h>

#include "dancepro/audio/feature_preset.hpp"
#include "dancepro/audio/music_features.hpp"
#include "golden_cases.hpp"

namespace dancepro::audio {
namespace {

// The parity requirement: relative error ≤ 1e-4 wherever the reference power is at least 1e-6 of
// its maximum. A requirement, not a rounding bound: at 60 dB below the peak a bin's statistical
// float32 FFT error, u·√(log2 2048) ≈ 2e-7 of the frame's norm (support/float_tolerance.hpp),
// is 2e-4 of its amplitude, 4e-4 of its power, and a mel band averages tens of bins and frames
// of such errors of either sign, ours and librosa's alike. Returns the worst relative error
// there, and counts the entries checked.
double worst_relative_error(const Spectrogram& ours, const Spectrogram& golden, double golden_max,
                            std::int64_t* checked = nullptr) {
  double worst = 0;
  std::int64_t count = 0;
  for (Eigen::Index t = 0; t < golden.cols(); ++t)
    for (Eigen::Index b = 0; b < golden.rows(); ++b) {
      const double g = golden(b, t);
      if (g < 1e-6 * golden_max) continue;
      worst = std::max(worst, std::abs(ours(b, t) - g) / g);
      ++count;
    }
  if (checked) *checked = count;
  return worst;
}

class MelGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(MelGolden, ExactPresetMatchesLibrosa) {
  DANCEPRO_REQUIRE_DECODER();
  const test::GoldenCase c = test::golden_case(GetParam());
  const Spectrogram mel = preset_mel(test::golden_input(c), exact_preset());
  const auto& exact = c.json["exact"];
  ASSERT_EQ(mel.cols(), exact["n_frames"].get<Eigen::Index>());
  ASSERT_EQ(mel.rows(), 80);
  // The requirement at the peak, where the FFT's relative error is smallest.
  EXPECT_NEAR(mel.maxCoeff(), exact["mel_max"].get<double>(), 1e-4 * exact["mel_max"].get<double>());
  const auto& entry = exact["arrays"]["mel_power"];
  const Spectrogram golden = test::read_golden_matrix(entry["file"]);
  std::int64_t checked = 0;
  const double worst = worst_relative_error(test::select_frames(mel, test::frame_ranges(entry)),
                                            golden, exact["mel_max"], &checked);
  EXPECT_LE(worst, 1e-4) << checked << " values checked";
  EXPECT_GT(checked, 0);
}

INSTANTIATE_TEST_SUITE_P(Golden, MelGolden, ::testing::ValuesIn(test::preset_case_names()),
                         test::CaseName());

class MelVariant : public ::testing::TestWithParam<std::string> {};

TEST_P(MelVariant, HtkScaleAndUnnormalisedBandsMatchLibrosa) {
  DANCEPRO_REQUIRE_DECODER();
  const test::GoldenCase c = test::golden_case("mBR0_alt");
  const auto& variant = c.json["variants"][GetParam()];
  FeaturePreset preset = exact_preset();
  if (variant["params_override"].contains("htk")) preset.mel.scale = "htk";
  if (variant["params_override"].contains("norm")) preset.mel.norm = "none";
  const Spectrogram mel = preset_mel(test::golden_input(c), preset);
  const auto& entry = variant["arrays"]["mel_power"];
  const Spectrogram golden = test::read_golden_matrix(entry["file"]);
  ASSERT_EQ(mel.cols(), variant["n_frames"].get<Eigen::Index>());
  EXPECT_LE(worst_relative_error(mel, golden, golden.maxCoeff()), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Golden, MelVariant,
                         ::testing::Values("htk", "norm_none", "htk_norm_none"), test::CaseName());

TEST(MelSpectrogram, EqualsTheFilterbankAppliedToTheStftPower) {
  std::vector<float> y(20000);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::sin(0.05f * static_cast<float>(i)) * 0.3f;
  const StftOptions stft{.n_fft = 1024, .hop = 300, .padding = Padding::Reflect};
  const MelOptions mel{.n_mels = 64};
  const Spectrogram fused = mel_spectrogram(y, 22050, stft, mel);
  const Spectrogram staged = apply_filterbank(mel_filterbank(22050, 1024, mel), stft_power(y, stft));
  EXPECT_EQ(fused, staged);
}

}  // namespace
}  // namespace dancepro::audio
