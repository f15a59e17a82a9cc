#include "dancepro/nn/enhance_net.hpp"

#include <gtest/gtest.h>

#include "authors_reference.hpp"
#include "dancepro/io/error.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::nn {
namespace {

using testing::parameter_count;
const std::vector<int> kStrides{2, 2, 2};

// A column-stochastic alignment: the real T×T block random with unit column sums, the identity
// on padded frames (the stage-2 form, DESIGN §5.4).
torch::Tensor stage_two_alignment(std::int64_t T, std::int64_t total) {
  torch::manual_seed(9);
  torch::Tensor w = torch::eye(total).unsqueeze(0).clone();
  const torch::Tensor block = torch::rand({T, T});
  w[0].slice(0, 0, T).slice(1, 0, T).copy_(block / block.sum(0, true));
  return w;
}

TEST(EnhanceNet, HasTheAuthorsParameterCounts) {
  EnhanceNet net(EnhanceNetConfig{});
  EXPECT_EQ(parameter_count(*net), 2270652);
  EXPECT_EQ(parameter_count(*net, "dance_enc.convs."), 1434048);
  EXPECT_EQ(parameter_count(*net, "dance_enc.transformer."), 791552);
  EXPECT_EQ(parameter_count(*net, "decoder."), 45052);
}

TEST(EnhanceNet, GivesDirectionsOfTheInputShapeZeroOnPadding) {
  EnhanceNet net(EnhanceNetConfig{});
  const std::int64_t total = 192;
  const torch::Tensor alignment = pool_alignment(torch::eye(total).expand({2, total, total}), kStrides);
  const torch::Tensor out =
      net(torch::randn({2, 60, total}), alignment, testing::padding_from_lengths({192, 77}, total));
  EXPECT_EQ(out.sizes(), (std::vector<std::int64_t>{2, 60, total}));
  EXPECT_EQ(out[1].slice(1, 77, total).abs().max().item<double>(), 0.0);
  EXPECT_GT(out[1].slice(1, 0, 77).abs().max().item<double>(), 0.0);
}

TEST(EnhanceNet, RealOutputsDoNotDependOnThePaddedLength) {
  // DESIGN §5.4: independent whenever T̄ ≥ 8⌊(T−1)/8⌋ + 121; T = 100 gives 217, so 224.
  torch::manual_seed(2);
  EnhanceNet net(EnhanceNetConfig{});
  net->eval();
  const std::int64_t T = 100;
  const torch::Tensor directions = torch::randn({1, 60, T});
  const auto run = [&](std::int64_t total) {
    namespace F = torch::nn::functional;
    return net(F::pad(directions, F::PadFuncOptions({0, total - T})),
               pool_alignment(stage_two_alignment(T, total), kStrides),
               testing::padding_from_lengths({T}, total));
  };
  const torch::Tensor shortest = run(224), longer = run(320);
  // Exact in exact arithmetic; oneDNN picks kernels by shape and CPU, so the two lengths may sum
  // in different orders. Tolerance: two orders of the reductions each output passes through, at
  // the outputs' magnitude — the strided convs (60·32, 64·32, 128·32 terms), per Transformer
  // layer eight 256-wide sums (projections, FF, LayerNorms), 64-wide scores and the 15-key band
  // (softmax and context), the warp over ≤ 40 latent frames, and the decoder's 256-, 128- and
  // 64-wide Linears after 2-tap interpolations. A padding leak changes outputs by their magnitude.
  const double transformer = 8 * 256 + 64 + 15 + 15;
  const double tolerance = test::reordering_bound(longer.slice(2, 0, T).abs().max().item<double>(),
                                                  {60 * 32, 64 * 32, 128 * 32, transformer, transformer, 40,
                                                   2 + 256, 2 + 128, 2 + 64});
  EXPECT_LT((shortest.slice(2, 0, T) - longer.slice(2, 0, T)).abs().max().item<double>(), tolerance);
}

TEST(EnhanceNet, RejectsAnAlignmentAtFullResolution) {
  EnhanceNet net(EnhanceNetConfig{});
  EXPECT_THROW(net(torch::randn({1, 60, 160}), torch::eye(160).unsqueeze(0), torch::Tensor()), Error);
}

EnhanceNetConfig residual_config() {
  EnhanceNetConfig config;
  config.residual = true;
  return config;
}

TEST(EnhanceNet, AResidualNetworkStartsAsTheWarpAndLearnsACorrection) {
  EnhanceNet net(residual_config());
  EXPECT_EQ(parameter_count(*net), 2270652);  // the same weights, the last layer starting at zero
  const std::int64_t total = 192;
  const torch::Tensor padding = testing::padding_from_lengths({192, 77}, total);
  const torch::Tensor warped = torch::randn({2, 60, total}).masked_fill(padding.unsqueeze(1), 0.0);
  const torch::Tensor alignment = pool_alignment(torch::eye(total).expand({2, total, total}), kStrides);
  const torch::Tensor directions = torch::randn({2, 60, total});
  // Exact on any CPU: a zero layer adds +0 to each warped value.
  EXPECT_TRUE(torch::equal(net(directions, alignment, padding, warped), warped));
  {
    torch::NoGradGuard no_grad;
    net->decoder->layers[2]->as<torch::nn::Linear>()->bias.fill_(0.5);
  }
  const torch::Tensor corrected = net(directions, alignment, padding, warped);
  // A correction of 0.5 on every real frame, none on the padding. Tolerance: (x + 0.5) − x rounds
  // twice at the values' magnitude.
  const torch::Tensor real = (corrected - warped).slice(2, 0, 77);
  EXPECT_LT((real - 0.5).abs().max().item<double>(),
            test::rounding_bound(warped.abs().max().item<double>() + 0.5, {2}));
  EXPECT_EQ(corrected[1].slice(1, 77, total).abs().max().item<double>(), 0.0);
}

TEST(EnhanceNet, AResidualNetworkNeedsTheWarpedDirections) {
  EnhanceNet net(residual_config());
  const torch::Tensor alignment = pool_alignment(torch::eye(64).unsqueeze(0), kStrides);
  EXPECT_THROW(net(torch::randn({1, 60, 64}), alignment, torch::Tensor()), Error);
  EXPECT_THROW(net(torch::randn({1, 60, 64}), alignment, torch::Tensor(), torch::zeros({1, 60, 32})), Error);
}

TEST(EnhanceNet, RunsOnCudaAsOnTheCpu) {
  if (!torch::cuda::is_available()) GTEST_SKIP() << "no CUDA device";
  torch::manual_seed(8);
  EnhanceNet net(EnhanceNetConfig{});
  net->eval();
  const std::int64_t T = 100, total = 224;
  const torch::Tensor directions = torch::randn({1, 60, total});
  const torch::Tensor alignment = pool_alignment(stage_two_alignment(T, total), kStrides);
  const torch::Tensor padding = testing::padding_from_lengths({T}, total);
  const torch::Tensor cpu = net(directions, alignment, padding);
  net->to(torch::kCUDA);
  const torch::Tensor gpu = net(directions.cuda(), alignment.cuda(), padding.cuda()).cpu();
  // Tolerance: TF32 rounds each GPU matmul's and convolution's inputs to 11 significant bits,
  // 2u = 2^-10 ≈ 1e-3 relative per product; through the convs, the two Transformer layers, the
  // warp and the decoder's Linears (about 20 chained reductions, first-order model) that is
  // 2e-2 of the outputs' magnitude.
  EXPECT_LT((gpu - cpu).abs().max().item<double>(), 2e-2 * cpu.abs().max().item<double>());
}

TEST(PoolAlignment, KeepsColumnSums) {
  const torch::Tensor w = stage_two_alignment(50, 64);
  const torch::Tensor pooled = pool_alignment(w, kStrides);
  ASSERT_EQ(pooled.sizes(), (std::vector<std::int64_t>{1, 8, 8}));
  // Tolerance: W's column entries 1/count are rounded once (≤ u of their total, 1); a pooled
  // column sums 8 · 8 of them (total 8, divided by 8), then the test sums the 8 pooled entries:
  // 1 + 64 + 8 terms' worth of γ at magnitude 1, in float32.
  EXPECT_LT((pooled.sum(1) - 1).abs().max().item<double>(), test::rounding_bound(1.0, {1, 64, 8}));
}

TEST(PoolAlignment, IsTheBlockSumOverTheFactor) {
  const torch::Tensor w = torch::rand({1, 64, 64});
  const torch::Tensor pooled = pool_alignment(w, kStrides);
  const double block = w[0].slice(0, 16, 24).slice(1, 40, 48).sum().item<double>() / 8;
  // Tolerance: both sum the same 64 positive values (≤ 1 each, total ≤ 64, then / 8) in float32,
  // in orders that may differ.
  EXPECT_NEAR(pooled[0][2][5].item<double>(), block, test::reordering_bound(64.0 / 8, {64}));
}

TEST(Warp, IdentityAlignmentReturnsTheInput) {
  const torch::Tensor latent = torch::randn({2, 16, 24});
  const torch::Tensor identity = pool_alignment(torch::eye(192).expand({2, 192, 192}), kStrides);
  // Exact on any CPU: the pooled identity is 0 and 1 (8 ones / 8), and a sum of one product by 1
  // and zeros is exact in any order.
  EXPECT_TRUE(torch::equal(warp(latent, identity), latent));
}

TEST(Warp, AveragesTheMotionFramesMatchedToAMusicFrame) {
  const torch::Tensor latent = torch::tensor({1.0f, 3.0f, 10.0f}).view({1, 1, 3});
  // Music frame 0 ← motion frames 0 and 1 (a column with two cells, normalised); 1 ← 2; 2 ← 2.
  const torch::Tensor w = torch::tensor({0.5f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f}).view({1, 3, 3});
  // Exact on any CPU: halves and ones of small integers.
  EXPECT_TRUE(torch::equal(warp(latent, w), torch::tensor({2.0f, 10.0f, 10.0f}).view({1, 1, 3})));
}

TEST(Decoder, UpsamplesLinearlyWithoutAlignedCorners) {
  Decoder decoder(1, DecoderConfig{{1}, {2}});
  {
    torch::NoGradGuard no_grad;
    auto linear = decoder->layers[0]->as<torch::nn::Linear>();
    linear->weight.fill_(1.0);
    linear->bias.zero_();
  }
  // Source positions (t + 0.5)/2 − 0.5 = −0.25, 0.25, 0.75, 1.25, clamped to [0, 1].
  const torch::Tensor out = decoder(torch::tensor({0.0f, 1.0f}).view({1, 1, 2}));
  // Exact on any CPU: interpolation weights 0.25 and 0.75 of 0 and 1, a weight of 1, no bias.
  EXPECT_TRUE(torch::equal(out, torch::tensor({0.0f, 0.25f, 0.75f, 1.0f}).view({1, 1, 4})));
}

}  // namespace
}  // namespace dancepro::nn
