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

// N steps, a stop, a new process resuming, N more steps: the same run as 2N straight — in both
// batch layouts (the bucketed one pads each batch differently).
TEST(AlignTraining, StoppingAndResumingIsTheSameRunBitForBit) {
  for (const char* layout : {"bucketed", "padded"}) {
    const auto dir = test::output_dir(std::string("align_resume_") + layout);
    const auto cache = tiny::write_cache(dir, {160, 100, 120}, 2, 2);  // 160 frames are cropped into T̄ = 128
    AlignTrainingConfig straight = tiny::align_config(cache, 4);
    straight.data.layout = layout;
    const RunStart a = tiny::new_run(align_training_schema(straight), dir / "straight");
    train_alignment(straight, a.config_yaml, a.run, false);

    AlignTrainingConfig split = straight;
    split.training.stop_after_steps = 5;  // inside epoch 2 of 3 batches each
    const RunStart b = tiny::new_run(align_training_schema(split), dir / "split");
    EXPECT_EQ(train_alignment(split, b.config_yaml, b.run, false), LoopEnd::Stopped);
    split.training.stop_after_steps = 0;
    EXPECT_EQ(train_alignment(split, b.config_yaml, b.run, true), LoopEnd::Finished);

    EXPECT_EQ(tiny::train_losses(a.run), tiny::train_losses(b.run)) << layout;
    const auto x = nn::load_align_net(a.run.model(), c10::Device(c10::kCPU));
    const auto y = nn::load_align_net(b.run.model(), c10::Device(c10::kCPU));
    const auto px = x.net->parameters(), py = y.net->parameters();
    ASSERT_EQ(px.size(), py.size());
    for (std::size_t i = 0; i < px.size(); ++i) EXPECT_TRUE(torch::equal(px[i], py[i])) << layout << " parameter " << i;
  }
}

// The bucketed layout trains on fewer padded frames than the authors' for the same real ones.
TEST(AlignTraining, TheBucketedLayoutComputesFewerPaddedFrames) {
  const auto dir = test::output_dir("align_padding");
  const auto cache = tiny::write_cache(dir, {128, 60, 64, 70}, 1, 6);
  double padded_rate[2] = {0, 0}, real_rate[2] = {0, 0};
  int i = 0;
  for (const char* layout : {"padded", "bucketed"}) {
    AlignTrainingConfig c = tiny::align_config(cache, 1);
    c.data.layout = layout;
    const RunStart start = tiny::new_run(align_training_schema(c), dir / layout);
    train_alignment(c, start.config_yaml, start.run, false);
    MetricsLog log(start.run.metrics());
    log.resume(10);
    for (const auto& [name, value] : log.rows()[0].values) {
      if (name == "padded_frames_per_s") padded_rate[i] = value;
      if (name == "frames_per_s") real_rate[i] = value;
    }
    ++i;
  }
  // Real frames 322 in both; computed: 4 · 128 = 512 padded, 2 · 72 + 2 · 128 = 400 bucketed
  // (the 60 + 64 frames batch needs 64 + 8 = 72 with the tiny encoders' reach of 2 · 4 frames,
  // the 70 + 128 one the whole T̄). The two rates share their denominator, so their ratio is
  // the frames' ratio up to a few double roundings.
  EXPECT_NEAR(padded_rate[0] / real_rate[0], 512.0 / 322.0, 1e-12);
  EXPECT_NEAR(padded_rate[1] / real_rate[1], 400.0 / 322.0, 1e-12);
}

}  // namespace
}  // namespace dancepro::train
