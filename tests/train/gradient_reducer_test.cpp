// The reducer's bookkeeping on a group of one (Gloo on 127.0.0.1), where the sum over the ranks
// is the rank's own gradient: what comes back must be each parameter's gradient bit for bit,
// whatever the buckets. The sums over two ranks are tested through the tools
// (distributed_training_test.cpp).
#include "dancepro/train/gradient_reducer.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "dancepro/train/process_launcher.hpp"

namespace dancepro::train {
namespace {

DistributedEnv group_of_one() {
  DistributedEnv env;
  env.launched = true;
  env.master_port = free_local_port();
  return env;
}

struct SmallNet {
  torch::nn::Sequential net{torch::nn::Linear(8, 16), torch::nn::ReLU(), torch::nn::Linear(16, 16),
                            torch::nn::ReLU(), torch::nn::Linear(16, 4)};
  torch::Tensor unused = torch::randn({5}).requires_grad_(true);  // in no graph
  std::vector<torch::Tensor> parameters() const {
    std::vector<torch::Tensor> all = net->parameters();
    all.push_back(unused);
    return all;
  }
  torch::Tensor loss(const torch::Tensor& x) { return net->forward(x).pow(2).sum(); }
};

TEST(GradientReducer, SmallBucketsGiveBackEveryGradientAndNoneForAnUnreachedParameter) {
  Communicator group(group_of_one(), c10::Device(c10::DeviceType::CPU), std::chrono::seconds(30));
  torch::manual_seed(3);
  SmallNet model;
  // Buckets of one float: every one of the 7 tensors (4 to 256 floats) is a bucket of its own.
  GradientReducer reducer(model.parameters(), group, 4, 4);
  EXPECT_EQ(reducer.buckets(), 7u);
  for (int step = 0; step < 2; ++step) {  // the second step reuses the buckets
    const torch::Tensor x = torch::randn({3, 8});
    const std::vector<torch::Tensor> expected =
        torch::autograd::grad({model.loss(x)}, model.net->parameters());  // unarmed: the hooks pass
    for (auto& p : model.parameters()) p.mutable_grad() = torch::Tensor();
    reducer.prepare();
    model.loss(x).backward();
    reducer.finish();
    const std::vector<torch::Tensor> trained = model.net->parameters();
    for (std::size_t k = 0; k < trained.size(); ++k)
      EXPECT_TRUE(torch::equal(trained[k].grad(), expected[k])) << "step " << step << ", parameter " << k;
    EXPECT_FALSE(model.unused.grad().defined());  // the optimiser skips it, as without the reducer
  }
}

// A rank whose slice of the batch is empty runs no backward: prepare() and finish() alone take
// part in the sums with zeros, and with no rank's backward every gradient stays undefined.
TEST(GradientReducer, AStepWithoutBackwardLeavesNoGradient) {
  Communicator group(group_of_one(), c10::Device(c10::DeviceType::CPU), std::chrono::seconds(30));
  SmallNet model;
  GradientReducer reducer(model.parameters(), group);
  EXPECT_EQ(reducer.buckets(), 1u);  // 2 KB: one bucket at DDP's sizes
  reducer.prepare();
  reducer.finish();
  for (const auto& p : model.parameters()) EXPECT_FALSE(p.grad().defined());
}

}  // namespace
}  // namespace dancepro::train
