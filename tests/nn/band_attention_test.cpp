#include "dancepro/nn/band_attention.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "authors_reference.hpp"
#include "support/float_tolerance.hpp"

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

// Tolerance for two float32 evaluations, in different orders, of softmax(q·kᵀ/√d + mask)·v
// over at most `keys` keys (the band; masked keys add exact zeros). A score sums d products of
// total Σ|q_i k_i|/√d ≤ S and is scaled once: error Δs ≤ (γ_d + u)·S. A score error Δs is a
// relative error Δs of its probability, and the normalisation adds Δs again; exp rounds within
// 2u; the normaliser and the context sum `keys` terms. With |v| ≤ V the output errs by at most
// V·(2Δs + 2u + 2γ_keys), and two evaluations by twice that.
double attention_tolerance(const Qkv& x, double keys) {
  const double d = static_cast<double>(x.q.size(-1));
  const double scores =
      (torch::matmul(x.q.abs(), x.k.abs().transpose(-1, -2)).max() / std::sqrt(d)).item<double>();
  const double values = x.v.abs().max().item<double>();
  const double score_error = test::rounding_bound(scores, {d, 1});
  return 2 * values * (2 * score_error + 2 * test::kFloat32Roundoff + 2 * test::gamma_n(keys));
}

// The full-resolution band holds at most 2δ = 100 keys; the latent one 15 (offsets −7 … 7).
constexpr double kBandKeys = 100;
constexpr double kLatentBandKeys = 15;

TEST(BandAttention, EqualsDenseMaskedAttention) {
  const AttentionBand band = full_resolution_band(AttentionConfig{});
  const Qkv x = random_qkv(2, 2, 256, 8);
  const torch::Tensor banded = band_attention(x.q, x.k, x.v, band, {}, 0.0, false);
  const torch::Tensor dense = testing::dense_attention(x.q, x.k, x.v, testing::authors_attention_mask(256), {});
  EXPECT_LT((banded - dense).abs().max().item<double>(), attention_tolerance(x, kBandKeys));
}

TEST(BandAttention, EqualsDenseMaskedAttentionWithKeyPadding) {
  const AttentionBand band = full_resolution_band(AttentionConfig{});
  const std::vector<std::int64_t> lengths{256, 150};
  const torch::Tensor padding = testing::padding_from_lengths(lengths, 256);
  const Qkv x = random_qkv(2, 2, 256, 8);
  const torch::Tensor banded = band_attention(x.q, x.k, x.v, band, padding, 0.0, false);
  const torch::Tensor dense =
      testing::dense_attention(x.q, x.k, x.v, testing::authors_attention_mask(256), padding);
  EXPECT_LT(max_difference(banded, dense, comparable_rows(lengths, 256, band)), attention_tolerance(x, kBandKeys));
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
              attention_tolerance(x, kBandKeys))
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
  // Tolerance: each gradient passes through the forward's reductions (d-wide scores, the
  // softmax normaliser and the context over ≤ 100 keys) and the backward's (g·vᵀ over d, the
  // softmax's Σ p·dp and the final sum over keys); the first-order model at each gradient's own
  // magnitude (support/float_tolerance.hpp), for two evaluations.
  const auto tolerance = [](const torch::Tensor& grad) {
    return test::reordering_bound(grad.abs().max().item<double>(), {8, kBandKeys, kBandKeys, 8, kBandKeys, kBandKeys});
  };
  EXPECT_LT((a.q.grad() - b.q.grad()).abs().max().item<double>(), tolerance(b.q.grad()));
  EXPECT_LT((a.k.grad() - b.k.grad()).abs().max().item<double>(), tolerance(b.k.grad()));
  EXPECT_LT((a.v.grad() - b.v.grad()).abs().max().item<double>(), tolerance(b.v.grad()));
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
  // (The dense softmax also sums the keys beyond the window, whose exp(−800,000) is an exact 0.)
  EXPECT_LT(max_difference(banded, dense, comparable_rows(lengths, 64, band)), attention_tolerance(x, kLatentBandKeys));
}

TEST(BandAttention, SymmetricBandEqualsItsDenseMask) {
  AttentionConfig config;
  config.band_symmetric = true;
  const Qkv x = random_qkv(1, 2, 200, 8);
  const torch::Tensor banded = band_attention(x.q, x.k, x.v, full_resolution_band(config), {}, 0.0, false);
  const torch::Tensor dense =
      testing::dense_attention(x.q, x.k, x.v, testing::authors_attention_mask(200, 50, true), {});
  EXPECT_LT((banded - dense).abs().max().item<double>(), attention_tolerance(x, kBandKeys));
}

TEST(BandAttention, HandlesSequencesShorterThanTheWindow) {
  const Qkv x = random_qkv(1, 1, 30, 4);
  const torch::Tensor banded =
      band_attention(x.q, x.k, x.v, full_resolution_band(AttentionConfig{}), {}, 0.0, false);
  const torch::Tensor dense = testing::dense_attention(x.q, x.k, x.v, testing::authors_attention_mask(30), {});
  EXPECT_LT((banded - dense).abs().max().item<double>(), attention_tolerance(x, 30));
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
  // Exact: the same kernels on the same shapes and threads, dropout off.
  EXPECT_TRUE(torch::equal(band_attention(x.q, x.k, x.v, band, {}, 0.5, false), plain));
  // Dropping half the probabilities (and scaling the rest by 2) moves outputs by their own size.
  EXPECT_GT((band_attention(x.q, x.k, x.v, band, {}, 0.5, true) - plain).abs().max().item<double>(), 0.1);
}

}  // namespace
}  // namespace dancepro::nn
