#include "dancepro/nn/losses.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <array>
#include <cmath>

#include "authors_reference.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::nn {
namespace {

using Point = std::array<double, 2>;

// ‖x − y + ε‖₂, as nn.PairwiseDistance.
double distance(const Point& x, const Point& y, double eps = 1e-6) {
  return std::hypot(x[0] - y[0] + eps, x[1] - y[1] + eps);
}

torch::Tensor latents(const std::vector<Point>& frames) {
  torch::Tensor t = torch::empty({1, 2, static_cast<std::int64_t>(frames.size())});
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (int a = 0; a < 2; ++a) t[0][a][static_cast<std::int64_t>(i)] = frames[i][static_cast<std::size_t>(a)];
  return t;
}

// With T̄ = 4 the only shift is r = 2, so negative t is frame (t + 2) mod 4.
double hand_triplet(const std::vector<Point>& motion, const std::vector<Point>& music,
                    const std::vector<int>& anchors) {
  double sum = 0;
  for (int t = 0; t < 4; ++t) {
    const Point& a = music[static_cast<std::size_t>(anchors[static_cast<std::size_t>(t)])];
    const double margin = distance(a, motion[static_cast<std::size_t>(t)]) -
                          distance(a, motion[static_cast<std::size_t>((t + 2) % 4)]) + 1.0;
    sum += std::max(0.0, margin);
  }
  return sum / 4;
}

// Tolerance for the float32 loss against hand_triplet in double: per frame two distances (the
// ε shift, two squares, a sum and a root: about 6 roundings each of the distance) and the margin
// (2 roundings of at most d₊ + d₋ + 1), then the mean over 4 frames (a 4-term sum and a division):
// the bound at the magnitude Σ_t (d₊ + d₋ + 1), divided by 4 as the loss is.
double hand_triplet_tolerance(const std::vector<Point>& motion, const std::vector<Point>& music,
                              const std::vector<int>& anchors) {
  double magnitude = 0;
  for (int t = 0; t < 4; ++t) {
    const Point& a = music[static_cast<std::size_t>(anchors[static_cast<std::size_t>(t)])];
    magnitude += distance(a, motion[static_cast<std::size_t>(t)]) +
                 distance(a, motion[static_cast<std::size_t>((t + 2) % 4)]) + 1.0;
  }
  return test::rounding_bound(magnitude, {6, 2, 4, 1}) / 4;
}

const std::vector<Point> kMotion{{0, 0}, {1, 0}, {0, 2}, {3, 3}};
const std::vector<Point> kMusic{{0, 1}, {2, 0}, {1, 1}, {0, 0}};
const std::vector<int> kAnchors{1, 1, 3, 0};

TEST(TripletAlignmentLoss, MatchesAHandComputedCase) {
  at::Generator generator = at::detail::createCPUGenerator(1);
  const torch::Tensor loss = triplet_alignment_loss(latents(kMotion), latents(kMusic),
                                                    torch::tensor({1, 1, 3, 0}).view({1, 4}), generator);
  EXPECT_NEAR(loss.item<double>(), hand_triplet(kMotion, kMusic, kAnchors),
              hand_triplet_tolerance(kMotion, kMusic, kAnchors));
}

TEST(TripletAlignmentLoss, SumsOverTheBatch) {
  const std::vector<Point> motion2{{1, 1}, {0, 0}, {2, 2}, {0, 1}};
  const std::vector<int> anchors2{0, 2, 2, 3};
  at::Generator generator = at::detail::createCPUGenerator(1);
  const torch::Tensor loss = triplet_alignment_loss(
      torch::cat({latents(kMotion), latents(motion2)}), torch::cat({latents(kMusic), latents(kMusic)}),
      torch::tensor({1, 1, 3, 0, 0, 2, 2, 3}).view({2, 4}), generator);
  // The batch's losses are summed (one more rounding at their sum, ≤ 2 · 4).
  EXPECT_NEAR(loss.item<double>(),
              hand_triplet(kMotion, kMusic, kAnchors) + hand_triplet(motion2, kMusic, anchors2),
              hand_triplet_tolerance(kMotion, kMusic, kAnchors) + hand_triplet_tolerance(motion2, kMusic, anchors2) +
                  test::rounding_bound(8, {1}));
}

TEST(TripletAlignmentLoss, IsDeterministicForASeed) {
  const torch::Tensor motion = torch::randn({2, 8, 64});
  const torch::Tensor music = torch::randn({2, 8, 64});
  const torch::Tensor anchors = torch::randint(0, 64, {2, 64});
  at::Generator a = at::detail::createCPUGenerator(42), b = at::detail::createCPUGenerator(42);
  EXPECT_EQ(triplet_alignment_loss(motion, music, anchors, a).item<double>(),
            triplet_alignment_loss(motion, music, anchors, b).item<double>());
}

TEST(NegativeIndices, NeverPickTheFrameOrItsNeighbours) {
  at::Generator generator = at::detail::createCPUGenerator(3);
  const std::int64_t T = 12;
  const torch::Tensor negatives = negative_indices(500, T, generator);
  const torch::Tensor shift = (negatives - torch::arange(T).unsqueeze(0)).remainder(T);
  EXPECT_EQ(shift.min().item<std::int64_t>(), 2);
  EXPECT_EQ(shift.max().item<std::int64_t>(), T - 2);
}

TEST(AnchorIndices, TakeTheFirstMaximumAndZeroForEmptyRows) {
  const torch::Tensor alignment =
      torch::tensor({0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.5f}).view({1, 3, 3});
  EXPECT_TRUE(torch::equal(anchor_indices(alignment), torch::tensor({1, 0, 0}).view({1, 3})));
}

TEST(ReconstructionLoss, AveragesAbsoluteErrorsWithPaddingZeroedAndCounted) {
  const torch::Tensor prediction = torch::tensor({1.0f, -2.0f, 7.0f}).view({1, 1, 3});
  const torch::Tensor target = torch::zeros({1, 1, 3});
  const torch::Tensor loss = reconstruction_loss(prediction, target, testing::padding_from_lengths({2}, 3));
  // Tolerance: an exact sum of small integers, then one division by 3 or a multiplication by a
  // rounded 1/3 (2 roundings): within gtest's 4 ulps.
  EXPECT_FLOAT_EQ(loss.item<float>(), 1.0f);  // (1 + 2 + 0) / 3
}

TEST(VelocityLoss, MatchesAHandComputedCase) {
  // One bone of length 2. Predicted directions +x, +y, +5z; target +x throughout; frame 2 padded.
  const std::vector<int> parents{-1, 0};
  const torch::Tensor prediction =
      torch::tensor({1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 5.0f}).view({1, 3, 3}).transpose(1, 2).contiguous();
  const torch::Tensor target = torch::tensor({1.0f, 0.0f, 0.0f}).view({1, 3, 1}).repeat({1, 1, 3});
  const torch::Tensor loss = velocity_loss(prediction, target, torch::tensor({2.0f}),
                                           testing::padding_from_lengths({2}, 3), parents);
  // Step 0: X̂₀ − X̂₁ = (2, −2, 0), X₀ − X₁ = 0; step 1 ends on a padded frame: zeroed.
  // Tolerance: unit axis directions times 2 and their differences are exact, their sum too; the
  // mean is one division by 6 or a multiplication by a rounded 1/6: within gtest's 4 ulps.
  EXPECT_FLOAT_EQ(loss.item<float>(), 4.0f / 6.0f);
}

TEST(VelocityLoss, HasFiniteGradientsWhereThePredictionIsZeroed) {
  const torch::Tensor padding = testing::padding_from_lengths({40, 25}, 48);
  const torch::Tensor raw = torch::randn({2, 60, 48}).requires_grad_(true);
  const torch::Tensor prediction = raw.masked_fill(padding.unsqueeze(1), 0.0);
  velocity_loss(prediction, torch::randn({2, 60, 48}), torch::rand({20}) + 1, padding).backward();
  EXPECT_TRUE(torch::isfinite(raw.grad()).all().item<bool>());
}

}  // namespace
}  // namespace dancepro::nn
