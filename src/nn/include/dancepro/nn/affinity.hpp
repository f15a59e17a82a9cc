// The music–motion affinity of DESIGN §5.4: the Euclidean distance between every motion latent
// frame and every music latent frame, and the authors' min–max normalisation of it. DTW (§5.5)
// runs on the normalised matrix.
#pragma once

#include <torch/types.h>

namespace dancepro::nn {

// D[b, i, j] = ‖f_K(b, :, i) − f_G(b, :, j)‖₂: rows are motion frames, columns music frames.
// motion: [B, d, Tm], music: [B, d, Ta] → [B, Tm, Ta] in motion's dtype.
// Computed as sqrt(max(0, ‖a‖² + ‖b‖² − 2 a·b)) with one batched matmul after removing the
// latents' common per-channel mean, in O(B·T²) memory (the authors broadcast a [B, T, T, d]
// difference: two 4.2 GB tensors at T = 2,878). In float32 (the default, the authors' dtype) the
// expansion rounds D² to about 1e−7·(‖a‖² + ‖b‖²): D is exact to ~1e−5 where it is of the size
// of the latents, but a near-zero distance only to ~3e−4·‖a‖. Pass torch::kFloat64 to
// accumulate in double (about 2× the time on the CPU) when small distances must be exact.
// Not meant for autograd (the square root has no finite derivative at 0).
torch::Tensor affinity(const torch::Tensor& motion, const torch::Tensor& music,
                       torch::ScalarType accumulate = torch::kFloat32);

enum class MinMaxScope {
  Batch,  // one min and one max over the whole [B, Tm, Ta] tensor, padding included (the authors)
  Item,   // one min and max per batch item
};

// (D − min D) / (max D − min D) over `scope`; an all-equal scope maps to 0 instead of NaN.
torch::Tensor minmax_normalise(const torch::Tensor& distance, MinMaxScope scope = MinMaxScope::Batch);

}  // namespace dancepro::nn
