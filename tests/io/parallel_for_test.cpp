#include "dancepro/io/parallel_for.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace dancepro::io {
namespace {

TEST(ParallelFor, VisitsEveryIndexOnce) {
  for (const int workers : {1, 3, 64}) {
    std::vector<std::atomic<int>> visits(1000);
    parallel_for(visits.size(), workers, [&](std::size_t i) { ++visits[i]; });
    for (std::size_t i = 0; i < visits.size(); ++i) ASSERT_EQ(visits[i], 1) << "index " << i << ", " << workers << " workers";
  }
}

TEST(ParallelFor, NothingToDoCallsNothing) {
  bool called = false;
  parallel_for(0, 4, [&](std::size_t) { called = true; });
  EXPECT_FALSE(called);
}

TEST(ParallelFor, MakesOneStatePerThreadAndNoMoreThreadsThanItems) {
  std::mutex lock;
  std::set<std::thread::id> threads;
  std::atomic<int> states{0};
  parallel_for_with(
      3, 8,
      [&] {
        ++states;
        return std::this_thread::get_id();
      },
      [&](const std::thread::id& owner, std::size_t) {
        EXPECT_EQ(owner, std::this_thread::get_id());  // a thread's state is its own
        const std::lock_guard guard(lock);
        threads.insert(owner);
      });
  EXPECT_LE(states, 3);
  EXPECT_LE(threads.size(), 3u);
}

TEST(ParallelFor, TheFirstFailureStopsTheRestAndReachesTheCaller) {
  std::atomic<int> calls{0};
  try {
    // Each item sleeps, so that all of them would take seconds: the stop is what ends the loop.
    parallel_for(100000, 4, [&](std::size_t i) {
      ++calls;
      if (i == 10) throw std::runtime_error("item 10");
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    });
    FAIL() << "expected the body's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 10");
  }
  // Indices taken before the stop finish; far from all 100,000 are.
  EXPECT_LT(calls, 100000);
}

}  // namespace
}  // namespace dancepro::io
