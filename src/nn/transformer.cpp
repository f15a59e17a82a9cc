#include "dancepro/nn/transformer.hpp"

#include <torch/torch.h>

#include "dancepro/nn/band_attention.hpp"
#include "dancepro/nn/weight_init.hpp"

namespace dancepro::nn {

BandSelfAttentionImpl::BandSelfAttentionImpl(int d_model, int heads, double dropout)
    : heads_(heads), dropout_(dropout) {
  in_proj_weight = register_parameter("in_proj_weight", torch::empty({3 * d_model, d_model}));
  in_proj_bias = register_parameter("in_proj_bias", torch::zeros({3 * d_model}));
  out_proj = register_module("out_proj", torch::nn::Linear(d_model, d_model));
  // PyTorch's MultiheadAttention._reset_parameters.
  torch::NoGradGuard no_grad;
  torch::nn::init::xavier_uniform_(in_proj_weight);
  out_proj->bias.zero_();
}

torch::Tensor BandSelfAttentionImpl::forward(const torch::Tensor& x, const AttentionBand& band,
                                             const torch::Tensor& key_padding) {
  const std::int64_t B = x.size(0), T = x.size(1), d = x.size(2);
  const std::int64_t head_dim = d / heads_;
  const auto heads_first = [&](const torch::Tensor& t) {
    return t.view({B, T, heads_, head_dim}).transpose(1, 2);  // [B, H, T, d/H]
  };
  const std::vector<torch::Tensor> qkv =
      torch::nn::functional::linear(x, in_proj_weight, in_proj_bias).chunk(3, -1);
  const torch::Tensor attended =
      band_attention(heads_first(qkv[0]), heads_first(qkv[1]), heads_first(qkv[2]), band,
                     key_padding, dropout_, is_training());
  return out_proj(attended.transpose(1, 2).reshape({B, T, d}));
}

TransformerLayerImpl::TransformerLayerImpl(int d_model, const TransformerConfig& config)
    : dropout_(config.dropout), activation_(feedforward_activation(config)) {
  self_attn = register_module("self_attn", BandSelfAttention(d_model, config.heads, config.dropout));
  linear1 = register_module("linear1", torch::nn::Linear(d_model, config.feedforward));
  linear2 = register_module("linear2", torch::nn::Linear(config.feedforward, d_model));
  norm1 = register_module("norm1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d_model})));
  norm2 = register_module("norm2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d_model})));
  kaiming_init(linear1->weight, linear1->bias);
  kaiming_init(linear2->weight, linear2->bias);
}

torch::Tensor TransformerLayerImpl::forward(const torch::Tensor& x, const AttentionBand& band,
                                            const torch::Tensor& key_padding) {
  const bool train = is_training();
  torch::Tensor y = norm1(x + torch::dropout(self_attn(x, band, key_padding), dropout_, train));
  torch::Tensor hidden = linear1(y);
  hidden = activation_ == FeedForwardActivation::Gelu ? torch::gelu(hidden) : torch::relu(hidden);
  return norm2(y + torch::dropout(linear2(torch::dropout(hidden, dropout_, train)), dropout_, train));
}

TransformerStackImpl::TransformerStackImpl(int d_model, const TransformerConfig& config) {
  layers = register_module("layers", torch::nn::ModuleList());
  for (int l = 0; l < config.layers; ++l) layers->push_back(TransformerLayer(d_model, config));
  if (config.layers < 2) return;
  // The deep-copy quirk: every layer starts with layer 0's attention (and norm) weights.
  torch::NoGradGuard no_grad;
  const auto& first = layers[0]->as<TransformerLayer>();
  for (int l = 1; l < config.layers; ++l) {
    auto* layer = layers[static_cast<std::size_t>(l)]->as<TransformerLayer>();
    layer->self_attn->in_proj_weight.copy_(first->self_attn->in_proj_weight);
    layer->self_attn->in_proj_bias.copy_(first->self_attn->in_proj_bias);
    layer->self_attn->out_proj->weight.copy_(first->self_attn->out_proj->weight);
    layer->self_attn->out_proj->bias.copy_(first->self_attn->out_proj->bias);
  }
}

torch::Tensor TransformerStackImpl::forward(torch::Tensor x, const AttentionBand& band,
                                            const torch::Tensor& key_padding) {
  for (const auto& layer : *layers) x = layer->as<TransformerLayer>()->forward(x, band, key_padding);
  return x;
}

}  // namespace dancepro::nn
