#include "dancepro/train/batch_prefetcher.hpp"

#include <torch/torch.h>

namespace dancepro::train {

BatchPrefetcher::BatchPrefetcher(Make make, std::int64_t batches_per_epoch)
    : make_(std::move(make)), batches_per_epoch_(batches_per_epoch) {}

BatchPrefetcher::~BatchPrefetcher() {
  if (pending_.valid()) pending_.wait();
}

data::Batch BatchPrefetcher::get(std::int64_t epoch, std::int64_t index) {
  data::Batch batch;
  if (pending_.valid() && pending_key_ == std::make_pair(epoch, index)) {
    batch = pending_.get();
  } else {
    if (pending_.valid()) pending_.wait();  // not the one asked for: let it finish, drop it
    pending_ = {};
    batch = make_(epoch, index);
  }
  pending_key_ = index + 1 < batches_per_epoch_ ? std::make_pair(epoch, index + 1) : std::make_pair(epoch + 1, std::int64_t{0});
  pending_ = std::async(std::launch::async, make_, pending_key_.first, pending_key_.second);
  return batch;
}

}  // namespace dancepro::train
