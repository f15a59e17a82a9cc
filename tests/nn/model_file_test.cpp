#include "dancepro/nn/model_file.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::nn {
namespace {

// A module with parameters and buffers (BatchNorm's running statistics).
struct Small : torch::nn::Module {
  explicit Small(int width) {
    linear = register_module("linear", torch::nn::Linear(3, width));
    norm = register_module("norm", torch::nn::BatchNorm1d(width));
  }
  torch::nn::Linear linear{nullptr};
  torch::nn::BatchNorm1d norm{nullptr};
};

std::filesystem::path saved(const std::string& name, const torch::nn::Module& module) {
  const auto path = test::output_dir(name) / "small.safetensors";
  save_module(module, path, {{"k", "v"}});
  return path;
}

TEST(ModelFile, RoundTripsParametersAndBuffers) {
  Small a(4);
  {
    torch::NoGradGuard no_grad;
    a.norm->running_mean.uniform_();
    a.norm->num_batches_tracked.fill_(17);
  }
  const auto path = saved("model_round_trip", a);
  Small b(4);
  EXPECT_EQ(load_module(b, path).at("k"), "v");
  EXPECT_TRUE(torch::equal(b.linear->weight, a.linear->weight));
  EXPECT_TRUE(torch::equal(b.norm->running_mean, a.norm->running_mean));
  EXPECT_EQ(b.norm->num_batches_tracked.item<std::int64_t>(), 17);
}

TEST(ModelFile, NamesEveryMisShapedTensorAndLeavesTheModuleUnchanged) {
  const auto path = saved("model_mis_shaped", Small(4));
  Small other(5);
  const torch::Tensor before = other.linear->weight.clone();
  try {
    load_module(other, path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("'linear.weight' is [4, 3], the network expects [5, 3]"), std::string::npos)
        << e.message();
    EXPECT_NE(e.message().find("'norm.running_var'"), std::string::npos);
  }
  EXPECT_TRUE(torch::equal(other.linear->weight, before));
}

TEST(ModelFile, NamesMissingAndUnexpectedTensors) {
  torch::nn::Sequential only_linear(torch::nn::Linear(3, 4));
  const auto path = saved("model_missing", *only_linear);
  Small small(4);
  try {
    load_module(small, path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("missing tensor 'linear.weight'"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("unexpected tensor '0.weight'"), std::string::npos) << e.message();
  }
}

}  // namespace
}  // namespace dancepro::nn
