// Validation metrics of the two stages on a validation set (DESIGN §6.7 defaults): TimeError of
// alignment paths, PoseError of the enhancement network's output, and both for the untouched
// input — the numbers a trained model has to beat (23.63 and 3.315 on the shared val set).
//
// PoseError here is the §6.7 default: root-centred positions of the 20 non-root canonical joints
// from bone directions (normalised, chained with the professional's bone lengths: get_glb),
// compared frame by frame in music time with the professional's, in skeleton units; the mean over
// frames and joints per copy, then over copies.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <c10/core/Device.h>

#include "dancepro/align/path.hpp"
#include "dancepro/data/training_set.hpp"
#include "dancepro/nn/enhance_net.hpp"

namespace dancepro::train {

// Mean over copies of eval::time_error(mean matched amateur frame per music frame, gt_index).
double mean_time_error(std::span<const align::Path> paths, const data::TrainingSet& set);
// The same for one matched amateur frame per music frame (W/O DTW's best matches).
double mean_time_error(std::span<const std::vector<std::int64_t>> matches, const data::TrainingSet& set);

// Runs `net` (eval mode, no gradients; its mode is restored) on every copy alone, padded to
// its padding-independent length (8⌊(L−1)/8⌋ + 128 frames for the authors' network, DESIGN
// §5.4), with each copy's alignment (`alignments` indexed like the set; empty = the
// ground truth) pooled as the network takes it, and returns the mean PoseError of the output.
double mean_pose_error(nn::EnhanceNet& net, const data::TrainingSet& set,
                       std::span<const data::SparseAlignment> alignments, bool identity_padding,
                       const c10::Device& device, bool bf16);

// The untouched input: TimeError of the identity path, and PoseError of the amateur's own
// directions at the same frame index.
double input_time_error(const data::TrainingSet& set);
double input_pose_error(const data::TrainingSet& set);

}  // namespace dancepro::train
