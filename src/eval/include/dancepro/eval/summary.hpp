// Reducing per-dance metric values to the numbers a report shows (DESIGN §6.7): the mean over
// dances (the default aggregation) with its spread (min, median, max), or the frame-pooled mean
// (`--pool frames`), in which every dance weighs as much as it has frames.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace dancepro::eval {

struct Summary {
  double mean = 0;
  double min = 0;
  double median = 0;  // numpy's: the mean of the two middle values for an even count
  double max = 0;
  std::size_t count = 0;
};

// Throws dancepro::Error for an empty input or a non-finite value.
Summary summarize(std::span<const double> values);
double median(std::span<const double> values);

// How a per-frame metric becomes one number for a set of dances.
enum class Pooling {
  PerDance,  // mean over frames within a dance, then mean over dances (DESIGN §6.2, §6.3)
  Frames,    // mean over all frames of all dances (length-weighted)
};

// `per_dance[i]` is dance i's mean over its `frames[i]` frames. PerDance: the plain mean;
// Frames: Σ frames[i]·per_dance[i] / Σ frames[i], which equals the mean over the pooled frames.
double pool(std::span<const double> per_dance, std::span<const std::int64_t> frames, Pooling pooling);

}  // namespace dancepro::eval
