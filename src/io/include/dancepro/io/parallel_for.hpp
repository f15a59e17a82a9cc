// One pool for the tools' parallel loops (dances of a batch, frames of an IK solve): `workers`
// threads, this one among them, each taking the next index as it finishes one, so that long and
// short items even out. Header-only: the loops' bodies are lambdas of their callers.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace dancepro::io {

// Calls body(state, i) for every i in [0, count), with one `state = make_state()` per thread
// (a workspace). The first exception stops the hand-out of further indices and is rethrown here
// once every thread has stopped; the indices already taken finish.
template <class MakeState, class Body>
void parallel_for_with(std::size_t count, int workers, MakeState&& make_state, Body&& body) {
  const std::size_t threads = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(workers, 1)), 1,
                                                      std::max<std::size_t>(count, 1));
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  std::exception_ptr failure;
  const auto work = [&] {
    try {
      auto state = make_state();
      for (std::size_t i; (i = next++) < count;) body(state, i);
    } catch (...) {
      const std::lock_guard guard(lock);
      if (!failure) failure = std::current_exception();
      next = count;
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < threads; ++w) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

// body(i) for every i in [0, count), as parallel_for_with without per-thread state.
template <class Body>
void parallel_for(std::size_t count, int workers, Body&& body) {
  struct None {};
  parallel_for_with(count, workers, [] { return None{}; }, [&](None&, std::size_t i) { body(i); });
}

}  // namespace dancepro::io
