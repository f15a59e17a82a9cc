#include "dancepro/eval/time_error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "dancepro/eval/summary.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::eval {

std::vector<PathCell> path_cells(std::span<const std::int64_t> interleaved_pairs) {
  if (interleaved_pairs.size() % 2 != 0)
    throw Error("alignment path: " + std::to_string(interleaved_pairs.size()) +
                " values do not form (motion, music) pairs");
  std::vector<PathCell> cells(interleaved_pairs.size() / 2);
  for (std::size_t k = 0; k < cells.size(); ++k)
    cells[k] = {interleaved_pairs[2 * k], interleaved_pairs[2 * k + 1]};
  return cells;
}

std::vector<double> matched_motion_frames(std::span<const PathCell> path, std::int64_t music_frames,
                                          PathReduction reduction) {
  if (music_frames <= 0) throw Error("alignment path: no music frames");
  std::vector<std::vector<std::int64_t>> columns(static_cast<std::size_t>(music_frames));
  for (const PathCell& cell : path) {
    if (cell.motion < 0 || cell.music < 0 || cell.music >= music_frames)
      throw Error("alignment path: cell (" + std::to_string(cell.motion) + ", " +
                  std::to_string(cell.music) + ") outside " + std::to_string(music_frames) +
                  " music frames");
    columns[static_cast<std::size_t>(cell.music)].push_back(cell.motion);
  }
  std::vector<double> matched(columns.size());
  for (std::size_t j = 0; j < columns.size(); ++j) {
    std::vector<std::int64_t>& frames = columns[j];
    if (frames.empty())
      throw Error("alignment path: music frame " + std::to_string(j) + " has no matched motion frame");
    switch (reduction) {
      case PathReduction::Mean:
        matched[j] = static_cast<double>(std::accumulate(frames.begin(), frames.end(), std::int64_t{0})) /
                     static_cast<double>(frames.size());
        break;
      case PathReduction::Median: {
        std::vector<double> values(frames.begin(), frames.end());
        matched[j] = median(values);
        break;
      }
      case PathReduction::First:
        matched[j] = static_cast<double>(*std::min_element(frames.begin(), frames.end()));
        break;
      case PathReduction::Last:
        matched[j] = static_cast<double>(*std::max_element(frames.begin(), frames.end()));
        break;
    }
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
