#include "dancepro/train/checkpoint.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <fstream>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::train {
namespace {

// A model with a random op inside (dropout), trained on random batches: every step draws from
// the default generator, so resuming is exact only if its state travels too.
struct Tiny : torch::nn::Module {
  Tiny() {
    a = register_module("a", torch::nn::Linear(6, 16));
    b = register_module("b", torch::nn::Linear(16, 2));
  }
  torch::Tensor forward(const torch::Tensor& x) {
    return b(torch::dropout(torch::relu(a(x)), 0.3, is_training()));
  }
  torch::nn::Linear a{nullptr}, b{nullptr};
};

struct Trainee {
  std::shared_ptr<Tiny> model = std::make_shared<Tiny>();
  torch::optim::Adam optimizer{model->parameters(), torch::optim::AdamOptions(1e-2)};
  at::Generator extra = at::detail::createCPUGenerator(99);  // like the triplet negatives'

  std::vector<NamedGenerator> generators() {
    auto g = default_generators(c10::Device(c10::kCPU));
    g.emplace_back("extra", extra);
    return g;
  }
  void step() {
    const auto x = torch::randn({8, 6});
    const auto noise = torch::randn({8, 2}, extra);
    optimizer.zero_grad();
    const auto loss = (model->forward(x) - x.narrow(1, 0, 2) - 0.1 * noise).pow(2).mean();
    loss.backward();
    optimizer.step();
  }
};

std::vector<torch::Tensor> parameters_of(const Trainee& t) {
  std::vector<torch::Tensor> p;
  for (const auto& v : t.model->parameters()) p.push_back(v.detach().clone());
  return p;
}

TrainingProgress some_progress() {
  TrainingProgress p;
  p.stage = "finetune";
  p.epoch = 7;
  p.next_batch = 3;
  p.step = 1234;
  p.best_score = 18.25;
  p.best_metric = "val_pose_error_dtw";
  p.best_epoch = 6;
  p.train_seconds = 99.5;
  p.epoch_sums = {{"loss", 2.5}, {"frames", 12000}};
  return p;
}

TEST(Checkpoint, RoundTripRestoresWeightsOptimiserProgressAndConfig) {
  torch::manual_seed(1);
  Trainee a;
  for (int i = 0; i < 5; ++i) a.step();
  const auto path = test::output_dir("checkpoint_round_trip") / "last.ckpt";
  save_checkpoint(path, *a.model, a.optimizer, some_progress(), "training:\n  epochs: 3\n", a.generators());

  torch::manual_seed(2);
  Trainee b;  // different initial weights
  EXPECT_EQ(load_checkpoint(path, *b.model, b.optimizer, b.generators(), c10::Device(c10::kCPU)), some_progress());
  const auto pa = parameters_of(a), pb = parameters_of(b);
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i]));
  EXPECT_EQ(checkpoint_config(path), "training:\n  epochs: 3\n");
}

TEST(Checkpoint, StepsAfterALoadAreTheStepsThatWouldHaveFollowed) {
  const auto path = test::output_dir("checkpoint_resume") / "last.ckpt";
  torch::manual_seed(3);
  Trainee straight;
  for (int i = 0; i < 20; ++i) straight.step();

  torch::manual_seed(3);
  {
    Trainee first_half;
    for (int i = 0; i < 10; ++i) first_half.step();
    save_checkpoint(path, *first_half.model, first_half.optimizer, some_progress(), "", first_half.generators());
  }
  torch::manual_seed(42);  // a new process: other weights, other generator states
  Trainee resumed;
  resumed.extra.set_current_seed(7);
  load_checkpoint(path, *resumed.model, resumed.optimizer, resumed.generators(), c10::Device(c10::kCPU));
  for (int i = 0; i < 10; ++i) resumed.step();

  const auto ps = parameters_of(straight), pr = parameters_of(resumed);
  for (std::size_t i = 0; i < ps.size(); ++i) EXPECT_TRUE(torch::equal(ps[i], pr[i])) << "parameter " << i;
}

TEST(Checkpoint, AMissingGeneratorIsAnError) {
  torch::manual_seed(4);
  Trainee a;
  const auto path = test::output_dir("checkpoint_generator") / "last.ckpt";
  save_checkpoint(path, *a.model, a.optimizer, some_progress(), "", default_generators(c10::Device(c10::kCPU)));
  Trainee b;
  EXPECT_THROW(load_checkpoint(path, *b.model, b.optimizer, b.generators(), c10::Device(c10::kCPU)), Error);
}

TEST(Checkpoint, ForeignOrMissingFilesAreErrorsNamingThem) {
  const auto dir = test::output_dir("checkpoint_foreign");
  std::ofstream(dir / "junk.ckpt") << "not a checkpoint";
  Trainee t;
  try {
    load_checkpoint(dir / "junk.ckpt", *t.model, t.optimizer, t.generators(), c10::Device(c10::kCPU));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), (dir / "junk.ckpt").string());
  }
  EXPECT_THROW(checkpoint_config(dir / "absent.ckpt"), Error);
}

TEST(Checkpoint, AModelOfAnotherShapeIsRejected) {
  Trainee a;
  const auto path = test::output_dir("checkpoint_shape") / "last.ckpt";
  save_checkpoint(path, *a.model, a.optimizer, some_progress(), "", a.generators());
  auto other = std::make_shared<torch::nn::LinearImpl>(3, 3);
  torch::optim::Adam optimizer(other->parameters(), torch::optim::AdamOptions(1e-2));
  EXPECT_THROW(load_checkpoint(path, *other, optimizer, a.generators(), c10::Device(c10::kCPU)), Error);
}

}  // namespace
}  // namespace dancepro::train
