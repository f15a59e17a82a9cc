// The alignments of the paper's ablations (Table 2) in the sparse form batches are cut from:
// W/O DTW warps by one best match per music frame, W/O Alignment by the identity.
#include <gtest/gtest.h>

#include <vector>

#include "dancepro/data/alignment.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::data {
namespace {

std::vector<float> pooled_of(const SparseAlignment& w, int total, bool identity_padding) {
  std::vector<float> pooled(static_cast<std::size_t>(total / 8) * (total / 8), 0.0f);
  add_pooled_alignment(w, total, 8, identity_padding, pooled);
  return pooled;
}

TEST(AblationAlignment, BestMatchesPutOneUnitWeightInEachMusicColumn) {
  const std::vector<std::int64_t> rows = {3, 0, 0, 7, 2, 9, 9, 1, 4, 5};  // not monotone: no path
  const SparseAlignment w = best_match_alignment(rows, 10);
  ASSERT_EQ(w.entries.size(), 10u);
  for (int j = 0; j < 10; ++j) {
    EXPECT_EQ(w.entries[j].col, j);
    EXPECT_EQ(w.entries[j].row, rows[j]);
    EXPECT_EQ(w.entries[j].weight, 1.0f);
  }
  // The triplet anchor of amateur frame 9 is the first music frame matched to it.
  EXPECT_EQ(anchor_indices(w)[9], 5);
  EXPECT_THROW(best_match_alignment(std::vector<std::int64_t>{0, 10}, 2), Error);
  EXPECT_THROW(best_match_alignment(std::vector<std::int64_t>{0}, 2), Error);
}

TEST(AblationAlignment, IdentityPooledIsTheLatentIdentity) {
  // 20 real frames in T̄ = 32: with identity padding the whole pooled matrix is the identity of
  // the 4 latent frames (each diagonal block sums 8 entries of 1, divided by 8).
  const auto pooled = pooled_of(identity_alignment(20), 32, true);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(pooled[i * 4 + j], i == j ? 1.0f : 0.0f) << i << ", " << j;
  // Without it (stage 1's zero padding) the partly padded block holds 4 of its 8 frames.
  EXPECT_EQ(pooled_of(identity_alignment(20), 32, false)[2 * 4 + 2], 0.5f);
}

}  // namespace
}  // namespace dancepro::data
