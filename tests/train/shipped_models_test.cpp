// data/models/: the networks that enhance ships load, say how they were made, and score on the
// validation split (the authors' 80 amateur val copies, read from ../shared with exact music
// features) what docs/training.md §5 records — better than the untouched input on both metrics.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "../data/amateur_val_set.hpp"
#include "dancepro/data/training_set.hpp"
#include "dancepro/nn/model_file.hpp"
#include "dancepro/nn/network_file.hpp"
#include "dancepro/train/alignment_paths.hpp"
#include "dancepro/train/validation.hpp"
#include "support/test_paths.hpp"

namespace dancepro::train {
namespace {

std::filesystem::path shipped(const std::string& name) {
  return test::source_dir() / "data/models" / (name + ".safetensors");
}

// The val set and the shipped alignment network's DTW paths on it, computed once.
struct ShippedPipeline {
  data::TrainingSet val = data::prepare_training_set(data::testing_data::amateur_val_set(), 2);
  nn::LoadedAlignNet aligner = nn::load_align_net(shipped("align"), c10::Device(c10::kCPU));
  std::vector<align::Path> paths =
      predict_paths(aligner.net, val, c10::Device(c10::kCPU), false, DtwPlace::Cpu, "val DTW paths");
};

const ShippedPipeline& pipeline() {
  static const ShippedPipeline instance;
  return instance;
}

TEST(ShippedModels, CarryTheirNetworkConfigAndProvenance) {
  for (const char* name : {"align", "enhance"}) {
    const auto metadata = nn::read_model_metadata(shipped(name));
    EXPECT_EQ(metadata.at(nn::kNetworkKey), name);
    EXPECT_NE(metadata.at("dancepro.training_config").find("optimiser:"), std::string::npos) << name;
    EXPECT_NE(metadata.at("dancepro.training_run").find("docs/training.md"), std::string::npos) << name;
  }
  // ≤ 20 MB in all (issue 6).
  EXPECT_LE(std::filesystem::file_size(shipped("align")) + std::filesystem::file_size(shipped("enhance")),
            20'000'000u);
}

TEST(ShippedModels, TheAlignmentNetworkBeatsTheUntouchedTiming) {
  const ShippedPipeline& p = pipeline();
  const double time_error = mean_time_error(p.paths, p.val);
  // docs/training.md §5 (exact music features). Another CPU's float32 kernels (oneDNN, OpenBLAS)
  // change the encoders' outputs by reordered sums only: ≲ 5 layers · √4,096 · ε ≈ 4e-5 of their
  // size. DTW then takes another step only where two accumulated costs lie within that of each
  // other, and each such flip moves a few cells of one copy's path by one frame, i.e. its copy's
  // TimeError by k/L and the mean over 80 copies by k/(80 L). 0.005 allows k/L = 0.4 over the
  // whole set — forty percent of one dance shifted by a frame, far more than ties at 4e-5.
  EXPECT_NEAR(time_error, 20.089, 0.005);
  EXPECT_LT(time_error, input_time_error(p.val) - 3.0);
}

TEST(ShippedModels, ThePipelineBeatsTheUntouchedPose) {
  const ShippedPipeline& p = pipeline();
  auto enhancer = nn::load_enhance_net(shipped("enhance"), c10::Device(c10::kCPU));
  const double pose_error = mean_pose_error(enhancer.net, p.val, path_alignments(p.paths, p.val), true,
                                            c10::Device(c10::kCPU), false);
  // docs/training.md §5. Reordered float32 sums move the enhancement output by ≲ 8 layers · √4,096
  // · ε ≈ 6e-5 of its size, so PoseError (≈ 2.4) by ≲ 1.5e-4; a DTW flip as above changes one
  // music frame's warp of one copy, i.e. the mean by ≲ (a frame's error, < 10) / (80 L ≈ 45,000)
  // ≈ 2e-4 per flipped frame. 0.0005 holds one flip on top of the rounding.
  EXPECT_NEAR(pose_error, 2.4121, 0.0005);
  EXPECT_LT(pose_error, input_pose_error(p.val) - 0.5);
}

}  // namespace
}  // namespace dancepro::train
