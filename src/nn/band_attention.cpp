#include "dancepro/nn/band_attention.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::nn {
namespace {

// The score given to excluded keys. Finite, so that a query with no valid key gets a uniform
// (finite) distribution instead of NaN; far enough below any real score that its weight is
// exactly 0 otherwise.
constexpr float kExcluded = -1e30f;

// The additive mask of one block: row c (query c of the block) and column s (key s of the span)
// hold the band value of offset s − c + first_offset, or kExcluded outside the window.
torch::Tensor block_mask(const AttentionBand& band, std::int64_t block, std::int64_t span) {
  const std::int64_t window = band.window();
  std::vector<float> mask(static_cast<std::size_t>(block * span), kExcluded);
  for (std::int64_t c = 0; c < block; ++c)
    for (std::int64_t w = 0; w < window; ++w)
      mask[static_cast<std::size_t>(c * span + c + w)] = band.values[static_cast<std::size_t>(w)];
  return torch::from_blob(mask.data(), {block, span}, torch::kFloat32).clone();
}

void check_inputs(const torch::Tensor& q, const torch::Tensor& k, const torch::Tensor& v,
                  const AttentionBand& band, const torch::Tensor& key_padding) {
  if (q.dim() != 4 || k.sizes() != q.sizes() || v.sizes() != q.sizes())
    throw Error("band_attention: query, key and value must all be [B, H, T, d]");
  if (band.window() < 1 || band.first_offset > 0 || band.last_offset() < 0)
    throw Error("band_attention: the band window must contain offset 0");
  if (key_padding.defined() &&
      (key_padding.dim() != 2 || key_padding.size(0) != q.size(0) ||
       key_padding.size(1) != q.size(2) || key_padding.scalar_type() != torch::kBool))
    throw Error("band_attention: key_padding must be bool [B, T] = [" +
                std::to_string(q.size(0)) + ", " + std::to_string(q.size(2)) + "]");
}

}  // namespace

std::int64_t default_block(std::int64_t window) { return std::max<std::int64_t>(16, (window + 3) / 4); }

torch::Tensor band_attention(const torch::Tensor& query, const torch::Tensor& key,
                             const torch::Tensor& value, const AttentionBand& band,
                             const torch::Tensor& key_padding, double dropout, bool training,
                             std::int64_t block) {
  check_inputs(query, key, value, band, key_padding);
  const std::int64_t B = query.size(0), H = query.size(1), T = query.size(2), d = query.size(3);
  const std::int64_t window = band.window();
  if (block <= 0) block = default_block(window);
  const std::int64_t span = block + window - 1;  // keys a block can see
  const std::int64_t blocks = (T + block - 1) / block;
  // Key j = n·block + s + first_offset sits at span slot s of block n.
  const std::int64_t front = -band.first_offset;
  const std::int64_t back = blocks * block + window - 1 - T - front;

  namespace F = torch::nn::functional;
  const double scaling = 1.0 / std::sqrt(static_cast<double>(d));
  const torch::Tensor q_blocks = F::pad(query * scaling, F::PadFuncOptions({0, 0, 0, blocks * block - T}))
                                     .view({B, H, blocks, block, d});
  const torch::Tensor k_spans =
      F::pad(key, F::PadFuncOptions({0, 0, front, back})).unfold(2, span, block);  // [B,H,n,d,span]
  const torch::Tensor v_spans = F::pad(value, F::PadFuncOptions({0, 0, front, back}))
                                    .unfold(2, span, block)
                                    .transpose(-1, -2);  // [B,H,n,span,d]

  // Scores and softmax in float32 (under autocast the matmul itself runs in bf16/f16).
  torch::Tensor scores = torch::matmul(q_blocks, k_spans).to(torch::kFloat32) +
                         block_mask(band, block, span).to(query.device());

  // Keys outside [0, T) and padded keys, per block span: [B or 1, n, span].
  const auto bool_options = torch::TensorOptions().dtype(torch::kBool).device(query.device());
  const torch::Tensor padded = key_padding.defined() ? key_padding
                                                     : torch::zeros({1, T}, bool_options);
  const std::int64_t rows = padded.size(0);
  const torch::Tensor excluded = torch::cat({torch::ones({rows, front}, bool_options), padded,
                                             torch::ones({rows, back}, bool_options)},
                                            1)
                                     .unfold(1, span, block);
  scores = scores.masked_fill(excluded.view({rows, 1, blocks, 1, span}), kExcluded);

  torch::Tensor probs = torch::softmax(scores, -1);
  probs = torch::dropout(probs, dropout, training);
  const torch::Tensor out = torch::matmul(probs.to(value.scalar_type()), v_spans);
  return out.reshape({B, H, blocks * block, d}).narrow(2, 0, T);
}

}  // namespace dancepro::nn
