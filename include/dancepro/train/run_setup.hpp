// What every training run does before its first step: pick the device and thread count, seed
// LibTorch, load the training and validation caches, and build the optimiser.
#pragma once

#include <memory>
#include <vector>

#include <c10/core/Device.h>
#include <torch/optim/adam.h>

#include "dancepro/data/training_set.hpp"
#include "dancepro/train/epoch_loop.hpp"
#include "dancepro/train/training_config.hpp"

namespace dancepro::train {

// Parses training.device (nn::parse_device), sets the intra-op threads (nn::set_torch_threads)
// and seeds LibTorch's default generators with training.seed (the weight init draws from them).
// Prints one line saying where the run trains.
c10::Device start_training(const ScheduleConfig& schedule);

struct StageData {
  data::TrainingSet train;
  data::TrainingSet val;  // empty when data.val is empty
};

// Reads data.train (restricted to data.max_dances × data.max_copies) and data.val (to
// data.max_val_copies copies, spread evenly), makes the recipe copies and each pair's network
// inputs (data::prepare_training_set), and prints what was loaded with the untouched input's
// validation TimeError and PoseError.
StageData load_stage_data(const DataConfig& config, int threads);

// Where the run stands: with `resume` and a last checkpoint, restored from it (the model,
// optimiser and generators of `context` included, tensors onto `device`), else at the start of
// `first_stage`; `log` is trimmed to match (MetricsLog::resume).
TrainingProgress restore_progress(LoopContext& context, const std::string& first_stage, bool resume,
                                  const c10::Device& device, MetricsLog& log);

// Adam over `parameters` with optimiser.* (DESIGN §5.6).
std::unique_ptr<torch::optim::Adam> make_optimiser(std::vector<torch::Tensor> parameters,
                                                   const OptimiserConfig& config);

// Sets optimiser.* on every parameter group again. A checkpoint restores the settings it was
// saved with; after it, this makes a value changed in a resumed run's config take effect (and
// changes nothing otherwise).
void apply_optimiser_config(torch::optim::Adam& optimiser, const OptimiserConfig& config);

}  // namespace dancepro::train
