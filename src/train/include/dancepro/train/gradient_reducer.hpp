// Gradients summed over the ranks as PyTorch's DistributedDataParallel sums them: the parameters
// are grouped into buckets (in reverse order of registration, the order in which backward
// produces their gradients) — the first of about 1 MB, so that a sum starts early, the others
// of about `bucket_bytes` — each bucket is one flat tensor, and a bucket's
// allreduce starts as soon as backward has produced all of its gradients — while backward goes
// on with the layers below — in bucket order on every rank, as the backends require.
//
// What it sums is each rank's gradient of its share of the global batch's loss (the trainers
// weight their shard's loss so that the shares add up to the authors' loss of the whole batch,
// batch_shard.hpp); the sum is then the gradient of the global batch, the same on every rank.
//
// The overlap uses LibTorch's tensor hooks on the parameters (called once per backward with a
// leaf's whole gradient, before it is accumulated into .grad), which the 1.13 and 2.x C++ APIs
// both have. c10d's own Reducer is not used: its constructor's arguments changed between 1.13
// and 2.x and it averages by the world size, not by the global batch.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include <torch/types.h>

#include "dancepro/train/distributed.hpp"

namespace dancepro::train {

class GradientReducer {
 public:
  static constexpr std::int64_t kDefaultBucketBytes = 25 << 20;     // DDP's bucket_cap_mb
  static constexpr std::int64_t kDefaultFirstBucketBytes = 1 << 20;  // DDP's first bucket

  // `parameters` must outlive the reducer, all of one dtype and device.
  GradientReducer(std::vector<torch::Tensor> parameters, Communicator& communicator,
                  std::int64_t bucket_bytes = kDefaultBucketBytes,
                  std::int64_t first_bucket_bytes = kDefaultFirstBucketBytes);
  ~GradientReducer();
  GradientReducer(const GradientReducer&) = delete;
  GradientReducer& operator=(const GradientReducer&) = delete;

  // Before this rank's backward (or instead of one, for a rank whose shard is empty): forgets
  // the last step's gradients.
  void prepare();
  // After backward: starts the buckets backward did not finish (a parameter it did not reach
  // counts as zero), waits for every sum and writes it into each parameter's .grad. A parameter
  // that no rank's backward reached keeps no gradient (the optimiser skips it, as without data
  // parallelism).
  void finish();

  std::size_t buckets() const { return buckets_.size(); }

 private:
  struct Bucket {
    std::vector<std::size_t> parameters;  // indices into parameters_
    std::vector<std::int64_t> offsets;    // of each in `flat`
    torch::Tensor flat;
    std::size_t waiting = 0;  // gradients not yet copied in this step
    std::unique_ptr<Communicator::Pending> pending;
  };
  void on_gradient(std::size_t parameter, const torch::Tensor& gradient);
  void start_ready_buckets();  // in bucket order, under mutex_

  std::vector<torch::Tensor> parameters_;
  std::vector<unsigned> hooks_;  // register_hook's handles, one per parameter
  Communicator& communicator_;
  std::vector<Bucket> buckets_;
  std::vector<std::size_t> bucket_of_, slot_of_;
  std::vector<bool> reached_;
  std::size_t next_to_start_ = 0;
  bool armed_ = false;
  std::mutex mutex_;  // hooks run on the autograd engine's threads
};

}  // namespace dancepro::train
