#include "dancepro/train/dance_inference.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "dancepro/data/alignment.hpp"
#include "dancepro/nn/enhance_net.hpp"

namespace dancepro::train {
namespace {

// A residual enhancement network (model.residual) corrects the amateur warped into music time at
// the frame rate; untrained, its correction is zero, so a dance comes out as the warp alone.
TEST(DanceInference, AnUntrainedResidualNetworkGivesTheWarpedDance) {
  nn::EnhanceNetConfig config;
  config.residual = true;
  nn::EnhanceNet net(config);
  const int frames = 90;
  torch::manual_seed(4);
  const torch::Tensor values = torch::randn({frames, 60});
  const std::span<const float> directions(values.data_ptr<float>(), static_cast<std::size_t>(values.numel()));
  std::vector<double> gt(frames);  // a slow start and a fast end, at fractional frames
  for (int j = 0; j < frames; ++j) gt[j] = (frames - 1) * std::pow(j / (frames - 1.0), 1.3);
  const data::SparseAlignment alignment = data::gt_alignment(gt);
  const std::vector<float> out =
      enhance_directions(net, directions, frames, alignment, true, c10::Device(c10::kCPU), false);
  // Exact on any CPU: the zero last layer adds +0 to each warped value.
  EXPECT_EQ(out, data::warp_frames(alignment, directions, 60));
}

}  // namespace
}  // namespace dancepro::train
