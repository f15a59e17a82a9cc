// Choosing where the learned stages run, with the errors a user should see.
#pragma once

#include <string>

#include <c10/core/Device.h>

namespace dancepro::nn {

// "cpu", "cuda" or "cuda:N". Throws dancepro::Error when CUDA is asked for but this build or
// machine has none, so that a tool says so instead of crashing inside LibTorch.
c10::Device parse_device(const std::string& name);

// Sets LibTorch's intra-op threads (it starts with one on these machines) and returns the count:
// `requested` if > 0, else the number of cores.
int set_torch_threads(int requested);

}  // namespace dancepro::nn
