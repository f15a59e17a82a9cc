// Scaled dot-product self-attention limited to a band of key offsets, in O(T·W) time and memory
// (W = band window, 100 for δ = 50) instead of the O(T²) of a dense [T, T] mask.
//
// The sequence is cut into blocks of queries; a block attends to the span of keys that holds
// every window of its queries, so all work is batched matmuls over [block, d] × [d, span]
// tiles. Scores outside a query's window, of padded keys, and of positions beyond [0, T) are
// excluded. For every query that has at least one non-padded key inside its window the result
// equals dense attention with the authors' additive mask (band values inside, the band's
// beyond_value outside; padded keys −∞) to float rounding: the beyond value (≤ −1e5) underflows
// to a weight of exactly 0. Tested in tests/nn/band_attention_test.cpp.
// A query whose window holds only padding gets a finite, unspecified output (dense attention
// would attend outside the band there); the encoders only produce such queries on padded frames,
// whose outputs are zeroed or never reach a real frame (DESIGN §5.4).
#pragma once

#include <torch/types.h>

#include "dancepro/nn/band_mask.hpp"

namespace dancepro::nn {

// query, key, value: [B, H, T, d] on one device, float32 (or bf16/f16 under autocast; the softmax
// runs in float32). key_padding: bool [B, T], true = padded frame, or an undefined tensor for none.
// Scores are (q/√d)·k + band value, as PyTorch's multi-head attention scales q first.
// Dropout with probability `dropout` is applied to the attention probabilities when `training`.
// `block` queries share one span of block + W − 1 keys; 0 picks default_block(W). Any block
// gives the same result; smaller blocks score fewer excluded slots but run smaller matmuls.
// Returns [B, H, T, d] in value's dtype. Differentiable in query, key and value.
torch::Tensor band_attention(const torch::Tensor& query, const torch::Tensor& key,
                             const torch::Tensor& value, const AttentionBand& band,
                             const torch::Tensor& key_padding, double dropout, bool training,
                             std::int64_t block = 0);

// ⌈W/4⌉, at least 16: a span then holds about 1.25 W keys instead of 2 W for block = W. For
// W = 100 on [4, 4, 1000, 32] with dropout, forward + backward took 0.084 CPU-s at block 25 against
// 0.142 at block 100 (0.088 at 34, 0.093 at 17, 0.108 at 8; one thread).
std::int64_t default_block(std::int64_t window);

}  // namespace dancepro::nn
