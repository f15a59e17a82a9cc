// What the two feedback files (feedback_json.cpp: one dance; feedback_set.cpp: a set) write alike:
// rounded numbers and timing summaries.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>

#include "dancepro/pipeline/beat_timing.hpp"

namespace dancepro::pipeline::feedback_parts {

using json = nlohmann::ordered_json;  // keys in the order the schema lists them

inline constexpr int kSeconds = 4, kMilliseconds = 2, kShare = 4;  // decimals written

// To `decimals` places. Dividing by the power of ten (not multiplying by its inverse) gives the
// double nearest the decimal, which the JSON writer prints as such ("0.5167", not "0.5167000000000001").
inline double rounded(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

inline json number_or_null(const std::optional<double>& value, int decimals) {
  return value ? json(rounded(*value, decimals)) : json(nullptr);
}

// {"mean_abs_ms", "within_50ms"}, null where no beat has a value.
inline json summary_json(const TimingSummary& s) {
  if (s.beats == 0) return {{"mean_abs_ms", nullptr}, {"within_50ms", nullptr}};
  return {{"mean_abs_ms", rounded(s.mean_abs_ms, kMilliseconds)}, {"within_50ms", rounded(s.within_50ms, kShare)}};
}

}  // namespace dancepro::pipeline::feedback_parts
