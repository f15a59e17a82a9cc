// Time Error (DESIGN §6.2): how far, in frames, a predicted alignment puts each music frame from
// the amateur frame that the ground truth says performs it.
//
// An alignment is one fractional amateur (motion) frame index per music frame j, the form of
// `gt_index` (../shared/data/amateur_val/README.md) and of `enhance --alignment-out`. A DTW path
// becomes such an array by reducing each music column to one motion index; the untouched input
// is the identity m̂(j) = j.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace dancepro::eval {

// One cell of a DTW path: motion (amateur) frame i, music frame j — the (row, column) pairs of
// the `dtw` tool's int64 [K, 2] .npy output (DESIGN §5.5).
struct PathCell {
  std::int64_t motion = 0;
  std::int64_t music = 0;
};

// The pairs of an int64 [K, 2] array, C order: values[2k] = motion, values[2k+1] = music.
std::vector<PathCell> path_cells(std::span<const std::int64_t> interleaved_pairs);

// How the motion frames that a path matches to one music frame become one index (§6.7
// `--te-reduce`). Mean is the default: it is what the enhancement network computes with its
// column-normalised path matrix (§5.4). On a monotone, continuous DTW path the frames of a
// column are consecutive, so Mean and Median coincide there; they differ only on other paths.
enum class PathReduction { Mean, Median, First, Last };

// m̂(j) for j = 0 … music_frames−1. Cells may come in any order. Throws dancepro::Error if a
// cell lies outside [0, ∞) × [0, music_frames) or a music frame has no cell.
std::vector<double> matched_motion_frames(std::span<const PathCell> path, std::int64_t music_frames,
                                          PathReduction reduction = PathReduction::Mean);

// m̂(j) = j: the untouched input, performed frame for frame against the music.
std::vector<double> identity_alignment(std::int64_t frames);

// |m̂(j) − m*(j)| per music frame, in frames. Throws on a length mismatch, an empty input or a
// non-finite value.
std::vector<double> time_error_per_frame(std::span<const double> predicted,
                                         std::span<const double> ground_truth);

// TE of one dance: the mean of time_error_per_frame (frames at the dance's frame rate).
double time_error(std::span<const double> predicted, std::span<const double> ground_truth);

}  // namespace dancepro::eval
