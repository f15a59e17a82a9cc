#include "dancepro/nn/affinity.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "support/float_tolerance.hpp"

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
  // Tolerance: both forms sum d = 16 products per D² (the expansion two more terms), whose
  // absolute values total at most 2(‖a‖² + ‖b‖²); a D² error δ moves D by δ / (2D).
  const double norms = (motion.pow(2).sum(1).max() + music.pow(2).sum(1).max()).item<double>();
  const double tolerance = test::reordering_bound(2 * norms, {18}) / (2 * d.min().item<double>());
  EXPECT_LT((d - broadcast_distance(motion, music)).abs().max().item<double>(), tolerance);
}

TEST(Affinity, IsAccurateForLayerNormSizedLatentsWithACommonOffset) {
  // Latents of norm ≈ √128 around a shared offset of 5 (a LayerNorm bias): the centring keeps
  // the float32 expansion close to the exact distances.
  const torch::Tensor offset = torch::full({1, 128, 1}, 5.0, torch::kFloat64);
  const torch::Tensor motion = torch::randn({1, 128, 300}, torch::kFloat64) + offset;
  const torch::Tensor music = torch::randn({1, 128, 200}, torch::kFloat64) + offset;
  const torch::Tensor exact = broadcast_distance(motion, music);
  const torch::Tensor got = affinity(motion.to(torch::kFloat32), music.to(torch::kFloat32));
  // Tolerance: the float32 expansion of the centred latents a, b sums 128 products (and two
  // more terms) per D², of absolute values Σ|terms| = ‖a‖² + ‖b‖² + 2|a|ᵀ|b|; a D² error δ moves
  // D by δ / (2D). (Without the centring these norms, and the bound, would be 26 times larger.)
  const torch::Tensor centre = (motion.sum(2, true) + music.sum(2, true)) / 500.0;
  const torch::Tensor a = (motion - centre).abs(), b = (music - centre).abs();
  const torch::Tensor terms = a.pow(2).sum(1).unsqueeze(2) + b.pow(2).sum(1).unsqueeze(1) +
                              2 * torch::bmm(a.transpose(1, 2), b);
  const double tolerance = test::rounding_bound((terms / (2 * exact)).max().item<double>(), {130});
  EXPECT_LT((got.to(torch::kFloat64) - exact).abs().max().item<double>(), tolerance);
}

TEST(Affinity, InFloat64KeepsNearlyEqualLatentsApart) {
  const torch::Tensor music = torch::randn({1, 128, 20}, torch::kFloat64);
  const torch::Tensor motion = music + 1e-4 * torch::randn({1, 128, 20}, torch::kFloat64);
  const torch::Tensor exact = broadcast_distance(motion, music);
  const torch::Tensor got = affinity(motion, music, torch::kFloat64);
  // Tolerance: in float64 the D² expansion of 128-dim latents with ‖a‖² ≈ ‖b‖² ≈ 128 (200 at
  // most) errs by γ_130 · 4 · 200 ≈ 1.2e-11, and D ≈ 1.1e-3 turns that into
  // 1.2e-11 / (2 · 1.1e-3) ≈ 5e-9 on D, against distances 1e-3 that float32 would not resolve.
  const double norms = (motion.pow(2).sum(1).max() + music.pow(2).sum(1).max()).item<double>();
  const double tolerance = test::rounding_bound(2 * norms, {130}, test::kFloat64Roundoff) /
                           (2 * exact.min().item<double>());
  EXPECT_LT((got - exact).abs().max().item<double>(), tolerance);
}

TEST(Affinity, ClampsRoundingBelowZero) {
  const torch::Tensor same = torch::randn({1, 128, 10}) * 30;
  const torch::Tensor d = affinity(same, same);  // the diagonal's D² rounds around 0
  EXPECT_TRUE(torch::isfinite(d).all().item<bool>());
  EXPECT_GE(d.min().item<double>(), 0.0);
  // Tolerance: the float64 diagonal D² = ‖a‖² + ‖a‖² − 2‖a‖² cancels to its rounding error,
  // γ_130 · 4‖a‖² (‖a‖² ≤ 900 · 200 for these latents of scale 30); D is its square root.
  const double norms = (same.to(torch::kFloat64) - same.mean(2, true).to(torch::kFloat64)).pow(2).sum(1).max().item<double>();
  const double tolerance = std::sqrt(test::rounding_bound(4 * norms, {130}, test::kFloat64Roundoff));
  EXPECT_LT(affinity(same, same, torch::kFloat64).diagonal(0, 1, 2).abs().max().item<double>(), tolerance);
}

TEST(MinMaxNormalise, BatchScopeUsesOneMinimumAndMaximum) {
  const torch::Tensor d = torch::tensor({1.0f, 2.0f, 3.0f, 5.0f}).view({2, 1, 2});
  const torch::Tensor n = minmax_normalise(d);
  // Exact on any CPU: (d − 1) · (1/4) with small integers and a power-of-two reciprocal.
  EXPECT_TRUE(torch::equal(n, torch::tensor({0.0f, 0.25f, 0.5f, 1.0f}).view({2, 1, 2})));
}

TEST(MinMaxNormalise, ItemScopeNormalisesEachItemAlone) {
  const torch::Tensor d = torch::tensor({1.0f, 2.0f, 3.0f, 5.0f}).view({2, 1, 2});
  const torch::Tensor n = minmax_normalise(d, MinMaxScope::Item);
  // Exact on any CPU: (d − min) · 1/(max − min) with ranges of 1 and 2.
  EXPECT_TRUE(torch::equal(n, torch::tensor({0.0f, 1.0f, 0.0f, 1.0f}).view({2, 1, 2})));
}

TEST(MinMaxNormalise, MapsAConstantMatrixToZero) {
  EXPECT_EQ(minmax_normalise(torch::full({1, 3, 3}, 2.0f)).abs().max().item<double>(), 0.0);
}

}  // namespace
}  // namespace dancepro::nn
