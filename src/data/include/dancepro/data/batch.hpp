// Batches as the networks take them (DESIGN §5.4, §5.6): channel-first float tensors [B, C, T̄]
// zero-padded (or cropped) to T̄ = `total_length` frames, a padding mask, and the alignment in
// the two forms the stages use — triplet anchors for the alignment network, the pooled
// latent-resolution matrix for the enhancement network.
//
// Which pairs form a batch, and where a long pair is cropped, are functions of (seed, epoch,
// position): a run that stops and continues (train/checkpoint.hpp) sees the same batches.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <torch/types.h>

#include "dancepro/data/alignment.hpp"
#include "dancepro/data/training_set.hpp"

namespace dancepro::data {

// The examples of each batch of `epoch`: a permutation of 0…examples−1 drawn from (seed, epoch)
// (the authors shuffle every epoch), cut into batches of `batch_size`; the last batch is kept
// even if smaller (the authors' drop_last = False).
std::vector<std::vector<int>> epoch_batches(std::uint64_t seed, std::int64_t epoch, int examples,
                                            int batch_size);

// How an epoch's batches are formed and padded (the training configs' data.layout).
enum class BatchLayout {
  // The authors': epoch_batches, every batch padded to T̄ = total_length (3,000). An AIST++
  // train dance has 855 frames on average, so about 70 % of each step is padding.
  Padded,
  // Every example once per epoch as well, and as many batches, but of similar lengths: the
  // permutation of epoch_batches is arranged in rounds — the first copy of every dance in the
  // permutation's order, then every second copy, … — and cut into pools of `pool_batches`
  // batches; each pool is sorted by length (stably, so equal lengths keep the random order) and
  // cut into batches, and the batches are shuffled (seed, epoch). Each batch is padded only to
  // what its longest pair needs for padding-independent outputs (the stage's `needed_length`, at
  // most total_length). Pools keep the composition of a batch random from epoch to epoch, and
  // rounds keep the copies of a dance apart: they have equal lengths, so in one sorted pool they
  // would share a batch (at batch 64 and pools of 16 batches, 83 % of a batch's copies would be
  // of distinct dances instead of the random batches' 98 %; with rounds 99 %).
  Bucketed,
};

// "padded" or "bucketed"; throws dancepro::Error naming `key` otherwise.
BatchLayout parse_batch_layout(const std::string& name, const std::string& key = "data.layout");

// Bucketed epochs (see BatchLayout::Bucketed): `lengths[e]` is example e's window length,
// `dances[e]` the dance it is a copy of (empty: every example its own dance, no rounds).
std::vector<std::vector<int>> bucketed_epoch_batches(std::uint64_t seed, std::int64_t epoch,
                                                     std::span<const int> lengths, std::span<const int> dances,
                                                     int batch_size, int pool_batches);

// The window of example `example` (of `frames` frames) in epoch `epoch`: the whole pair when it
// fits in `total_length`, else `total_length` frames from an offset drawn uniformly from (seed,
// epoch, example) — or from 0 when `random` is false (validation, and the authors' README
// `--total_length 1000`, which keeps the start).
CropWindow crop_window(int frames, int total_length, bool random, std::uint64_t seed,
                       std::int64_t epoch, int example);

// How the batches of a stage are planned (the data.* and training.batch_size keys).
struct BatchingOptions {
  int batch_size = 64;
  int total_length = 3000;  // the authors' T̄: every batch's length (Padded), the longest (Bucketed)
  bool random_crop = true;  // crop_window's `random`
  BatchLayout layout = BatchLayout::Padded;
  int pool_batches = 16;    // Bucketed: batches per sorted pool
};

// Batch `index` of epoch `epoch` for a set: its examples, their windows (crop_window with
// total_length and random_crop) and the T̄ it is padded to: total_length in the padded layout;
// in the bucketed one needed_length(longest window) — the shortest padded length at which the
// stage's network gives the same real outputs as at any longer one (nn's
// padding_independent_length) — rounded up to a multiple of `multiple` and capped at
// total_length (a crop of total_length frames then gets exactly the authors' T̄).
struct BatchPlan {
  std::vector<int> examples;
  std::vector<CropWindow> windows;
  int padded_length = 0;
};
BatchPlan plan_batch(const TrainingSet& set, std::uint64_t seed, std::int64_t epoch, std::int64_t index,
                     const BatchingOptions& options, const std::function<int(int)>& needed_length,
                     int multiple = 8);

// Batches per epoch: ⌈examples / batch_size⌉ in either layout.
std::int64_t batches_per_epoch(int examples, int batch_size);

struct BatchRequest {
  int total_length = 3000;  // T̄; a multiple of `latent_factor` when `enhance` is set
  bool align = false;       // motion_features, music, anchors
  bool enhance = false;     // amateur and professional directions, bone lengths, alignment
  int latent_factor = 8;    // DanceEnc's downsampling (nn::EnhanceNet::downsampling())
  // Stage 2 (DESIGN §5.4): the padded frames are matched to themselves instead of to nothing.
  bool identity_padding = false;
  bool warped_directions = false;  // with enhance: also the amateur warped into music time (model.residual)
  int threads = 1;  // items are filled in on this many threads (a 64 × 3,000 batch is ~250 MB)
};

// What the alignment stage needs (align), and what the enhancement stage needs (enhance).
BatchRequest align_request(int total_length);
BatchRequest enhance_request(int total_length, int latent_factor, bool identity_padding);

struct Batch {
  std::vector<int> examples;        // indices into the TrainingSet
  std::vector<CropWindow> windows;  // one per example
  torch::Tensor padding;            // bool [B, T̄], true on padded frames (nn's convention)
  std::int64_t real_frames = 0;     // Σ window lengths (for frames/s)

  // align
  torch::Tensor motion_features;  // float [B, 126, T̄], the amateur's MotionEnc input
  torch::Tensor music;            // float [B, 80, T̄]
  torch::Tensor anchors;          // int64 [B, T̄]: c_t, the music frame anchoring amateur frame t
                                  // (nn::anchor_indices of the full pair, cropped; see below)

  // enhance
  torch::Tensor amateur_directions;       // float [B, 60, T̄]
  torch::Tensor professional_directions;  // float [B, 60, T̄], the target
  torch::Tensor bone_lengths;             // float [B, 20]
  torch::Tensor alignment;                // float [B, T̄/F, T̄/F], the pooled W (rows amateur)
  torch::Tensor warped_directions;        // float [B, 60, T̄]: warp_frames of the cropped W (on request)
};

// Cuts the batch of `examples` with `windows` (one each) from `set`. `alignments`, when given,
// replaces each example's ground truth (indexed like the set: a DTW path per copy, stage 2).
// Anchors come from the full pair's alignment and are cropped by shifting and clamping into the
// window, so an amateur frame whose music frame lies outside the crop is anchored at the crop's
// nearest frame; padded rows keep anchor 0, as in the authors' loss. Tensors are on the CPU.
// Throws dancepro::Error for a window outside its pair or longer than T̄.
Batch make_batch(const TrainingSet& set, std::span<const int> examples,
                 std::span<const CropWindow> windows, const BatchRequest& request,
                 std::span<const SparseAlignment> alignments = {});

}  // namespace dancepro::data
