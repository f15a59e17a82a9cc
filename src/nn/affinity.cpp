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
  // Distances do not change under a common shift; removing the per-channel mean of both
  // latents (the LayerNorm bias, for one) shrinks ‖a‖² + ‖b‖² and with it the cancellation.
  const torch::Tensor centre =
      (motion.sum(2, /*keepdim=*/true) + music.sum(2, /*keepdim=*/true)) /
      static_cast<double>(motion.size(2) + music.size(2));
  const torch::Tensor a = (motion - centre).to(accumulate);
  const torch::Tensor b = (music - centre).to(accumulate);
  const torch::Tensor a2 = a.pow(2).sum(1).unsqueeze(2);  // [B, Tm, 1]
  const torch::Tensor b2 = b.pow(2).sum(1).unsqueeze(1);  // [B, 1, Ta]
  // ‖a‖² + ‖b‖² − 2 aᵀb in one baddbmm, then clamp and root in place.
  torch::Tensor distance = torch::baddbmm(a2 + b2, a.transpose(1, 2), b, 1.0, -2.0);
  distance.clamp_min_(0.0).sqrt_();
  return distance.to(motion.scalar_type());
}

torch::Tensor minmax_normalise(const torch::Tensor& distance, MinMaxScope scope) {
  if (distance.dim() != 3) throw Error("minmax_normalise: expected [B, Tm, Ta]");
  torch::Tensor low, high;
  if (scope == MinMaxScope::Batch) {
    std::tie(low, high) = torch::aminmax(distance);
  } else {
    std::tie(low, high) = torch::aminmax(distance.flatten(1), /*dim=*/1, /*keepdim=*/true);
    low = low.unsqueeze(2);
    high = high.unsqueeze(2);
  }
  // A constant scope has D − min = 0 everywhere; a zero scale keeps it 0 instead of NaN.
  const torch::Tensor range = high - low;
  const torch::Tensor scale = torch::where(range > 0, range.reciprocal(), torch::zeros_like(range));
  return (distance - low).mul_(scale);
}

}  // namespace dancepro::nn
