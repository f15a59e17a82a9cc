#include "dancepro/train/batch_prefetcher.hpp"

#include <gtest/gtest.h>

#include <atomic>

namespace dancepro::train {
namespace {

data::Batch labelled(std::int64_t epoch, std::int64_t index) {
  data::Batch b;
  b.examples = {static_cast<int>(epoch), static_cast<int>(index)};
  return b;
}

TEST(BatchPrefetcher, ServesEveryRequestWithTheBatchAskedFor) {
  std::atomic<int> made{0};
  BatchPrefetcher prefetcher([&](std::int64_t e, std::int64_t i) { ++made; return labelled(e, i); }, 3);
  // The loop's order across an epoch boundary, then a jump (a resume elsewhere).
  const std::vector<std::pair<int, int>> order = {{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}, {4, 2}, {5, 0}};
  for (const auto& [e, i] : order) EXPECT_EQ(prefetcher.get(e, i).examples, (std::vector<int>{e, i}));
  // Each batch was made once, plus the one wasted prefetch before the jump and the one in flight.
  EXPECT_LE(made.load(), static_cast<int>(order.size()) + 2);
}

}  // namespace
}  // namespace dancepro::train
