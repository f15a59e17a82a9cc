#include "dancepro/nn/band_attention.hpp"

#include <gtest/gtest.h>

#include "authors_reference.hpp"

namespace dancepro::nn {
namespace {

struct Qkv {
  torch::Tensor q, k, v;
};

Qkv random_qkv(std::int64_t batch, std::int64_t heads, std::int64_t frames, std::int64_t dim,
               bool grad = false) {
  torch::manual_seed(7);
  const auto leaf = [&](double scale) {
    return (torch::randn({batch, heads, frames, dim}) * scale).requires_grad_(grad);
  };
  torch::Tensor q = leaf(2.0), k = leaf(2.0), v = leaf(1.0);
  return {q, k, v};
}

// Rows i of item b whose window [i + first, i + last] holds a key < lengths[b]: there band and
// dense attention must agree.
torch::Tensor comparable_rows(const std::vector<std::int64_t>& lengths, std::int64_t frames,
                              const AttentionBand& band) {
  torch::Tensor rows = torch::zeros({static_cast<std::int64_t>(lengths.size()), 1, frames, 1}, torch::kBool);
  for (std::size_t b = 0; b < lengths.size(); ++b)
    rows[static_cast<std::int64_t>(b)][0].slice(0, 0, std::min(frames, lengths[b] - band.first_offset)).fill_(true);
  return rows;
}

double max_difference(const torch::Tensor& a, const torch::Tensor& b, const torch::Tensor& rows) {
  return ((a - b).abs() * rows).max().item<double>();
}

TEST(BandAttention, EqualsDenseMaskedAttention) {
  const AttentionBand band = full_resolution_band(AttentionConfig{});
  const Qkv x = random_qkv(2, 2, 256, 8);
  const torch::Tensor banded = band_attention(x.q, x.k, x.v, band, {}, 0.0, false);
  const torch::Tensor dense = testing::dense_attention(x.q, x.k, x.v, testing::authors_attention_mask(256), {});
  EXPECT_LT((banded - dense).abs().max().item<double>(), 1e-5);
}

TEST(BandAttention, EqualsDenseMaskedAttentionWithKeyPadding) {
  const AttentionBand band = full_resolution_band(AttentionConfig{});
  const std::vector<std::int64_t> lengths{256, 150};
  const torch::Tensor padding = testing::padding_from_lengths(lengths, 256);
  const Qkv x = random_qkv(2, 2, 256, 8);
  const torch::Tensor banded = band_attention(x.q, x.k, x.v, band, padding, 0.0, false);
  const torch::Tensor dense =
      testing::dense_attention(x.q, x.k, x.v, testing::authors_attention_mask(256), padding);
  EXPECT_LT(max_difference(banded, dense, comparable_rows(lengths, 256, band)), 1e-5);
}

TEST(BandAttention, GivesTheSameResultForAnyBlockSize) {
  const AttentionBand band = full_resolution_band(AttentionConfig{});
  const std::vector<std::int64_t> lengths{256, 150};
  const torch::Tensor padding = testing::padding_from_lengths(lengths, 256);
  const Qkv x = random_qkv(2, 2, 256, 8);
  const torch::Tensor dense =
      testing::dense_attention(x.q, x.k, x.v, testing::authors_attention_mask(256), padding);
  for (std::int64_t block : {1, 7, 33, 100, 300})
    EXPECT_LT(max_difference(band_attention(x.q, x.k, x.v, band, padding, 0.0, false, block), dense,
                             comparable_rows(lengths, 256, band)),
              1e-5)
        << "block " << block;
}

TEST(BandAttention, GradientsEqualDenseMaskedAttention) {
  const AttentionBand band = full_resolution_band(AttentionConfig{});
  const std::vector<std::int64_t> lengths{256, 150};
  const torch::Tensor padding = testing::padding_from_lengths(lengths, 256);
  const torch::Tensor rows = comparable_rows(lengths, 256, band);
  const torch::Tensor weights = torch::randn({2, 2, 256, 8}) * rows;

  const Qkv a = random_qkv(2, 2, 256, 8, /*grad=*/true);
  (band_attention(a.q, a.k, a.v, band, padding, 0.0, false) * weights).sum().backward();
  const Qkv b = random_qkv(2, 2, 256, 8, /*grad=*/true);
  (testing::dense_attention(b.q, b.k, b.v, testing::authors_attention_mask(256), padding) * weights)
      .sum()
      .backward();
  EXPECT_LT((a.q.grad() - b.q.grad()).abs().max().item<double>(), 1e-5);
  EXPECT_LT((a.k.grad() - b.k.grad()).abs().max().item<double>(), 1e-5);
  EXPECT_LT((a.v.grad() - b.v.grad()).abs().max().item<double>(), 1e-5);
}

TEST(BandAttention, LatentBandEqualsTheAuthorsPooledMask) {
  // DanceEnc: the windowed band against the full pooled M₃, whose entries beyond the window
  // (−800,000) are included in the dense softmax.
  const std::vector<int> strides{2, 2, 2};
  const AttentionBand band = pooled_band(full_resolution_band(AttentionConfig{}), strides);
  const std::vector<std::int64_t> lengths{64, 23};
  const torch::Tensor padding = testing::padding_from_lengths(lengths, 64);
  const Qkv x = random_qkv(2, 4, 64, 16);
  const torch::Tensor banded = band_attention(x.q, x.k, x.v, band, padding, 0.0, false);
  const torch::Tensor dense = testing::dense_attention(x.q, x.k, x.v, testing::authors_latent_mask(64), padding);
  EXPECT_LT(max_difference(banded, dense, comparable_rows(lengths, 64, band)), 1e-5);
}

TEST(BandAttention, SymmetricBandEqualsItsDenseMask) {
  AttentionConfig config;
  config.band_symmetric = true;
  const Qkv x = random_qkv(1, 2, 200, 8);
  const torch::Tensor banded = band_attention(x.q, x.k, x.v, full_resolution_band(config), {}, 0.0, false);
  const torch::Tensor dense =
      testing::dense_attention(x.q, x.k, x.v, testing::authors_attention_mask(200, 50, true), {});
  EXPECT_LT((banded - dense).abs().max().item<double>(), 1e-5);
}

TEST(BandAttention, HandlesSequencesShorterThanTheWindow) {
  const Qkv x = random_qkv(1, 1, 30, 4);
  const torch::Tensor banded =
      band_attention(x.q, x.k, x.v, full_resolution_band(AttentionConfig{}), {}, 0.0, false);
  const torch::Tensor dense = testing::dense_attention(x.q, x.k, x.v, testing::authors_attention_mask(30), {});
  EXPECT_LT((banded - dense).abs().max().item<double>(), 1e-5);
}

TEST(BandAttention, QueriesWithOnlyPaddedKeysStayFinite) {
  const AttentionBand band = full_resolution_band(AttentionConfig{});
  const torch::Tensor padding = testing::padding_from_lengths({10}, 256);
  const Qkv x = random_qkv(1, 2, 256, 8, /*grad=*/true);
  const torch::Tensor out = band_attention(x.q, x.k, x.v, band, padding, 0.0, false);
  EXPECT_TRUE(torch::isfinite(out).all().item<bool>());
  out.sum().backward();
  EXPECT_TRUE(torch::isfinite(x.q.grad()).all().item<bool>());
  EXPECT_TRUE(torch::isfinite(x.k.grad()).all().item<bool>());
}

TEST(BandAttention, DropsAttentionProbabilitiesOnlyWhenTraining) {
  const AttentionBand band = full_resolution_band(AttentionConfig{});
  const Qkv x = random_qkv(1, 2, 128, 8);
  const torch::Tensor plain = band_attention(x.q, x.k, x.v, band, {}, 0.0, false);
  EXPECT_TRUE(torch::equal(band_attention(x.q, x.k, x.v, band, {}, 0.5, false), plain));
  EXPECT_GT((band_attention(x.q, x.k, x.v, band, {}, 0.5, true) - plain).abs().max().item<double>(), 0.1);
}

}  // namespace
}  // namespace dancepro::nn
