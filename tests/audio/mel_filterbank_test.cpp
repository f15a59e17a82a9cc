#include "dancepro/audio/mel_filterbank.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dancepro/io/error.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::audio {
namespace {

TEST(MelScale, SlaneyIsLinearTo1kHzThenLogarithmic) {
  // Within 4 ulps: one product or division below 1 kHz.
  EXPECT_DOUBLE_EQ(hz_to_mel(60), 0.9);            // librosa's docstring example
  EXPECT_DOUBLE_EQ(hz_to_mel(1000), 15.0);
  // Tolerances (float64): a log, a division by the log step and a sum, ≤ 8 roundings at 42 mels;
  // the round trip adds an exp, whose relative error is the absolute error of its argument,
  // ≤ 16 roundings relative to hz.
  EXPECT_NEAR(hz_to_mel(6400), 15.0 + 27.0, dancepro::test::rounding_bound(42, {8}, dancepro::test::kFloat64Roundoff));  // 27 mels per factor 6.4
  for (const double hz : {0.0, 110.0, 999.0, 1000.0, 4410.0, 22050.0})
    EXPECT_NEAR(mel_to_hz(hz_to_mel(hz)), hz, dancepro::test::rounding_bound(std::max(1.0, hz), {16}, dancepro::test::kFloat64Roundoff));
}

TEST(MelScale, HtkIs2595Log10OfOnePlusHzOver700) {
  EXPECT_DOUBLE_EQ(hz_to_mel(700, MelScale::Htk), 2595.0 * std::log10(2.0));  // the same two operations
  // Tolerance: log10 and 10^x round trip, ≤ 16 roundings relative to 3000 Hz (float64).
  EXPECT_NEAR(mel_to_hz(hz_to_mel(3000, MelScale::Htk), MelScale::Htk), 3000,
              dancepro::test::rounding_bound(3000, {16}, dancepro::test::kFloat64Roundoff));
}

TEST(MelFrequencies, AreEquallySpacedInMelBetweenTheLimits) {
  const std::vector<double> f = mel_frequencies(82, 0, 22050);
  ASSERT_EQ(f.size(), 82u);
  EXPECT_EQ(f.front(), 0.0);
  // Tolerances (float64): a mel point i·step, then mel_to_hz (≤ 16 roundings relative to the
  // frequency), and back (≤ 16 relative to the mel value, at most hz_to_mel(22050)).
  EXPECT_NEAR(f.back(), 22050.0, dancepro::test::rounding_bound(22050, {16}, dancepro::test::kFloat64Roundoff));
  const double step = hz_to_mel(22050) / 81;
  for (int i = 0; i < 82; ++i)
    EXPECT_NEAR(hz_to_mel(f[i]), i * step, dancepro::test::rounding_bound(hz_to_mel(22050), {32}, dancepro::test::kFloat64Roundoff)) << i;
}

TEST(MelFilterbank, SlaneyBandsHaveUnitAreaInHz) {
  // Each triangle spans f_i..f_{i+2} with height 2/(f_{i+2} − f_i): area 1. Sampled on bins of
  // sr/n_fft Hz, the sum of weights × bin width approaches 1 for bands many bins wide.
  const MelFilterbank fb = mel_filterbank(44100, 2048, {.n_mels = 80});
  const Spectrogram w = fb.dense();
  const double bin_hz = 44100.0 / 2048;
  const std::vector<double> f = mel_frequencies(82, 0, 22050);
  for (int b = 0; b < 80; ++b) {
    const double width = (f[b + 2] - f[b]) / bin_hz;  // the triangle's base, in bins
    if (width < 20) continue;                          // too few bins for a Riemann sum
    // Tolerance (sampling, not rounding): a triangle of unit area sampled on a grid is summed
    // exactly but for its three kinks, which leave at most 2 / width² (1.17 / width² over every
    // offset and peak position, checked numerically); the float32 weights add 2u.
    EXPECT_NEAR(w.row(b).cast<double>().sum() * bin_hz, 1.0, 2 / (width * width) + dancepro::test::rounding_bound(1.0, {2}))
        << "band " << b;
  }
}

TEST(MelFilterbank, UnnormalisedBandsPeakAtOneAtTheirCentre) {
  const MelFilterbank fb = mel_filterbank(44100, 2048, {.n_mels = 80, .norm = MelNorm::None});
  const Spectrogram w = fb.dense();
  for (int b = 0; b < 80; ++b) {
    EXPECT_LE(w.row(b).maxCoeff(), 1.0f);
    EXPECT_GE(w.minCoeff(), 0.0f);
  }
  EXPECT_GT(w.row(60).maxCoeff(), 0.95f);  // wide bands (≥ 40 bins) have a bin within 1/20 of their peak
}

TEST(MelFilterbank, EachBinFeedsAtMostTwoNeighbouringBands) {
  const MelFilterbank fb = mel_filterbank(44100, 1024, {.n_mels = 80});
  const Spectrogram w = fb.dense();
  for (int k = 0; k < fb.n_bins; ++k) EXPECT_LE((w.col(k).array() > 0).count(), 2) << "bin " << k;
  EXPECT_LE(fb.weights.size(), static_cast<std::size_t>(2 * fb.n_bins));
}

TEST(MelFilterbank, SparseApplyEqualsTheDenseProduct) {
  const MelFilterbank fb = mel_filterbank(22050, 512, {.n_mels = 40, .fmin = 50, .fmax = 8000});
  std::vector<float> power(257);
  for (int k = 0; k < 257; ++k) power[k] = 1.0f + static_cast<float>(k % 7);
  std::vector<float> mel(40);
  fb.apply(power.data(), mel.data());
  const Eigen::VectorXf dense = fb.dense() * Eigen::Map<const Eigen::VectorXf>(power.data(), 257);
  // Tolerance: the same positive products summed in two orders (the dense one with zeros, in
  // Eigen's lanes over all 257 bins): 2γ_257 of the band's value.
  for (int b = 0; b < 40; ++b)
    EXPECT_NEAR(mel[b], dense[b], dancepro::test::reordering_bound(std::abs(dense[b]), {257})) << b;
}

TEST(MelFilterbank, RejectsFrequenciesOutsideTheSpectrum) {
  EXPECT_THROW(mel_filterbank(44100, 2048, {.n_mels = 80, .fmax = 30000}), Error);
  EXPECT_THROW(mel_filterbank(44100, 2048, {.n_mels = 80, .fmin = 5000, .fmax = 4000}), Error);
  EXPECT_THROW(mel_filterbank(44100, 2048, {.n_mels = 0}), Error);
}

}  // namespace
}  // namespace dancepro::audio
