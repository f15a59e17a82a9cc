#include "dancepro/train/alignment_paths.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "../data/synthetic_dances.hpp"
#include "dancepro/io/error.hpp"
#include "tiny_runs.hpp"

namespace dancepro::train {
namespace {

TEST(AlignmentPaths, OneValidPathPerCopy) {
  torch::manual_seed(0);
  const AlignTrainingConfig config = tiny::align_config("unused", 1);
  nn::AlignNet net(config.model);
  const data::TrainingSet set = data::prepare_training_set(data::synthetic::dance_set({90, 130}, 2, 8), 1);
  const auto paths = predict_paths(net, set, c10::Device(c10::kCPU), false, DtwPlace::Cpu, "test");
  ASSERT_EQ(paths.size(), 4u);
  for (int e = 0; e < 4; ++e) EXPECT_NO_THROW(align::check_path(paths[e], set.frames(e), set.frames(e)));
  EXPECT_TRUE(net->is_training());  // its mode is restored
}

TEST(AlignmentPaths, DtwPlaceFollowsTheDeviceAndTheBuild) {
  EXPECT_EQ(parse_dtw_place("auto", c10::Device(c10::kCPU)), DtwPlace::Cpu);
  EXPECT_EQ(parse_dtw_place("cpu", c10::Device(c10::kCUDA, 0)), DtwPlace::Cpu);
  EXPECT_THROW(parse_dtw_place("cuda", c10::Device(c10::kCPU)), Error);
  EXPECT_THROW(parse_dtw_place("gpu", c10::Device(c10::kCPU)), Error);
}

}  // namespace
}  // namespace dancepro::train
