#include "dancepro/train/model_export.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "dancepro/io/error.hpp"
#include "dancepro/nn/model_file.hpp"
#include "dancepro/nn/network_file.hpp"
#include "dancepro/nn/safetensors.hpp"
#include "dancepro/train/enhance_training.hpp"
#include "support/test_paths.hpp"
#include "tiny_runs.hpp"

namespace dancepro::train {
namespace {

TEST(ModelExport, AHalfPrecisionCopyLoadsAsTheSameNetworkToFloat16Rounding) {
  const auto dir = test::output_dir("model_export");
  EnhanceTrainingConfig config = tiny::enhance_config(tiny::write_cache(dir, 2, 128, 1, 6), 2);
  const RunStart start = tiny::new_run(enhance_training_schema(config), dir / "run");
  train_enhancement(config, start.config_yaml, start.run, false);
  ModelExport request;
  request.run = start.run.root;
  request.out = dir / "shipped" / "enhance.safetensors";
  request.note = "two epochs of a tiny run";
  export_model(request);

  const nn::TensorFile file = nn::read_tensor_file(request.out);
  for (const auto& [name, t] : file.tensors) EXPECT_EQ(t.scalar_type(), torch::kFloat16) << name;
  EXPECT_EQ(file.metadata.at("dancepro.training_config"), read_run_config(start.run));
  EXPECT_EQ(file.metadata.at("dancepro.training_run"), "two epochs of a tiny run");
  EXPECT_EQ(file.metadata.at(nn::kNetworkKey), "enhance");
  EXPECT_LT(std::filesystem::file_size(request.out), std::filesystem::file_size(start.run.model()) * 0.6);

  const auto original = nn::load_enhance_net(start.run.model(), c10::Device(c10::kCPU));
  const auto shipped = nn::load_enhance_net(request.out, c10::Device(c10::kCPU));
  const auto a = original.net->parameters(), b = shipped.net->parameters();
  // Rounding to float16 (10 mantissa bits, to nearest) moves a value by at most 2⁻¹¹ of itself in
  // float16's normal range and by at most 2⁻²⁵ (half its subnormal spacing) below 2⁻¹⁴; relative
  // to the rounded value b that is < 2⁻¹⁰ |b|. allclose: |a − b| ≤ atol + rtol · |b|.
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_TRUE(torch::allclose(a[i], b[i], /*rtol=*/std::ldexp(1.0, -10), /*atol=*/std::ldexp(1.0, -25)))
        << "parameter " << i;
}

TEST(ModelExport, ARunWithoutAModelIsAnError) {
  const auto dir = test::output_dir("model_export_missing");
  const RunDirectory run = create_run_directory(dir / "run", "training:\n  epochs: 1\n");
  ModelExport request;
  request.run = run.root;
  request.out = dir / "out.safetensors";
  EXPECT_THROW(export_model(request), Error);
}

}  // namespace
}  // namespace dancepro::train
