#include "dancepro/train/epoch_loop.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>

#include "support/test_paths.hpp"

namespace dancepro::train {
namespace {

// A stage whose "validation score" is scripted, to watch what the loop does with it.
struct Scripted {
  torch::nn::Linear model{3, 1};
  torch::optim::SGD optimizer{model->parameters(), torch::optim::SGDOptions(0.1)};
  std::vector<double> scores;  // returned by the n-th validation
  std::string metric = "val_score";
  int validations = 0, models_saved = 0;

  StageHooks hooks(std::int64_t end_epoch) {
    StageHooks h;
    h.stage = "scripted";
    h.end_epoch = end_epoch;
    h.batches_per_epoch = 3;
    h.train_batch = [this](std::int64_t, std::int64_t) -> NamedValues {
      optimizer.zero_grad();
      const auto loss = model->forward(torch::ones({2, 3})).pow(2).mean();
      loss.backward();
      optimizer.step();
      return {{"loss", loss.item<double>()}, {"frames", 100}};
    };
    h.validate = [this]() -> NamedValues { return {{metric, scores.at(validations++)}}; };
    return h;
  }
  LoopContext context(const RunDirectory& run, ScheduleConfig schedule) {
    LoopContext c;
    c.model = model.ptr().get();
    c.optimizer = &optimizer;
    c.generators = default_generators(c10::Device(c10::kCPU));
    c.run = run;
    c.schedule = schedule;
    c.save_model = [this] { ++models_saved; };
    return c;
  }
};

TEST(EpochLoop, ValidatesOnScheduleAndKeepsTheBest) {
  const RunDirectory run{test::output_dir("loop_best")};
  Scripted s;
  s.scores = {5.0, 3.0, 4.0};
  ScheduleConfig schedule;
  schedule.validate_every = 2;
  auto context = s.context(run, schedule);
  TrainingProgress progress;
  MetricsLog log(run.metrics());
  EXPECT_EQ(run_epochs(s.hooks(5), context, progress, log), LoopEnd::Finished);
  EXPECT_EQ(s.validations, 3);  // after epochs 2 and 4, and the last (5)
  EXPECT_EQ(progress.epoch, 5);
  EXPECT_EQ(progress.step, 15);
  EXPECT_EQ(progress.best_score, 3.0);
  EXPECT_EQ(progress.best_epoch, 4);
  EXPECT_EQ(s.models_saved, 2);  // new bests at epochs 2 and 4
  EXPECT_TRUE(std::filesystem::exists(run.best_checkpoint()));
  EXPECT_TRUE(std::filesystem::exists(run.last_checkpoint()));
  ASSERT_EQ(log.rows().size(), 5u);
  EXPECT_EQ(log.rows()[0].values.size(), 2u);  // train_loss, frames_per_s
  EXPECT_EQ(log.rows()[3].values.back().first, "val_score");
}

TEST(EpochLoop, ARunResumedWithAnotherFirstMetricStartsItsBestAfresh) {
  const RunDirectory run{test::output_dir("loop_metric")};
  Scripted s;
  s.scores = {2.0, 3.5, 3.0};
  ScheduleConfig schedule;
  schedule.validate_every = 1;
  auto context = s.context(run, schedule);
  TrainingProgress progress;
  MetricsLog log(run.metrics());
  EXPECT_EQ(run_epochs(s.hooks(1), context, progress, log), LoopEnd::Finished);
  EXPECT_EQ(progress.best_metric, "val_score");
  s.metric = "val_pipeline";  // e.g. fine-tuning now given an alignment model
  EXPECT_EQ(run_epochs(s.hooks(3), context, progress, log), LoopEnd::Finished);
  EXPECT_EQ(progress.best_metric, "val_pipeline");
  EXPECT_EQ(progress.best_score, 3.0);  // 3.5 replaced 2.0 of the other metric, then 3.0 beat it
  EXPECT_EQ(progress.best_epoch, 3);
  EXPECT_EQ(s.models_saved, 3);
}

TEST(EpochLoop, AStepLimitStopsWithACheckpointAndTheRunContinues) {
  const RunDirectory run{test::output_dir("loop_stop")};
  Scripted s;
  s.scores = {1.0};
  ScheduleConfig schedule;
  schedule.validate_every = 0;
  schedule.stop_after_steps = 4;
  auto context = s.context(run, schedule);
  TrainingProgress progress;
  MetricsLog log(run.metrics());
  EXPECT_EQ(run_epochs(s.hooks(2), context, progress, log), LoopEnd::Stopped);
  EXPECT_EQ(progress.epoch, 1);
  EXPECT_EQ(progress.next_batch, 1);
  EXPECT_EQ(s.validations, 0);

  Scripted again;
  again.scores = {1.0};
  schedule.stop_after_steps = 0;
  auto context2 = again.context(run, schedule);
  TrainingProgress resumed = load_checkpoint(run.last_checkpoint(), *again.model, again.optimizer,
                                             context2.generators, c10::Device(c10::kCPU));
  EXPECT_EQ(resumed, progress);
  MetricsLog log2(run.metrics());
  log2.resume(resumed.epoch);
  EXPECT_EQ(run_epochs(again.hooks(2), context2, resumed, log2), LoopEnd::Finished);
  EXPECT_EQ(resumed.step, 6);
  EXPECT_EQ(again.validations, 1);
  EXPECT_EQ(log2.rows().size(), 2u);
}

}  // namespace
}  // namespace dancepro::train
