#include "dancepro/nn/losses.hpp"

#include <torch/torch.h>

#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::nn {
namespace {

// Gathers frames: x [B, C, T], index int64 [B, T] → x[b, :, index[b, t]] as [B, T, C].
torch::Tensor frames_at(const torch::Tensor& x, const torch::Tensor& index) {
  return x.gather(2, index.unsqueeze(1).expand({x.size(0), x.size(1), index.size(1)}))
      .transpose(1, 2);
}

torch::Tensor zero_padded(const torch::Tensor& x, const torch::Tensor& padding) {
  return padding.defined() ? x.masked_fill(padding.unsqueeze(1), 0.0) : x;
}

}  // namespace

torch::Tensor anchor_indices(const torch::Tensor& alignment) {
  if (alignment.dim() != 3) throw Error("anchor_indices: expected an alignment [B, T, T]");
  return alignment.argmax(2);
}

torch::Tensor negative_indices(std::int64_t batch, std::int64_t frames, at::Generator& generator) {
  if (frames < 4) throw Error("negative_indices: needs at least 4 frames");
  const auto long_cpu = torch::TensorOptions().dtype(torch::kLong);
  const torch::Tensor rows = torch::arange(frames, long_cpu).expand({batch, frames});
  return (rows + torch::randint(2, frames - 1, {batch, frames}, generator, long_cpu)) % frames;
}

torch::Tensor triplet_alignment_loss(const torch::Tensor& motion, const torch::Tensor& music,
                                     const torch::Tensor& anchors, at::Generator& generator,
                                     const TripletLossOptions& options) {
  if (motion.dim() != 3 || music.sizes() != motion.sizes())
    throw Error("triplet_alignment_loss: expected motion and music latents [B, d, T], got " +
                c10::str(motion.sizes()) + " and " + c10::str(music.sizes()));
  const std::int64_t B = motion.size(0), T = motion.size(2);
  if (anchors.sizes() != torch::IntArrayRef{B, T} || anchors.scalar_type() != torch::kLong)
    throw Error("triplet_alignment_loss: anchors must be int64 [B, T]");

  const torch::Tensor negatives = negative_indices(B, T, generator).to(motion.device());

  const torch::Tensor anchor = frames_at(music, anchors.to(motion.device()));  // [B, T, d]
  const torch::Tensor positive = motion.transpose(1, 2);
  const torch::Tensor negative = frames_at(motion, negatives);
  const torch::Tensor to_positive = torch::pairwise_distance(anchor, positive, 2.0, options.eps);
  const torch::Tensor to_negative = torch::pairwise_distance(anchor, negative, 2.0, options.eps);
  return (to_positive - to_negative + options.margin).clamp_min(0.0).mean(1).sum();
}

torch::Tensor reconstruction_loss(const torch::Tensor& prediction, const torch::Tensor& target,
                                  const torch::Tensor& padding) {
  if (prediction.dim() != 3 || target.sizes() != prediction.sizes())
    throw Error("reconstruction_loss: expected prediction and target of one shape [B, C, T], got " +
                c10::str(prediction.sizes()) + " and " + c10::str(target.sizes()));
  return (zero_padded(prediction, padding) - zero_padded(target, padding)).abs().mean();
}

torch::Tensor velocity_loss(const torch::Tensor& prediction, const torch::Tensor& target,
                            const torch::Tensor& bone_lengths, const torch::Tensor& padding,
                            std::span<const int> parents) {
  if (target.sizes() != prediction.sizes())
    throw Error("velocity_loss: prediction " + c10::str(prediction.sizes()) + " and target " +
                c10::str(target.sizes()) + " differ in shape");
  const torch::Tensor predicted = positions_from_directions(prediction, bone_lengths, parents, padding);
  const torch::Tensor actual = positions_from_directions(target, bone_lengths, parents, padding);
  const std::int64_t T = prediction.size(2);
  const auto step = [&](const torch::Tensor& x) {
    return x.narrow(2, 0, T - 1) - x.narrow(2, 1, T - 1);
  };
  const torch::Tensor next_padding = padding.defined() ? padding.narrow(1, 1, T - 1) : padding;
  return reconstruction_loss(step(predicted), step(actual), next_padding);
}

}  // namespace dancepro::nn
