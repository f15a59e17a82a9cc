// The loop both training tools run: epochs of batches, a checkpoint every few minutes and after
// every epoch, validation every N epochs with the best model kept, a progress bar, metrics.csv,
// and a clean stop (with a checkpoint) at a time limit — so that a run can continue exactly
// where it stopped, in a later process or on another day (DESIGN §7).
//
// What is stage-specific — how a batch is trained and how the model is validated — comes in as
// two functions; the loop owns the order of events and everything that is saved.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "dancepro/train/checkpoint.hpp"
#include "dancepro/train/distributed.hpp"
#include "dancepro/train/metrics_log.hpp"
#include "dancepro/train/run_directory.hpp"
#include "dancepro/train/training_config.hpp"

namespace dancepro::train {

// Named values of one batch or one validation, in a fixed order.
using NamedValues = std::vector<std::pair<std::string, double>>;

struct StageHooks {
  std::string stage;               // "align", "enhance" or "finetune"
  std::int64_t end_epoch = 0;      // the run-wide epoch at which this stage is done
  std::int64_t batches_per_epoch = 0;
  // Trains batch `batch` of epoch `epoch` — forward, backward, one optimiser step — and returns
  // the batch's values for the log: its loss parts (e.g. {"loss", 0.81}) and {"frames", n}, the
  // real frames it held. The log gets each part's mean over the epoch as "train_<name>".
  std::function<NamedValues(std::int64_t epoch, std::int64_t batch)> train_batch;
  // Validates the model as it is now; the first value is the score (lower is better) that
  // decides the best checkpoint. Names are logged as they are (e.g. "val_time_error").
  std::function<NamedValues()> validate;
};

struct LoopContext {
  torch::nn::Module* model = nullptr;
  torch::optim::Optimizer* optimizer = nullptr;
  std::vector<NamedGenerator> generators;  // every generator the batches draw from
  RunDirectory run;
  std::string config_yaml;  // stored in every checkpoint
  ScheduleConfig schedule;
  std::function<void()> save_model;  // writes run.model() from the model as it is now
  // What schedule.time_limit_s counts from (the trainers pass the moment they were called), and
  // the steps this process has taken over all stages (for schedule.stop_after_steps).
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  std::int64_t steps_taken = 0;
  // Data-parallel training (null: one process). Only rank 0 validates, logs, shows progress and
  // writes checkpoints and the model; the others wait for it at the end of each epoch. The
  // ranks agree on every decision to stop (a time limit runs out on each rank's own clock).
  Communicator* communicator = nullptr;
};

enum class LoopEnd {
  Finished,   // progress.epoch reached hooks.end_epoch
  Stopped,    // time_limit_s ran out or stop_after_steps were taken; last.ckpt holds where it stands
};

// Runs the stage from `progress` (epoch progress.epoch, batch progress.next_batch) to
// hooks.end_epoch, updating `progress` and `log`. After each epoch: validation when the count of
// finished epochs is a multiple of schedule.validate_every, and always after the stage's last
// epoch; then a row of metrics.csv and `last` — and, on a new best score, `best` and the model
// file. Inside an epoch, `last` every schedule.checkpoint_every_s. With a communicator, the
// values `hooks.train_batch` returns must be the global batch's (the same on every rank).
LoopEnd run_epochs(const StageHooks& hooks, LoopContext& context, TrainingProgress& progress,
                   MetricsLog& log);

}  // namespace dancepro::train
