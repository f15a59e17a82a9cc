#include "dancepro/audio/real_fft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <limits>
#include <numbers>
#include <utility>
#include <thread>
#include <vector>

namespace dancepro::audio {
namespace {

TEST(RealFft, TransformsACosineIntoTwoConjugateBins) {
  RealFft fft(64);
  for (int n = 0; n < 64; ++n) fft.signal()[n] = std::cos(2 * std::numbers::pi * 5 * n / 64.0);
  fft.forward();
  ASSERT_EQ(fft.spectrum().size(), 33u);
  for (int k = 0; k < 33; ++k) {
    const double expected = k == 5 ? 32.0 : 0.0;  // N/2 in bin 5, the other half in bin 59
    EXPECT_NEAR(fft.spectrum()[k].real(), expected, 1e-12) << "bin " << k;
    EXPECT_NEAR(fft.spectrum()[k].imag(), 0.0, 1e-12) << "bin " << k;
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
  for (int n = 0; n < 960; ++n) ASSERT_NEAR(fft.signal()[n], 960 * x[n], 1e-9 * 960 * 100) << n;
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
  // Amplitudes within float32 rounding: a few ulps of the bin, plus a few ulps of the louder
  // signal's peak (the pair shares one transform, so its rounding follows the louder signal).
  const double peak = std::sqrt(*std::max_element(expected_a.begin(), expected_a.end()));
  const double ulp = std::numeric_limits<float>::epsilon();
  for (int k = 0; k <= n / 2; ++k) {
    for (const auto& [ours, theirs] : {std::pair{power_a[k], expected_a[k]}, std::pair{power_b[k], expected_b[k]}})
      ASSERT_NEAR(std::sqrt(ours), std::sqrt(theirs), 8 * ulp * (std::sqrt(theirs) + peak)) << "bin " << k;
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
  for (int t = 0; t < 8; ++t) EXPECT_EQ(peaks[t], 512 + 16 * (t % 2));
}

}  // namespace
}  // namespace dancepro::audio
