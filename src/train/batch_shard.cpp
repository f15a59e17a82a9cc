#include "dancepro/train/batch_shard.hpp"

#include <torch/torch.h>

#include "dancepro/io/error.hpp"
#include "dancepro/nn/losses.hpp"

namespace dancepro::train {

BatchShard shard_of(int global_size, int rank, int world_size) {
  if (world_size < 1 || rank < 0 || rank >= world_size || global_size < 0)
    throw Error("shard_of: rank " + std::to_string(rank) + " of " + std::to_string(world_size) + ", batch of " +
                std::to_string(global_size));
  const int base = global_size / world_size, extra = global_size % world_size;
  return {rank * base + std::min(rank, extra), base + (rank < extra ? 1 : 0), global_size};
}

ShardBatch make_shard_batch(const data::TrainingSet& set, const data::BatchPlan& plan, int rank, int world_size,
                            const data::BatchRequest& request, std::span<const data::SparseAlignment> alignments) {
  ShardBatch out;
  out.shard = shard_of(static_cast<int>(plan.examples.size()), rank, world_size);
  const auto offset = static_cast<std::size_t>(out.shard.offset), size = static_cast<std::size_t>(out.shard.size);
  out.batch = data::make_batch(set, std::span<const int>(plan.examples).subspan(offset, size),
                               std::span<const data::CropWindow>(plan.windows).subspan(offset, size), request, alignments);
  return out;
}

void skip_negative_draws(at::Generator& generator, std::int64_t rows, std::int64_t frames) {
  if (rows > 0) nn::negative_indices(rows, frames, generator);
}

}  // namespace dancepro::train
