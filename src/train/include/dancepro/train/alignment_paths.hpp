// The alignment network's DTW paths over a set of pairs (DESIGN §5.5): each copy alone through
// predict_alignment (dance_inference.hpp). Used for the alignment stage's validation (TimeError)
// and for the enhancement network's fine-tuning and pipeline validation.
#pragma once

#include <cstdint>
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

// The paper's W/O DTW (Table 2): per music frame j of a copy, the amateur frame of least
// normalised affinity distance in the same L × L block that DTW takes
// (align::best_row_per_column) — no monotonicity, no continuity. One entry per music frame.
using BestMatches = std::vector<std::int64_t>;
std::vector<BestMatches> predict_best_matches(nn::AlignNet& net, const data::TrainingSet& set,
                                              const c10::Device& device, bool bf16, const std::string& label);

// The enhancement stage's alignment from best matches (data::best_match_alignment).
std::vector<data::SparseAlignment> best_match_alignments(std::span<const BestMatches> matches,
                                                         const data::TrainingSet& set);

// The paper's W/O Alignment: every copy's identity (data::identity_alignment).
std::vector<data::SparseAlignment> identity_alignments(const data::TrainingSet& set);

}  // namespace dancepro::train
