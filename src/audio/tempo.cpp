#include "dancepro/audio/tempo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "dancepro/audio/real_fft.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::audio {
namespace {

// The onset envelope padded by window/2 on each side with numpy's "linear_ramp" to 0: the ramps
// are numpy.linspace(0, edge, window/2, endpoint=False) in float64, rounded to float32, the right
// one reversed so that it falls away from the signal.
std::vector<float> ramp_padded(std::span<const float> onset, int half) {
  const std::size_t n = onset.size();
  std::vector<float> padded(n + 2 * static_cast<std::size_t>(half));
  const double left_step = static_cast<double>(onset.front()) / half;
  const double right_step = static_cast<double>(onset.back()) / half;
  for (int i = 0; i < half; ++i) {
    padded[i] = static_cast<float>(i * left_step);
    padded[n + half + i] = static_cast<float>((half - 1 - i) * right_step);
  }
  std::copy(onset.begin(), onset.end(), padded.begin() + half);
  return padded;
}

}  // namespace

int tempogram_window(double sample_rate, int hop, const TempoOptions& options) {
  const auto samples = static_cast<std::int64_t>(options.ac_size * sample_rate);  // astype(int)
  return static_cast<int>(samples / hop);
}

std::vector<double> mean_tempogram(std::span<const float> onset, int window) {
  if (window < 1) throw Error("tempogram: the autocorrelation window must be at least 1 frame");
  if (onset.empty()) throw Error("tempogram: the onset envelope is empty");
  const std::size_t n = onset.size();
  const std::vector<float> padded = ramp_padded(onset, window / 2);

  // Periodic Hann window of `window` points, scipy's expression.
  std::vector<double> hann(static_cast<std::size_t>(window), 1.0);
  if (window > 1) {
    const double step = (std::numbers::pi - -std::numbers::pi) / window;
    for (int k = 0; k < window; ++k) hann[k] = 0.5 + 0.5 * std::cos(k * step + -std::numbers::pi);
  }

  // Linear autocorrelation by FFT: any length ≥ 2·window − 1 avoids wrap-around; an even one is
  // faster than librosa's 2·window − 1 and gives the same lags up to rounding.
  RealFft fft(2 * window);
  const std::span<double> x = fft.signal();
  const std::span<std::complex<double>> spectrum = fft.spectrum();
  std::vector<double> sum(static_cast<std::size_t>(window), 0.0);
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < window; ++k) x[k] = padded[t + k] * hann[k];
    std::fill(x.begin() + window, x.end(), 0.0);
    fft.forward();
    for (auto& c : spectrum) c = std::norm(c);
    fft.inverse();
    // librosa.util.normalize(norm=inf) over lags; columns whose peak is below the smallest
    // normal double are left as they are.
    double peak = 0.0;
    for (int l = 0; l < window; ++l) peak = std::max(peak, std::abs(x[l]));
    const double scale = peak < std::numeric_limits<double>::min() ? 1.0 : peak;
    for (int l = 0; l < window; ++l) sum[l] += x[l] / scale;
  }
  for (double& v : sum) v /= static_cast<double>(n);
  return sum;
}

double estimate_tempo(std::span<const float> onset, double sample_rate, int hop,
                      const TempoOptions& options) {
  if (!(options.start_bpm > 0) || !(options.std_bpm > 0) || !(options.ac_size > 0))
    throw Error("tempo: start_bpm, std_bpm and ac_size must be positive");
  if (!(sample_rate > 0) || hop < 1) throw Error("tempo: sample rate and hop must be positive");
  const int window = tempogram_window(sample_rate, hop, options);
  const std::vector<double> tempogram = mean_tempogram(onset, window);

  // bpm(lag) = 60·sr/(hop·lag) (librosa.tempo_frequencies); lag 0 is infinitely fast.
  const double inf = std::numeric_limits<double>::infinity();
  auto bpm_of = [&](int lag) { return lag == 0 ? inf : 60.0 * sample_rate / (hop * static_cast<double>(lag)); };
  // Lags below the first one under max_tempo are excluded (np.argmax(bpms < max_tempo)).
  int first_allowed = 0;
  if (options.max_tempo > 0) {
    while (first_allowed < window && !(bpm_of(first_allowed) < options.max_tempo)) ++first_allowed;
    if (first_allowed == window) first_allowed = 0;
  }
  int best = 0;
  double best_score = -inf;
  for (int lag = 0; lag < window; ++lag) {
    const double octaves = (std::log2(bpm_of(lag)) - std::log2(options.start_bpm)) / options.std_bpm;
    const double log_prior = lag < first_allowed ? -inf : -0.5 * (octaves * octaves);
    const double score = std::log1p(1e6 * tempogram[lag]) + log_prior;
    if (score > best_score) {  // np.argmax: the first maximum
      best_score = score;
      best = lag;
    }
  }
  return bpm_of(best);
}

}  // namespace dancepro::audio
