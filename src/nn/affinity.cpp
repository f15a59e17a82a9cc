#include "dancepro/nn/affinity.hpp"

#include <torch/torch.h>

#include "dancepro/io/error.hpp"

namespace dancepro::nn {

torch::Tensor affinity(const torch::Tensor& motion, const torch::Tensor& music,
                       torch::ScalarType accumulate) {
  if (motion.dim() != 3 || music.dim() != 3 || motion.size(0) != music.size(0) ||
      motion.size(1) != music.size(1))
    throw Error("affinity: expected motion [B, d, Tm] and music [B, d, Ta], got " +
                c10::str(motion.sizes()) + " and " + c10::str(music.sizes()));
  const torch::Tensor a = motion.to(accumulate);
  const torch::Tensor b = music.to(accumulate);
  const torch::Tensor a2 = a.pow(2).sum(1).unsqueeze(2);  // [B, Tm, 1]
  const torch::Tensor b2 = b.pow(2).sum(1).unsqueeze(1);  // [B, 1, Ta]
  // ‖a‖² + ‖b‖² − 2 aᵀb in one fused baddbmm.
  const torch::Tensor squared = torch::baddbmm(a2 + b2, a.transpose(1, 2), b, 1.0, -2.0);
  return squared.clamp_min(0.0).sqrt().to(motion.scalar_type());
}

torch::Tensor minmax_normalise(const torch::Tensor& distance, MinMaxScope scope) {
  if (distance.dim() != 3) throw Error("minmax_normalise: expected [B, Tm, Ta]");
  torch::Tensor low, high;
  if (scope == MinMaxScope::Batch) {
    low = distance.min();
    high = distance.max();
  } else {
    low = distance.amin({1, 2}, /*keepdim=*/true);
    high = distance.amax({1, 2}, /*keepdim=*/true);
  }
  const torch::Tensor range = high - low;
  return torch::where(range > 0, (distance - low) / range.clamp_min(1e-30),
                      torch::zeros_like(distance));
}

}  // namespace dancepro::nn
