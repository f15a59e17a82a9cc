// The feedback file `enhance --feedback F.json` writes and `view --feedback` shows (issue 17,
// docs/view.md §Feedback): per music beat, how early or late the dancer was before and after
// enhancement, a summary, the worst passages, and per limb how much larger the enhanced movement
// is than the input.
//
//   { "schema": "dancepro.feedback", "version": 1, "fps": 60.0, "duration_s": 12.3,
//     "beats": [ {"time_s": 0.52, "offset_ms_before": 35.1, "offset_ms_after": -4.0}, … ],
//     "summary": { "before": {"mean_abs_ms": 41.2, "within_50ms": 0.62},
//                  "after":  {"mean_abs_ms": 12.0, "within_50ms": 0.95} },
//     "worst_passages": [ {"start_s": 20.1, "end_s": 24.0, "mean_abs_offset_ms": 80.2}, … ],
//     "limbs": [ {"limb": "left_arm", "label": "left arm", "ratio": 1.21,
//                 "intervals": [ {"start_s": 0.0, "end_s": 0.5, "ratio": 1.3}, … ] }, … ] }
//
// Units: seconds of song time (the dance starts at song time 0), milliseconds for offsets
// (+ = the dancer is late, − = early). An offset is null where no kinematic beat is near the
// music beat; a summary value is null where no beat has an offset; a ratio (enhanced / input
// movement, 1 = the same) is null where the input does not move. Every key above is required and
// no other is allowed, so that a misspelt key is an error rather than a silently empty chart.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dancepro::view {

inline constexpr std::string_view kFeedbackSchema = "dancepro.feedback";
inline constexpr int kFeedbackVersion = 1;

struct FeedbackBeat {
  double time_s = 0;
  std::optional<double> offset_ms_before;
  std::optional<double> offset_ms_after;
};

struct TimingSummary {
  std::optional<double> mean_abs_ms;  // ≥ 0
  std::optional<double> within_50ms;  // share of beats within ±50 ms, in [0, 1]
};

struct WorstPassage {
  double start_s = 0;
  double end_s = 0;
  double mean_abs_offset_ms = 0;
};

struct LimbInterval {
  double start_s = 0;
  double end_s = 0;
  std::optional<double> ratio;  // > 0
};

struct LimbAmplitude {
  std::string limb;   // a key of limbs.hpp's kLimbNames
  std::string label;  // what the page prints
  std::optional<double> ratio;
  std::vector<LimbInterval> intervals;
};

struct Feedback {
  double fps = 60;
  double duration_s = 0;
  std::vector<FeedbackBeat> beats;  // by time, non-decreasing
  TimingSummary before;
  TimingSummary after;
  std::vector<WorstPassage> worst_passages;
  std::vector<LimbAmplitude> limbs;  // each limb at most once
};

// Parses and checks a feedback file's text. `source` names it in errors: dancepro::Error(source,
// [line,] "beats[3].time_s: …") for invalid JSON (with its line), a wrong schema or version, a
// missing or unknown key, a value of the wrong type, a non-finite or out-of-range number (fps ≤ 0,
// negative times or magnitudes, within_50ms outside [0, 1], ratios ≤ 0, start after end, beats
// out of order), an unknown or repeated limb.
Feedback parse_feedback(std::string_view text, const std::string& source = "<feedback>");
Feedback read_feedback(const std::filesystem::path& path);

// The file's JSON text for `feedback` (compact, keys in the order above), which parse_feedback
// reads back to the same values.
std::string format_feedback(const Feedback& feedback);

}  // namespace dancepro::view
