#include "dancepro/audio/stft.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "dancepro/audio/real_fft.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::audio {
namespace {

int window_length(const StftOptions& o) { return o.win_length > 0 ? o.win_length : o.n_fft; }

void check_options(const StftOptions& o) {
  if (o.n_fft < 2) throw Error("stft: n_fft must be at least 2, got " + std::to_string(o.n_fft));
  if (o.hop < 1) throw Error("stft: hop must be at least 1, got " + std::to_string(o.hop));
  if (o.win_length < 0 || o.win_length > o.n_fft)
    throw Error("stft: win_length must be in 1.." + std::to_string(o.n_fft) + " (0 for n_fft), got " +
                std::to_string(o.win_length));
}

// Index into the signal for a position of the padded signal (numpy.pad semantics). `i` may lie
// outside [0, n); for Reflect the mirror repeats with period 2(n − 1), as numpy pads iteratively.
std::int64_t reflect_index(std::int64_t i, std::int64_t n) {
  if (n == 1) return 0;
  const std::int64_t period = 2 * (n - 1);
  i %= period;
  if (i < 0) i += period;
  return i < n ? i : period - i;
}

}  // namespace

std::int64_t stft_frame_count(std::int64_t n_samples, const StftOptions& options) {
  check_options(options);
  if (options.center) return 1 + n_samples / options.hop;
  return n_samples < options.n_fft ? 0 : 1 + (n_samples - options.n_fft) / options.hop;
}

std::vector<double> stft_window(const StftOptions& options) {
  check_options(options);
  const int length = window_length(options);
  std::vector<double> window(static_cast<std::size_t>(options.n_fft), 0.0);
  const int left = (options.n_fft - length) / 2;  // librosa.util.pad_center
  if (length == 1) {
    window[left] = 1.0;  // scipy's guard for M ≤ 1
    return window;
  }
  // scipy.signal.windows.general_cosine(M + 1, [0.5, 0.5]) truncated to M (periodic):
  // fac = linspace(−π, π, M + 1); w = 0.5 + 0.5·cos(fac). Same expression, same bits.
  const double step = (std::numbers::pi - -std::numbers::pi) / length;
  for (int n = 0; n < length; ++n) {
    const double fac = n * step + -std::numbers::pi;
    window[left + n] = 0.5 + 0.5 * std::cos(fac);
  }
  return window;
}

void check_stft_input(std::int64_t n_samples, const StftOptions& options) {
  check_options(options);
  if (n_samples < options.n_fft)
    throw Error("the signal has " + std::to_string(n_samples) +
                " samples, fewer than one analysis window of " + std::to_string(options.n_fft));
}

void for_each_power_frame(
    std::span<const float> samples, const StftOptions& options,
    const std::function<void(std::int64_t, std::span<const float>)>& consume) {
  check_stft_input(static_cast<std::int64_t>(samples.size()), options);
  const std::int64_t n = static_cast<std::int64_t>(samples.size());
  const int n_fft = options.n_fft;
  const std::int64_t frames = stft_frame_count(n, options);
  const std::int64_t shift = options.center ? n_fft / 2 : 0;
  const std::vector<double> window64 = stft_window(options);
  const std::vector<float> window(window64.begin(), window64.end());

  auto inside = [&](std::int64_t start) { return start >= 0 && start + n_fft <= n; };
  auto sample = [&](std::int64_t i) -> float {
    if (i >= 0 && i < n) return samples[i];
    return options.padding == Padding::Reflect ? samples[reflect_index(i, n)] : 0.0f;
  };

  // Frames t and t + 1 go through one complex FFT as z = a + i·b (real_fft.hpp): a frame's power
  // from the pair and from its own real transform differ by float32 rounding only.
  RealFftPair fft(n_fft);
  std::complex<float>* z = fft.signals().data();
  std::vector<float> power_a(static_cast<std::size_t>(fft.bins()));
  std::vector<float> power_b(static_cast<std::size_t>(fft.bins()));
  for (std::int64_t t = 0; t < frames; t += 2) {
    const bool pair = t + 1 < frames;
    const std::int64_t a = t * options.hop - shift;
    const std::int64_t b = a + options.hop;
    if (pair && inside(a) && inside(b)) {
      const float* xa = samples.data() + a;
      const float* xb = samples.data() + b;
      for (int k = 0; k < n_fft; ++k) z[k] = {window[k] * xa[k], window[k] * xb[k]};
    } else {
      for (int k = 0; k < n_fft; ++k)
        z[k] = {window[k] * sample(a + k), pair ? window[k] * sample(b + k) : 0.0f};
    }
    fft.power_spectra(power_a.data(), power_b.data());
    consume(t, power_a);
    if (pair) consume(t + 1, power_b);
  }
}

Spectrogram stft_power(std::span<const float> samples, const StftOptions& options) {
  check_stft_input(static_cast<std::int64_t>(samples.size()), options);
  Spectrogram out(options.n_fft / 2 + 1, stft_frame_count(static_cast<std::int64_t>(samples.size()), options));
  for_each_power_frame(samples, options, [&](std::int64_t t, std::span<const float> power) {
    std::copy(power.begin(), power.end(), out.col(t).data());
  });
  return out;
}

}  // namespace dancepro::audio
