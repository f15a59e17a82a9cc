// bf16 autocast of a forward pass on CUDA, as a scope (Python's `with torch.autocast("cuda",
// torch.bfloat16)`): matmuls and convolutions run in bf16, reductions and losses stay float32.
// On the CPU it does nothing — CPU runs stay float32 and deterministic.
//
// LibTorch changed this API in 2.4 (device-type arguments); the GPU machine has 2.11, this
// machine 1.13. The difference stays inside autocast.cpp.
#pragma once

#include <c10/core/Device.h>

namespace dancepro::train {

class AutocastScope {
 public:
  // Enables bf16 autocast for CUDA when `enabled` and `device` is a CUDA device.
  AutocastScope(const c10::Device& device, bool enabled);
  ~AutocastScope();
  AutocastScope(const AutocastScope&) = delete;
  AutocastScope& operator=(const AutocastScope&) = delete;

  bool active() const { return active_; }

 private:
  bool active_ = false;
  bool previous_ = false;
};

}  // namespace dancepro::train
