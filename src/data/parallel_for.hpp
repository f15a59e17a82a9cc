// The data module's one way of spreading independent items over threads (reading dances,
// making amateur copies, working out their network inputs).
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace dancepro::data {

// Runs body(i) for every i in [0, count) on `threads` threads (0: all cores), each taking the
// next index as it finishes one; rethrows the first exception after all threads have stopped.
template <class Body>
void parallel_for(int count, int threads, const Body& body) {
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  const int workers = std::clamp(threads > 0 ? threads : cores, 1, std::max(count, 1));
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(workers);
  const auto work = [&](int worker) {
    try {
      for (int i = next++; i < count; i = next++) body(i);
    } catch (...) {
      errors[worker] = std::current_exception();
      next = count;  // the others stop at their next index
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace dancepro::data
