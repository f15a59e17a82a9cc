#include "dancepro/audio/mel_filterbank.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dancepro/io/error.hpp"

namespace dancepro::audio {
namespace {

TEST(MelScale, SlaneyIsLinearTo1kHzThenLogarithmic) {
  EXPECT_DOUBLE_EQ(hz_to_mel(60), 0.9);            // librosa's docstring example
  EXPECT_DOUBLE_EQ(hz_to_mel(1000), 15.0);
  EXPECT_NEAR(hz_to_mel(6400), 15.0 + 27.0, 1e-12);  // 27 mels per factor 6.4
  for (const double hz : {0.0, 110.0, 999.0, 1000.0, 4410.0, 22050.0})
    EXPECT_NEAR(mel_to_hz(hz_to_mel(hz)), hz, 1e-9 * std::max(1.0, hz));
}

TEST(MelScale, HtkIs2595Log10OfOnePlusHzOver700) {
  EXPECT_DOUBLE_EQ(hz_to_mel(700, MelScale::Htk), 2595.0 * std::log10(2.0));
  EXPECT_NEAR(mel_to_hz(hz_to_mel(3000, MelScale::Htk), MelScale::Htk), 3000, 1e-9);
}

TEST(MelFrequencies, AreEquallySpacedInMelBetweenTheLimits) {
  const std::vector<double> f = mel_frequencies(82, 0, 22050);
  ASSERT_EQ(f.size(), 82u);
  EXPECT_EQ(f.front(), 0.0);
  EXPECT_NEAR(f.back(), 22050.0, 1e-9);
  const double step = hz_to_mel(22050) / 81;
  for (int i = 0; i < 82; ++i) EXPECT_NEAR(hz_to_mel(f[i]), i * step, 1e-9) << i;
}

TEST(MelFilterbank, SlaneyBandsHaveUnitAreaInHz) {
  // Each triangle spans f_i..f_{i+2} with height 2/(f_{i+2} − f_i): area 1. Sampled on bins of
  // sr/n_fft Hz, the sum of weights × bin width approaches 1 for bands many bins wide.
  const MelFilterbank fb = mel_filterbank(44100, 2048, {.n_mels = 80});
  const Spectrogram w = fb.dense();
  const double bin_hz = 44100.0 / 2048;
  const std::vector<double> f = mel_frequencies(82, 0, 22050);
  for (int b = 0; b < 80; ++b) {
    if ((f[b + 2] - f[b]) / bin_hz < 20) continue;  // too few bins for a Riemann sum
    EXPECT_NEAR(w.row(b).cast<double>().sum() * bin_hz, 1.0, 0.02) << "band " << b;
  }
}

TEST(MelFilterbank, UnnormalisedBandsPeakAtOneAtTheirCentre) {
  const MelFilterbank fb = mel_filterbank(44100, 2048, {.n_mels = 80, .norm = MelNorm::None});
  const Spectrogram w = fb.dense();
  for (int b = 0; b < 80; ++b) {
    EXPECT_LE(w.row(b).maxCoeff(), 1.0f);
    EXPECT_GE(w.minCoeff(), 0.0f);
  }
  EXPECT_GT(w.row(60).maxCoeff(), 0.95f);  // wide bands have a bin near their peak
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
  for (int b = 0; b < 40; ++b) EXPECT_NEAR(mel[b], dense[b], 1e-5f * std::abs(dense[b])) << b;
}

TEST(MelFilterbank, RejectsFrequenciesOutsideTheSpectrum) {
  EXPECT_THROW(mel_filterbank(44100, 2048, {.n_mels = 80, .fmax = 30000}), Error);
  EXPECT_THROW(mel_filterbank(44100, 2048, {.n_mels = 80, .fmin = 5000, .fmax = 4000}), Error);
  EXPECT_THROW(mel_filterbank(44100, 2048, {.n_mels = 0}), Error);
}

}  // namespace
}  // namespace dancepro::audio
