#include "dancepro/train/layout_losses.hpp"

#include <torch/torch.h>

#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::train {
namespace {

std::int64_t frames_of(const torch::Tensor& x, std::int64_t reference_length) {
  const std::int64_t frames = x.size(-1);
  if (frames > reference_length)
    throw Error("layout losses: a batch of " + std::to_string(frames) + " frames exceeds the reference length " +
                std::to_string(reference_length));
  return frames;
}

torch::Tensor extended(const torch::Tensor& x, std::int64_t reference_length) {
  const std::int64_t frames = x.size(-1);
  if (frames == reference_length) return x;
  namespace F = torch::nn::functional;
  return F::pad(x, F::PadFuncOptions({0, reference_length - frames}));  // zeros, as the encoders' padded outputs
}

}  // namespace

torch::Tensor reference_triplet_loss(const torch::Tensor& motion, const torch::Tensor& music,
                                     const torch::Tensor& anchors, at::Generator& generator,
                                     const nn::TripletLossOptions& options, std::int64_t reference_length) {
  frames_of(motion, reference_length);
  return nn::triplet_alignment_loss(extended(motion, reference_length), extended(music, reference_length),
                                    extended(anchors, reference_length), generator, options);
}

torch::Tensor reference_reconstruction_loss(const torch::Tensor& prediction, const torch::Tensor& target,
                                            const torch::Tensor& padding, std::int64_t reference_length) {
  const std::int64_t frames = frames_of(prediction, reference_length);
  const torch::Tensor loss = nn::reconstruction_loss(prediction, target, padding);
  return frames == reference_length ? loss : loss * (static_cast<double>(frames) / static_cast<double>(reference_length));
}

torch::Tensor reference_velocity_loss(const torch::Tensor& prediction, const torch::Tensor& target,
                                      const torch::Tensor& bone_lengths, const torch::Tensor& padding,
                                      std::int64_t reference_length) {
  const std::int64_t frames = frames_of(prediction, reference_length);
  const torch::Tensor loss = nn::velocity_loss(prediction, target, bone_lengths, padding);
  return frames == reference_length
             ? loss
             : loss * (static_cast<double>(frames - 1) / static_cast<double>(reference_length - 1));
}

}  // namespace dancepro::train
