// The alignment network's DTW paths over a set of pairs (DESIGN §5.5): each copy alone through
// predict_alignment (dance_inference.hpp). Used for the alignment stage's validation (TimeError)
// and for the enhancement network's fine-tuning and pipeline validation.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <c10/core/Device.h>

#include "dancepro/align/path.hpp"
#include "dancepro/data/alignment.hpp"
#include "dancepro/data/training_set.hpp"
#include "dancepro/nn/align_net.hpp"
#include "dancepro/train/dance_inference.hpp"

namespace dancepro::train {

// One path per copy of `set`, in order. `net` is used in eval mode without gradients (its mode
// is restored). `bf16` autocasts the encoders on CUDA (the affinity is taken in float32 from their outputs). Shows a
// progress bar labelled `label`.
std::vector<align::Path> predict_paths(nn::AlignNet& net, const data::TrainingSet& set,
                                       const c10::Device& device, bool bf16, DtwPlace dtw,
                                       const std::string& label);

// The enhancement stage's alignment of each copy of `set` from its path (data::path_alignment).
std::vector<data::SparseAlignment> path_alignments(std::span<const align::Path> paths,
                                                   const data::TrainingSet& set);

}  // namespace dancepro::train
