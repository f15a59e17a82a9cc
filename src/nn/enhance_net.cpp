#include "dancepro/nn/enhance_net.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <string>

#include "dancepro/io/error.hpp"
#include "dancepro/nn/weight_init.hpp"

namespace dancepro::nn {

torch::Tensor pool_alignment(const torch::Tensor& alignment, std::span<const int> strides) {
  if (alignment.dim() != 3) throw Error("pool_alignment: expected [B, T, T]");
  torch::Tensor pooled = alignment.unsqueeze(1);  // [B, 1, T, T]
  for (int s : strides) {
    if (s == 1) continue;
    if (pooled.size(2) % s != 0 || pooled.size(3) % s != 0)
      throw Error("pool_alignment: " + c10::str(alignment.sizes()) +
                  " is not divisible by the strides");
    pooled = torch::avg_pool2d(pooled, {s, s}, {s, s}) * s;
  }
  return pooled.squeeze(1);
}

torch::Tensor warp(const torch::Tensor& latent, const torch::Tensor& alignment) {
  if (latent.dim() != 3 || alignment.dim() != 3 || alignment.size(0) != latent.size(0) ||
      alignment.size(1) != latent.size(2))
    throw Error("warp: expected latent [B, C, N] and alignment [B, N, M], got " +
                c10::str(latent.sizes()) + " and " + c10::str(alignment.sizes()));
  return torch::bmm(latent, alignment.to(latent.scalar_type()));
}

DecoderImpl::DecoderImpl(int in_channels, const DecoderConfig& config) : scales_(config.scales) {
  layers = register_module("layers", torch::nn::ModuleList());
  int in = in_channels;
  for (int width : config.widths) {
    torch::nn::Linear linear(in, width);
    kaiming_init(linear->weight, linear->bias);
    layers->push_back(linear);
    in = width;
  }
}

torch::Tensor DecoderImpl::forward(torch::Tensor x) {
  namespace F = torch::nn::functional;
  for (std::size_t l = 0; l < layers->size(); ++l) {
    const std::int64_t frames = x.size(2) * scales_[l];
    x = F::interpolate(x, F::InterpolateFuncOptions()
                              .size(std::vector<std::int64_t>{frames})
                              .mode(torch::kLinear)
                              .align_corners(false));
    x = layers[l]->as<torch::nn::Linear>()->forward(x.transpose(1, 2)).transpose(1, 2);
    if (l + 1 < layers->size()) x = torch::relu(x);
  }
  return x;
}

EnhanceNetImpl::EnhanceNetImpl(const EnhanceNetConfig& config)
    : strides_(config.dance_enc.strides), residual_(config.residual) {
  validate(config);
  dance_enc = register_module(
      "dance_enc", Encoder(config.dance_enc, config.transformer, config.attention,
                           config.use_convs, config.use_transformer, PaddedOutput::Kept));
  decoder = register_module("decoder", Decoder(config.dance_enc.widths.back(), config.decoder));
  if (residual_) {  // a residual network starts as the warp: its correction is zero
    torch::NoGradGuard no_grad;
    auto& last = *decoder->layers[decoder->layers->size() - 1]->as<torch::nn::Linear>();
    last.weight.zero_();
    last.bias.zero_();
  }
}

int EnhanceNetImpl::padding_independent_length(int frames) const {
  const int factor = downsampling();
  const int next_latent = (std::max(frames, 1) - 1) / factor + 1;
  const int needed = factor * next_latent + dance_enc->right_reach() + 1;
  return (needed + factor - 1) / factor * factor;
}

torch::Tensor EnhanceNetImpl::forward(const torch::Tensor& directions,
                                      const torch::Tensor& alignment,
                                      const torch::Tensor& padding, const torch::Tensor& warped) {
  const torch::Tensor latent = dance_enc(directions, padding);  // [B, d, N]
  if (alignment.dim() != 3 || alignment.size(1) != latent.size(2) ||
      alignment.size(2) != latent.size(2))
    throw Error("enhance: the alignment must be pooled to the latent resolution [B, " +
                std::to_string(latent.size(2)) + ", " + std::to_string(latent.size(2)) +
                "], got " + c10::str(alignment.sizes()));
  torch::Tensor out = decoder(warp(latent, alignment));
  if (residual_) {
    if (!warped.defined() || !warped.sizes().equals(out.sizes()))
      throw Error("enhance: a residual network needs the warped directions " + c10::str(out.sizes()) + ", got " +
                  (warped.defined() ? c10::str(warped.sizes()) : std::string("none")));
    out = out + warped.to(out.scalar_type());
  }
  if (padding.defined()) out = out.masked_fill(padding.unsqueeze(1), 0.0);
  return out;
}

}  // namespace dancepro::nn
