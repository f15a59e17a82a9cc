#include "dancepro/nn/weight_init.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

namespace dancepro::nn {
namespace {

TEST(KaimingInit, DrawsNormalWithVarianceTwoOverFanIn) {
  torch::manual_seed(5);
  const torch::Tensor weight = torch::empty({128, 126, 32});  // a Conv1d: fan_in = 126 · 32
  const torch::Tensor bias = torch::ones({128});
  kaiming_init(weight, bias);
  const double expected = std::sqrt(2.0 / (126 * 32));
  // Tolerances (sampling, not rounding): from n = 128 · 126 · 32 = 516,096 draws the standard
  // error of the standard deviation is σ/√(2n) = 0.098% of σ and that of the mean σ/√n = 0.14%
  // of σ; 1% is 10 and 7 of them, so any CPU's normal generator passes unless it is wrong.
  EXPECT_NEAR(weight.std().item<double>(), expected, 0.01 * expected);
  EXPECT_NEAR(weight.mean().item<double>(), 0.0, 0.01 * expected);
  EXPECT_EQ(bias.abs().max().item<double>(), 0.0);
}

TEST(KaimingInit, AcceptsALayerWithoutBias) {
  const torch::Tensor weight = torch::zeros({64, 60});
  kaiming_init(weight, {});
  EXPECT_GT(weight.abs().max().item<double>(), 0.0);
}

}  // namespace
}  // namespace dancepro::nn
