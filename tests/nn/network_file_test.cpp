#include "dancepro/nn/network_file.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "dancepro/io/error.hpp"
#include "dancepro/nn/model_file.hpp"
#include "support/test_paths.hpp"

namespace dancepro::nn {
namespace {

// Sizes unlike the defaults, so that a load that ignored the stored config would fail.
AlignNetConfig small_align() {
  AlignNetConfig c;
  c.motion_enc = {126, {32, 16}, {1, 1}, 8};
  c.music_enc = {80, {16}, {1}, 4, "batch"};
  c.transformer = {1, 2, 24, 0.3};
  c.attention.delta = 10;
  return c;
}

TEST(NetworkFile, AlignNetComesBackWithItsConfigAndOutputs) {
  const AlignNetConfig config = small_align();
  AlignNet net(config);
  net->eval();
  const auto path = test::output_dir("network_align") / "align.safetensors";
  save_align_net(net, config, path);

  LoadedAlignNet loaded = load_align_net(path, torch::kCPU);
  EXPECT_EQ(loaded.config.motion_enc.widths, config.motion_enc.widths);
  EXPECT_EQ(loaded.config.attention.delta, 10);
  const torch::Tensor motion = torch::rand({1, 126, 64}), music = torch::randn({1, 80, 64});
  const AlignLatents a = net(motion, music, torch::Tensor());
  const AlignLatents b = loaded.net(motion, music, torch::Tensor());
  // Exact on any CPU: the same weights (float32 stored bit for bit) on the same shapes in one
  // process pick the same kernels, so the sums run in the same order.
  EXPECT_TRUE(torch::equal(a.motion, b.motion));
  EXPECT_TRUE(torch::equal(a.music, b.music));
}

TEST(NetworkFile, EnhanceNetComesBackWithItsOutputs) {
  EnhanceNetConfig config;
  config.dance_enc.widths = {16, 32};
  config.dance_enc.strides = {2, 2};
  config.transformer = {1, 4, 32, 0.1};
  config.decoder = {{16, 60}, {2, 2}};
  EnhanceNet net(config);
  net->eval();
  const auto path = test::output_dir("network_enhance") / "enhance.safetensors";
  save_enhance_net(net, config, path);

  LoadedEnhanceNet loaded = load_enhance_net(path, torch::kCPU);
  const torch::Tensor x = torch::randn({1, 60, 96});
  const torch::Tensor w = pool_alignment(torch::eye(96).unsqueeze(0), net->strides());
  // Exact on any CPU: same weights, same shapes, same process (as above).
  EXPECT_TRUE(torch::equal(net(x, w, torch::Tensor()), loaded.net(x, w, torch::Tensor())));
}

TEST(NetworkFile, StoresTheKindAndTheResolvedConfig) {
  AlignNetConfig config = small_align();
  const auto path = test::output_dir("network_metadata") / "align.safetensors";
  save_align_net(AlignNet(config), config, path);
  const auto metadata = read_model_metadata(path);
  EXPECT_EQ(metadata.at(kNetworkKey), "align");
  EXPECT_EQ(metadata.at(kConfigKey), io::dump_config(align_net_schema(config), false));
}

TEST(NetworkFile, RefusesTheOtherKindOfNetwork) {
  AlignNetConfig config = small_align();
  const auto path = test::output_dir("network_kind") / "align.safetensors";
  save_align_net(AlignNet(config), config, path);
  EXPECT_THROW(load_enhance_net(path, torch::kCPU), Error);
}

}  // namespace
}  // namespace dancepro::nn
