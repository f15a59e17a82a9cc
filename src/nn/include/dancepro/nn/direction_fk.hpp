// Forward kinematics from bone directions in torch, differentiable (the authors' `get_glb`,
// DESIGN §5.1 "FK from directions"). Used by the velocity loss.
#pragma once

#include <span>

#include <torch/types.h>

#include "dancepro/motion/canonical.hpp"

namespace dancepro::nn {

// directions: [B, 3J, T], channel 3(c − 1) + a = axis a of bone c, which ends at joint c
// (c = 1…J); bone_lengths: [J] or [B, J], entry c − 1 = ℓ_c (DESIGN §5.1, file units);
// parents: J + 1 entries, parents[0] = −1 for the root (at the origin) and 0 ≤ parents[c] < c
// (motion::kCanonicalParents: the 21-joint tree of DESIGN §4.2);
// padding: bool [B, T] (true = padded frame) or undefined.
// Each direction is normalised (a zero vector is divided by 1e−9, i.e. stays 0), scaled by its
// bone length and chained from the root. Returns the root-centred positions of joints 1…J as
// [B, 3J, T] in the same channel layout, zero on padded frames.
torch::Tensor positions_from_directions(const torch::Tensor& directions,
                                        const torch::Tensor& bone_lengths,
                                        std::span<const int> parents = motion::kCanonicalParents,
                                        const torch::Tensor& padding = {});

}  // namespace dancepro::nn
