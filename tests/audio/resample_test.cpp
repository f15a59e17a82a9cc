#include "dancepro/audio/resample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dancepro/io/error.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::audio {
namespace {

std::vector<float> sine(double hz, double rate, std::size_t n) {
  std::vector<float> out(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = static_cast<float>(0.5 * std::sin(2 * std::numbers::pi * hz * static_cast<double>(i) / rate));
  return out;
}

#define DANCEPRO_REQUIRE_RESAMPLER()                                                  \
  do {                                                                                \
    if (!have_resampler()) GTEST_SKIP() << "built with DANCEPRO_WITH_SOXR=OFF";       \
  } while (0)

TEST(Resample, GivesCeilOfTheRatioSamples) {
  DANCEPRO_REQUIRE_RESAMPLER();
  EXPECT_EQ(resample(sine(440, 48000, 48001), 48000, 44100).size(), 44101u);  // ceil(44100.91875)
  EXPECT_EQ(resample(sine(440, 22050, 1000), 22050, 44100).size(), 2000u);
}

TEST(Resample, KeepsASineAtItsFrequencyAndAmplitude) {
  DANCEPRO_REQUIRE_RESAMPLER();
  // 1 kHz at 48 kHz to 44.1 kHz: away from the ends, the output is the same sine sampled at
  // 44.1 kHz, to within soxr's HQ specification, not a rounding bound: 20-bit precision (2^-20
  // of full scale) and ≤ 0.01 dB passband ripple (a factor 10^(0.01/20): 5.8e-4 of the 0.5
  // amplitude), with float32 samples (u · 0.5). soxr picks SIMD kernels by CPU; the bound holds
  // for any of them.
  const std::vector<float> out = resample(sine(1000, 48000, 48000), 48000, 44100);
  const std::vector<float> expected = sine(1000, 44100, out.size());
  double worst = 0;
  for (std::size_t i = 2000; i + 2000 < out.size(); ++i)
    worst = std::max(worst, static_cast<double>(std::abs(out[i] - expected[i])));
  EXPECT_LT(worst, 0.5 * (std::pow(10.0, 0.01 / 20) - 1) + 0x1p-20 + dancepro::test::rounding_bound(0.5, {2}));
}

TEST(Resample, ConvertsAudioAndItsRate) {
  DANCEPRO_REQUIRE_RESAMPLER();
  const Audio audio{sine(440, 32000, 32000), 32000};
  const Audio out = resample(audio, 44100);
  EXPECT_EQ(out.sample_rate, 44100);
  EXPECT_EQ(out.samples.size(), 44100u);
}

TEST(Resample, SameRateIsACopyInEveryBuild) {
  const std::vector<float> in = sine(440, 44100, 100);
  EXPECT_EQ(resample(in, 44100, 44100), in);
}

TEST(Resample, RejectsNonPositiveRates) {
  const std::vector<float> in = sine(440, 44100, 100);
  EXPECT_THROW(resample(in, 0, 44100), Error);
  EXPECT_THROW(resample(in, 44100, -1), Error);
}

TEST(Resample, SaysWhetherThisBuildCanResample) {
#ifdef DANCEPRO_WITH_SOXR
  EXPECT_TRUE(have_resampler());
#else
  EXPECT_FALSE(have_resampler());
  try {
    resample(sine(440, 48000, 100), 48000, 44100);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no resampler"), std::string::npos);
  }
#endif
}

}  // namespace
}  // namespace dancepro::audio
