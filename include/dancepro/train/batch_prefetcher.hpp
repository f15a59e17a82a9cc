// Assembles the next batch on a worker thread while the current one trains, so that the GPU
// does not wait for the CPU (a 64 × 3,000-frame batch is ~250 MB of tensors to fill).
//
// Batches are requested by (epoch, index). After serving one, the prefetcher starts the one
// that follows it in the epoch loop's order; a request for anything else (the first batch after
// a resume) is made on the spot. Results do not depend on the prefetching.
#pragma once

#include <cstdint>
#include <functional>
#include <future>
#include <utility>

#include "dancepro/data/batch.hpp"

namespace dancepro::train {

class BatchPrefetcher {
 public:
  using Make = std::function<data::Batch(std::int64_t epoch, std::int64_t index)>;

  // `make` must be safe to call from another thread; `batches_per_epoch` ≥ 1.
  BatchPrefetcher(Make make, std::int64_t batches_per_epoch);
  ~BatchPrefetcher();  // waits for a batch in flight
  BatchPrefetcher(const BatchPrefetcher&) = delete;
  BatchPrefetcher& operator=(const BatchPrefetcher&) = delete;

  data::Batch get(std::int64_t epoch, std::int64_t index);

 private:
  Make make_;
  std::int64_t batches_per_epoch_;
  std::pair<std::int64_t, std::int64_t> pending_key_{-1, -1};
  std::future<data::Batch> pending_;
};

}  // namespace dancepro::train
