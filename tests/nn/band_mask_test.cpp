#include "dancepro/nn/band_mask.hpp"

#include <gtest/gtest.h>

#include "authors_reference.hpp"

namespace dancepro::nn {
namespace {

const std::vector<int> kDanceEncStrides{2, 2, 2};

// The band's additive value at offset k, beyond the window included.
double value_at(const AttentionBand& band, int k) {
  if (k < band.first_offset || k > band.last_offset()) return band.beyond_value;
  return band.values[static_cast<std::size_t>(k - band.first_offset)];
}

TEST(AttentionBand, FullResolutionIsTheCodesAsymmetricBand) {
  const AttentionBand band = full_resolution_band(AttentionConfig{});
  EXPECT_EQ(band.first_offset, -50);
  EXPECT_EQ(band.last_offset(), 49);
  for (float v : band.values) EXPECT_EQ(v, 0.0f);
  EXPECT_EQ(band.beyond_value, -1e5);
}

TEST(AttentionBand, SymmetricOptionIsEquationFour) {
  AttentionConfig config;
  config.band_symmetric = true;
  const AttentionBand band = full_resolution_band(config);
  EXPECT_EQ(band.first_offset, -49);
  EXPECT_EQ(band.last_offset(), 49);
}

TEST(AttentionBand, FullResolutionBandEqualsTheAuthorsDenseMask) {
  const AttentionBand band = full_resolution_band(AttentionConfig{});
  const torch::Tensor mask = testing::authors_attention_mask(300);
  const auto m = mask.accessor<float, 2>();
  for (int i = 0; i < 300; ++i)
    for (int j = 0; j < 300; ++j) ASSERT_EQ(m[i][j], value_at(band, j - i)) << i << ", " << j;
}

TEST(AttentionBand, PooledBandEqualsTheAuthorsPooledDenseMask) {
  const AttentionBand band = pooled_band(full_resolution_band(AttentionConfig{}), kDanceEncStrides);
  const torch::Tensor mask = testing::authors_latent_mask(64);
  const auto m = mask.accessor<float, 2>();
  // Exact on any CPU: each pooling level averages four values and doubles them, so the entries
  // stay multiples of 1e5 / 2^3 = 12,500 below 2^24, which float32 holds exactly.
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) ASSERT_EQ(m[i][j], value_at(band, j - i)) << i << ", " << j;
}

TEST(AttentionBand, PooledBandHasTheValuesOfDesign) {
  // DESIGN §5.4 "Masks at latent resolution", derived by hand from the 8×8 block sums.
  const AttentionBand band = pooled_band(full_resolution_band(AttentionConfig{}), kDanceEncStrides);
  for (int k = -5; k <= 5; ++k) EXPECT_EQ(value_at(band, k), 0.0) << k;
  EXPECT_EQ(value_at(band, -6), -187500.0);
  EXPECT_EQ(value_at(band, 6), -262500.0);
  EXPECT_EQ(value_at(band, -7), -762500.0);
  EXPECT_EQ(value_at(band, 7), -787500.0);
  EXPECT_EQ(band.first_offset, -7);
  EXPECT_EQ(band.last_offset(), 7);
  EXPECT_EQ(band.beyond_value, -800000.0);
}

TEST(AttentionBand, StrideOneKeepsTheBand) {
  const AttentionBand band = full_resolution_band(AttentionConfig{});
  const std::vector<int> ones{1, 1, 1};
  const AttentionBand same = pooled_band(band, ones);
  EXPECT_EQ(same.first_offset, band.first_offset);
  EXPECT_EQ(same.values, band.values);
  EXPECT_EQ(same.beyond_value, band.beyond_value);
}

}  // namespace
}  // namespace dancepro::nn
