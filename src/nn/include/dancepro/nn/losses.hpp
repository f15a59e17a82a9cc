// The training losses of DESIGN §5.6, exactly as the authors compute them.
#pragma once

#include <span>

#include <ATen/core/Generator.h>
#include <torch/types.h>

#include "dancepro/nn/direction_fk.hpp"

namespace dancepro::nn {

// c_t = argmax_j Gᵀ[t, j] per motion frame t (the first maximum; 0 for an all-zero row, i.e.
// padded frames and untouched amateur frames). alignment: [B, T̄, T̄] → int64 [B, T̄].
torch::Tensor anchor_indices(const torch::Tensor& alignment);

struct TripletLossOptions {
  double margin = 1.0;  // nn.TripletMarginLoss defaults, p = 2
  double eps = 1e-6;
};

// The negatives' frames (t + r_t) mod T̄ with r_t ~ U{2, …, T̄−2} (never t or t ± 1), drawn on the
// CPU from `generator` as the authors' `randint_like(row, 2, T−1)`: int64 [batch, frames].
torch::Tensor negative_indices(std::int64_t batch, std::int64_t frames, at::Generator& generator);

// The alignment loss (`AlignNet_losses` with useTripletloss). For every item b and every row t
// of T̄ (padding included, no masking): anchor f_G(c_t), positive f_K(t), negative
// f_K(negative_indices(B, T̄, generator)) (a CPU generator, so a seed fixes the draw on any
// device). With d(x, y) = ‖x − y + ε‖₂:
// L = Σ_b mean_t max(0, d(a_t, p_t) − d(a_t, n_t) + margin)  — a sum over the batch.
// motion (f_K), music (f_G): [B, d, T̄], T̄ ≥ 4; anchors: int64 [B, T̄] (anchor_indices).
// Returns a scalar; the authors multiply it by corr_w (1).
torch::Tensor triplet_alignment_loss(const torch::Tensor& motion, const torch::Tensor& music,
                                     const torch::Tensor& anchors, at::Generator& generator,
                                     const TripletLossOptions& options = {});

// L_rec = mean |ŷ − y| over all B·C·T̄ entries, both sides zeroed on padded frames (padding
// counts in the denominator). prediction, target: [B, C, T̄]; padding: bool [B, T̄] or undefined.
torch::Tensor reconstruction_loss(const torch::Tensor& prediction, const torch::Tensor& target,
                                  const torch::Tensor& padding);

// L_vel = mean |(X̂_t − X̂_{t+1}) − (X_t − X_{t+1})| over B·3J·(T̄−1), with X̂, X the
// root-centred FK positions of prediction and target (positions_from_directions, zero on padded
// frames, ground-truth bone lengths for both) and entries zeroed where frame t+1 is padding.
torch::Tensor velocity_loss(const torch::Tensor& prediction, const torch::Tensor& target,
                            const torch::Tensor& bone_lengths, const torch::Tensor& padding,
                            std::span<const int> parents = motion::kCanonicalParents);

}  // namespace dancepro::nn
