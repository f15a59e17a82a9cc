#include "dancepro/audio/decibels.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dancepro/audio/music_features.hpp"
#include "dancepro/io/error.hpp"
#include "golden_cases.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::audio {
namespace {

// The parity requirement against librosa, in dB: a requirement, not a rounding bound. Both
// pipelines round in float32 through an FFT whose codelets depend on the CPU; the statistical
// FFT error per bin, u·√(log2 2048)·‖frame‖₂ (support/float_tolerance.hpp), is about 2e-7 of a
// frame's peak amplitude, so 4.34 · 2 · 2e-7 · 10^(p/20) dB at p dB below it: 2e-3 dB at the
// 80 dB floor (where top_db clips both sides to the same value), 5 times inside 0.01 dB for
// either implementation, whichever CPU made the golden and runs the test.
constexpr double kDbTolerance = 0.01;

double worst_abs_error(const Spectrogram& a, const Spectrogram& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// Per-frame band sums of the full-length array against the stored float64 sums: every frame is
// checked, to within the per-value tolerance times the band count (each of the 80 values within
// it; the float64 sums add nothing worth counting).
void expect_frame_sums(const Spectrogram& full, const std::string& file, double per_value) {
  const std::vector<float> sums = test::read_golden_vector(file);
  ASSERT_EQ(static_cast<Eigen::Index>(sums.size()), full.cols());
  for (Eigen::Index t = 0; t < full.cols(); ++t)
    ASSERT_NEAR(full.col(t).cast<double>().sum(), sums[t], per_value * full.rows()) << "frame " << t;
}

class DbGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(DbGolden, ExactPresetPowerToDbMatchesLibrosa) {
  DANCEPRO_REQUIRE_DECODER();
  const test::GoldenCase c = test::golden_case(GetParam());
  const FeaturePreset preset = exact_preset();
  const Spectrogram db = test::golden_input_db(c, preset);
  const auto& exact = c.json["exact"];
  EXPECT_NEAR(db.maxCoeff(), exact["db_max"].get<double>(), kDbTolerance);
  EXPECT_NEAR(db.minCoeff(), exact["db_min"].get<double>(), kDbTolerance);
  const auto& entry = exact["arrays"]["db"];
  const Spectrogram golden = test::read_golden_matrix(entry["file"]);
  EXPECT_LE(worst_abs_error(test::select_frames(db, test::frame_ranges(entry)), golden), kDbTolerance);
  if (exact["arrays"].contains("db_frame_sum"))
    expect_frame_sums(db, exact["arrays"]["db_frame_sum"]["file"], kDbTolerance);
}

TEST_P(DbGolden, OfficialPresetAmplitudeToDbOfThePowerMelMatchesLibrosa) {
  DANCEPRO_REQUIRE_DECODER();
  const test::GoldenCase c = test::golden_case(GetParam());
  const FeaturePreset preset = official_preset();
  const Spectrogram db = test::golden_input_db(c, preset);
  const auto& official = c.json["official"];
  ASSERT_EQ(db.cols(), official["n_frames"].get<Eigen::Index>());
  EXPECT_NEAR(db.maxCoeff(), official["stats"]["max"].get<double>(), kDbTolerance);
  EXPECT_NEAR(db.minCoeff(), official["stats"]["min"].get<double>(), kDbTolerance);
  const auto& entry = official["arrays"]["db"];
  const Spectrogram golden = test::read_golden_matrix(entry["file"]);
  EXPECT_LE(worst_abs_error(test::select_frames(db, test::frame_ranges(entry)), golden), kDbTolerance);
}

INSTANTIATE_TEST_SUITE_P(Golden, DbGolden, ::testing::ValuesIn(test::preset_case_names()),
                         test::CaseName());

Spectrogram row(std::initializer_list<float> values) {
  Spectrogram s(1, static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const float v : values) s(0, i++) = v;
  return s;
}

TEST(PowerToDb, IsTenLog10WithAFloorTopDbBelowTheMaximum) {
  const Spectrogram db = power_to_db(row({1.0f, 10.0f, 100.0f, 1e-3f, 0.0f}), 1.0, 1e-10, 40.0);
  // Within 4 ulps (here and below): 10·log10 of powers of ten is exact but for log10's last ulp
  // (glibc picks an FMA variant on some CPUs) and one product.
  EXPECT_FLOAT_EQ(db(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(db(0, 1), 10.0f);
  EXPECT_FLOAT_EQ(db(0, 2), 20.0f);
  EXPECT_FLOAT_EQ(db(0, 3), -20.0f);  // floor 20 − 40 = −20 … just reached
  EXPECT_FLOAT_EQ(db(0, 4), -20.0f);  // 0 → amin → −100 dB → floored
}

TEST(PowerToDb, ClampsAtAminWithoutAFloor) {
  const Spectrogram db = power_to_db(row({0.0f, 1e-12f, 1e-10f}), 1.0, 1e-10, std::nullopt);
  EXPECT_FLOAT_EQ(db(0, 0), -100.0f);
  EXPECT_FLOAT_EQ(db(0, 1), -100.0f);
  EXPECT_FLOAT_EQ(db(0, 2), -100.0f);
}

TEST(PowerToDb, MeasuresAgainstTheReference) {
  const Spectrogram db = power_to_db(row({2.0f, 20.0f}), 2.0, 1e-10, std::nullopt);
  // Tolerance: 10·(log10(p) − log10(ref)), each log within an ulp of ≤ 1.3, the difference and
  // the product one rounding each: 4 roundings at 10 · 1.3 (0 is exact only if the logs are).
  EXPECT_NEAR(db(0, 0), 0.0f, dancepro::test::rounding_bound(13, {4}));
  EXPECT_NEAR(db(0, 1), 10.0f, dancepro::test::rounding_bound(13, {4}));
}

TEST(PowerToDb, TheFloorIsTheFloat64MaxMinusTopDbRoundedToFloat32) {
  const Spectrogram db = power_to_db(row({6018.854f, 0.0f}), 1.0, 1e-10, 80.0);
  const float max = 10.0f * std::log10(6018.854f);
  EXPECT_EQ(db(0, 1), static_cast<float>(static_cast<double>(max) - 80.0));
}

TEST(AmplitudeToDb, IsTwentyLog10WithAminSquared) {
  const Spectrogram db = amplitude_to_db(row({1.0f, 10.0f, 1e-7f}), 1.0, 1e-5, std::nullopt);
  EXPECT_FLOAT_EQ(db(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(db(0, 1), 20.0f);
  EXPECT_FLOAT_EQ(db(0, 2), -100.0f);  // below amin 1e-5: 20·log10(1e-5)
}

TEST(PowerToDb, RejectsANonPositiveAminAndANegativeTopDb) {
  EXPECT_THROW(power_to_db(row({1.0f}), 1.0, 0.0), Error);
  EXPECT_THROW(power_to_db(row({1.0f}), 1.0, 1e-10, -1.0), Error);
  EXPECT_THROW(amplitude_to_db(row({1.0f}), 1.0, -1.0), Error);
}

}  // namespace
}  // namespace dancepro::audio
