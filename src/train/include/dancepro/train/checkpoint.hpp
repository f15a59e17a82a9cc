// Checkpoints that let a run stop at any step and continue exactly (DESIGN §7: GPU machines come
// and go; a call ends after 10 minutes).
//
// A checkpoint holds everything the next step depends on: the model's parameters and buffers,
// the optimiser's state (Adam's moments and step counts), the states of the random generators
// (dropout, the triplet negatives), where the run stands in its data order, and the resolved
// config the run was started with. The data order itself needs no state: it is a function of the
// seed and the epoch (data/batch.hpp). On the CPU, N steps + save + load + N steps is bit for bit
// the same as 2N steps (tests/train/checkpoint_test.cpp). Files are written atomically, so a run
// killed while saving keeps its previous checkpoint.
//
// The format is LibTorch's archive (torch::serialize), meant for resuming on the same build; the
// model a run ships is written separately in the version-independent safetensors layout (nn).
#pragma once

#include <ATen/core/Generator.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <torch/nn/module.h>
#include <torch/optim/optimizer.h>

namespace dancepro::train {

// Where a run stands.
struct TrainingProgress {
  std::string stage;            // "align", "enhance" or "finetune"
  std::int64_t epoch = 0;       // the epoch in progress, 0-based, counted over the whole run
  std::int64_t next_batch = 0;  // batches of `epoch` already trained
  std::int64_t step = 0;        // optimiser steps taken in all
  double best_score = std::numeric_limits<double>::infinity();  // lowest validation score
  std::string best_metric;       // the validation metric best_score is a value of
  std::int64_t best_epoch = -1;  // the epoch (1-based count of finished epochs) that reached it
  double train_seconds = 0;      // wall time spent training, over every run that continued it
  // Sums of the values the current epoch's batches returned so far (loss parts, frames, seconds),
  // so that an epoch split over two runs logs the same means as one that was not.
  std::vector<std::pair<std::string, double>> epoch_sums;

  friend bool operator==(const TrainingProgress&, const TrainingProgress&) = default;
};

// A random generator whose state travels with the checkpoint, under a stable name.
using NamedGenerator = std::pair<std::string, at::Generator>;

// The generators LibTorch's own ops draw from on `device`: the default CPU generator and, for a
// CUDA device, that device's default generator ("torch.cpu", "torch.cuda").
std::vector<NamedGenerator> default_generators(const c10::Device& device);

// Writes `path` atomically. The model and optimiser may live on any device.
void save_checkpoint(const std::filesystem::path& path, const torch::nn::Module& model,
                     const torch::optim::Optimizer& optimizer, const TrainingProgress& progress,
                     const std::string& config_yaml, std::span<const NamedGenerator> generators);

// Restores `model`, `optimizer` and the states of `generators` (each must be present in the
// file) from `path`, loading tensors onto `device`, and returns the progress. The model and
// optimiser must have the structure of the ones saved. Throws dancepro::Error naming the file
// for a missing, truncated or foreign file or a missing generator.
TrainingProgress load_checkpoint(const std::filesystem::path& path, torch::nn::Module& model,
                                 torch::optim::Optimizer& optimizer,
                                 std::span<const NamedGenerator> generators,
                                 const c10::Device& device);

// The same from the bytes of the checkpoint file `path` (rank 0 reads the file and sends its
// bytes to the other ranks of a data-parallel run, which need not see the run directory).
TrainingProgress load_checkpoint_bytes(const std::string& bytes, const std::filesystem::path& path,
                                       torch::nn::Module& model, torch::optim::Optimizer& optimizer,
                                       std::span<const NamedGenerator> generators, const c10::Device& device);

// The resolved config stored in a checkpoint (to rebuild the model before load_checkpoint).
std::string checkpoint_config(const std::filesystem::path& path);

}  // namespace dancepro::train
