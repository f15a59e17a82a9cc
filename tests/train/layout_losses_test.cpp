// The bucketed layout optimises the authors' objective: its losses, computed from a batch padded
// only to T̄_b, are the authors' losses of the same batch padded to T̄ (train/layout_losses.hpp).
#include "dancepro/train/layout_losses.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <limits>

#include "../data/synthetic_dances.hpp"
#include "dancepro/data/batch.hpp"
#include "dancepro/nn/align_net.hpp"
#include "dancepro/nn/direction_fk.hpp"
#include "dancepro/nn/enhance_net.hpp"

namespace dancepro::train {
namespace {

constexpr double kEps = std::numeric_limits<float>::epsilon();

// Zeros on frames t ≥ length of item b, as the encoders output there. x: [B, C, T].
torch::Tensor zero_after(torch::Tensor x, const std::vector<std::int64_t>& lengths) {
  for (std::size_t b = 0; b < lengths.size(); ++b) x[b].slice(1, lengths[b]).zero_();
  return x;
}

torch::Tensor padding_of(const std::vector<std::int64_t>& lengths, std::int64_t total) {
  torch::Tensor p = torch::ones({static_cast<std::int64_t>(lengths.size()), total}, torch::kBool);
  for (std::size_t b = 0; b < lengths.size(); ++b) p[b].slice(0, 0, lengths[b]).fill_(false);
  return p;
}

// A mean of N non-negative float32 terms is exact up to about log₂(N) roundings of the running
// sum (LibTorch reduces in a tree or in double); the rescaling by T̄_b/T̄ adds one more. Both
// sides make that error, so twice (log₂ N + 2) · ε · the value bounds their difference.
double mean_tolerance(double value, std::int64_t entries) {
  return 2 * (std::log2(static_cast<double>(entries)) + 2) * kEps * std::abs(value);
}

TEST(LayoutLosses, TheTripletLossOfTheShortBatchIsTheAuthorsLossExactly) {
  torch::manual_seed(1);
  const std::vector<std::int64_t> lengths = {40, 61};
  const std::int64_t reference = 96, bucketed = 64;  // 61 real frames fit 64
  const torch::Tensor motion = zero_after(torch::randn({2, 16, reference}), lengths);
  const torch::Tensor music = zero_after(torch::randn({2, 16, reference}), lengths);
  torch::Tensor anchors = torch::zeros({2, reference}, torch::kLong);
  for (int b = 0; b < 2; ++b) anchors[b].slice(0, 0, lengths[b]).copy_(torch::randint(lengths[b], {lengths[b]}, torch::kLong));

  at::Generator authors = at::detail::createCPUGenerator(3), ours = at::detail::createCPUGenerator(3);
  const double expected = nn::triplet_alignment_loss(motion, music, anchors, authors).item<double>();
  const double got = reference_triplet_loss(motion.narrow(2, 0, bucketed), music.narrow(2, 0, bucketed),
                                            anchors.narrow(1, 0, bucketed), ours, {}, reference).item<double>();
  // The zero extension rebuilds the padded tensors bit for bit and the negatives are the same
  // draws, so the loss is the same computation on the same values.
  EXPECT_EQ(got, expected);
  // Without it the 32 padded rows and the negatives that fall into them are missing: a change
  // far above the float rounding (≈ 1e-7 of the loss) even for these random latents, whose
  // padded rows happen to score much like the real ones.
  at::Generator plain = at::detail::createCPUGenerator(3);
  const double short_loss = nn::triplet_alignment_loss(motion.narrow(2, 0, bucketed), music.narrow(2, 0, bucketed),
                                                       anchors.narrow(1, 0, bucketed), plain).item<double>();
  EXPECT_GT(std::abs(short_loss - expected), 1e-3 * expected);
}

TEST(LayoutLosses, TheReconstructionAndVelocityLossesAreRenormalisedToTheAuthorsLength) {
  torch::manual_seed(2);
  const std::vector<std::int64_t> lengths = {50, 77};
  const std::int64_t reference = 120, bucketed = 80;
  const torch::Tensor padding = padding_of(lengths, reference);
  const torch::Tensor prediction = zero_after(torch::randn({2, 60, reference}), lengths);
  const torch::Tensor target = zero_after(torch::randn({2, 60, reference}), lengths);
  const torch::Tensor bones = torch::rand({2, 20}) + 0.5;

  const double rec = nn::reconstruction_loss(prediction, target, padding).item<double>();
  const double rec_b = reference_reconstruction_loss(prediction.narrow(2, 0, bucketed), target.narrow(2, 0, bucketed),
                                                     padding.narrow(1, 0, bucketed), reference).item<double>();
  EXPECT_NEAR(rec_b, rec, mean_tolerance(rec, 2 * 60 * reference));
  const double vel = nn::velocity_loss(prediction, target, bones, padding).item<double>();
  const double vel_b = reference_velocity_loss(prediction.narrow(2, 0, bucketed), target.narrow(2, 0, bucketed), bones,
                                               padding.narrow(1, 0, bucketed), reference).item<double>();
  EXPECT_NEAR(vel_b, vel, mean_tolerance(vel, 2 * 60 * (reference - 1)));
  // Normalised by its own length instead, the loss would be 1.5 times the authors'.
  EXPECT_GT(nn::reconstruction_loss(prediction.narrow(2, 0, bucketed), target.narrow(2, 0, bucketed),
                                    padding.narrow(1, 0, bucketed)).item<double>(),
            1.4 * rec);
}

// End to end with the authors' networks (eval mode: no dropout) on real batches: a pair padded
// to its bucketed T̄_b and to the authors' T̄ gives the same loss, up to the encoders' rounding.
struct TwoLayouts {
  data::TrainingSet set = data::prepare_training_set(data::synthetic::dance_set({300, 410}, 1, 11), 1);
  const std::vector<int> examples = {0, 1};
  const std::vector<data::CropWindow> windows = {{0, 300}, {0, 410}};
  static constexpr int kReference = 640;
};

TEST(LayoutLosses, ABucketedAlignmentBatchGivesThePaddedLayoutsLoss) {
  TwoLayouts t;
  torch::manual_seed(5);
  nn::AlignNet net(nn::AlignNetConfig{});
  net->eval();
  torch::NoGradGuard no_grad;
  const int bucketed = (net->padding_independent_length(410) + 7) / 8 * 8;  // 464
  ASSERT_LT(bucketed, TwoLayouts::kReference);
  const auto latents = [&](int total) {
    const data::Batch b = data::make_batch(t.set, t.examples, t.windows, data::align_request(total));
    return std::make_pair(net->forward(b.motion_features, b.music, b.padding), b.anchors);
  };
  const auto [padded, padded_anchors] = latents(TwoLayouts::kReference);
  const auto [short_latents, short_anchors] = latents(bucketed);
  at::Generator authors = at::detail::createCPUGenerator(8), ours = at::detail::createCPUGenerator(8);
  const double expected = nn::triplet_alignment_loss(padded.motion, padded.music, padded_anchors, authors).item<double>();
  const double got = reference_triplet_loss(short_latents.motion, short_latents.music, short_anchors, ours, {},
                                            TwoLayouts::kReference).item<double>();
  // Each row's term moves by at most ‖Δa‖ twice, ‖Δp‖ and ‖Δn‖ (triangle inequality; the hinge
  // is 1-Lipschitz), and the loss sums B = 2 row means: |ΔL| ≤ 2 · 4 · max_t ‖Δf(t)‖₂ over the
  // latents of both towers, which differ only by the encoders' rounding (tests/nn); the loss's
  // own reductions add the mean's rounding.
  const auto frame_norm = [](const torch::Tensor& x) { return x.norm(2, 1).max().item<double>(); };
  const double latent_change =
      std::max(frame_norm(short_latents.motion - padded.motion.narrow(2, 0, bucketed)),
               frame_norm(short_latents.music - padded.music.narrow(2, 0, bucketed)));
  EXPECT_NEAR(got, expected, 2 * 4 * latent_change + mean_tolerance(expected, 2 * TwoLayouts::kReference));
  // The latents agree as the nn tests require: 5 layers of reductions of ≤ 4,096 products.
  const double scale = padded.motion.abs().max().item<double>();
  EXPECT_LE(latent_change, std::sqrt(128.0) * 5 * std::sqrt(4096.0) * kEps * scale);
}

TEST(LayoutLosses, ABucketedEnhancementBatchGivesThePaddedLayoutsLoss) {
  TwoLayouts t;
  torch::manual_seed(6);
  nn::EnhanceNet net(nn::EnhanceNetConfig{});
  net->eval();
  torch::NoGradGuard no_grad;
  const int bucketed = net->padding_independent_length(410);  // 8 · 51 + 128 = 536
  ASSERT_EQ(bucketed, 536);
  struct Run {
    torch::Tensor output, target, padding, bones;
  };
  const auto run = [&](int total) {
    const data::Batch b = data::make_batch(t.set, t.examples, t.windows, data::enhance_request(total, 8, false));
    return Run{net->forward(b.amateur_directions, b.alignment, b.padding), b.professional_directions, b.padding,
               b.bone_lengths};
  };
  const Run padded = run(TwoLayouts::kReference), small = run(bucketed);
  const double output_change = (small.output - padded.output.narrow(2, 0, bucketed)).abs().max().item<double>();
  const std::int64_t entries = 2 * 60 * TwoLayouts::kReference;

  const double rec = nn::reconstruction_loss(padded.output, padded.target, padded.padding).item<double>();
  const double rec_b = reference_reconstruction_loss(small.output, small.target, small.padding, TwoLayouts::kReference).item<double>();
  // A mean of |ŷ − y| moves by at most max|Δŷ|.
  EXPECT_NEAR(rec_b, rec, output_change + mean_tolerance(rec, entries));

  const double vel = nn::velocity_loss(padded.output, padded.target, padded.bones, padded.padding).item<double>();
  const double vel_b =
      reference_velocity_loss(small.output, small.target, small.bones, small.padding, TwoLayouts::kReference).item<double>();
  // Each step term moves by at most twice the largest change of an FK position.
  const torch::Tensor positions = nn::positions_from_directions(padded.output, padded.bones, motion::kCanonicalParents, padded.padding);
  const torch::Tensor positions_b = nn::positions_from_directions(small.output, small.bones, motion::kCanonicalParents, small.padding);
  const double position_change = (positions_b - positions.narrow(2, 0, bucketed)).abs().max().item<double>();
  EXPECT_NEAR(vel_b, vel, 2 * position_change + mean_tolerance(vel, 2 * 60 * (TwoLayouts::kReference - 1)));
}

}  // namespace
}  // namespace dancepro::train
