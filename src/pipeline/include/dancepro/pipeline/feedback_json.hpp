// The feedback file (`enhance --feedback F.json`, `eval --feedback DIR`), schema
// "dancepro.feedback" version 1, as `view --feedback` reads it (docs/feedback.md §The file):
//
//   { "schema": "dancepro.feedback", "version": 1, "fps": 60.0, "duration_s": 12.3,
//     "beats": [ {"time_s": 0.52, "offset_ms_before": 35.1, "offset_ms_after": -4.0,
//                 "offset_ms_before_kinematic": 28.3}, … ],
//     "summary": { "before": {"mean_abs_ms": 41.2, "within_50ms": 0.62},
//                  "after":  {"mean_abs_ms": 12.0, "within_50ms": 0.95},
//                  "before_kinematic": {…} },
//     "worst_passages": [ {"start_s": 20.1, "end_s": 24.0, "mean_abs_offset_ms": 80.2}, … ],
//     "limbs": [ {"limb": "left_arm", "label": "left arm", "ratio": 1.21,
//                 "intervals": [ {"start_s": 0.0, "end_s": 0.5, "ratio": 1.3}, … ] }, … ] }
//
// offset_ms_before is the path's offset (feedback.hpp); offset_ms_before_kinematic and
// summary.before_kinematic are the keys this writer adds to the shared schema. Absent values are
// null. Numbers are rounded to what can be read off: times to 0.1 ms, offsets to 0.01 ms, shares
// and ratios to 4 decimals.
#pragma once

#include <filesystem>
#include <string>

#include "dancepro/pipeline/feedback.hpp"

namespace dancepro::pipeline {

inline constexpr const char* kFeedbackSchema = "dancepro.feedback";
inline constexpr int kFeedbackVersion = 1;

// Indented JSON with a final newline.
std::string feedback_json(const DanceFeedback& feedback);

// Writes feedback_json atomically.
void write_feedback(const std::filesystem::path& file, const DanceFeedback& feedback);

}  // namespace dancepro::pipeline
