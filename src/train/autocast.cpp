#include "dancepro/train/autocast.hpp"

#include <ATen/autocast_mode.h>
#include <torch/version.h>

namespace dancepro::train {
namespace {

#if TORCH_VERSION_MAJOR > 2 || (TORCH_VERSION_MAJOR == 2 && TORCH_VERSION_MINOR >= 4)
bool cuda_enabled() { return at::autocast::is_autocast_enabled(at::kCUDA); }
void set_cuda(bool on) {
  at::autocast::set_autocast_dtype(at::kCUDA, at::kBFloat16);
  at::autocast::set_autocast_enabled(at::kCUDA, on);
}
#else  // LibTorch 1.13 … 2.3: CUDA-only functions
bool cuda_enabled() { return at::autocast::is_enabled(); }
void set_cuda(bool on) {
  at::autocast::set_autocast_gpu_dtype(at::kBFloat16);
  at::autocast::set_enabled(on);
}
#endif

}  // namespace

AutocastScope::AutocastScope(const c10::Device& device, bool enabled)
    : active_(enabled && device.is_cuda()) {
  if (!active_) return;
  previous_ = cuda_enabled();
  set_cuda(true);
  at::autocast::increment_nesting();
}

AutocastScope::~AutocastScope() {
  if (!active_) return;
  // As Python's autocast.__exit__: the cast cache lives until the outermost scope ends.
  if (at::autocast::decrement_nesting() == 0) at::autocast::clear_cache();
  set_cuda(previous_);
}

}  // namespace dancepro::train
