#include "dancepro/pipeline/beat_timing.hpp"

#include <algorithm>
#include <cmath>

#include "dancepro/io/error.hpp"

namespace dancepro::pipeline {
namespace {

// The kinematic beat nearest `beat` within `window` frames, as an offset in frames.
std::optional<double> nearest_offset(std::span<const int> kinematic, int beat, double window) {
  std::optional<double> best;
  for (const int k : kinematic) {
    const double offset = k - beat;
    if (std::abs(offset) <= window && (!best || std::abs(offset) < std::abs(*best))) best = offset;
  }
  return best;
}

}  // namespace

std::vector<BeatTiming> beat_timing(std::span<const int> music_beats, std::span<const double> matched,
                                    std::span<const int> kinematic_before, std::span<const int> kinematic_after,
                                    double fps) {
  if (!(fps > 0)) throw Error("beat timing: the frame rate must be positive");
  double window = 0.25 * fps;
  if (music_beats.size() >= 2) {
    std::vector<double> spacing;
    for (std::size_t i = 1; i < music_beats.size(); ++i) spacing.push_back(music_beats[i] - music_beats[i - 1]);
    std::nth_element(spacing.begin(), spacing.begin() + static_cast<std::ptrdiff_t>(spacing.size() / 2), spacing.end());
    window = 0.5 * spacing[spacing.size() / 2];
  }
  const double ms_per_frame = 1000 / fps;
  std::vector<BeatTiming> out;
  for (const int beat : music_beats) {
    if (beat < 0 || static_cast<std::size_t>(beat) >= matched.size())
      throw Error("beat timing: beat frame " + std::to_string(beat) + " is outside the " +
                  std::to_string(matched.size()) + " aligned frames");
    BeatTiming t;
    t.time_s = beat / fps;
    t.path_ms = (matched[static_cast<std::size_t>(beat)] - beat) * ms_per_frame;
    if (const auto b = nearest_offset(kinematic_before, beat, window)) t.before_ms = *b * ms_per_frame;
    if (const auto a = nearest_offset(kinematic_after, beat, window)) t.after_ms = *a * ms_per_frame;
    out.push_back(t);
  }
  return out;
}

TimingSummary summarize_timing(std::span<const BeatTiming> beats, TimingColumn column) {
  TimingSummary s;
  double sum = 0;
  int within = 0;
  for (const BeatTiming& b : beats) {
    const std::optional<double> value = column == TimingColumn::Path     ? std::optional<double>(b.path_ms)
                                        : column == TimingColumn::Before ? b.before_ms
                                                                         : b.after_ms;
    if (!value) continue;
    ++s.beats;
    sum += std::abs(*value);
    within += std::abs(*value) <= 50 ? 1 : 0;
  }
  if (s.beats > 0) {
    s.mean_abs_ms = sum / s.beats;
    s.within_50ms = static_cast<double>(within) / s.beats;
  }
  return s;
}

}  // namespace dancepro::pipeline
