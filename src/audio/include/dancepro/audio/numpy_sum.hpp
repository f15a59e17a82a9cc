// Float32 sums in numpy's order, for the few places where the reference outputs depend on it.
//
// numpy 1.24 sums a contiguous float32 array in chunks of 8192 elements (its iterator's buffer
// size), each chunk pairwise — runs of ≤ 128 values through eight interleaved partial sums,
// longer runs split in two at a multiple of 8 (numpy's `pairwise_sum`) — and the chunk sums one
// after another. That is what np.sum / np.mean / np.std without an axis compute; the golden
// official statistics (mean_f32) confirm the chunking. A reduction across rows (np.mean(S,
// axis=0) on a C-order array) instead adds row after row, sequentially.
#pragma once

#include <cstdint>
#include <span>

namespace dancepro::audio {

float pairwise_sum(std::span<const float> values);

// np.mean of a float32 array: pairwise_sum / n, in float32 (n ≥ 1).
float numpy_mean(std::span<const float> values);

// np.std(values, ddof) of a float32 array, in float32: sqrt(pairwise Σ (x − mean)² / (n − ddof)).
float numpy_std(std::span<const float> values, int ddof);

}  // namespace dancepro::audio
