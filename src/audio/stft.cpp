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
  const std::vector<double> window = stft_window(options);

  RealFft fft(n_fft);
  const std::span<double> frame = fft.signal();
  const std::span<const std::complex<double>> spectrum = fft.spectrum();
  std::vector<float> power(static_cast<std::size_t>(fft.bins()));

  for (std::int64_t t = 0; t < frames; ++t) {
    const std::int64_t start = t * options.hop - shift;
    if (start >= 0 && start + n_fft <= n) {
      // float32 sample × float64 window, as numpy broadcasts `fft_window * y_frames`.
      const float* x = samples.data() + start;
      for (int k = 0; k < n_fft; ++k) frame[k] = window[k] * x[k];
    } else {
      for (int k = 0; k < n_fft; ++k) {
        const std::int64_t i = start + k;
        double value = 0.0;
        if (i >= 0 && i < n) value = samples[i];
        else if (options.padding == Padding::Reflect) value = samples[reflect_index(i, n)];
        frame[k] = window[k] * value;
      }
    }
    fft.forward();
    // librosa keeps the STFT as complex64 and squares np.abs of it in float32; squaring the
    // float64 coefficients and rounding once differs from that by at most a few float32 ulps.
    for (std::size_t k = 0; k < power.size(); ++k)
      power[k] = static_cast<float>(std::norm(spectrum[k]));
    consume(t, power);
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
