#include "dancepro/nn/align_net.hpp"

#include <torch/torch.h>

#include <algorithm>

namespace dancepro::nn {

AlignNetImpl::AlignNetImpl(const AlignNetConfig& config) {
  validate(config);
  const auto tower = [&](const ConvStackConfig& convs) {
    return Encoder(convs, config.transformer, config.attention, config.use_convs,
                   config.use_transformer, PaddedOutput::Zeroed);
  };
  motion_enc = register_module("motion_enc", tower(config.motion_enc));
  music_enc = register_module("music_enc", tower(config.music_enc));
}

AlignLatents AlignNetImpl::forward(const torch::Tensor& motion_features,
                                   const torch::Tensor& music_features,
                                   const torch::Tensor& padding) {
  return {motion_enc(motion_features, padding), music_enc(music_features, padding)};
}

int AlignNetImpl::padding_independent_length(int frames) const {
  return frames + std::max(motion_enc->right_reach(), music_enc->right_reach());
}

}  // namespace dancepro::nn
