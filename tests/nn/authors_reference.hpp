// The authors' dense constructions, used as test oracles for dancepro's windowed ones:
// `make_attn_mask` (DESIGN §5.4), its pooling to DanceEnc's latent resolution, and attention with
// a dense additive mask as PyTorch 1.6's multi-head attention computes it.
#pragma once

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dancepro/nn/encoder.hpp"

namespace dancepro::nn::testing {

// M[i, j] = 0 for max(0, i − pad) ≤ j < min(T, i + pad), else −1e5 (with `symmetric`, the
// band starts at i − pad + 1: |i − j| < pad).
inline torch::Tensor authors_attention_mask(std::int64_t frames, int pad = 50, bool symmetric = false) {
  torch::Tensor mask = torch::full({frames, frames}, -100000.0f);
  for (std::int64_t i = 0; i < frames; ++i) {
    const std::int64_t start = std::max<std::int64_t>(0, i - pad + (symmetric ? 1 : 0));
    const std::int64_t finish = std::min<std::int64_t>(frames, i + pad);
    mask[i].slice(0, start, finish).zero_();
  }
  return mask;
}

// DanceEnc's M₃: avg_pool2d(2)·2 three times over the full-resolution mask of 8·latent frames.
inline torch::Tensor authors_latent_mask(std::int64_t latent_frames, int pad = 50) {
  torch::Tensor m = authors_attention_mask(8 * latent_frames, pad).unsqueeze(0).unsqueeze(0);
  for (int level = 0; level < 3; ++level) m = torch::avg_pool2d(m, {2, 2}, {2, 2}) * 2;
  return m.squeeze(0).squeeze(0);
}

// softmax((q/√d)·kᵀ + mask, padded keys −∞) · v for q, k, v [B, H, T, d]; mask [T, T];
// key_padding bool [B, T] or undefined.
inline torch::Tensor dense_attention(const torch::Tensor& q, const torch::Tensor& k,
                                     const torch::Tensor& v, const torch::Tensor& mask,
                                     const torch::Tensor& key_padding) {
  torch::Tensor scores =
      torch::matmul(q * (1.0 / std::sqrt(static_cast<double>(q.size(-1)))), k.transpose(-1, -2)) + mask;
  if (key_padding.defined())
    scores = scores.masked_fill(key_padding.unsqueeze(1).unsqueeze(2),
                                -std::numeric_limits<float>::infinity());
  return torch::matmul(torch::softmax(scores, -1), v);
}

// bool [B, T]: true on frames ≥ lengths[b].
inline torch::Tensor padding_from_lengths(const std::vector<std::int64_t>& lengths, std::int64_t frames) {
  return padding_mask(torch::tensor(lengths, torch::kLong), frames);
}

// Number of scalars in the parameters of `module` whose name starts with `prefix`.
inline std::int64_t parameter_count(const torch::nn::Module& module, const std::string& prefix = "") {
  std::int64_t count = 0;
  for (const auto& p : module.named_parameters())
    if (p.key().rfind(prefix, 0) == 0) count += p.value().numel();
  return count;
}

}  // namespace dancepro::nn::testing
