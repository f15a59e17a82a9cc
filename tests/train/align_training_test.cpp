#include "dancepro/train/align_training.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "dancepro/nn/network_file.hpp"
#include "dancepro/train/checkpoint.hpp"
#include "dancepro/train/metrics_log.hpp"
#include "support/test_paths.hpp"
#include "tiny_runs.hpp"

namespace dancepro::train {
namespace {

TEST(AlignTraining, OverfitsATinySet) {
  const auto dir = test::output_dir("align_overfit");
  AlignTrainingConfig config = tiny::align_config(tiny::write_cache(dir, 2, 128, 1, 1), 150);
  const RunStart start = tiny::new_run(align_training_schema(config), dir / "run");
  EXPECT_EQ(train_alignment(config, start.config_yaml, start.run, false), LoopEnd::Finished);
  const auto losses = tiny::train_losses(start.run);
  ASSERT_EQ(losses.size(), 150u);
  EXPECT_LT(losses.back(), losses.front() / 10.0) << "first " << losses.front() << ", last " << losses.back();
  // The model file holds the network of the run (validated once, at the end).
  EXPECT_NO_THROW(nn::load_align_net(start.run.model(), c10::Device(c10::kCPU)));
  MetricsLog log(start.run.metrics());
  log.resume(1000);
  EXPECT_EQ(log.rows().back().values.back().first, "val_time_error");
}

// N steps, a stop, a new process resuming, N more steps: the same run as 2N straight.
TEST(AlignTraining, StoppingAndResumingIsTheSameRunBitForBit) {
  const auto dir = test::output_dir("align_resume");
  const auto cache = tiny::write_cache(dir, 3, 160, 2, 2);  // crops: 160 frames into T̄ = 128
  AlignTrainingConfig straight = tiny::align_config(cache, 4);
  const RunStart a = tiny::new_run(align_training_schema(straight), dir / "straight");
  train_alignment(straight, a.config_yaml, a.run, false);

  AlignTrainingConfig split = tiny::align_config(cache, 4);
  split.training.stop_after_steps = 5;  // inside epoch 2 of 3 batches each
  const RunStart b = tiny::new_run(align_training_schema(split), dir / "split");
  EXPECT_EQ(train_alignment(split, b.config_yaml, b.run, false), LoopEnd::Stopped);
  split.training.stop_after_steps = 0;
  EXPECT_EQ(train_alignment(split, b.config_yaml, b.run, true), LoopEnd::Finished);

  EXPECT_EQ(tiny::train_losses(a.run), tiny::train_losses(b.run));
  const auto x = nn::load_align_net(a.run.model(), c10::Device(c10::kCPU));
  const auto y = nn::load_align_net(b.run.model(), c10::Device(c10::kCPU));
  const auto px = x.net->parameters(), py = y.net->parameters();
  ASSERT_EQ(px.size(), py.size());
  for (std::size_t i = 0; i < px.size(); ++i) EXPECT_TRUE(torch::equal(px[i], py[i])) << "parameter " << i;
}

}  // namespace
}  // namespace dancepro::train
