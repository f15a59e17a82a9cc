#include "dancepro/audio/stft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dancepro/audio/real_fft.hpp"
#include "dancepro/io/error.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::audio {
namespace {

TEST(StftFrameCount, IsOnePlusSamplesOverHopWhenCentred) {
  const StftOptions exact{.n_fft = 2048, .hop = 735};
  EXPECT_EQ(stft_frame_count(2381400, exact), 3241);  // mBR0: golden n_frames
  EXPECT_EQ(stft_frame_count(882000, exact), 1201);
  const StftOptions official{.n_fft = 1024, .hop = 736, .padding = Padding::Reflect};
  EXPECT_EQ(stft_frame_count(2381400, official), 3236);
  EXPECT_EQ(stft_frame_count(882000, official), 1199);
}

TEST(StftFrameCount, CountsWholeWindowsWhenNotCentred) {
  const StftOptions o{.n_fft = 1024, .hop = 256, .center = false};
  EXPECT_EQ(stft_frame_count(1023, o), 0);
  EXPECT_EQ(stft_frame_count(1024, o), 1);
  EXPECT_EQ(stft_frame_count(1024 + 255, o), 1);
  EXPECT_EQ(stft_frame_count(1024 + 256, o), 2);
}

TEST(StftWindow, IsAPeriodicHannWindow) {
  const std::vector<double> w = stft_window({.n_fft = 4, .hop = 1});
  ASSERT_EQ(w.size(), 4u);
  // Within 4 ulps: 0.5 − 0.5·cos(2πn/4) with cos within an ulp of 1, 0, −1 (our compiled code,
  // the same on any x86-64 CPU but for glibc's cos, which is within an ulp).
  EXPECT_DOUBLE_EQ(w[0], 0.0);
  EXPECT_DOUBLE_EQ(w[1], 0.5);
  EXPECT_DOUBLE_EQ(w[2], 1.0);
  EXPECT_DOUBLE_EQ(w[3], 0.5);
  const std::vector<double> long_window = stft_window({.n_fft = 2048, .hop = 512});
  // Tolerance: the same formula, possibly with another rounding of the angle and of cos (≤ 1 ulp
  // each, glibc picks an FMA variant on some CPUs): 0.5 · 3 roundings at 1, plus one of the sum.
  for (int n = 0; n < 2048; ++n)
    ASSERT_NEAR(long_window[n], 0.5 - 0.5 * std::cos(2 * std::numbers::pi * n / 2048),
                dancepro::test::rounding_bound(1.0, {4}, dancepro::test::kFloat64Roundoff));
}

TEST(StftWindow, ShorterWindowsAreCentredInTheFrame) {
  const std::vector<double> w = stft_window({.n_fft = 8, .hop = 1, .win_length = 4});
  const std::vector<double> expected = {0, 0, 0, 0.5, 1, 0.5, 0, 0};
  ASSERT_EQ(w.size(), expected.size());
  // Tolerance: the 4-point Hann values 0, 0.5, 1, 0.5 within a rounding of cos at 1.
  for (std::size_t i = 0; i < w.size(); ++i)
    EXPECT_NEAR(w[i], expected[i], dancepro::test::rounding_bound(1.0, {2}, dancepro::test::kFloat64Roundoff)) << i;
}

TEST(StftPower, PutsABinCentredSineInItsBinWithHannGain) {
  // A sine of amplitude A at bin k under a Hann window of N: |X[k]| = A·N/4 (window mean 1/2,
  // half the energy at −k), the neighbours k ± 1 at half that, the rest ~0.
  const int n_fft = 1024, bin = 40;
  std::vector<float> y(8192);
  for (std::size_t i = 0; i < y.size(); ++i)
    y[i] = static_cast<float>(0.5 * std::sin(2 * std::numbers::pi * bin * static_cast<double>(i) / n_fft));
  const Spectrogram p = stft_power(y, {.n_fft = n_fft, .hop = 512});
  ASSERT_EQ(p.rows(), 513);
  const int t = 5;  // a frame inside the signal
  // Tolerance: the DFT of a bin-centred sine under the periodic Hann window is exactly A·N/4 in
  // bin k (A·N/8 beside it, 0 beyond), so only rounding remains: the frame pair's float32
  // transform, within Higham's bound at √n times the pair's norm (two such frames, each
  // ‖A·sin·w‖₂ ≤ A·√(3N/8)), and the samples' and window's rounding (u·Σ|y·w| each). A bin's
  // amplitude error δ moves its power by 2|X|δ + δ², and |X|² itself rounds by 3u·|X|².
  const double frame = 0.5 * std::sqrt(3.0 * n_fft / 8);
  const double delta = dancepro::test::fft_error_bound(n_fft, std::sqrt(n_fft) * std::sqrt(2.0) * frame) +
                       2 * dancepro::test::kFloat32Roundoff * 0.5 * n_fft / 2;
  const auto power_tolerance = [&](double amplitude) {
    return 2 * amplitude * delta + delta * delta + 3 * dancepro::test::kFloat32Roundoff * amplitude * amplitude;
  };
  EXPECT_NEAR(p(bin, t), std::pow(0.5 * n_fft / 4, 2), power_tolerance(0.5 * n_fft / 4));
  EXPECT_NEAR(p(bin + 1, t), std::pow(0.5 * n_fft / 8, 2), power_tolerance(0.5 * n_fft / 8));
  EXPECT_LT(p(bin + 5, t), power_tolerance(0.0));
}

TEST(StftPower, ReflectPaddingMirrorsTheSignalAboutItsEnds) {
  // With n_fft 8, frame 0 is y[4], y[3], y[2], y[1] | y[0..3] under reflect padding and
  // 0 0 0 0 | y[0..3] under zero padding; its DC bin is the windowed sum of that.
  const std::vector<float> y = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  const std::vector<double> w = stft_window({.n_fft = 8, .hop = 4});
  const double frame_reflect[8] = {5, 4, 3, 2, 1, 2, 3, 4};
  const double frame_zero[8] = {0, 0, 0, 0, 1, 2, 3, 4};
  double dc_reflect = 0, dc_zero = 0;
  for (int k = 0; k < 8; ++k) {
    dc_reflect += w[k] * frame_reflect[k];
    dc_zero += w[k] * frame_zero[k];
  }
  const Spectrogram reflect = stft_power(y, {.n_fft = 8, .hop = 4, .padding = Padding::Reflect});
  const Spectrogram zero = stft_power(y, {.n_fft = 8, .hop = 4, .padding = Padding::Zero});
  EXPECT_FLOAT_EQ(reflect(0, 0), static_cast<float>(dc_reflect * dc_reflect));
  EXPECT_FLOAT_EQ(zero(0, 0), static_cast<float>(dc_zero * dc_zero));
  // The last frame (t = 3, centred on y[12], past the end) mirrors y[11], y[10], …
  const double last_reflect[8] = {9, 10, 11, 12, 11, 10, 9, 8};
  double dc_last = 0;
  for (int k = 0; k < 8; ++k) dc_last += w[k] * last_reflect[k];
  EXPECT_FLOAT_EQ(reflect(0, 3), static_cast<float>(dc_last * dc_last));
}

// Each frame's power in float64 with its own real transform: the reference for the float32
// frame-pair path.
Spectrogram reference_power(const std::vector<float>& y, const StftOptions& o) {
  const std::vector<double> w = stft_window(o);
  RealFft fft(o.n_fft);
  const auto frames = stft_frame_count(static_cast<std::int64_t>(y.size()), o);
  Spectrogram out(o.n_fft / 2 + 1, frames);
  for (std::int64_t t = 0; t < frames; ++t) {
    for (int k = 0; k < o.n_fft; ++k) {
      const std::int64_t i = t * o.hop - o.n_fft / 2 + k;
      fft.signal()[k] = i >= 0 && i < static_cast<std::int64_t>(y.size()) ? w[k] * y[i] : 0.0;
    }
    fft.forward();
    for (int k = 0; k <= o.n_fft / 2; ++k) out(k, t) = static_cast<float>(std::norm(fft.spectrum()[k]));
  }
  return out;
}

TEST(StftPower, AQuietFrameBesideALoudOneKeepsItsPrecision) {
  // Frames are transformed in pairs; a pair's rounding follows its louder frame. Noise 80 dB
  // down, then a loud chord from mid-frame on: every bin within 60 dB of the spectrogram's peak
  // stays within 1e-4 of the float64 reference (the bound of the mel parity test, per bin).
  // A requirement, not a rounding bound: the float32 transform's statistical error per bin,
  // u·√(log2 2048)·‖pair‖₂ ≈ 2e-7 · 2 · 8.3 (support/float_tolerance.hpp), is 2e-5 of a bin
  // 60 dB (10^-3 in amplitude) below the chord's peak (≈ 154) in power: 5 times inside 1e-4,
  // whichever codelets FFTW picks.
  std::vector<float> y(40000);
  std::uint32_t state = 1;
  for (std::size_t i = 0; i < y.size(); ++i) {
    state = state * 1664525u + 1013904223u;
    y[i] = 1e-4f * (static_cast<float>(state >> 8) / 16777216.0f - 0.5f);
    if (i >= 20000 + 300) y[i] += 0.3f * std::sin(0.02f * static_cast<float>(i)) + 0.3f * std::sin(0.0731f * static_cast<float>(i));
  }
  const StftOptions o{.n_fft = 2048, .hop = 735};
  const Spectrogram ours = stft_power(y, o);
  const Spectrogram reference = reference_power(y, o);
  const float floor = 1e-6f * reference.maxCoeff();
  double worst = 0;
  for (Eigen::Index t = 0; t < reference.cols(); ++t)
    for (Eigen::Index k = 0; k < reference.rows(); ++k)
      if (reference(k, t) >= floor)
        worst = std::max(worst, std::abs(static_cast<double>(ours(k, t)) - reference(k, t)) / reference(k, t));
  EXPECT_LE(worst, 1e-4);
}

TEST(StftPower, VisitsEveryFrameOnceInOrder) {
  std::vector<float> y(5000, 0.25f);
  std::int64_t expected = 0;
  for_each_power_frame(y, {.n_fft = 512, .hop = 100}, [&](std::int64_t t, std::span<const float> power) {
    EXPECT_EQ(t, expected++);
    EXPECT_EQ(power.size(), 257u);
  });
  EXPECT_EQ(expected, 51);
}

TEST(StftPower, RejectsASignalShorterThanOneWindow) {
  const std::vector<float> y(2047, 0.1f);
  EXPECT_THROW(stft_power(y, {.n_fft = 2048, .hop = 735}), Error);
  EXPECT_NO_THROW(stft_power(std::vector<float>(2048, 0.1f), {.n_fft = 2048, .hop = 735}));
}

TEST(StftPower, RejectsOptionsOutOfRange) {
  const std::vector<float> y(4096, 0.1f);
  EXPECT_THROW(stft_power(y, {.n_fft = 1024, .hop = 0}), Error);
  EXPECT_THROW(stft_power(y, {.n_fft = 1, .hop = 1}), Error);
  EXPECT_THROW(stft_power(y, {.n_fft = 1024, .hop = 256, .win_length = 2048}), Error);
}

}  // namespace
}  // namespace dancepro::audio
