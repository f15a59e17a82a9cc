// Feedback for the dancer (`enhance --feedback`, `eval --feedback`; docs/feedback.md): per beat of
// the song how early or late the dance was before enhancement and after it, a summary, the
// passages that were furthest off, and per limb how much larger the enhanced movement is than
// the dancer's own (limb_amplitude.hpp).
//
// Timing, in milliseconds, + = late, − = early, per music beat b (a 60-fps frame):
//  * before (the file's `offset_ms_before`): from the alignment path, (m̂(b) − b) · 1000 / 60 —
//    the input frame that performs the beat's music frame, minus the beat: what the alignment
//    corrects (beat_timing.hpp's path_ms). None in --mode spatial, which has no path.
//  * before, kinematic (`offset_ms_before_kinematic`): the input's nearest kinematic beat (a
//    minimum of its joint speed) within half a beat, minus the beat; none where there is none.
//  * after (`offset_ms_after`): the same for the output's kinematic beats.
// The output has no path of its own (it is the music's timeline), so the "after" column is the
// kinematic one; the kinematic "before" is kept beside it for a like-for-like comparison.
// Worst passages: maximal runs of at least kPassageMinBeats consecutive beats whose |before| is
// over kToleranceMs, the worst kMaxPassages by mean |before|, from the first beat's time to the
// last's.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/motion.hpp"
#include "dancepro/pipeline/beat_timing.hpp"
#include "dancepro/pipeline/canonical_track.hpp"
#include "dancepro/pipeline/enhance.hpp"
#include "dancepro/pipeline/limb_amplitude.hpp"

namespace dancepro::pipeline {

inline constexpr double kToleranceMs = 50;  // "on the beat": within ±50 ms (3 frames at 60 fps)
inline constexpr int kPassageMinBeats = 2;  // one beat off is a slip, two in a row a passage
inline constexpr int kMaxPassages = 3;
// A limb whose input extent over a beat is below 1 % of the leg length (≈ 8 mm on an adult) is
// held still there: a ratio over such a movement would be noise.
inline constexpr double kStillFraction = 0.01;

struct FeedbackBeat {
  int frame = 0;                              // 60-fps music frame from the dance's start
  double time_s = 0;
  std::optional<double> before_ms;            // from the path
  std::optional<double> before_kinematic_ms;  // the input's kinematic beat
  std::optional<double> after_ms;             // the output's kinematic beat
};

struct Passage {
  int first_beat = 0, beats = 0;  // indices into DanceFeedback::beats
  double start_s = 0, end_s = 0;
  double mean_abs_ms = 0;
};

struct DanceFeedback {
  double fps = kNetworkFps;  // the rate of the beats' frames and the intervals
  double duration_s = 0;
  std::vector<FeedbackBeat> beats;
  TimingSummary before, before_kinematic, after;  // over the beats that have a value
  std::vector<Passage> worst_passages;            // worst first
  std::vector<LimbAmplitude> limbs;               // in kFeedbackLimbs order
};

// Mean |offset| and the share within ±kToleranceMs of one column, over the beats that have a
// value (a set's beats pooled, or one dance's).
enum class FeedbackColumn { Before, BeforeKinematic, After };
TimingSummary summarize_feedback(std::span<const FeedbackBeat> beats, FeedbackColumn column);

// The passages of `beats` (see above).
std::vector<Passage> worst_passages(std::span<const FeedbackBeat> beats);

// Interval bounds for the amplitude: the music beats inside [0, frames) when there are at least
// two, else the whole dance {0, frames}.
std::vector<int> beat_intervals(std::span<const int> music_beats, int frames);

// m̂ per 60-fps music frame (`frames` of them) from an alignment at the dance's rate
// (`enhance --alignment-out`: per output frame, the fractional input frame it shows), inverting
// what enhance does: alignment(i) = step · m̂(i / step), step = fps / 60.
std::vector<double> matched_from_alignment(std::span<const double> alignment, double fps, int frames);

// Per music beat, the path and kinematic offsets of tracks at 60 fps (what enhance computes on
// its rig motions), for dances enhanced elsewhere (`eval --feedback`). Beats outside `matched`
// are dropped.
std::vector<BeatTiming> track_beat_timing(std::span<const int> music_beats, std::span<const double> matched,
                                          const CanonicalTrack& input, const CanonicalTrack& output);

struct FeedbackInputs {
  std::span<const int> music_beats;   // 60-fps frames from the dance's start
  std::span<const double> matched;    // m̂ per 60-fps music frame (the dance's 60-fps frames)
  std::span<const BeatTiming> beats;  // the timing of these beats (beat_timing.hpp)
  const CanonicalTrack& input;        // any rate: resampled to 60 fps
  const CanonicalTrack& output;       // in music time, any rate
  double duration_s = 0;
  bool path_timing = true;            // false: the path is the identity (--mode spatial), no "before"
};

// Throws dancepro::Error for tracks without frames.
DanceFeedback dance_feedback(const FeedbackInputs& inputs);

// From enhance's result and the input and output as rig motions (motion::to_rig_motion with
// result.rig: y-up, every rig joint). `path_timing`: whether the result has an alignment (not
// --mode spatial).
DanceFeedback dance_feedback(const EnhanceResult& result, const motion::Motion& input, const motion::Motion& output,
                             bool path_timing = true);
// The same from the input file as read (the output is result.bvh).
DanceFeedback dance_feedback(const EnhanceResult& result, const motion::BvhFile& input, bool path_timing = true);

}  // namespace dancepro::pipeline
