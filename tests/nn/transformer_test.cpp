#include "dancepro/nn/transformer.hpp"

#include <gtest/gtest.h>

#include "authors_reference.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::nn {
namespace {

TransformerConfig small_config() { return TransformerConfig{2, 4, 48, 0.5}; }

TEST(TransformerLayer, EqualsPyTorchsPostNormLayerWithTheDenseMask) {
  torch::manual_seed(3);
  const TransformerConfig config = small_config();
  TransformerLayer ours(32, config);
  torch::nn::TransformerEncoderLayer theirs(
      torch::nn::TransformerEncoderLayerOptions(32, config.heads).dim_feedforward(48).dropout(0.5));
  {
    torch::NoGradGuard no_grad;
    const auto mine = ours->named_parameters();
    for (auto& p : theirs->named_parameters())
      if (p.value().defined()) p.value().copy_(mine[p.key()]);
  }
  ours->eval();
  theirs->eval();

  const std::vector<std::int64_t> lengths{200, 120};
  const torch::Tensor padding = testing::padding_from_lengths(lengths, 200);
  const torch::Tensor x = torch::randn({2, 200, 32});
  const torch::Tensor got = ours(x, full_resolution_band(AttentionConfig{}), padding);
  const torch::Tensor expected =
      theirs(x.transpose(0, 1), testing::authors_attention_mask(200), padding).transpose(0, 1);
  // Tolerance: two float32 evaluations (ours windowed, PyTorch's dense; masked keys add exact
  // zeros) of one post-norm layer, at the magnitude of its LayerNorm-sized output: the 32-wide
  // in-projection, 8-wide scores (4 heads), softmax and context over ≤ 100 keys, the 32-wide
  // out-projection, two LayerNorms of two 32-term sums each, and the FF's 32- and 48-wide sums.
  const double tolerance = test::reordering_bound(expected.abs().max().item<double>(),
                                                  {32, 8, 100, 100, 32, 32, 32, 32, 48, 32, 32});
  // Rows whose band holds a real key (frames < length + 50).
  EXPECT_LT((got[0] - expected[0]).abs().max().item<double>(), tolerance);
  EXPECT_LT((got[1].slice(0, 0, 170) - expected[1].slice(0, 0, 170)).abs().max().item<double>(), tolerance);
}

TEST(TransformerStack, HasPyTorchsParameterNames) {
  TransformerStack stack(32, small_config());
  const auto parameters = stack->named_parameters();
  for (const char* name : {"layers.0.self_attn.in_proj_weight", "layers.0.self_attn.in_proj_bias",
                           "layers.0.self_attn.out_proj.weight", "layers.1.linear1.weight",
                           "layers.1.linear2.bias", "layers.1.norm1.weight", "layers.1.norm2.bias"})
    EXPECT_TRUE(parameters.contains(name)) << name;
}

TEST(TransformerStack, LayersStartWithIdenticalAttentionWeights) {
  TransformerStack stack(32, small_config());
  auto p = stack->named_parameters();
  EXPECT_TRUE(torch::equal(p["layers.0.self_attn.in_proj_weight"], p["layers.1.self_attn.in_proj_weight"]));
  EXPECT_TRUE(torch::equal(p["layers.0.self_attn.out_proj.weight"], p["layers.1.self_attn.out_proj.weight"]));
  EXPECT_FALSE(torch::equal(p["layers.0.linear1.weight"], p["layers.1.linear1.weight"]));
  EXPECT_FALSE(torch::equal(p["layers.0.linear2.weight"], p["layers.1.linear2.weight"]));
}

TEST(TransformerStack, CopiedWeightsAreNotShared) {
  TransformerStack stack(32, small_config());
  auto p = stack->named_parameters();
  {
    torch::NoGradGuard no_grad;
    p["layers.0.self_attn.in_proj_weight"].add_(1.0);
  }
  EXPECT_FALSE(torch::equal(p["layers.0.self_attn.in_proj_weight"], p["layers.1.self_attn.in_proj_weight"]));
}

TEST(TransformerStack, InitialisesLikeTheAuthors) {
  torch::manual_seed(11);
  TransformerStack stack(256, TransformerConfig{2, 4, 256, 0.1});
  auto p = stack->named_parameters();
  const double d = 256;
  // xavier_uniform on [3d, d]: bound √(6 / (d + 3d)).
  // (The largest of 196,608 uniform draws falls below 0.95 of the bound with probability
  // 0.95^196608, i.e. never.)
  EXPECT_LE(p["layers.0.self_attn.in_proj_weight"].abs().max().item<double>(), std::sqrt(6.0 / (4 * d)));
  EXPECT_GT(p["layers.0.self_attn.in_proj_weight"].abs().max().item<double>(), 0.95 * std::sqrt(6.0 / (4 * d)));
  // The default Linear init: U(−1/√d, 1/√d).
  EXPECT_LE(p["layers.0.self_attn.out_proj.weight"].abs().max().item<double>(), 1.0 / std::sqrt(d));
  // kaiming_normal fan_in: std √(2/d). Tolerance (sampling, not rounding): the standard error
  // of a standard deviation from n = 256 · 256 draws is σ/√(2n) = 0.28% of σ; 3% is 11 of them,
  // so any CPU's normal generator passes unless it is wrong.
  EXPECT_NEAR(p["layers.1.linear1.weight"].std().item<double>(), std::sqrt(2.0 / d), 0.03 * std::sqrt(2.0 / d));
  for (const char* bias : {"layers.0.self_attn.in_proj_bias", "layers.0.self_attn.out_proj.bias",
                           "layers.0.linear1.bias", "layers.1.linear2.bias", "layers.1.norm1.bias"})
    EXPECT_EQ(p[bias].abs().max().item<double>(), 0.0) << bias;
  EXPECT_TRUE(torch::equal(p["layers.1.norm2.weight"], torch::ones({256})));
}

TEST(TransformerStack, ParameterCountOfTheAlignmentTowers) {
  EXPECT_EQ(testing::parameter_count(*TransformerStack(128, TransformerConfig{})), 199168);
}

TEST(TransformerLayer, DropoutActsOnlyInTraining) {
  TransformerLayer layer(32, small_config());
  const torch::Tensor x = torch::randn({1, 64, 32});
  const AttentionBand band = full_resolution_band(AttentionConfig{});
  layer->eval();
  const torch::Tensor a = layer(x, band, torch::Tensor());
  EXPECT_TRUE(torch::equal(layer(x, band, torch::Tensor()), a));
  layer->train();
  // Dropout of 0.5 zeroes half the activations: outputs move by their own size (≈ 1), not 1e-3.
  EXPECT_GT((layer(x, band, torch::Tensor()) - a).abs().max().item<double>(), 1e-3);
}

}  // namespace
}  // namespace dancepro::nn
