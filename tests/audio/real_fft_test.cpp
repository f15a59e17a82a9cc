#include "dancepro/audio/real_fft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <limits>
#include <numbers>
#include <utility>
#include <thread>
#include <vector>

#include "support/float_tolerance.hpp"

namespace dancepro::audio {
namespace {

TEST(RealFft, TransformsACosineIntoTwoConjugateBins) {
  RealFft fft(64);
  for (int n = 0; n < 64; ++n) fft.signal()[n] = std::cos(2 * std::numbers::pi * 5 * n / 64.0);
  fft.forward();
  ASSERT_EQ(fft.spectrum().size(), 33u);
  for (int k = 0; k < 33; ++k) {
    const double expected = k == 5 ? 32.0 : 0.0;  // N/2 in bin 5, the other half in bin 59
    // Tolerance: Higham's float64 FFT bound at ‖y‖₂ = √64 · ‖x‖₂ = 8 · √32 (the cosines are
    // within u of exact; FFTW's codelets, picked per CPU, only reorder the same bound).
    const double tolerance = dancepro::test::fft_error_bound(64, 8 * std::sqrt(32.0), dancepro::test::kFloat64Roundoff);
    EXPECT_NEAR(fft.spectrum()[k].real(), expected, tolerance) << "bin " << k;
    EXPECT_NEAR(fft.spectrum()[k].imag(), 0.0, tolerance) << "bin " << k;
  }
}

TEST(RealFft, InverseOfForwardIsSizeTimesTheSignal) {
  RealFft fft(960);
  std::vector<double> x(960);
  for (int n = 0; n < 960; ++n) x[n] = std::sin(0.37 * n) + 0.1 * n;
  std::copy(x.begin(), x.end(), fft.signal().begin());
  fft.forward();
  EXPECT_EQ(fft.signal()[17], x[17]);  // forward keeps its input
  fft.inverse();
  // Tolerance: two float64 transforms of 960 (⌈log2⌉ = 10 stages), each within Higham's bound
  // of its output's norm: ‖y‖₂ = √960·‖x‖₂ forward, √960·‖y‖₂ = 960·‖x‖₂ inverse.
  double norm = 0;
  for (const double v : x) norm += v * v;
  norm = std::sqrt(norm);
  const double tolerance = std::sqrt(960.0) * dancepro::test::fft_error_bound(960, std::sqrt(960.0) * norm, dancepro::test::kFloat64Roundoff) +
                           dancepro::test::fft_error_bound(960, 960 * norm, dancepro::test::kFloat64Roundoff);
  for (int n = 0; n < 960; ++n) ASSERT_NEAR(fft.signal()[n], 960 * x[n], tolerance) << n;
}

TEST(RealFftPair, GivesThePowerSpectraOfBothSignals) {
  const int n = 256;
  RealFftPair pair(n);
  RealFft single(n);
  std::vector<double> a(n), b(n);
  for (int i = 0; i < n; ++i) {
    a[i] = std::sin(0.3 * i) + 0.25 * std::cos(1.7 * i);
    b[i] = 0.001 * std::cos(0.05 * i * i);  // 60 dB quieter than a
    pair.signals()[i] = {static_cast<float>(a[i]), static_cast<float>(b[i])};
  }
  std::vector<float> power_a(n / 2 + 1), power_b(n / 2 + 1);
  pair.power_spectra(power_a.data(), power_b.data());
  auto reference = [&](const std::vector<double>& signal) {
    std::copy(signal.begin(), signal.end(), single.signal().begin());
    single.forward();
    std::vector<double> power;
    for (const auto& c : single.spectrum()) power.push_back(std::norm(c));
    return power;
  };
  const std::vector<double> expected_a = reference(a), expected_b = reference(b);
  // Tolerance on the amplitudes: the pair is one float32 complex transform of z = a + ib, within
  // Higham's bound at ‖Z‖₂ = √n·‖z‖₂ (so its rounding follows the louder signal), plus the
  // inputs' rounding to float32 (u·Σ|z|, ≤ u·√n·‖z‖₂), the split into two spectra (u of the
  // bin) and the power and its root (2u of the bin).
  double norm = 0;
  for (int i = 0; i < n; ++i) norm += a[i] * a[i] + b[i] * b[i];
  norm = std::sqrt(norm);
  const double shared = dancepro::test::fft_error_bound(n, std::sqrt(n) * norm) + dancepro::test::kFloat32Roundoff * std::sqrt(n) * norm;
  for (int k = 0; k <= n / 2; ++k) {
    for (const auto& [ours, theirs] : {std::pair{power_a[k], expected_a[k]}, std::pair{power_b[k], expected_b[k]}})
      ASSERT_NEAR(std::sqrt(ours), std::sqrt(theirs), shared + 3 * dancepro::test::kFloat32Roundoff * std::sqrt(theirs)) << "bin " << k;
  }
}

TEST(RealFft, InstancesOnManyThreadsShareOnePlanSafely) {
  std::vector<double> peaks(8);
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([t, &peaks] {
      RealFft fft(512 + 16 * (t % 2));  // two sizes, planned concurrently
      for (int n = 0; n < fft.size(); ++n) fft.signal()[n] = 1.0;
      fft.forward();
      peaks[t] = fft.spectrum()[0].real();
    });
  for (auto& thread : threads) thread.join();
  // Exact on any CPU: bin 0 of ones sums ones, exact in any order.
  for (int t = 0; t < 8; ++t) EXPECT_EQ(peaks[t], 512 + 16 * (t % 2));
}

}  // namespace
}  // namespace dancepro::audio
