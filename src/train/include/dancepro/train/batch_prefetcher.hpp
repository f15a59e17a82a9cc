// Assembles the next batch on a worker thread while the current one trains, so that the GPU
// does not wait for the CPU (a 64 × 3,000-frame batch is ~250 MB of tensors to fill).
//
// Batches are requested by (epoch, index). After serving one, the prefetcher starts the one
// that follows it in the epoch loop's order; a request for anything else (the first batch after
// a resume) is made on the spot. Results do not depend on the prefetching. `Item` is what one
// (epoch, index) makes: a data::Batch, or a rank's shard of one with where it lies in the batch.
#pragma once

#include <cstdint>
#include <functional>
#include <future>
#include <utility>

#include "dancepro/data/batch.hpp"

namespace dancepro::train {

template <class Item>
class Prefetcher {
 public:
  using Make = std::function<Item(std::int64_t epoch, std::int64_t index)>;

  // `make` must be safe to call from another thread; `batches_per_epoch` ≥ 1.
  Prefetcher(Make make, std::int64_t batches_per_epoch)
      : make_(std::move(make)), batches_per_epoch_(batches_per_epoch) {}
  ~Prefetcher() {  // waits for a batch in flight
    if (pending_.valid()) pending_.wait();
  }
  Prefetcher(const Prefetcher&) = delete;
  Prefetcher& operator=(const Prefetcher&) = delete;

  Item get(std::int64_t epoch, std::int64_t index) {
    Item item;
    if (pending_.valid() && pending_key_ == std::make_pair(epoch, index)) {
      item = pending_.get();
    } else {
      if (pending_.valid()) pending_.wait();  // not the one asked for: let it finish, drop it
      pending_ = {};
      item = make_(epoch, index);
    }
    pending_key_ = index + 1 < batches_per_epoch_ ? std::make_pair(epoch, index + 1)
                                                  : std::make_pair(epoch + 1, std::int64_t{0});
    pending_ = std::async(std::launch::async, make_, pending_key_.first, pending_key_.second);
    return item;
  }

 private:
  Make make_;
  std::int64_t batches_per_epoch_;
  std::pair<std::int64_t, std::int64_t> pending_key_{-1, -1};
  std::future<Item> pending_;
};

using BatchPrefetcher = Prefetcher<data::Batch>;

}  // namespace dancepro::train
