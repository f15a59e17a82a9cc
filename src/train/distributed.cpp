// The c10d calls of data-parallel training (distributed.hpp). The collectives have the same
// signatures on LibTorch 1.13 (members of c10d::ProcessGroup) and 2.x (members of c10d::Backend,
// which ProcessGroupGloo and ProcessGroupNCCL derive from there); only the base class differs.
// Gloo and NCCL are compiled in when their headers are there: the Debian build has Gloo's
// (libgloo-dev), the GPU machine's wheel has NCCL's (cmake finds nccl.h beside it), unless the
// build leaves them out (-DDANCEPRO_WITH_C10D_BACKENDS=OFF: DANCEPRO_NO_C10D_BACKENDS).
#include "dancepro/train/distributed.hpp"

#include <torch/torch.h>
#include <torch/version.h>

#include <cstdlib>
#include <limits>
#include <string_view>

#include "dancepro/io/error.hpp"

#if !defined(DANCEPRO_NO_C10D_BACKENDS) && __has_include(<gloo/algorithm.h>)
#ifndef USE_C10D_GLOO
#define USE_C10D_GLOO  // what the header guards itself with; LibTorch's config does not set it
#endif
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#define DANCEPRO_HAVE_GLOO 1
#endif
#if !defined(DANCEPRO_NO_C10D_BACKENDS) && defined(DANCEPRO_WITH_CUDA) && TORCH_VERSION_MAJOR >= 2 && \
    __has_include(<nccl.h>)
#ifndef USE_C10D_NCCL
#define USE_C10D_NCCL
#endif
#include <c10/cuda/CUDAFunctions.h>
#include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
#define DANCEPRO_HAVE_NCCL 1
#endif
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#if TORCH_VERSION_MAJOR >= 2
#include <torch/csrc/distributed/c10d/Backend.hpp>
#else
#include <torch/csrc/distributed/c10d/ProcessGroup.hpp>
#endif

namespace dancepro::train {

#if TORCH_VERSION_MAJOR >= 2
using GroupBase = c10d::Backend;  // 2.x: a ProcessGroup dispatches to Backends, which hold the collectives
#else
using GroupBase = c10d::ProcessGroup;
#endif

struct Communicator::Group {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<GroupBase> group;
  std::chrono::milliseconds timeout{0};
};

namespace {

int read_int(const char* name, long lo, long hi, int fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < lo || value > hi)
    throw Error(std::string(name) + ": expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                "], got '" + text + "'");
  return static_cast<int>(value);
}

// The first line of a c10d or Gloo message (the rest is a C++ backtrace).
std::string first_line(const char* what) {
  const std::string_view text(what);
  return std::string(text.substr(0, text.find('\n')));
}

[[noreturn]] void collective_failed(int rank, int world, const std::exception& e) {
  throw Error("rank " + std::to_string(rank) + " of " + std::to_string(world) +
              ": a collective with the other ranks failed — another rank has died or stopped answering "
              "(within training.dist_timeout_s): " + first_line(e.what()));
}

#ifdef DANCEPRO_HAVE_GLOO
bool is_loopback(const std::string& host) { return host == "localhost" || host.rfind("127.", 0) == 0; }
#endif

}  // namespace

DistributedEnv distributed_env_from_environment() {
  DistributedEnv env;
  const char* world = std::getenv("WORLD_SIZE");
  env.launched = world != nullptr && *world != '\0';
  if (!env.launched) {
    if (const char* rank = std::getenv("RANK"); rank != nullptr && *rank != '\0' && std::string_view(rank) != "0")
      throw Error("RANK is " + std::string(rank) + " but WORLD_SIZE is not set (the torchrun convention sets both)");
    return env;
  }
  constexpr long kMaxRanks = 1 << 20;
  env.world_size = read_int("WORLD_SIZE", 1, kMaxRanks, 1);
  env.rank = read_int("RANK", 0, env.world_size - 1, 0);
  env.local_rank = read_int("LOCAL_RANK", 0, kMaxRanks, env.rank);
  env.master_port = read_int("MASTER_PORT", 1, 65535, 29500);
  if (const char* addr = std::getenv("MASTER_ADDR"); addr != nullptr && *addr != '\0') env.master_addr = addr;
  return env;
}

std::string rank_device(const std::string& configured, const DistributedEnv& env) {
  if (configured == "cuda" && env.launched) return "cuda:" + std::to_string(env.local_rank);
  return configured;
}

Communicator::Communicator(const DistributedEnv& env, const c10::Device& device, std::chrono::milliseconds timeout)
    : group_(std::make_unique<Group>()), rank_(env.rank), world_size_(env.world_size), device_(device) {
  group_->timeout = timeout;
  try {
    c10d::TCPStoreOptions store_options;
    store_options.port = static_cast<std::uint16_t>(env.master_port);
    store_options.isServer = env.rank == 0;
    store_options.numWorkers = static_cast<std::size_t>(env.world_size);
    store_options.waitWorkers = true;
    store_options.timeout = timeout;
    group_->store = c10::make_intrusive<c10d::TCPStore>(env.master_addr, store_options);
    if (device.is_cuda()) {
#ifdef DANCEPRO_HAVE_NCCL
      c10::cuda::set_device(device.index());
      auto options = c10d::ProcessGroupNCCL::Options::create();
      options->timeout = timeout;
      group_->group = c10::make_intrusive<c10d::ProcessGroupNCCL>(group_->store, rank_, world_size_, options);
      backend_ = "nccl";
#else
      throw Error("training.device " + device.str() +
                  ": data-parallel training on CUDA needs NCCL, which this build has not (the GPU build on "
                  "PyTorch 2.x has it)");
#endif
    } else {
#ifdef DANCEPRO_HAVE_GLOO
      auto options = c10d::ProcessGroupGloo::Options::create(timeout);
      // One host: the loopback. Several: the interface GLOO_SOCKET_IFNAME names, else the one
      // this host's name resolves to (as torch.distributed picks it).
      if (const char* ifname = std::getenv("GLOO_SOCKET_IFNAME"); ifname != nullptr && *ifname != '\0')
        options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(ifname));
      else if (is_loopback(env.master_addr))
        options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
      else
        options->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
      group_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(group_->store, rank_, world_size_, options);
      backend_ = "gloo";
#else
      throw Error("data-parallel training on the CPU needs Gloo, which this build has not (libgloo-dev)");
#endif
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error("rank " + std::to_string(rank_) + " of " + std::to_string(world_size_) + ": cannot join the group at " +
                env.master_addr + ":" + std::to_string(env.master_port) + " (MASTER_ADDR:MASTER_PORT): " +
                first_line(e.what()));
  }
}

Communicator::~Communicator() = default;

namespace {

class PendingWork : public Communicator::Pending {
 public:
  PendingWork(c10::intrusive_ptr<c10d::Work> work, std::chrono::milliseconds timeout, int rank, int world)
      : work_(std::move(work)), timeout_(timeout), rank_(rank), world_(world) {}
  void wait() override {
    try {
      work_->wait(timeout_);
    } catch (const std::exception& e) {
      collective_failed(rank_, world_, e);
    }
  }

 private:
  c10::intrusive_ptr<c10d::Work> work_;
  std::chrono::milliseconds timeout_;
  int rank_, world_;
};

}  // namespace

std::unique_ptr<Communicator::Pending> Communicator::start_sum(torch::Tensor tensor) {
  std::vector<torch::Tensor> tensors{std::move(tensor)};
  try {
    c10d::AllreduceOptions options;
    options.reduceOp = c10d::ReduceOp::SUM;
    return std::make_unique<PendingWork>(group_->group->allreduce(tensors, options), group_->timeout, rank_, world_size_);
  } catch (const std::exception& e) {
    collective_failed(rank_, world_size_, e);
  }
}

void Communicator::broadcast_from_leader(std::vector<torch::Tensor> tensors) {
  for (auto& tensor : tensors) {
    // Gloo and NCCL broadcast dense contiguous tensors: send a contiguous copy when it is not one.
    torch::Tensor buffer = tensor.is_contiguous() ? tensor : tensor.contiguous();
    std::vector<torch::Tensor> one{buffer};
    try {
      c10d::BroadcastOptions options;
      options.rootRank = 0;
      PendingWork(group_->group->broadcast(one, options), group_->timeout, rank_, world_size_).wait();
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      collective_failed(rank_, world_size_, e);
    }
    if (!buffer.is_same(tensor)) tensor.copy_(buffer);
  }
}

void Communicator::broadcast_from_leader(std::string& bytes) {
  const auto on_device = torch::TensorOptions().device(device_);
  torch::Tensor size = torch::tensor({static_cast<std::int64_t>(bytes.size())}, torch::kInt64).to(device_);
  broadcast_from_leader(std::vector<torch::Tensor>{size});
  const std::int64_t n = size.cpu().item<std::int64_t>();
  if (n == 0) {  // nothing to send (a new run: no checkpoint); the backends need not see an empty tensor
    bytes.clear();
    return;
  }
  torch::Tensor data = torch::empty({n}, on_device.dtype(torch::kUInt8));
  if (leader())
    data.copy_(torch::from_blob(bytes.data(), {n}, torch::kUInt8));
  broadcast_from_leader(std::vector<torch::Tensor>{data});
  if (!leader()) {
    const torch::Tensor host = data.cpu();
    bytes.assign(reinterpret_cast<const char*>(host.data_ptr<std::uint8_t>()), static_cast<std::size_t>(n));
  }
}

void Communicator::sum(std::vector<double>& values) {
  torch::Tensor t = torch::tensor(values, torch::kFloat64).to(device_);
  sum(t);
  const torch::Tensor host = t.cpu();
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = host[static_cast<std::int64_t>(i)].item<double>();
}

bool Communicator::any(bool flag) {
  torch::Tensor count = torch::tensor({flag ? 1.0f : 0.0f}).to(device_);
  sum(count);
  return count.cpu().item<float>() > 0.0f;
}

// A sum of one number rather than the backends' barrier(): NCCL's 2.x barrier guesses a device,
// and a sum keeps to the order of the other collectives.
void Communicator::barrier() { any(false); }

}  // namespace dancepro::train
