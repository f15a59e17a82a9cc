#include "dancepro/train/batch_shard.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "dancepro/nn/losses.hpp"

namespace dancepro::train {
namespace {

TEST(BatchShard, SlicesCoverTheBatchInOrderWithTheRemainderOnTheFirstRanks) {
  for (const int world : {1, 2, 3, 4}) {
    for (const int batch : {0, 1, 2, 3, 5, 7, 64}) {
      int next = 0;
      for (int rank = 0; rank < world; ++rank) {
        const BatchShard shard = shard_of(batch, rank, world);
        EXPECT_EQ(shard.offset, next) << batch << " over " << world;
        EXPECT_EQ(shard.size, batch / world + (rank < batch % world ? 1 : 0)) << batch << " over " << world;
        EXPECT_EQ(shard.global_size, batch);
        next += shard.size;
      }
      EXPECT_EQ(next, batch);
    }
  }
  EXPECT_EQ(shard_of(1, 1, 2).size, 0);  // more ranks than pairs: an empty slice
  EXPECT_DOUBLE_EQ(shard_of(3, 1, 2).mean_weight(), 1.0 / 3.0);
  EXPECT_EQ(shard_of(64, 0, 1).mean_weight(), 1.0);  // exactly: world size 1 keeps the authors' loss
}

// The negatives a slice's loss draws, after skip_negative_draws of the rows before it, are the
// single-process batch's negatives of its rows — what makes the triplet loss of 2 slices that
// of the whole batch.
TEST(BatchShard, SkippedDrawsGiveEachSliceTheWholeBatchsNegatives) {
  constexpr std::int64_t kFrames = 3000, kBatch = 7;
  at::Generator whole = at::detail::createCPUGenerator(11);
  const torch::Tensor reference = nn::negative_indices(kBatch, kFrames, whole);
  for (const int world : {2, 3}) {
    std::vector<torch::Tensor> slices;
    for (int rank = 0; rank < world; ++rank) {
      at::Generator g = at::detail::createCPUGenerator(11);
      const BatchShard shard = shard_of(kBatch, rank, world);
      skip_negative_draws(g, shard.offset, kFrames);
      slices.push_back(nn::negative_indices(shard.size, kFrames, g));
      skip_negative_draws(g, kBatch - shard.offset - shard.size, kFrames);
      // Every rank's generator ends where the single process's does.
      at::Generator after_whole = whole.clone();
      EXPECT_TRUE(torch::equal(nn::negative_indices(1, kFrames, g), nn::negative_indices(1, kFrames, after_whole))) << rank;
    }
    EXPECT_TRUE(torch::equal(torch::cat(slices), reference)) << world;
  }
}

}  // namespace
}  // namespace dancepro::train
