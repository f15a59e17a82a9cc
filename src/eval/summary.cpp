#include "dancepro/eval/summary.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

void check_values(std::span<const double> values, const char* what) {
  if (values.empty()) throw Error(std::string(what) + ": no values");
  for (const double v : values)
    if (!std::isfinite(v)) throw Error(std::string(what) + ": non-finite value");
}

}  // namespace

double median(std::span<const double> values) {
  check_values(values, "median");
  std::vector<double> sorted(values.begin(), values.end());
  const std::size_t half = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(half), sorted.end());
  const double upper = sorted[half];
  if (sorted.size() % 2 == 1) return upper;
  const double lower = *std::max_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(half));
  return 0.5 * (lower + upper);
}

Summary summarize(std::span<const double> values) {
  check_values(values, "summary");
  Summary s;
  s.count = values.size();
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  s.min = *lo;
  s.max = *hi;
  s.median = median(values);
  return s;
}

double pool(std::span<const double> per_dance, std::span<const std::int64_t> frames, Pooling pooling) {
  check_values(per_dance, "pool");
  if (frames.size() != per_dance.size())
    throw Error("pool: " + std::to_string(per_dance.size()) + " values but " +
                std::to_string(frames.size()) + " frame counts");
  if (pooling == Pooling::PerDance) return summarize(per_dance).mean;
  double weighted = 0;
  double total = 0;
  for (std::size_t i = 0; i < per_dance.size(); ++i) {
    if (frames[i] <= 0) throw Error("pool: a dance has " + std::to_string(frames[i]) + " frames");
    weighted += static_cast<double>(frames[i]) * per_dance[i];
    total += static_cast<double>(frames[i]);
  }
  return weighted / total;
}

}  // namespace dancepro::eval
