// One rank's part of a global batch (data-parallel training, distributed.hpp). The batch plan —
// which pairs, their crops, the padded length — is the single-process run's, a function of
// (seed, epoch, index) and training.batch_size alone, so the epochs do not depend on the world
// size; each rank takes a contiguous slice of it. 2 ranks × half a batch see exactly the pairs
// of 1 rank × the whole batch.
#pragma once

#include <cstdint>

#include <span>

#include <ATen/core/Generator.h>

#include "dancepro/data/batch.hpp"

namespace dancepro::train {

struct BatchShard {
  int offset = 0;       // the slice's first pair in the global batch
  int size = 0;         // its pairs (0 when the batch has fewer pairs than there are ranks)
  int global_size = 0;  // the global batch's pairs
  // The weight of the slice's mean loss in the global batch's mean loss (L_rec, L_vel average
  // over the batch): size / global_size. The triplet loss sums over the batch and needs none.
  double mean_weight() const { return global_size > 0 ? static_cast<double>(size) / global_size : 0.0; }
};

// Rank `rank`'s slice of a batch of `global_size` pairs over `world_size` ranks: the first
// global_size mod world_size ranks take one pair more than the others.
BatchShard shard_of(int global_size, int rank, int world_size);

// A rank's slice of a planned batch, made into tensors (data::make_batch of its pairs, padded
// to the plan's length, as the whole batch would be), and where it lies in the batch.
struct ShardBatch {
  data::Batch batch;
  BatchShard shard;
};
ShardBatch make_shard_batch(const data::TrainingSet& set, const data::BatchPlan& plan, int rank, int world_size,
                            const data::BatchRequest& request, std::span<const data::SparseAlignment> alignments = {});

// Draws, and drops, the triplet negatives of `rows` rows of `frames` frames
// (nn::negative_indices), so that a rank's generator reaches the draws of its own rows: the
// negatives a rank's slice gets are then those of the same rows in the single-process batch.
void skip_negative_draws(at::Generator& generator, std::int64_t rows, std::int64_t frames);

}  // namespace dancepro::train
