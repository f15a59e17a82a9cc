#include "dancepro/audio/beat_track.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "dancepro/audio/numpy_sum.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::audio {
namespace {

// __normalize_onsets: onset / (std(onset, ddof=1) + tiny), all float32.
std::vector<double> normalized_onsets(std::span<const float> onset) {
  const float norm = numpy_std(onset, 1) + std::numeric_limits<float>::min();
  std::vector<double> out(onset.size());
  for (std::size_t i = 0; i < onset.size(); ++i) out[i] = onset[i] / norm;
  return out;
}

// __beat_local_score, static tempo: a "same" convolution with a Gaussian of 2·period + 1 taps,
// in float64, summing taps in ascending order. librosa's bounds leave out onset[0].
std::vector<double> local_score(const std::vector<double>& onset, double period) {
  const auto n = static_cast<std::int64_t>(onset.size());
  const auto taps = static_cast<std::int64_t>(2 * period + 1);
  std::vector<double> window(static_cast<std::size_t>(taps));
  for (std::int64_t k = 0; k < taps; ++k) {
    const double x = (-period + static_cast<double>(k)) * 32.0 / period;
    window[k] = std::exp(-0.5 * (x * x));
  }
  const std::int64_t half = taps / 2;
  std::vector<double> score(onset.size(), 0.0);
  for (std::int64_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::int64_t k = std::max<std::int64_t>(0, i + half - n + 1); k < std::min(i + half, taps); ++k)
      sum += window[k] * onset[i + half - k];
    score[i] = sum;
  }
  return score;
}

struct DpResult {
  std::vector<std::int64_t> backlink;
  std::vector<double> cumscore;
};

// __beat_track_dp, static tempo.
DpResult beat_dp(const std::vector<double>& local, double period, double tightness) {
  const auto n = static_cast<std::int64_t>(local.size());
  const double threshold = 0.01 * *std::max_element(local.begin(), local.end());
  // Predecessors lie d = i − p frames back, d from round(period/2) to 2·period; the penalty
  // depends on d only, so it is tabulated once (same expression, same values as per step).
  const auto nearest = static_cast<std::int64_t>(std::nearbyint(period / 2));
  const auto farthest = static_cast<std::int64_t>(2 * period);
  std::vector<double> penalty(static_cast<std::size_t>(farthest + 1), 0.0);
  for (std::int64_t d = nearest; d <= farthest; ++d) {
    const double x = std::log(static_cast<double>(d)) - std::log(period);
    penalty[d] = tightness * (x * x);
  }

  DpResult dp{std::vector<std::int64_t>(local.size(), -1), std::vector<double>(local.size(), 0.0)};
  bool first_beat = true;
  for (std::int64_t i = 0; i < n; ++i) {
    double best = -std::numeric_limits<double>::infinity();
    std::int64_t best_at = -1;
    for (std::int64_t p = i - nearest; p > i - farthest - 1; --p) {
      if (p < 0) break;
      const double score = dp.cumscore[p] - penalty[i - p];
      if (score > best) {  // strict: on ties the nearest predecessor stays
        best = score;
        best_at = p;
      }
    }
    dp.cumscore[i] = best_at >= 0 ? local[i] + best : local[i];
    if (first_beat && local[i] < threshold) {
      dp.backlink[i] = -1;
    } else {
      dp.backlink[i] = best_at;
      first_beat = false;
    }
  }
  return dp;
}

// __last_beat: the last local maximum of cumscore (x[i] > x[i−1], x[i] ≥ x[i+1], edges
// repeated) that reaches half the median of all local maxima.
std::int64_t last_beat(const std::vector<double>& cumscore) {
  const auto n = static_cast<std::int64_t>(cumscore.size());
  auto is_peak = [&](std::int64_t i) {
    const double before = cumscore[std::max<std::int64_t>(i - 1, 0)];
    const double after = cumscore[std::min(i + 1, n - 1)];
    return cumscore[i] > before && cumscore[i] >= after;
  };
  std::vector<double> peaks;
  for (std::int64_t i = 0; i < n; ++i)
    if (is_peak(i)) peaks.push_back(cumscore[i]);
  if (peaks.empty()) return n - 1;
  std::sort(peaks.begin(), peaks.end());
  const std::size_t m = peaks.size();
  const double median = m % 2 ? peaks[m / 2] : (0.0 + peaks[m / 2 - 1] + peaks[m / 2]) / 2.0;
  const double threshold = 0.5 * median;
  for (std::int64_t i = n - 1; i >= 0; --i)
    if (is_peak(i) && cumscore[i] >= threshold) return i;
  return n - 1;
}

// __trim_beats (0.10.2): the threshold is half the RMS of np.convolve(local[beats], hann(5))
// sliced [2 : len(local) + 2] — which, local being longer than the beats, keeps the "same" part
// plus two tail values. Frames from each end are unmarked while their local score is at or below
// it.
void trim_beats(const std::vector<double>& local, std::vector<bool>& is_beat, bool trim) {
  const auto n = static_cast<std::int64_t>(local.size());
  double threshold = 0.0;
  if (trim) {
    std::vector<double> beat_scores;
    for (std::int64_t i = 0; i < n; ++i)
      if (is_beat[i]) beat_scores.push_back(local[i]);
    const auto m = static_cast<std::int64_t>(beat_scores.size());
    const double hann5[5] = {0.0, 0.5, 1.0, 0.5, 0.0};  // np.hanning(5)
    const std::int64_t full = m + 4;                     // np.convolve, mode "full"
    const std::int64_t end = std::min(full, n + 2);
    double sum_squares = 0.0;
    for (std::int64_t k = 2; k < end; ++k) {
      double v = 0.0;
      for (std::int64_t j = std::max<std::int64_t>(0, k - 4); j <= std::min(k, m - 1); ++j)
        v += beat_scores[j] * hann5[k - j];
      sum_squares += v * v;
    }
    threshold = end > 2 ? 0.5 * std::sqrt(sum_squares / static_cast<double>(end - 2)) : 0.0;
  }
  for (std::int64_t i = 0; i < n && local[i] <= threshold; ++i) is_beat[i] = false;
  for (std::int64_t i = n - 1; i >= 0 && local[i] <= threshold; --i) is_beat[i] = false;
}

}  // namespace

BeatTrack beat_track(std::span<const float> onset, double sample_rate, int hop,
                     const BeatOptions& options) {
  if (!(options.tightness > 0))
    throw Error("beat_track: tightness must be positive, got " + std::to_string(options.tightness));
  if (!(sample_rate > 0) || hop < 1) throw Error("beat_track: sample rate and hop must be positive");
  BeatTrack result;
  if (std::none_of(onset.begin(), onset.end(), [](float v) { return v != 0.0f; })) return result;

  const double bpm = options.bpm ? *options.bpm : estimate_tempo(onset, sample_rate, hop, options.tempo);
  if (!(bpm > 0) || !std::isfinite(bpm))
    throw Error("beat_track: the tempo must be positive and finite, got " + std::to_string(bpm));
  result.tempo_bpm = bpm;
  const double frame_rate = sample_rate / hop;
  const double period = std::nearbyint(frame_rate * 60.0 / bpm);  // np.round: half to even
  if (period < 2)  // below 2 frames the nearest predecessor would be the frame itself
    throw Error("beat_track: " + std::to_string(bpm) + " bpm gives a beat period under 2 frames");

  // librosa's numba kernels have float32 and float64 loops; numpy's dispatch picks the float64
  // ones because the beat period (from the float64 tempo) is float64, so the float32 normalised
  // envelope is widened and the local score and DP run in float64 — except tightness, which both
  // loops declare float32. (The goldens' beats are reproduced exactly this way.)
  const std::vector<double> local = local_score(normalized_onsets(onset), period);
  const double tightness = static_cast<float>(options.tightness);
  const DpResult dp = beat_dp(local, period, tightness);

  std::vector<bool> is_beat(onset.size(), false);
  for (std::int64_t i = last_beat(dp.cumscore); i >= 0; i = dp.backlink[i]) is_beat[i] = true;
  trim_beats(local, is_beat, options.trim);
  for (std::size_t i = 0; i < is_beat.size(); ++i)
    if (is_beat[i]) result.beat_frames.push_back(static_cast<std::int64_t>(i));
  return result;
}

}  // namespace dancepro::audio
