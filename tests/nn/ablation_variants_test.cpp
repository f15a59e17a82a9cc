// The paper's ablations of the enhancement network (Table 2) as model config switches:
// ConvNet-only and Transformer-only DanceEnc (model.use_transformer / model.use_convs, as the
// alignment network has them) and the alignment it is run with (model.alignment). Each variant
// builds, keeps the latent frame rate, has real outputs independent of the padding from its own
// padding_independent_length on, and comes back from a model file saying what it is.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <limits>

#include "authors_reference.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/nn/enhance_net.hpp"
#include "dancepro/nn/align_net.hpp"
#include "dancepro/nn/model_file.hpp"
#include "dancepro/nn/network_file.hpp"
#include "support/test_paths.hpp"

namespace dancepro::nn {
namespace {

struct Variant {
  const char* name;
  bool use_convs, use_transformer;
};
constexpr Variant kVariants[] = {{"full", true, true}, {"convnet_only", true, false}, {"transformer_only", false, true}};

EnhanceNetConfig variant_config(const Variant& v) {
  EnhanceNetConfig c;
  c.use_convs = v.use_convs;
  c.use_transformer = v.use_transformer;
  return c;
}

// Pads directions [1, 60, T] to `total` frames and runs `net` with the stage-2 identity warp.
torch::Tensor run_padded(EnhanceNet& net, const torch::Tensor& directions, std::int64_t total) {
  namespace F = torch::nn::functional;
  const std::int64_t T = directions.size(2);
  const std::int64_t latent = total / 8;
  return net(F::pad(directions, F::PadFuncOptions({0, total - T})), torch::eye(latent).unsqueeze(0),
             testing::padding_from_lengths({T}, total));
}

TEST(AblationVariants, EachDanceEncBuildsWithItsOwnModulesAndTheLatentRate) {
  for (const Variant& v : kVariants) {
    EnhanceNet net(variant_config(v));
    EXPECT_EQ(net->downsampling(), 8) << v.name;
    EXPECT_EQ(static_cast<bool>(net->dance_enc->convs), v.use_convs) << v.name;
    EXPECT_EQ(static_cast<bool>(net->dance_enc->linear), !v.use_convs) << v.name;
    EXPECT_EQ(static_cast<bool>(net->dance_enc->transformer), v.use_transformer) << v.name;
    const torch::Tensor out = run_padded(net, torch::randn({1, 60, 70}), 128);
    EXPECT_EQ(out.sizes(), (std::vector<std::int64_t>{1, 60, 128})) << v.name;
    EXPECT_EQ(out.slice(2, 70, 128).abs().max().item<double>(), 0.0) << v.name;
  }
  EnhanceNetConfig neither;
  neither.use_convs = neither.use_transformer = false;
  EXPECT_THROW(EnhanceNet{neither}, Error);
  EnhanceNetConfig unknown;
  unknown.alignment = "optical_flow";
  EXPECT_THROW(EnhanceNet{unknown}, Error);
}

TEST(AblationVariants, PaddingIndependentLengthsAreTheDesignBounds) {
  // DESIGN §5.4: DanceEnc needs T̄ ≥ 8⌊(T−1)/8⌋ + 121 (a multiple of 8: + 128), the stride-1
  // alignment encoders T̄ ≥ T + 48. Without convs the reach is one run of 8 averaged frames.
  EnhanceNet full(EnhanceNetConfig{});
  EXPECT_EQ(full->padding_independent_length(100), 224);
  EXPECT_EQ(full->padding_independent_length(2878), 3000);  // the longest train dance: the authors' T̄
  EXPECT_EQ(full->padding_independent_length(8), 128);
  EnhanceNet transformer_only(variant_config(kVariants[2]));
  EXPECT_EQ(transformer_only->padding_independent_length(100), 8 * 13 + 7 + 1);  // next latent 13, reach 7: 112
  AlignNet align(AlignNetConfig{});
  EXPECT_EQ(align->padding_independent_length(2878), 2926);
}

TEST(AblationVariants, RealOutputsDoNotDependOnThePaddingFromTheirOwnBound) {
  torch::manual_seed(4);
  const torch::Tensor directions = torch::nn::functional::normalize(torch::randn({1, 60, 100}),
                                                                    torch::nn::functional::NormalizeFuncOptions().dim(1));
  for (const Variant& v : kVariants) {
    EnhanceNet net(variant_config(v));
    net->eval();
    const std::int64_t shortest = net->padding_independent_length(100);
    const torch::Tensor a = run_padded(net, directions, shortest).slice(2, 0, 100);
    const torch::Tensor b = run_padded(net, directions, shortest + 96).slice(2, 0, 100);
    // Both runs reduce the same values; only the kernels' blocking may change with T̄, which
    // reorders sums of at most n = 128 · 32 = 4,096 products (the widest conv; the attention
    // and feed-forward sums are shorter). A reordered float32 sum of n terms differs by about
    // √n · ε · Σ|terms| (random rounding), and the outputs pass through at most 8 such layers
    // (3 convs, 2 transformer layers, 3 decoder layers), each of unit gain after kaiming init:
    // 8 · √4096 · ε · max|output|, with ε = 2⁻²³.
    const double scale = a.abs().max().item<double>();
    const double tolerance = 8 * std::sqrt(4096.0) * std::numeric_limits<float>::epsilon() * scale;
    EXPECT_LE((a - b).abs().max().item<double>(), tolerance) << v.name << " at T̄ = " << shortest;
  }
}

TEST(AblationVariants, AModelFileSaysWhichVariantItHolds) {
  EnhanceNetConfig config = variant_config(kVariants[2]);
  config.alignment = "best_match";
  EnhanceNet net(config);
  net->eval();
  const auto path = test::output_dir("ablation_variant_file") / "enhance.safetensors";
  save_enhance_net(net, config, path);
  const std::string stored = read_model_metadata(path).at(kConfigKey);
  EXPECT_NE(stored.find("use_convs: false"), std::string::npos) << stored;
  EXPECT_NE(stored.find("alignment: best_match"), std::string::npos) << stored;
  LoadedEnhanceNet loaded = load_enhance_net(path, torch::kCPU);
  EXPECT_FALSE(loaded.config.use_convs);
  EXPECT_TRUE(loaded.config.use_transformer);
  EXPECT_EQ(enhance_alignment(loaded.config), EnhanceAlignment::BestMatch);
  const torch::Tensor directions = torch::randn({1, 60, 64});
  EXPECT_TRUE(torch::equal(run_padded(net, directions, 192), run_padded(loaded.net, directions, 192)));
}

}  // namespace
}  // namespace dancepro::nn
