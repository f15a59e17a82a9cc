// The bucketed batch layout (data.layout: bucketed): the same epochs as the authors' padded
// layout — every pair once, as many batches, drawn from (seed, epoch) — in batches of similar
// lengths, each padded only to what its longest pair needs.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "dancepro/data/batch.hpp"
#include "dancepro/io/error.hpp"
#include "synthetic_dances.hpp"

namespace dancepro::data {
namespace {

std::vector<int> made_up_lengths(int n) {
  std::vector<int> lengths;
  for (int i = 0; i < n; ++i) lengths.push_back(300 + (i * 7919) % 2600);  // 300 … 2,899, scattered
  return lengths;
}

TEST(BatchLayout, BucketedEpochsVisitEveryPairOnceInAsManyBatches) {
  const auto lengths = made_up_lengths(203);
  for (const int pool : {1, 3, 100}) {
    const auto batches = bucketed_epoch_batches(4, 2, lengths, {}, 16, pool);
    EXPECT_EQ(static_cast<std::int64_t>(batches.size()), batches_per_epoch(203, 16)) << "pool " << pool;
    std::multiset<int> seen;
    int short_batches = 0;
    for (const auto& b : batches) {
      seen.insert(b.begin(), b.end());
      short_batches += b.size() < 16;
    }
    EXPECT_EQ(seen.size(), 203u);
    EXPECT_EQ(std::set<int>(seen.begin(), seen.end()).size(), 203u);  // none twice
    EXPECT_EQ(short_batches, 1);  // 203 = 12 · 16 + 11: one smaller batch, as in the padded layout
  }
}

TEST(BatchLayout, BucketedBatchesHoldNeighboursInLengthWithinTheirPool) {
  const auto lengths = made_up_lengths(256);
  const int batch = 8, pool = 4;  // pools of 32 pairs
  // The pools are the padded layout's permutation cut into runs of 32.
  const auto order = epoch_batches(1, 3, 256, 256).front();
  std::vector<int> pool_of(256);
  for (int i = 0; i < 256; ++i) pool_of[order[i]] = i / (batch * pool);
  for (const auto& b : bucketed_epoch_batches(1, 3, lengths, {}, batch, pool)) {
    const int p = pool_of[b.front()];
    const auto [shortest, longest] = std::minmax_element(b.begin(), b.end(), [&](int x, int y) { return lengths[x] < lengths[y]; });
    // No pair of the same pool lies strictly between the batch's shortest and longest: the
    // batch is a run of the pool sorted by length.
    for (int e = 0; e < 256; ++e) {
      if (pool_of[e] != p || std::find(b.begin(), b.end(), e) != b.end()) continue;
      EXPECT_FALSE(lengths[e] > lengths[*shortest] && lengths[e] < lengths[*longest]) << "pair " << e;
    }
    for (int e : b) EXPECT_EQ(pool_of[e], p);
  }
}

TEST(BatchLayout, BucketedBatchesKeepTheCopiesOfADanceApart) {
  // 64 dances × 4 copies; a copy has its dance's length. Pools of 2 batches of 16 = 32 copies:
  // rounds of 64 first copies, 64 second copies, … so a pool never holds two copies of a dance
  // (64 is a multiple of 32: no pool straddles two rounds).
  std::vector<int> lengths, dances;
  for (int d = 0; d < 64; ++d)
    for (int k = 0; k < 4; ++k) {
      lengths.push_back(300 + (d * 7919) % 2600);
      dances.push_back(d);
    }
  for (std::int64_t epoch = 0; epoch < 3; ++epoch) {
    const auto batches = bucketed_epoch_batches(9, epoch, lengths, dances, 16, 2);
    EXPECT_EQ(batches.size(), 16u);
    for (const auto& b : batches) {
      std::set<int> distinct;
      for (int e : b) distinct.insert(dances[e]);
      EXPECT_EQ(distinct.size(), b.size()) << "epoch " << epoch;
    }
  }
  // Without the dances, equal lengths sit side by side in a sorted pool and share batches.
  int shared = 0;
  for (const auto& b : bucketed_epoch_batches(9, 0, lengths, {}, 16, 2)) {
    std::set<int> distinct;
    for (int e : b) distinct.insert(dances[e]);
    shared += static_cast<int>(b.size() - distinct.size());
  }
  EXPECT_GT(shared, 0);
}

TEST(BatchLayout, BucketedOrderDependsOnSeedAndEpochOnly) {
  const auto lengths = made_up_lengths(100);
  EXPECT_EQ(bucketed_epoch_batches(3, 5, lengths, {}, 8, 4), bucketed_epoch_batches(3, 5, lengths, {}, 8, 4));
  EXPECT_NE(bucketed_epoch_batches(3, 5, lengths, {}, 8, 4), bucketed_epoch_batches(3, 6, lengths, {}, 8, 4));
  EXPECT_NE(bucketed_epoch_batches(3, 5, lengths, {}, 8, 4), bucketed_epoch_batches(4, 5, lengths, {}, 8, 4));
  EXPECT_TRUE(bucketed_epoch_batches(3, 5, {}, {}, 8, 4).empty());
}

TEST(BatchLayout, ABucketedBatchIsPaddedToWhatItsLongestPairNeeds) {
  const TrainingSet set = prepare_training_set(synthetic::dance_set({300, 520, 410, 130}, 2, 7), 1);
  BatchingOptions options;
  options.batch_size = 2;
  options.total_length = 512;  // the 520-frame dance is cropped to 512
  options.layout = BatchLayout::Bucketed;
  options.pool_batches = 4;  // one pool: the epoch sorted by length
  const auto needed = [](int frames) { return frames + 48; };  // as the authors' alignment encoders
  std::multiset<int> padded;
  for (std::int64_t b = 0; b < batches_per_epoch(set.size(), 2); ++b) {
    const BatchPlan plan = plan_batch(set, 6, 1, b, options, needed);
    int longest = 0;
    for (const auto& w : plan.windows) longest = std::max(longest, w.length);
    EXPECT_EQ(plan.padded_length, std::min(512, (longest + 48 + 7) / 8 * 8));
    // One pool holds the whole epoch, both rounds of copies: a dance's two copies are neighbours.
    EXPECT_EQ(plan.windows[0].length, plan.windows[1].length);
    padded.insert(plan.padded_length);
  }
  EXPECT_EQ(padded, (std::multiset<int>{184, 352, 464, 512}));  // 130, 300, 410 frames; 512 (the crop): T̄ itself
  options.layout = BatchLayout::Padded;
  EXPECT_EQ(plan_batch(set, 6, 1, 0, options, needed).padded_length, 512);
}

TEST(BatchLayout, BothLayoutsCropTheSameWindows) {
  const TrainingSet set = prepare_training_set(synthetic::dance_set({700, 300}, 2, 3), 1);
  BatchingOptions padded;
  padded.batch_size = 1;
  padded.total_length = 400;
  BatchingOptions bucketed = padded;
  bucketed.layout = BatchLayout::Bucketed;
  const auto needed = [](int frames) { return frames; };
  for (std::int64_t b = 0; b < 4; ++b) {
    const BatchPlan p = plan_batch(set, 2, 7, b, padded, needed);
    for (std::int64_t c = 0; c < 4; ++c) {
      const BatchPlan q = plan_batch(set, 2, 7, c, bucketed, needed);
      if (q.examples == p.examples) {
        EXPECT_EQ(q.windows[0].start, p.windows[0].start);
      }
    }
  }
}

TEST(BatchLayout, NamesAreParsedAtTheBoundary) {
  EXPECT_EQ(parse_batch_layout("padded"), BatchLayout::Padded);
  EXPECT_EQ(parse_batch_layout("bucketed"), BatchLayout::Bucketed);
  EXPECT_THROW(parse_batch_layout("sorted"), Error);
  EXPECT_THROW(bucketed_epoch_batches(1, 1, made_up_lengths(4), {}, 2, 0), Error);
}

}  // namespace
}  // namespace dancepro::data
