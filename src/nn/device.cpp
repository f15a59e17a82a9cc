#include "dancepro/nn/device.hpp"

#include <ATen/Parallel.h>
#include <torch/cuda.h>

#include "dancepro/io/error.hpp"
#include "dancepro/io/tool.hpp"

namespace dancepro::nn {

c10::Device parse_device(const std::string& name) {
  c10::Device device(c10::kCPU);
  try {
    device = c10::Device(name);
  } catch (const c10::Error&) {
    throw Error("--device " + name, "expected cpu, cuda or cuda:N");
  }
  if (device.is_cuda()) {
    if (!torch::cuda::is_available())
      throw Error("--device " + name, "CUDA is not available (CPU-only build or no GPU)");
    const int count = static_cast<int>(torch::cuda::device_count());
    if (device.has_index() && device.index() >= count)
      throw Error("--device " + name, "this machine has " + std::to_string(count) + " GPU(s)");
  } else if (!device.is_cpu()) {
    throw Error("--device " + name, "expected cpu, cuda or cuda:N");
  }
  return device;
}

int set_torch_threads(int requested) {
  const int threads = io::resolve_threads(requested);
  at::set_num_threads(threads);
  return threads;
}

}  // namespace dancepro::nn
