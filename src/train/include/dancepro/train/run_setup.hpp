// What every training run does before its first step: pick the device and thread count, seed
// LibTorch, load the training and validation caches, and build the optimiser.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <c10/core/Device.h>
#include <torch/optim/adam.h>

#include "dancepro/data/batch.hpp"
#include "dancepro/data/training_set.hpp"
#include "dancepro/train/epoch_loop.hpp"
#include "dancepro/train/training_config.hpp"

namespace dancepro::train {

// The lines that say how a run starts (device, data, the untouched input's scores, where a
// resumed run stands). They are collected while the start is checked and printed together by
// begin_run, so that a start that fails prints its one `error:` line alone (issue 16).
using StartReport = std::vector<std::string>;

// Parses training.device (nn::parse_device), sets the intra-op threads (nn::set_torch_threads)
// and seeds LibTorch's default generators with training.seed (the weight init draws from them).
// Adds one line saying where the run trains.
c10::Device start_training(const ScheduleConfig& schedule, StartReport& report);

struct StageData {
  data::TrainingSet train;
  data::TrainingSet val;  // empty when data.val is empty
};

// Reads data.train (restricted to data.max_dances × data.max_copies) and data.val (to
// data.max_val_copies copies, spread evenly), makes the recipe copies and each pair's network
// inputs (data::prepare_training_set), and reports what was loaded with the untouched input's
// validation TimeError and PoseError.
// Without `with_val` (ranks other than 0, which do not validate) data.val is not read.
StageData load_stage_data(const DataConfig& config, int threads, StartReport& report, bool with_val = true);

// training.* as this rank trains it: its own device (a data-parallel rank's, Communicator::device).
ScheduleConfig rank_schedule(const ScheduleConfig& schedule, const Communicator* communicator);

// The report's line for a data-parallel run: ranks, backend, the global batch's shards.
std::string data_parallel_line(const Communicator& communicator, int batch_size);

// What both stages' starts share, in order: who this process is among the ranks, its device
// (start_training of its rank_schedule), the data (the val split on the leader only) and, in a
// data-parallel run, the data_parallel_line.
struct StageStart {
  bool leader = true;
  int rank = 0;
  int world = 1;
  StartReport report;
  c10::Device device{c10::kCPU};
  StageData data;
};
StageStart start_stage(const ScheduleConfig& schedule, const DataConfig& data, Communicator* communicator);

// The data.* and training.* keys that plan a stage's batches (data::plan_batch).
data::BatchingOptions batching_options(const DataConfig& data, const ScheduleConfig& schedule);

// Where the run stands: with `resume` and a last checkpoint, restored from it (the model,
// optimiser and generators of `context` included, tensors onto `device`), else at the start of
// `first_stage`; `log` is trimmed to match (MetricsLog::resume). In a data-parallel run
// (context.communicator) rank 0 reads the checkpoint and sends it, and its weights, to the
// others; ranks other than 0 then reseed their dropout generators from (seed, rank, step).
TrainingProgress restore_progress(LoopContext& context, const std::string& first_stage, bool resume,
                                  const c10::Device& device, MetricsLog& log, StartReport& report);

// training.init_model: copies the weights of a `kind` ("align" or "enhance") model file into
// `net` (nn::load_module checks every name and shape). Throws dancepro::Error naming the file for
// the other kind of network or weights that do not fit.
void init_from_model(torch::nn::Module& net, const std::string& path, const std::string& kind, StartReport& report);

// A run already at or past `end_epoch` trains nothing; then its model file must exist already,
// else the run would end saying "done" and name a model.safetensors it never wrote (issue 16,
// defect 6: a resumed run stopped before its first validation, given a smaller
// training.epochs). Throws dancepro::Error naming the run and the epochs.
void check_model_will_exist(const TrainingProgress& progress, std::int64_t end_epoch, const RunDirectory& run);

// The start has been checked: makes the run directory real (prepare_run_directory) and prints
// the report. Nothing of a run exists on disk before this.
void begin_run(const RunDirectory& run, const std::string& config_yaml, bool resume, const StartReport& report);

// Adam over `parameters` with optimiser.* (DESIGN §5.6).
std::unique_ptr<torch::optim::Adam> make_optimiser(std::vector<torch::Tensor> parameters,
                                                   const OptimiserConfig& config);

// Sets optimiser.* on every parameter group again. A checkpoint restores the settings it was
// saved with; after it, this makes a value changed in a resumed run's config take effect (and
// changes nothing otherwise).
void apply_optimiser_config(torch::optim::Adam& optimiser, const OptimiserConfig& config);

}  // namespace dancepro::train
