#include "dancepro/pipeline/feedback.hpp"

#include <algorithm>
#include <cmath>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/resample.hpp"

namespace dancepro::pipeline {

TimingSummary summarize_feedback(std::span<const FeedbackBeat> beats, FeedbackColumn which) {
  std::optional<double> FeedbackBeat::*column = which == FeedbackColumn::Before            ? &FeedbackBeat::before_ms
                                                : which == FeedbackColumn::BeforeKinematic ? &FeedbackBeat::before_kinematic_ms
                                                                                           : &FeedbackBeat::after_ms;
  TimingSummary s;
  double sum = 0;
  int within = 0;
  for (const FeedbackBeat& b : beats) {
    const std::optional<double>& value = b.*column;
    if (!value) continue;
    ++s.beats;
    sum += std::abs(*value);
    within += std::abs(*value) <= kToleranceMs ? 1 : 0;
  }
  if (s.beats > 0) {
    s.mean_abs_ms = sum / s.beats;
    s.within_50ms = static_cast<double>(within) / s.beats;
  }
  return s;
}

namespace {

// Linear interpolation of `values` at fractional index `s`, clamped to its ends.
double value_at(std::span<const double> values, double s) {
  const double last = static_cast<double>(values.size() - 1);
  s = std::clamp(s, 0.0, last);
  const auto a = static_cast<std::size_t>(std::floor(s + 1e-9));
  const std::size_t b = std::min(a + 1, values.size() - 1);
  const double w = std::max(0.0, s - static_cast<double>(a));
  return w < 1e-9 ? values[a] : (1 - w) * values[a] + w * values[b];
}

}  // namespace

std::vector<Passage> worst_passages(std::span<const FeedbackBeat> beats) {
  std::vector<Passage> runs;
  const auto off = [&](std::size_t i) { return beats[i].before_ms && std::abs(*beats[i].before_ms) > kToleranceMs; };
  for (std::size_t i = 0; i < beats.size();) {
    if (!off(i)) {
      ++i;
      continue;
    }
    std::size_t end = i;
    double sum = 0;
    while (end < beats.size() && off(end)) sum += std::abs(*beats[end++].before_ms);
    const auto count = static_cast<int>(end - i);
    if (count >= kPassageMinBeats)
      runs.push_back({static_cast<int>(i), count, beats[i].time_s, beats[end - 1].time_s, sum / count});
    i = end;
  }
  // Worst first; among equals the earlier.
  std::stable_sort(runs.begin(), runs.end(), [](const Passage& a, const Passage& b) { return a.mean_abs_ms > b.mean_abs_ms; });
  if (runs.size() > static_cast<std::size_t>(kMaxPassages)) runs.resize(kMaxPassages);
  return runs;
}

std::vector<int> beat_intervals(std::span<const int> music_beats, int frames) {
  std::vector<int> bounds;
  for (const int b : music_beats)
    if (b >= 0 && b < frames && (bounds.empty() || b > bounds.back())) bounds.push_back(b);
  if (bounds.size() < 2) return {0, frames};
  return bounds;
}

std::vector<double> matched_from_alignment(std::span<const double> alignment, double fps, int frames) {
  if (alignment.empty()) throw Error("feedback: the alignment is empty");
  const double step = motion::resample_step(fps, kNetworkFps);
  std::vector<double> matched(static_cast<std::size_t>(std::max(frames, 0)));
  for (std::size_t j = 0; j < matched.size(); ++j)
    matched[j] = value_at(alignment, static_cast<double>(j) * step) / step;
  return matched;
}

std::vector<BeatTiming> track_beat_timing(std::span<const int> music_beats, std::span<const double> matched,
                                          const CanonicalTrack& input, const CanonicalTrack& output) {
  std::vector<int> inside;
  for (const int b : music_beats)
    if (b >= 0 && static_cast<std::size_t>(b) < matched.size()) inside.push_back(b);
  return beat_timing(inside, matched, kinematic_beats(track_at_rate(input, kNetworkFps)),
                     kinematic_beats(track_at_rate(output, kNetworkFps)), kNetworkFps);
}

DanceFeedback dance_feedback(const FeedbackInputs& inputs) {
  if (inputs.input.frames < 1 || inputs.output.frames < 1) throw Error("feedback: a dance without frames");
  DanceFeedback feedback;
  feedback.duration_s = inputs.duration_s;
  for (const BeatTiming& t : inputs.beats) {
    FeedbackBeat beat;
    beat.frame = static_cast<int>(std::lround(t.time_s * kNetworkFps));
    beat.time_s = t.time_s;
    if (inputs.path_timing) beat.before_ms = t.path_ms;
    beat.before_kinematic_ms = t.before_ms;
    beat.after_ms = t.after_ms;
    feedback.beats.push_back(beat);
  }
  feedback.before = summarize_feedback(feedback.beats, FeedbackColumn::Before);
  feedback.before_kinematic = summarize_feedback(feedback.beats, FeedbackColumn::BeforeKinematic);
  feedback.after = summarize_feedback(feedback.beats, FeedbackColumn::After);
  feedback.worst_passages = worst_passages(feedback.beats);

  // The amplitude on the music's timeline: the output at music frame j against the input at the
  // frame it performs there, m̂(j).
  const CanonicalTrack input = track_at_rate(inputs.input, kNetworkFps);
  const CanonicalTrack output = track_at_rate(inputs.output, kNetworkFps);
  const int frames = std::min(static_cast<int>(inputs.matched.size()), output.frames);
  if (frames < 1) throw Error("feedback: no aligned frame");
  CanonicalTrack performed = track_at_frames(input, inputs.matched.first(static_cast<std::size_t>(frames)));
  CanonicalTrack enhanced = output;
  enhanced.frames = frames;
  enhanced.positions.resize(static_cast<std::size_t>(frames) * motion::kCanonicalJointCount);
  feedback.limbs = limb_amplitudes(performed, enhanced, beat_intervals(inputs.music_beats, frames),
                                   kStillFraction * leg_length(input));
  return feedback;
}

DanceFeedback dance_feedback(const EnhanceResult& result, const motion::Motion& input, const motion::Motion& output,
                             bool path_timing) {
  const CanonicalTrack in = canonical_track(input, result.rig.canonical);
  const CanonicalTrack out = canonical_track(output, result.rig.canonical);
  return dance_feedback(FeedbackInputs{.music_beats = result.music_beats,
                                       .matched = result.matched,
                                       .beats = result.beats,
                                       .input = in,
                                       .output = out,
                                       .duration_s = result.dance_seconds,
                                       .path_timing = path_timing});
}

DanceFeedback dance_feedback(const EnhanceResult& result, const motion::BvhFile& input, bool path_timing) {
  return dance_feedback(result, motion::to_rig_motion(result.rig, motion::motion_from_bvh(input)),
                        motion::to_rig_motion(result.rig, motion::motion_from_bvh(result.bvh)), path_timing);
}

}  // namespace dancepro::pipeline
