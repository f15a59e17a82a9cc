// The enhancement network (DESIGN §5.4 "Enhancement network", the authors' MusicMotionGen):
// DanceEnc encodes the amateur bone directions to H [B, 256, T̄/8], the pooled alignment matrix
// warps H into music time (Z = H · W₃), and the upsampling decoder maps Z back to 60 direction
// channels at the frame rate. Padded output frames are zeroed; the output is not normalised
// (the loss compares it with unit vectors, DESIGN §5.6). With model.residual (ours) the decoder's
// output is a correction added to the amateur directions warped into music time.
#pragma once

#include <span>

#include <torch/nn/module.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/pimpl.h>

#include "dancepro/nn/encoder.hpp"
#include "dancepro/nn/network_config.hpp"

namespace dancepro::nn {

// W_L = Π_l (s_l · avgpool_{s_l})(W) over s×s blocks (the authors' `avg_pool(·)·2` per level):
// each latent entry is the block sum divided by F = Π s, which keeps column sums, so a
// column-stochastic W gives a column-stochastic W_L. alignment: [B, T̄, T̄] (rows amateur
// frames, columns music frames), T̄ a multiple of F → [B, T̄/F, T̄/F].
torch::Tensor pool_alignment(const torch::Tensor& alignment, std::span<const int> strides);

// Z[:, :, J] = Σ_I H[:, :, I] · W[I, J]: resamples the latent sequence into music time.
// latent: [B, C, N], alignment: [B, N, M] → [B, C, M].
torch::Tensor warp(const torch::Tensor& latent, const torch::Tensor& alignment);

class DecoderImpl : public torch::nn::Module {
 public:
  DecoderImpl(int in_channels, const DecoderConfig& config);
  // x: [B, C, N] → [B, widths.back(), N·Π scales]: per layer linear upsampling
  // (align_corners = false), a per-frame Linear, ReLU on all layers but the last.
  torch::Tensor forward(torch::Tensor x);

  torch::nn::ModuleList layers{nullptr};  // Linear modules

 private:
  std::vector<int> scales_;
};
TORCH_MODULE(Decoder);

class EnhanceNetImpl : public torch::nn::Module {
 public:
  // Validates `config` (dancepro::Error on sizes that cannot build a network).
  explicit EnhanceNetImpl(const EnhanceNetConfig& config);

  // directions: amateur bone directions [B, 60, T̄], T̄ a multiple of 8 (downsampling());
  // alignment: the alignment matrix already pooled to latent resolution (pool_alignment with
  // strides()), [B, T̄/8, T̄/8]; padding: bool [B, T̄] (true = padded frame) or undefined.
  // warped: the residual network's base, the amateur directions warped into music time at the
  // frame rate (data::warp_frames of the same alignment), [B, 60, T̄]; required when residual(),
  // ignored otherwise. Returns the enhanced directions [B, 60, T̄], zero on padded frames. Real
  // outputs do not depend on T̄ when T̄ ≥ 8⌊(T−1)/8⌋ + 121 (DESIGN §5.4).
  torch::Tensor forward(const torch::Tensor& directions, const torch::Tensor& alignment,
                        const torch::Tensor& padding, const torch::Tensor& warped = {});
  bool residual() const { return residual_; }

  // DanceEnc's strides, for pool_alignment.
  const std::vector<int>& strides() const { return strides_; }
  int downsampling() const { return dance_enc->downsampling(); }
  // The shortest T̄ (a multiple of downsampling() F) from which on the real outputs of a
  // `frames`-frame pair no longer depend on T̄ (DESIGN §5.4): the last real output frame reads
  // up to the next latent frame N = ⌊(T−1)/F⌋ + 1 through the upsamplings, and that latent frame
  // reads its input up to F·N + DanceEnc's right reach, which must stay inside T̄ — for the
  // authors' network 8⌊(T−1)/8⌋ + 121, i.e. 8⌊(T−1)/8⌋ + 128.
  int padding_independent_length(int frames) const;

  Encoder dance_enc{nullptr};
  Decoder decoder{nullptr};

 private:
  std::vector<int> strides_;
  bool residual_ = false;
};
TORCH_MODULE(EnhanceNet);

}  // namespace dancepro::nn
