// The authors' losses (DESIGN §5.6) of a batch as the authors' layout pads it — every pair to
// T̄ = `reference_length` (3,000) — computed from the same batch padded only to its own T̄_b ≤
// reference_length (data::BatchLayout::Bucketed). The padded layout (T̄_b = reference_length)
// gets the nn losses unchanged.
//
// What the bucketed layout normalises by: the reference length, not its own T̄_b and not the
// real frames. The authors average over every one of the T̄ = 3,000 rows, padding included, so
// each real frame of any pair weighs 1/3,000 of its pair's term, and the padded rows add terms
// of their own; these functions reproduce exactly that objective, so that switching the layout
// changes which pairs share a batch (length-sorted pools) and how many padded frames the
// encoders compute — not what is optimised:
// - L_rec and L_vel: a padded frame contributes 0 to the sums (both sides are zeroed there, and
//   a step is zeroed where its next frame is padding), so only the denominator differs:
//   mean over B·C·T̄_b × T̄_b / T̄, and over B·C·(T̄_b − 1) × (T̄_b − 1)/(T̄ − 1).
// - the triplet loss: the padded rows are not zero (their anchor is music frame 0, their
//   positive the zeroed latent, their negative any frame), and a real row's negative may fall
//   into the padding; the latents of frames T̄_b … T̄ − 1 are exactly the zeros the authors'
//   encoders output there, so the loss runs on the latents extended by zeros to T̄, with the
//   negatives drawn over T̄ frames as the authors draw them (the same generator draws: a
//   bucketed and a padded batch of the same pairs give the same loss, up to float rounding of
//   the encoders). Extending costs the loss's gathers at T̄, not the encoders'.
// The real outputs of both layouts are the same because T̄_b is at least the network's
// padding-independent length (nn::AlignNet/EnhanceNet::padding_independent_length).
#pragma once

#include <ATen/core/Generator.h>
#include <torch/types.h>

#include "dancepro/nn/losses.hpp"

namespace dancepro::train {

// nn::triplet_alignment_loss of motion and music latents [B, d, T̄_b] and anchors [B, T̄_b],
// extended by zeros (latents) and anchor 0 (padded rows) to `reference_length` ≥ T̄_b frames.
torch::Tensor reference_triplet_loss(const torch::Tensor& motion, const torch::Tensor& music,
                                     const torch::Tensor& anchors, at::Generator& generator,
                                     const nn::TripletLossOptions& options, std::int64_t reference_length);

// nn::reconstruction_loss of [B, C, T̄_b] tensors as a mean over B·C·reference_length entries.
torch::Tensor reference_reconstruction_loss(const torch::Tensor& prediction, const torch::Tensor& target,
                                            const torch::Tensor& padding, std::int64_t reference_length);

// nn::velocity_loss as a mean over B·C·(reference_length − 1) entries.
torch::Tensor reference_velocity_loss(const torch::Tensor& prediction, const torch::Tensor& target,
                                      const torch::Tensor& bone_lengths, const torch::Tensor& padding,
                                      std::int64_t reference_length);

}  // namespace dancepro::train
