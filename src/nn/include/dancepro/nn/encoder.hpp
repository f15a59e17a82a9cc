// The encoder towers of both networks (DESIGN §5.4): MotionEnc, MusicEnc and DanceEnc are each a
// stack of conv blocks followed by a band-attention Transformer.
//
// Conv block: ReflectionPad1d((k−1)/2, k/2) → Conv1d(k, stride, bias) → norm → activation (no
// dropout), kaiming-initialised. A stride-s block maps L frames to ⌈L/s⌉. The Transformer runs at
// the latent frame rate with the band pooled to it (band_mask.hpp) and the key padding mask
// subsampled as the authors do (m_l = m_{l−1}[::s_l], so latent frame I is padding iff input
// frame F·I is).
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/batchnorm.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/modules/conv.h>
#include <torch/nn/modules/instancenorm.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/pimpl.h>

#include "dancepro/nn/band_mask.hpp"
#include "dancepro/nn/network_config.hpp"
#include "dancepro/nn/transformer.hpp"

namespace dancepro::nn {

// The padding mask of suffix-padded sequences: bool [B, frames], true where t ≥ lengths[b]
// (the authors' `padding_mask`). lengths: int64 [B].
torch::Tensor padding_mask(const torch::Tensor& lengths, std::int64_t frames);

class ConvBlockImpl : public torch::nn::Module {
 public:
  ConvBlockImpl(int in_channels, int out_channels, int stride, const ConvStackConfig& config);
  // x: [B, C_in, L] → [B, C_out, ⌈L/stride⌉].
  torch::Tensor forward(const torch::Tensor& x);
  // The shortest input reflection padding accepts.
  int min_input_frames() const { return pad_right_ + 1; }

  torch::nn::Conv1d conv{nullptr};
  // At most one is present (registered as "norm"); both are empty for norm = none.
  torch::nn::BatchNorm1d batch_norm{nullptr};
  torch::nn::InstanceNorm1d instance_norm{nullptr};

 private:
  int pad_left_, pad_right_;
  ConvActivation activation_;
  double slope_;
};
TORCH_MODULE(ConvBlock);

// How an encoder treats its padded output frames.
enum class PaddedOutput {
  Zeroed,  // set to 0 (the alignment encoders: f_K, f_G)
  Kept,    // left as computed (DanceEnc: they reach the decoder through the warp)
};

class EncoderImpl : public torch::nn::Module {
 public:
  // `use_convs` false: a per-frame Linear(in → d) + the conv activation instead of the convs,
  // then the mean over each run of downsampling() frames (none for the stride-1 alignment
  // encoders), so that the latent frame rate is the convs' either way.
  EncoderImpl(const ConvStackConfig& convs, const TransformerConfig& transformer,
              const AttentionConfig& attention, bool use_convs, bool use_transformer,
              PaddedOutput padded_output);

  // features: [B, C_in, T̄] with T̄ a multiple of downsampling(); padding: bool [B, T̄]
  // (true = padded frame) or undefined. Returns [B, d, T̄ / downsampling()].
  torch::Tensor forward(const torch::Tensor& features, const torch::Tensor& padding);

  // The padding mask at this encoder's latent frame rate: [B, T̄ / downsampling()].
  torch::Tensor latent_padding(const torch::Tensor& padding) const;
  // Input frames per latent frame (1 for the alignment encoders, 8 for DanceEnc).
  int downsampling() const;
  // How far past F·n latent frame n reads its input (F = downsampling()): the right reflection
  // padding of every conv level in input frames, Σ_l ⌊k/2⌋·Π_{m<l} s_m (112 for DanceEnc, 48
  // for the alignment encoders, DESIGN §5.4), or F − 1 without convs. The transformer masks
  // padded keys, so nothing else reaches into the padding.
  int right_reach() const { return reach_; }
  // Input channels and output channels d.
  int in_channels() const { return in_channels_; }
  int width() const { return width_; }
  // The additive band the Transformer uses at latent resolution.
  const AttentionBand& latent_band() const { return band_; }

  torch::nn::ModuleList convs{nullptr};     // present when use_convs
  torch::nn::Linear linear{nullptr};        // present when !use_convs
  TransformerStack transformer{nullptr};    // present when use_transformer

 private:
  std::vector<int> strides_;  // the conv levels' (also without convs: the pooling's factors)
  int reach_ = 0;
  AttentionBand band_;
  int in_channels_, width_;
  ConvActivation activation_;
  double slope_;
  PaddedOutput padded_output_;
};
TORCH_MODULE(Encoder);

}  // namespace dancepro::nn
