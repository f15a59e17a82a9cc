#include "dancepro/nn/affinity.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

namespace dancepro::nn {
namespace {

// The authors' Euclidean_dist before normalisation: a broadcast [B, Tm, Ta, d] difference.
torch::Tensor broadcast_distance(const torch::Tensor& motion, const torch::Tensor& music) {
  const torch::Tensor a = motion.transpose(1, 2).unsqueeze(2);  // [B, Tm, 1, d]
  const torch::Tensor b = music.transpose(1, 2).unsqueeze(1);   // [B, 1, Ta, d]
  return (a - b).pow(2).sum(-1).sqrt();
}

TEST(Affinity, EqualsTheBroadcastEuclideanDistance) {
  const torch::Tensor motion = torch::randn({2, 16, 40});
  const torch::Tensor music = torch::randn({2, 16, 30});
  const torch::Tensor d = affinity(motion, music);
  ASSERT_EQ(d.sizes(), (std::vector<std::int64_t>{2, 40, 30}));
  EXPECT_LT((d - broadcast_distance(motion, music)).abs().max().item<double>(), 1e-5);
}

TEST(Affinity, IsAccurateForLayerNormSizedLatentsWithACommonOffset) {
  // Latents of norm ≈ √128 around a shared offset of 5 (a LayerNorm bias): the centring keeps
  // the float32 expansion close to the exact distances.
  const torch::Tensor offset = torch::full({1, 128, 1}, 5.0, torch::kFloat64);
  const torch::Tensor motion = torch::randn({1, 128, 300}, torch::kFloat64) + offset;
  const torch::Tensor music = torch::randn({1, 128, 200}, torch::kFloat64) + offset;
  const torch::Tensor exact = broadcast_distance(motion, music);
  const torch::Tensor got = affinity(motion.to(torch::kFloat32), music.to(torch::kFloat32));
  EXPECT_LT((got.to(torch::kFloat64) - exact).abs().max().item<double>(), 2e-5);
}

TEST(Affinity, InFloat64KeepsNearlyEqualLatentsApart) {
  const torch::Tensor music = torch::randn({1, 128, 20}, torch::kFloat64);
  const torch::Tensor motion = music + 1e-4 * torch::randn({1, 128, 20}, torch::kFloat64);
  const torch::Tensor exact = broadcast_distance(motion, music);
  const torch::Tensor got = affinity(motion, music, torch::kFloat64);
  EXPECT_LT((got - exact).abs().max().item<double>(), 1e-9);
}

TEST(Affinity, ClampsRoundingBelowZero) {
  const torch::Tensor same = torch::randn({1, 128, 10}) * 30;
  const torch::Tensor d = affinity(same, same);  // the diagonal's D² rounds around 0
  EXPECT_TRUE(torch::isfinite(d).all().item<bool>());
  EXPECT_GE(d.min().item<double>(), 0.0);
  EXPECT_LT(affinity(same, same, torch::kFloat64).diagonal(0, 1, 2).abs().max().item<double>(), 1e-3);
}

TEST(MinMaxNormalise, BatchScopeUsesOneMinimumAndMaximum) {
  const torch::Tensor d = torch::tensor({1.0f, 2.0f, 3.0f, 5.0f}).view({2, 1, 2});
  const torch::Tensor n = minmax_normalise(d);
  EXPECT_TRUE(torch::allclose(n, torch::tensor({0.0f, 0.25f, 0.5f, 1.0f}).view({2, 1, 2})));
}

TEST(MinMaxNormalise, ItemScopeNormalisesEachItemAlone) {
  const torch::Tensor d = torch::tensor({1.0f, 2.0f, 3.0f, 5.0f}).view({2, 1, 2});
  const torch::Tensor n = minmax_normalise(d, MinMaxScope::Item);
  EXPECT_TRUE(torch::allclose(n, torch::tensor({0.0f, 1.0f, 0.0f, 1.0f}).view({2, 1, 2})));
}

TEST(MinMaxNormalise, MapsAConstantMatrixToZero) {
  EXPECT_EQ(minmax_normalise(torch::full({1, 3, 3}, 2.0f)).abs().max().item<double>(), 0.0);
}

}  // namespace
}  // namespace dancepro::nn
