#include "dancepro/nn/align_net.hpp"

#include <gtest/gtest.h>

#include "authors_reference.hpp"
#include "dancepro/io/error.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::nn {
namespace {

using testing::parameter_count;

TEST(AlignNet, HasTheAuthorsParameterCounts) {
  AlignNet net(AlignNetConfig{});
  EXPECT_EQ(parameter_count(*net), 3004238);
  EXPECT_EQ(parameter_count(*net, "motion_enc.convs."), 1548798);
  EXPECT_EQ(parameter_count(*net, "music_enc.convs."), 1057104);
  EXPECT_EQ(parameter_count(*net, "motion_enc.transformer."), 199168);
  EXPECT_EQ(parameter_count(*net, "music_enc.transformer."), 199168);
}

TEST(AlignNet, AblationWithoutTransformerKeepsTheConvs) {
  AlignNetConfig config;
  config.use_transformer = false;
  EXPECT_EQ(parameter_count(*AlignNet(config)), 1548798 + 1057104);
}

TEST(AlignNet, AblationWithoutConvsUsesPerFrameLinears) {
  AlignNetConfig config;
  config.use_convs = false;
  EXPECT_EQ(parameter_count(*AlignNet(config)), (126 * 128 + 128) + (80 * 128 + 128) + 2 * 199168);
}

TEST(AlignNet, RejectsTowersOfDifferentWidths) {
  AlignNetConfig config;
  config.music_enc.widths = {80, 128, 64};
  EXPECT_THROW(AlignNet{config}, Error);
}

TEST(AlignNet, GivesLatentsAtTheFrameRateZeroOnPadding) {
  AlignNet net(AlignNetConfig{});
  const torch::Tensor padding = testing::padding_from_lengths({160, 90}, 160);
  const AlignLatents out = net(torch::rand({2, 126, 160}), torch::randn({2, 80, 160}), padding);
  EXPECT_EQ(out.motion.sizes(), (std::vector<std::int64_t>{2, 128, 160}));
  EXPECT_EQ(out.music.sizes(), (std::vector<std::int64_t>{2, 128, 160}));
  EXPECT_EQ(out.motion[1].slice(1, 90, 160).abs().max().item<double>(), 0.0);
  EXPECT_EQ(out.music[1].slice(1, 90, 160).abs().max().item<double>(), 0.0);
}

TEST(AlignNet, RealOutputsDoNotDependOnThePaddedLength) {
  // DESIGN §5.4: the stride-1 towers see 48 frames ahead, so T̄ ≥ T + 48 suffices.
  torch::manual_seed(1);
  AlignNet net(AlignNetConfig{});
  net->eval();
  const std::int64_t T = 100;
  const torch::Tensor motion = torch::rand({1, 126, T});
  const torch::Tensor music = torch::randn({1, 80, T});
  const auto run = [&](std::int64_t total) {
    namespace F = torch::nn::functional;
    const auto pad = F::PadFuncOptions({0, total - T});
    return net(F::pad(motion, pad), F::pad(music, pad), testing::padding_from_lengths({T}, total));
  };
  const AlignLatents shortest = run(T + 48), longer = run(256);
  // Exact in exact arithmetic; in float32 oneDNN picks its convolution and matmul kernels by
  // shape and CPU, so the two lengths may sum in different orders (issue 16: 1.03e-5 on an AMD
  // EPYC against a hand-picked 1e-5). Tolerance: two orders of the chain of reductions each
  // output passes through, at the magnitude of the LayerNorm-sized outputs — three convs of
  // 126·32, 126·32 and 128·32 terms (the motion tower; the music tower's are shorter), then per
  // Transformer layer the 128-wide projections and norms (in-proj, out-proj, two FF, two
  // LayerNorms of two sums each) and the ≤ 2δ = 100-key softmax and context sums, with 32-wide
  // scores. A padding leak would change outputs by their own magnitude, ~500 times more.
  const auto tolerance = [](const torch::Tensor& out) {
    const double per_layer[] = {128, 128, 128, 128, 128, 128, 128, 128, 32, 100, 100};
    double transformer = 0;
    for (const double n : per_layer) transformer += n;
    return test::reordering_bound(out.abs().max().item<double>(),
                                  {126 * 32, 126 * 32, 128 * 32, transformer, transformer});
  };
  EXPECT_LT((shortest.motion.slice(2, 0, T) - longer.motion.slice(2, 0, T)).abs().max().item<double>(),
            tolerance(longer.motion.slice(2, 0, T)));
  EXPECT_LT((shortest.music.slice(2, 0, T) - longer.music.slice(2, 0, T)).abs().max().item<double>(),
            tolerance(longer.music.slice(2, 0, T)));
}

TEST(AlignNet, BackpropagatesIntoEveryParameter) {
  AlignNet net(AlignNetConfig{});
  const AlignLatents out = net(torch::rand({1, 126, 96}), torch::randn({1, 80, 96}), torch::Tensor());
  (out.motion.sum() + out.music.pow(2).sum()).backward();
  for (const auto& p : net->named_parameters())
    EXPECT_TRUE(p.value().grad().defined() && p.value().grad().abs().sum().item<double>() > 0)
        << p.key();
}

TEST(AlignNet, RunsOnCudaAsOnTheCpu) {
  if (!torch::cuda::is_available()) GTEST_SKIP() << "no CUDA device";
  torch::manual_seed(6);
  AlignNet net(AlignNetConfig{});
  net->eval();
  const torch::Tensor motion = torch::rand({2, 126, 192}), music = torch::randn({2, 80, 192});
  const torch::Tensor padding = testing::padding_from_lengths({192, 120}, 192);
  const AlignLatents cpu = net(motion, music, padding);
  net->to(torch::kCUDA);
  const AlignLatents gpu = net(motion.cuda(), music.cuda(), padding.cuda());
  // Tolerance: TF32 rounds the inputs of each GPU matmul and convolution to 11 significant bits
  // (u = 2^-11), 2u ≈ 1e-3 relative per product, and sums in float32 (whose share is smaller).
  // Through the three convs and two Transformer layers of the first-order model
  // (support/float_tolerance.hpp) that is 5 · 1e-3 of the LayerNorm-sized outputs (|y| ≤ 4):
  // 2e-2.
  EXPECT_LT((gpu.motion.cpu() - cpu.motion).abs().max().item<double>(), 2e-2);
  EXPECT_LT((gpu.music.cpu() - cpu.music).abs().max().item<double>(), 2e-2);
  net->train();
  const AlignLatents out = net(motion.cuda(), music.cuda(), padding.cuda());
  (out.motion.sum() + out.music.pow(2).sum()).backward();
  for (const auto& p : net->parameters()) EXPECT_TRUE(torch::isfinite(p.grad()).all().item<bool>());
}

}  // namespace
}  // namespace dancepro::nn
