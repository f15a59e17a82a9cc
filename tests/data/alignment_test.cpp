#include "dancepro/data/alignment.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <random>

#include "dancepro/io/error.hpp"
#include "dancepro/nn/enhance_net.hpp"
#include "dancepro/nn/losses.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::data {
namespace {

std::vector<double> wavy_gt(int frames, std::uint32_t seed) {
  // A monotone map from music frames to amateur frames with slopes between 0.4 and 2.5.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> slope(0.4, 2.5);
  std::vector<double> steps(frames - 1);
  for (auto& s : steps) s = slope(rng);
  double total = 0;
  for (double s : steps) total += s;
  std::vector<double> gt(frames, 0.0);
  for (int j = 1; j < frames; ++j) gt[j] = gt[j - 1] + steps[j - 1] * (frames - 1) / total;
  gt.back() = frames - 1;
  return gt;
}

torch::Tensor dense(const SparseAlignment& w, int total) {
  auto m = torch::zeros({total, total}, torch::kFloat32);
  auto a = m.accessor<float, 2>();
  for (const auto& e : w.entries) a[e.row][e.col] += e.weight;
  return m;
}

TEST(Alignment, GroundTruthColumnsSumToOneAndAverageToTheIndex) {
  const auto gt = wavy_gt(300, 1);
  const auto w = gt_alignment(gt);
  const auto m = dense(w, 300).to(torch::kFloat64);
  // Tolerances: a column's two weights ceil(g) − g and g − floor(g) are exact in float64 and
  // rounded once to float32, u of each; summed in float64 they total 1 within u. Their mean
  // row floor(g)·w₁ + ceil(g)·w₂ is g exactly, and the roundings move it by u·g ≤ u·299.
  EXPECT_TRUE(torch::allclose(m.sum(0), torch::ones({300}, torch::kFloat64), 0, test::rounding_bound(1.0, {1})));
  const auto expectation = (m * torch::arange(300, torch::kFloat64).unsqueeze(1)).sum(0);
  for (int j = 0; j < 300; ++j) EXPECT_NEAR(expectation[j].item<double>(), gt[j], test::rounding_bound(gt[j], {1}));
}

TEST(Alignment, RejectsAnIndexOutsideTheDance) {
  std::vector<double> gt = {0.0, 1.5, 3.2};
  EXPECT_THROW(gt_alignment(gt), Error);
}

TEST(Alignment, PooledFromEntriesEqualsPoolingTheDenseMatrix) {
  const int frames = 250, total = 264;  // padding, T̄ a multiple of 8
  const auto w = gt_alignment(wavy_gt(frames, 2));
  const auto expected = nn::pool_alignment(dense(w, total).unsqueeze(0), std::vector<int>{2, 2, 2})[0];
  std::vector<float> pooled(33 * 33, 0.0f);
  add_pooled_alignment(w, total, 8, false, pooled);
  const auto got = torch::from_blob(pooled.data(), {33, 33}, torch::kFloat32);
  // Tolerance: a pooled cell sums at most 8 × 8 positive weights (8 columns of total 1 each,
  // scaled by 1/8 exactly), so at most 1, in two orders in float32.
  EXPECT_TRUE(torch::allclose(got, expected, 0, test::reordering_bound(1.0, {64})))
      << (got - expected).abs().max().item<float>();
}

TEST(Alignment, IdentityPaddingMatchesTheDenseIdentity) {
  const int frames = 100, total = 128;
  const auto w = gt_alignment(wavy_gt(frames, 3));
  auto m = dense(w, total);
  for (int i = frames; i < total; ++i) m[i][i] = 1.0f;
  const auto expected = nn::pool_alignment(m.unsqueeze(0), std::vector<int>{2, 2, 2})[0];
  std::vector<float> pooled(16 * 16, 0.0f);
  add_pooled_alignment(w, total, 8, true, pooled);
  // Tolerance: as above, a cell sums at most 64 positive weights of total ≤ 1.
  EXPECT_TRUE(torch::allclose(torch::from_blob(pooled.data(), {16, 16}, torch::kFloat32), expected, 0,
                              test::reordering_bound(1.0, {64})));
}

TEST(Alignment, AnchorsEqualTheDenseArgmax) {
  const int frames = 400;
  const auto w = gt_alignment(wavy_gt(frames, 4));
  const auto expected = nn::anchor_indices(dense(w, frames).unsqueeze(0))[0];
  const auto got = anchor_indices(w);
  for (int t = 0; t < frames; ++t) ASSERT_EQ(got[t], expected[t].item<std::int64_t>()) << "row " << t;
}

TEST(Alignment, PathAlignmentIsTheColumnNormalisedPathMatrix) {
  const align::Path path = {{0, 0}, {1, 0}, {1, 1}, {2, 2}, {3, 2}, {4, 2}, {4, 3}, {5, 4}, {5, 5}};
  const auto w = path_alignment(path, 6);
  const auto expected = align::path_matrix(path, 6, 6, align::PathMatrix::ColumnNormalised);
  const auto m = dense(w, 6);
  // Exact on any CPU: both are the one float division 1 / count.
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) EXPECT_EQ(m[i][j].item<float>(), expected(i, j));
}

TEST(Alignment, CropKeepsColumnsStochasticByMovingRowsToTheEdge) {
  const auto gt = wavy_gt(500, 5);
  const CropWindow window{120, 200};
  const auto w = crop_alignment(gt_alignment(gt), window);
  EXPECT_EQ(w.frames, 200);
  const auto m = dense(w, 200);
  // Tolerance: a cropped column holds its two rounded weights (u of 1), added into one cell
  // where the crop moves both rows to the edge, and summed with zeros: 3 roundings at 1.
  EXPECT_TRUE(torch::allclose(m.sum(0), torch::ones({200}), 0, test::rounding_bound(1.0, {3})));
  for (const auto& e : w.entries) {
    EXPECT_GE(e.row, 0);
    EXPECT_LT(e.row, 200);
  }
  // A column whose ground truth lies inside the window keeps it exactly.
  for (int j = 0; j < 200; ++j) {
    const double g = gt[window.start + j] - window.start;
    if (g < 0 || g > 199) continue;
    const double mean = (m.select(1, j) * torch::arange(200, torch::kFloat32)).sum().item<double>();
    // Tolerance: the weights' rounding (u·g), the two products' and their float32 sum (zeros
    // add exactly): 4 roundings at g ≤ 199.
    EXPECT_NEAR(mean, g, test::rounding_bound(std::max(g, 1.0), {4})) << "column " << j;
  }
}

TEST(Alignment, WarpedFramesAreTheColumnsAverageOfTheMatchedFrames) {
  const auto gt = wavy_gt(120, 6);
  const auto w = gt_alignment(gt);
  // Two channels: the frame index and a constant — warped, the index becomes gt itself (the
  // columns' mean row) and the constant stays (the columns sum to 1).
  std::vector<float> frames(240);
  for (int i = 0; i < 120; ++i) {
    frames[2 * i] = static_cast<float>(i);
    frames[2 * i + 1] = 1.0f;
  }
  const std::vector<float> warped = warp_frames(w, frames, 2);
  ASSERT_EQ(warped.size(), 240u);
  for (int j = 0; j < 120; ++j) {
    // Tolerance: the two weights rounded once, two products and one sum in float32 at g ≤ 119
    // (and at 1 for the constant).
    EXPECT_NEAR(warped[2 * j], gt[j], test::rounding_bound(std::max(gt[j], 1.0), {4})) << "frame " << j;
    EXPECT_NEAR(warped[2 * j + 1], 1.0, test::rounding_bound(1.0, {3})) << "frame " << j;
  }
  EXPECT_THROW(warp_frames(w, std::vector<float>(239), 2), Error);
}

}  // namespace
}  // namespace dancepro::data
