#include "dancepro/nn/weight_init.hpp"

#include <torch/torch.h>

namespace dancepro::nn {

void kaiming_init(const torch::Tensor& weight, const torch::Tensor& bias) {
  torch::NoGradGuard no_grad;
  torch::nn::init::kaiming_normal_(weight, 0.0, torch::kFanIn, torch::kLeakyReLU);
  if (bias.defined()) bias.zero_();
}

}  // namespace dancepro::nn
