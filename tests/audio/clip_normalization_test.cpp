#include "dancepro/audio/clip_normalization.hpp"

#include <gtest/gtest.h>

#include "dancepro/audio/music_features.hpp"
#include "dancepro/audio/numpy_sum.hpp"
#include "golden_cases.hpp"

namespace dancepro::audio {
namespace {

TEST(NormalizeClip, ReproducesTheGoldenNormalisationBitForBit) {
  // The synthetic cases store the whole official dB, so the normalisation can be checked on
  // exactly librosa's input: numpy's float32 mean (pairwise, band-major), max, min, division.
  for (const std::string name : {"synth_click120", "synth_chirp"}) {
    const test::GoldenCase c = test::golden_case(name);
    const auto& official = c.json["official"];
    const Spectrogram db = test::read_golden_matrix(official["arrays"]["db"]["file"]);
    const Spectrogram golden = test::read_golden_matrix(official["arrays"]["norm"]["file"]);
    const Spectrogram band_major = db.transpose();
    EXPECT_EQ(numpy_mean({band_major.data(), static_cast<std::size_t>(band_major.size())}),
              official["stats"]["mean_f32"].get<float>()) << name;
    EXPECT_EQ(normalize_clip(db), golden) << name;
  }
}

class NormGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(NormGolden, OfficialPresetMatchesLibrosaWithinTheDbTolerance) {
  DANCEPRO_REQUIRE_DECODER();
  const test::GoldenCase c = test::golden_case(GetParam());
  const FeaturePreset preset = official_preset();
  const Spectrogram db = test::golden_input_db(c, preset);
  const Spectrogram norm = normalize_clip(db);
  const auto& official = c.json["official"];
  // Tolerance from the dB parity requirement ε = 0.01 dB (decibels_test.cpp): (x − mean)/range
  // moves by ε for x, ε for the mean and |x − mean|/range ≤ 1 times 2ε for the range (max and
  // min within ε each): 4ε / range, the clip's range being 80 dB here.
  const double range = official["stats"]["max"].get<double>() - official["stats"]["min"].get<double>();
  const double tolerance = 4 * 0.01 / range;
  const auto& entry = official["arrays"]["norm"];
  const Spectrogram golden = test::read_golden_matrix(entry["file"]);
  EXPECT_LE((test::select_frames(norm, test::frame_ranges(entry)) - golden).cwiseAbs().maxCoeff(),
            tolerance);
  if (official["arrays"].contains("norm_frame_sum")) {
    const std::vector<float> sums = test::read_golden_vector(official["arrays"]["norm_frame_sum"]["file"]);
    ASSERT_EQ(static_cast<Eigen::Index>(sums.size()), norm.cols());
    for (Eigen::Index t = 0; t < norm.cols(); ++t)
      ASSERT_NEAR(norm.col(t).cast<double>().sum(), sums[t], tolerance * 80) << "frame " << t;
  }
}

INSTANTIATE_TEST_SUITE_P(Golden, NormGolden, ::testing::ValuesIn(test::preset_case_names()),
                         test::CaseName());

TEST(NormalizeClip, CentresOnTheMeanAndDividesByTheRange) {
  Spectrogram db(2, 2);
  db << 0, 1, 2, 3;
  const Spectrogram norm = normalize_clip(db);
  // Within 4 ulps: a mean of small integers (exact), one subtraction and one division by 3.
  EXPECT_FLOAT_EQ(norm(0, 0), -0.5f);
  EXPECT_FLOAT_EQ(norm(0, 1), (1 - 1.5f) / 3);
  EXPECT_FLOAT_EQ(norm(1, 1), 0.5f);
}

TEST(NormalizeClip, GivesZerosForAConstantClip) {
  const Spectrogram db = Spectrogram::Constant(80, 10, -42.0f);
  EXPECT_EQ(normalize_clip(db), Spectrogram::Zero(80, 10));
}

}  // namespace
}  // namespace dancepro::audio
