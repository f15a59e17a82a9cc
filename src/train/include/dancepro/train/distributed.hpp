// Data-parallel training on torch.distributed's c10d (issue 18): one process per GPU or CPU
// worker, started with the torchrun convention, joined in one process group — NCCL for CUDA
// devices, Gloo for the CPU — over a TCPStore rendezvous at MASTER_ADDR:MASTER_PORT.
//
// This file and distributed.cpp are the only ones that see c10d. Its API differs between the
// Debian LibTorch 1.13 of the CPU build (the collectives live on c10d::ProcessGroup) and the
// PyTorch 2.x wheel of the GPU machine (they live on c10d::Backend); distributed.cpp picks one
// with TORCH_VERSION_MAJOR.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <c10/core/Device.h>
#include <torch/types.h>

namespace dancepro::train {

// The torchrun environment of this process. World size 1 without WORLD_SIZE set is the plain,
// single-process run (no process group at all); WORLD_SIZE=1 set joins a group of one, which
// runs the data-parallel code path (to measure its overhead against the plain run).
struct DistributedEnv {
  bool launched = false;  // WORLD_SIZE was set
  int rank = 0;           // RANK: 0 … world_size − 1, over every host
  int world_size = 1;     // WORLD_SIZE
  int local_rank = 0;     // LOCAL_RANK: the process's index on its host (picks cuda:LOCAL_RANK)
  std::string master_addr = "127.0.0.1";  // MASTER_ADDR: the host of rank 0's TCPStore
  int master_port = 29500;                // MASTER_PORT
};

// Reads RANK, WORLD_SIZE, LOCAL_RANK (default: RANK), MASTER_ADDR (default 127.0.0.1) and
// MASTER_PORT (default 29500). Throws dancepro::Error naming the variable for a value that is
// not a number in its range, or RANK without WORLD_SIZE.
DistributedEnv distributed_env_from_environment();

// What a failed collective throws: dancepro::Error saying which rank saw it and what usually
// causes it (another rank died, or stopped answering for longer than the timeout).
class Communicator {
 public:
  // Joins the group of `env` (a TCPStore served by rank 0; every rank must call this, it returns
  // once all have). NCCL when `device` is CUDA, else Gloo. `timeout` bounds every collective, and
  // the rendezvous: a rank that dies or hangs makes the others fail within it instead of waiting
  // for ever.
  Communicator(const DistributedEnv& env, const c10::Device& device, std::chrono::milliseconds timeout);
  ~Communicator();
  Communicator(const Communicator&) = delete;
  Communicator& operator=(const Communicator&) = delete;

  int rank() const { return rank_; }
  int world_size() const { return world_size_; }
  bool leader() const { return rank_ == 0; }
  const std::string& backend() const { return backend_; }
  const c10::Device& device() const { return device_; }  // this rank's

  // A collective in flight; wait() returns once its tensors hold the result (or throws).
  class Pending {
   public:
    virtual ~Pending() = default;
    virtual void wait() = 0;
  };
  // Sums `tensor` (dense, contiguous, on the group's device) over the ranks, in place, without
  // waiting. Collectives must be started in the same order on every rank.
  std::unique_ptr<Pending> start_sum(torch::Tensor tensor);
  void sum(torch::Tensor tensor) { start_sum(std::move(tensor))->wait(); }
  // Sums each of `values` over the ranks (float64), in place.
  void sum(std::vector<double>& values);
  // Copies rank 0's values of `tensors` into every rank's, in place.
  void broadcast_from_leader(std::vector<torch::Tensor> tensors);
  // Rank 0's bytes on every rank (`bytes` is read on rank 0 and replaced elsewhere).
  void broadcast_from_leader(std::string& bytes);
  // Whether `flag` is true on any rank.
  bool any(bool flag);
  // Returns once every rank has called it.
  void barrier();

  struct Group;  // the c10d objects (distributed.cpp)

 private:
  std::unique_ptr<Group> group_;
  int rank_ = 0, world_size_ = 1;
  std::string backend_;
  c10::Device device_;
};

// The device a rank trains on: training.device, with a bare "cuda" made cuda:LOCAL_RANK so that
// the ranks of a host take one GPU each.
std::string rank_device(const std::string& configured, const DistributedEnv& env);

}  // namespace dancepro::train
