#include "dancepro/audio/numpy_sum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dancepro::audio {
namespace {

TEST(PairwiseSum, AddsShortRunsInEightInterleavedPartialSums) {
  // 2^24 + 1 rounds back to 2^24 in float32. Sequentially every 1 is lost; numpy's eight partial
  // sums pair a[0] with a[8] (lost once) and add the other fourteen 1s among themselves first.
  std::vector<float> values(16, 1.0f);
  values[0] = 16777216.0f;
  float sequential = 0.0f;
  for (const float v : values) sequential += v;
  EXPECT_EQ(sequential, 16777216.0f);
  EXPECT_EQ(pairwise_sum(values), 16777216.0f + 14.0f);
}

TEST(PairwiseSum, SplitsLongRunsInHalvesAtMultiplesOfEight) {
  // 300 values split 144 + 156, then 72 + 72 and 72 + 84. A run of 72 that starts with 2^24
  // sums to 2^24 + 62 (its partial sum r0 loses eight 1s, and 2^24 + 9 rounds to 2^24 + 8), so
  // the halves are 2^24 + 134 and 2^24 + 146, and the total 2^25 + 280 (exact: a multiple of 4).
  std::vector<float> values(300, 1.0f);
  values[0] = 16777216.0f;
  values[144] = 16777216.0f;
  EXPECT_EQ(pairwise_sum(std::span<const float>(values).subspan(0, 72)), 16777216.0f + 62.0f);
  EXPECT_EQ(pairwise_sum(values), 33554432.0f + 280.0f);
  EXPECT_EQ(pairwise_sum(std::vector<float>(300, 0.5f)), 150.0f);
}

TEST(PairwiseSum, SumsFewerThanEightValuesSequentially) {
  const std::vector<float> values = {16777216.0f, 1.0f, 1.0f};
  EXPECT_EQ(pairwise_sum(values), 16777216.0f);
}

TEST(NumpyMean, IsThePairwiseSumOverTheCountInFloat32) {
  const std::vector<float> values = {1, 2, 3, 4};
  EXPECT_EQ(numpy_mean(values), 2.5f);
}

TEST(NumpyStd, UsesDdofInTheDenominator) {
  const std::vector<float> values = {1, 2, 3, 4};
  // Within 4 ulps: an exact sum of squared deviations of small numbers, one division, one root.
  EXPECT_FLOAT_EQ(numpy_std(values, 1), std::sqrt(5.0f / 3.0f));
  EXPECT_FLOAT_EQ(numpy_std(values, 0), std::sqrt(1.25f));
}

}  // namespace
}  // namespace dancepro::audio
