#include "dancepro/nn/encoder.hpp"

#include <torch/torch.h>

#include <string>

#include "dancepro/io/error.hpp"
#include "dancepro/nn/weight_init.hpp"

namespace dancepro::nn {
namespace {

torch::Tensor activate(const torch::Tensor& x, ConvActivation activation, double slope) {
  return activation == ConvActivation::LeakyRelu ? torch::leaky_relu(x, slope) : torch::relu(x);
}

}  // namespace

torch::Tensor padding_mask(const torch::Tensor& lengths, std::int64_t frames) {
  if (lengths.dim() != 1) throw Error("padding_mask: expected lengths [B]");
  return torch::arange(frames, lengths.options().dtype(torch::kLong)).unsqueeze(0) >=
         lengths.to(torch::kLong).unsqueeze(1);
}

ConvBlockImpl::ConvBlockImpl(int in_channels, int out_channels, int stride,
                             const ConvStackConfig& config)
    : pad_left_((config.kernel - 1) / 2),
      pad_right_(config.kernel / 2),
      activation_(conv_activation(config)),
      slope_(config.leaky_slope) {
  conv = register_module("conv", torch::nn::Conv1d(torch::nn::Conv1dOptions(
                                                       in_channels, out_channels, config.kernel)
                                                       .stride(stride)));
  kaiming_init(conv->weight, conv->bias);
  const ConvNorm norm = conv_norm(config);
  if (norm == ConvNorm::Batch)
    batch_norm = register_module("norm", torch::nn::BatchNorm1d(out_channels));
  else if (norm == ConvNorm::Instance)
    instance_norm = register_module(
        "norm", torch::nn::InstanceNorm1d(torch::nn::InstanceNorm1dOptions(out_channels).affine(true)));
}

torch::Tensor ConvBlockImpl::forward(const torch::Tensor& x) {
  namespace F = torch::nn::functional;
  torch::Tensor y =
      conv(F::pad(x, F::PadFuncOptions({pad_left_, pad_right_}).mode(torch::kReflect)));
  if (batch_norm) y = batch_norm(y);
  if (instance_norm) y = instance_norm(y);
  return activate(y, activation_, slope_);
}

EncoderImpl::EncoderImpl(const ConvStackConfig& convs_config, const TransformerConfig& transformer_config,
                         const AttentionConfig& attention, bool use_convs, bool use_transformer,
                         PaddedOutput padded_output)
    : in_channels_(convs_config.in_channels),
      width_(convs_config.widths.back()),
      activation_(conv_activation(convs_config)),
      slope_(convs_config.leaky_slope),
      padded_output_(padded_output) {
  strides_ = convs_config.strides;
  if (use_convs) {
    convs = register_module("convs", torch::nn::ModuleList());
    int in = convs_config.in_channels;
    int input_frames_per_frame = 1;  // of this level's input
    for (std::size_t l = 0; l < convs_config.widths.size(); ++l) {
      convs->push_back(ConvBlock(in, convs_config.widths[l], convs_config.strides[l], convs_config));
      in = convs_config.widths[l];
      reach_ += convs_config.kernel / 2 * input_frames_per_frame;
      input_frames_per_frame *= convs_config.strides[l];
    }
  } else {
    linear = register_module("linear", torch::nn::Linear(in_channels_, width_));
    kaiming_init(linear->weight, linear->bias);
    reach_ = downsampling() - 1;
  }
  band_ = pooled_band(full_resolution_band(attention), strides_);
  if (use_transformer)
    transformer = register_module("transformer", TransformerStack(width_, transformer_config));
}

int EncoderImpl::downsampling() const {
  int factor = 1;
  for (int s : strides_) factor *= s;
  return factor;
}

torch::Tensor EncoderImpl::latent_padding(const torch::Tensor& padding) const {
  torch::Tensor latent = padding;
  for (int s : strides_) latent = latent.slice(1, 0, latent.size(1), s);
  return latent;
}

torch::Tensor EncoderImpl::forward(const torch::Tensor& features, const torch::Tensor& padding) {
  if (features.dim() != 3 || features.size(1) != in_channels_)
    throw Error("encoder: expected features [B, " + std::to_string(in_channels_) + ", T], got " +
                c10::str(features.sizes()));
  const std::int64_t frames = features.size(2);
  if (frames % downsampling() != 0)
    throw Error("encoder: the padded length " + std::to_string(frames) +
                " must be a multiple of " + std::to_string(downsampling()));
  if (padding.defined() && (padding.dim() != 2 || padding.size(0) != features.size(0) ||
                            padding.size(1) != frames || padding.scalar_type() != torch::kBool))
    throw Error("encoder: padding must be bool [B, T] matching the features " +
                c10::str(features.sizes()));

  torch::Tensor x;  // [B, T_latent, d]
  if (convs) {
    x = features;
    for (const auto& block : *convs) {
      auto* conv_block = block->as<ConvBlock>();
      if (x.size(2) < conv_block->min_input_frames())
        throw Error("encoder: " + std::to_string(frames) +
                    " frames are too few for the conv stack (its reflection padding needs at least " +
                    std::to_string(conv_block->min_input_frames()) + " frames at every level)");
      x = conv_block->forward(x);
    }
    x = x.transpose(1, 2);
  } else {
    x = activate(linear(features.transpose(1, 2)), activation_, slope_);  // [B, T̄, d]
    if (const int factor = downsampling(); factor > 1)
      x = torch::avg_pool1d(x.transpose(1, 2), {factor}, {factor}).transpose(1, 2);
  }

  const torch::Tensor latent_pad = padding.defined() ? latent_padding(padding) : torch::Tensor();
  if (transformer) x = transformer(x, band_, latent_pad);
  x = x.transpose(1, 2);  // [B, d, T_latent]
  if (padded_output_ == PaddedOutput::Zeroed && latent_pad.defined())
    x = x.masked_fill(latent_pad.unsqueeze(1), 0.0);
  return x;
}

}  // namespace dancepro::nn
