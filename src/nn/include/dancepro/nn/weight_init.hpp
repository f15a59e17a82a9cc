// The authors' weight init (DESIGN §5.4 "Weight init"): every module whose class name starts
// with Conv or Linear gets kaiming_normal_(a = 0, mode = fan_in), i.e. N(0, 2/fan_in), and a zero
// bias. The attention projections are initialised by the attention module itself.
#pragma once

#include <torch/types.h>

namespace dancepro::nn {

// weight: [out, in, ...] (Linear or Conv); bias: [out] or undefined. Uses torch's default
// generator, so torch::manual_seed makes it reproducible.
void kaiming_init(const torch::Tensor& weight, const torch::Tensor& bias);

}  // namespace dancepro::nn
