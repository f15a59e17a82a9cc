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

#include "dancepro/align/path.hpp"

namespace dancepro::eval {

// How the motion frames that a path matches to one music frame become one index (§6.7
// `--te-reduce`). Mean is the default: it is what the enhancement network computes with its
// column-normalised path matrix (§5.4; align::mean_row_per_column). A DTW path is monotone and
// continuous, so the frames of a column are consecutive and Median equals Mean; the option is
// kept because §6.2 names it.
enum class PathReduction { Mean, Median, First, Last };

// m̂(j) for j = 0 … music_frames − 1 from a DTW path of a motion_frames × music_frames matrix
// (rows: amateur frames, columns: music frames). Throws dancepro::Error unless `path` is such a
// path (align::check_path).
std::vector<double> matched_motion_frames(const align::Path& path, std::int64_t motion_frames,
                                          std::int64_t music_frames, PathReduction reduction = PathReduction::Mean);

// m̂(j) = j: the untouched input, performed frame for frame against the music.
std::vector<double> identity_alignment(std::int64_t frames);

// |m̂(j) − m*(j)| per music frame, in frames. Throws on a length mismatch, an empty input or a
// non-finite value.
std::vector<double> time_error_per_frame(std::span<const double> predicted,
                                         std::span<const double> ground_truth);

// TE of one dance: the mean of time_error_per_frame (frames at the dance's frame rate).
double time_error(std::span<const double> predicted, std::span<const double> ground_truth);

}  // namespace dancepro::eval
