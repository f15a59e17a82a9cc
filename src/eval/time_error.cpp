#include "dancepro/eval/time_error.hpp"

#include <cmath>
#include <numeric>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {

std::vector<double> matched_motion_frames(const align::Path& path, std::int64_t motion_frames,
                                          std::int64_t music_frames, PathReduction reduction) {
  if (reduction == PathReduction::Mean || reduction == PathReduction::Median)
    return align::mean_row_per_column(path, motion_frames, music_frames);
  align::check_path(path, motion_frames, music_frames);
  // The path is monotone, so a column's first cell has its lowest row and its last the highest.
  std::vector<double> matched(static_cast<std::size_t>(music_frames));
  std::vector<bool> seen(matched.size(), false);
  for (const align::PathStep& step : path) {
    const auto j = static_cast<std::size_t>(step.col);
    if (reduction == PathReduction::Last || !seen[j]) matched[j] = static_cast<double>(step.row);
    seen[j] = true;
  }
  return matched;
}

std::vector<double> identity_alignment(std::int64_t frames) {
  if (frames < 0) throw Error("identity alignment: negative frame count");
  std::vector<double> index(static_cast<std::size_t>(frames));
  std::iota(index.begin(), index.end(), 0.0);
  return index;
}

std::vector<double> time_error_per_frame(std::span<const double> predicted,
                                         std::span<const double> ground_truth) {
  if (predicted.size() != ground_truth.size())
    throw Error("time error: predicted alignment has " + std::to_string(predicted.size()) +
                " music frames, ground truth " + std::to_string(ground_truth.size()));
  if (predicted.empty()) throw Error("time error: empty alignment");
  std::vector<double> error(predicted.size());
  for (std::size_t j = 0; j < predicted.size(); ++j) {
    if (!std::isfinite(predicted[j]) || !std::isfinite(ground_truth[j]))
      throw Error("time error: non-finite index at music frame " + std::to_string(j));
    error[j] = std::abs(predicted[j] - ground_truth[j]);
  }
  return error;
}

double time_error(std::span<const double> predicted, std::span<const double> ground_truth) {
  const std::vector<double> error = time_error_per_frame(predicted, ground_truth);
  return std::accumulate(error.begin(), error.end(), 0.0) / static_cast<double>(error.size());
}

}  // namespace dancepro::eval
