#include "dancepro/train/enhance_training.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "dancepro/nn/network_file.hpp"
#include "dancepro/train/align_training.hpp"
#include "dancepro/train/metrics_log.hpp"
#include "support/test_paths.hpp"
#include "tiny_runs.hpp"

namespace dancepro::train {
namespace {

TEST(EnhanceTraining, OverfitsATinySet) {
  const auto dir = test::output_dir("enhance_overfit");
  EnhanceTrainingConfig config = tiny::enhance_config(tiny::write_cache(dir, 2, 128, 1, 3), 300);
  const RunStart start = tiny::new_run(enhance_training_schema(config), dir / "run");
  EXPECT_EQ(train_enhancement(config, start.config_yaml, start.run, false), LoopEnd::Finished);
  const auto losses = tiny::train_losses(start.run);
  ASSERT_EQ(losses.size(), 300u);
  EXPECT_LT(losses.back(), losses.front() / 10.0) << "first " << losses.front() << ", last " << losses.back();
  EXPECT_NO_THROW(nn::load_enhance_net(start.run.model(), c10::Device(c10::kCPU)));
}

// model.residual (ours): the decoder's output corrects the warped amateur; it trains as the
// authors' network does and its file loads back as residual.
TEST(EnhanceTraining, TrainsAResidualNetworkAndItsFileSaysSo) {
  const auto dir = test::output_dir("enhance_residual");
  EnhanceTrainingConfig config = tiny::enhance_config(tiny::write_cache(dir, 2, 128, 1, 3), 100);
  config.model.residual = true;
  const RunStart start = tiny::new_run(enhance_training_schema(config), dir / "run");
  EXPECT_EQ(train_enhancement(config, start.config_yaml, start.run, false), LoopEnd::Finished);
  const auto losses = tiny::train_losses(start.run);
  ASSERT_EQ(losses.size(), 100u);
  EXPECT_LT(losses.back(), losses.front() / 2.0) << "first " << losses.front() << ", last " << losses.back();
  EXPECT_TRUE(nn::load_enhance_net(start.run.model(), c10::Device(c10::kCPU)).net->residual());
}

// Stage 2 of the schedule: after the ground-truth epochs, fine-tuning on the DTW paths of an
// alignment network, with a stop and a resume inside the fine-tuning.
TEST(EnhanceTraining, FineTunesOnDtwPathsAndResumesThere) {
  const auto dir = test::output_dir("enhance_finetune");
  const auto cache = tiny::write_cache(dir, 2, 128, 2, 4);
  AlignTrainingConfig align = tiny::align_config(cache, 2);
  const RunStart aligner = tiny::new_run(align_training_schema(align), dir / "align");
  train_alignment(align, aligner.config_yaml, aligner.run, false);

  EnhanceTrainingConfig straight = tiny::enhance_config(cache, 2);
  straight.finetune.epochs = 2;
  straight.finetune.alignment_model = aligner.run.model().string();
  const RunStart a = tiny::new_run(enhance_training_schema(straight), dir / "straight");
  EXPECT_EQ(train_enhancement(straight, a.config_yaml, a.run, false), LoopEnd::Finished);
  EXPECT_TRUE(std::filesystem::exists(a.run.root / "finetune_paths.safetensors"));
  MetricsLog log(a.run.metrics());
  log.resume(100);
  ASSERT_EQ(log.rows().size(), 4u);
  EXPECT_EQ(log.rows()[1].stage, "enhance");
  EXPECT_EQ(log.rows()[3].stage, "finetune");
  EXPECT_EQ(log.rows()[3].values.back().first, "val_pose_error_gt");

  EnhanceTrainingConfig split = straight;
  split.training.stop_after_steps = 5;  // 2 batches per epoch: inside fine-tuning epoch 3
  const RunStart b = tiny::new_run(enhance_training_schema(split), dir / "split");
  EXPECT_EQ(train_enhancement(split, b.config_yaml, b.run, false), LoopEnd::Stopped);
  split.training.stop_after_steps = 0;
  EXPECT_EQ(train_enhancement(split, b.config_yaml, b.run, true), LoopEnd::Finished);
  EXPECT_EQ(tiny::train_losses(a.run), tiny::train_losses(b.run));
}

}  // namespace
}  // namespace dancepro::train
