// The authors' Transformer encoder (PyTorch 1.6 `TransformerEncoder` of post-norm
// `TransformerEncoderLayer`s, DESIGN §5.4), with band attention in place of the dense mask.
//
// Per layer:  x ← LN₁(x + Drop(MHA(x)))  then  x ← LN₂(x + Drop(W₂·Drop(act(W₁x)))),
// MHA with dropout on the attention probabilities, no final norm, no positional encoding.
// Parameter names and shapes are PyTorch's (`layers.0.self_attn.in_proj_weight`, …,
// `layers.1.norm2.bias`), so a layer loads the weights of a PyTorch layer by name.
//
// Init (DESIGN §5.4 "Weight init"): in_proj xavier_uniform with bias 0, out_proj the default
// Linear init with bias 0, LayerNorms (1, 0), linear1/linear2 kaiming_normal (fan_in, gain √2)
// with bias 0. As in PyTorch, the stack deep-copies one layer, so every layer starts with the
// *same* attention weights; only linear1/linear2 are drawn per layer.
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/normalization.h>
#include <torch/nn/pimpl.h>

#include "dancepro/nn/band_mask.hpp"
#include "dancepro/nn/network_config.hpp"

namespace dancepro::nn {

// Multi-head self-attention over a band (PyTorch's packed in_proj layout: rows [0, d) are the
// query projection, [d, 2d) key, [2d, 3d) value; head h uses columns [h·d/H, (h+1)·d/H)).
class BandSelfAttentionImpl : public torch::nn::Module {
 public:
  BandSelfAttentionImpl(int d_model, int heads, double dropout);
  // x: [B, T, d]; key_padding: bool [B, T] (true = padded) or undefined. Returns [B, T, d].
  torch::Tensor forward(const torch::Tensor& x, const AttentionBand& band,
                        const torch::Tensor& key_padding);

  torch::Tensor in_proj_weight;  // [3d, d]
  torch::Tensor in_proj_bias;    // [3d]
  torch::nn::Linear out_proj{nullptr};

 private:
  int heads_;
  double dropout_;
};
TORCH_MODULE(BandSelfAttention);

class TransformerLayerImpl : public torch::nn::Module {
 public:
  TransformerLayerImpl(int d_model, const TransformerConfig& config);
  torch::Tensor forward(const torch::Tensor& x, const AttentionBand& band,
                        const torch::Tensor& key_padding);

  BandSelfAttention self_attn{nullptr};
  torch::nn::Linear linear1{nullptr}, linear2{nullptr};
  torch::nn::LayerNorm norm1{nullptr}, norm2{nullptr};

 private:
  double dropout_;
  FeedForwardActivation activation_;
};
TORCH_MODULE(TransformerLayer);

class TransformerStackImpl : public torch::nn::Module {
 public:
  TransformerStackImpl(int d_model, const TransformerConfig& config);
  // x: [B, T, d] batch-first (the authors' [T, B, d] transposed; the maths is the same).
  torch::Tensor forward(torch::Tensor x, const AttentionBand& band,
                        const torch::Tensor& key_padding);

  torch::nn::ModuleList layers;
};
TORCH_MODULE(TransformerStack);

}  // namespace dancepro::nn
