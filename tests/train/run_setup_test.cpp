#include "dancepro/train/run_setup.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"
#include "tiny_runs.hpp"

namespace dancepro::train {
namespace {

TEST(RunSetup, TheOptimiserIsAdamWithTheConfiguredSettings) {
  auto w = torch::zeros({3}, torch::requires_grad());
  OptimiserConfig c;
  c.lr = 3e-4;
  c.beta2 = 0.99;
  c.weight_decay = 0.01;
  const auto adam = make_optimiser({w}, c);
  const auto& o = static_cast<const torch::optim::AdamOptions&>(adam->param_groups()[0].options());
  EXPECT_EQ(o.lr(), 3e-4);
  EXPECT_EQ(std::get<0>(o.betas()), 0.9);
  EXPECT_EQ(std::get<1>(o.betas()), 0.99);
  EXPECT_EQ(o.eps(), 1e-8);
  EXPECT_EQ(o.weight_decay(), 0.01);
}

TEST(RunSetup, ChangedOptimiserSettingsOutliveARestoredState) {
  auto w = torch::zeros({3}, torch::requires_grad());
  OptimiserConfig c;
  const auto adam = make_optimiser({w}, c);
  c.lr = 5e-4;  // a resumed run whose config now says 5e-4
  apply_optimiser_config(*adam, c);
  EXPECT_EQ(static_cast<const torch::optim::AdamOptions&>(adam->param_groups()[0].options()).lr(), 5e-4);
}

TEST(RunSetup, StartingSeedsLibTorchAndRejectsUnknownDevices) {
  ScheduleConfig s;
  s.threads = 1;
  s.seed = 11;
  StartReport report;
  start_training(s, report);
  const auto a = torch::rand({4});
  start_training(s, report);
  EXPECT_TRUE(torch::equal(a, torch::rand({4})));
  EXPECT_EQ(report.size(), 2u);
  EXPECT_EQ(report[0], "training on cpu with 1 CPU thread, seed 11");
  s.device = "gpu";
  EXPECT_THROW(start_training(s, report), Error);
}

TEST(RunSetup, LoadsTheSubsetAndValidationCopiesAsked) {
  const auto cache = tiny::write_cache(test::output_dir("run_setup_data"), 4, 100, 3, 9);
  DataConfig d;
  d.train = d.val = cache.string();
  d.max_dances = 2;
  d.max_copies = 2;
  d.max_val_copies = 5;
  StartReport report;
  const StageData data = load_stage_data(d, 1, report);
  EXPECT_EQ(report.size(), 2u);  // train and val lines, printed only once the start has succeeded
  EXPECT_EQ(data.train.size(), 4);  // 2 dances × 2 copies
  EXPECT_EQ(data.val.size(), 5);    // 5 of the 12, spread evenly
  EXPECT_EQ(data.train.motion_features[0].size(), 100u * 126);
}

}  // namespace
}  // namespace dancepro::train
