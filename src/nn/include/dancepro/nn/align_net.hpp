// The alignment network (DESIGN §5.4 "Alignment network", the authors' DTWEncTrans):
// MotionEnc maps the 126 motion features to f_K and MusicEnc the 80 mel bands to f_G, both
// [B, d, T̄] at the frame rate, padded frames zeroed. The affinity between them (affinity.hpp)
// feeds DTW; the triplet loss (losses.hpp) trains them.
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/pimpl.h>

#include "dancepro/nn/encoder.hpp"
#include "dancepro/nn/network_config.hpp"

namespace dancepro::nn {

struct AlignLatents {
  torch::Tensor motion;  // f_K: [B, d, T̄]
  torch::Tensor music;   // f_G: [B, d, T̄]
};

class AlignNetImpl : public torch::nn::Module {
 public:
  // Validates `config` (dancepro::Error on sizes that cannot build a network).
  explicit AlignNetImpl(const AlignNetConfig& config);

  // motion_features: [B, 126, T̄]; music_features: [B, 80, T̄]; padding: bool [B, T̄], true on
  // padded frames (the same for both: music and motion have the same length), or undefined.
  // T̄ ≥ T + 48 keeps the real outputs independent of the padding (DESIGN §5.4).
  AlignLatents forward(const torch::Tensor& motion_features, const torch::Tensor& music_features,
                       const torch::Tensor& padding);

  // The shortest T̄ from which on the real outputs of a `frames`-frame pair no longer depend on
  // T̄: frames + the towers' right reach (Encoder::right_reach; T + 48 for the authors' convs).
  int padding_independent_length(int frames) const;

  Encoder motion_enc{nullptr};
  Encoder music_enc{nullptr};
};
TORCH_MODULE(AlignNet);

}  // namespace dancepro::nn
