// The folder one training run lives in, and what it holds:
//   config.yaml        the resolved config (every key, with the values the run uses)
//   metrics.csv        one row per epoch (metrics_log.hpp)
//   last.ckpt          where the run stands, for --resume (checkpoint.hpp); also after a kill
//                      (written as last.pending.ckpt until the next step's loss is finite)
//   best.ckpt          the checkpoint of the best validation score so far
//   model.safetensors  the network of best.ckpt in the version-independent model file (nn), the
//                      file `enhance` and the next stage load
// Stage-specific files (the fine-tuning stage's DTW paths) sit beside them.
#pragma once

#include <filesystem>
#include <functional>
#include <span>
#include <string>

#include "dancepro/io/config.hpp"

namespace dancepro::train {

struct RunDirectory {
  std::filesystem::path root;

  std::filesystem::path config() const { return root / "config.yaml"; }
  std::filesystem::path metrics() const { return root / "metrics.csv"; }
  std::filesystem::path last_checkpoint() const { return root / "last.ckpt"; }
  // A `last` checkpoint not yet confirmed by a finite loss of the state it holds (epoch_loop.hpp).
  std::filesystem::path pending_checkpoint() const { return root / "last.pending.ckpt"; }
  std::filesystem::path best_checkpoint() const { return root / "best.ckpt"; }
  std::filesystem::path model() const { return root / "model.safetensors"; }
};

// A new run: creates `root` (and its parents) and writes `config_yaml`. Throws dancepro::Error if
// `root` already holds a run (use --resume) or cannot be created.
RunDirectory create_run_directory(const std::filesystem::path& root, const std::string& config_yaml);

// An existing run, for --resume: `root` must hold config.yaml (last.ckpt may be missing when the
// run was stopped before its first checkpoint; it then starts over with that config).
RunDirectory open_run_directory(const std::filesystem::path& root);

// The text of the run's config.yaml.
std::string read_run_config(const RunDirectory& run);

// How a training tool starts: a new run (`config_file`, may be empty for the defaults, then
// `overrides`, into a new `run_dir`) or a continued one (`resume_dir`'s config.yaml, then
// `overrides`). `check` runs on the resolved config. Nothing is written yet: the trainer calls
// prepare_run_directory once its inputs (data, device, models, checkpoint) are checked too, so
// that a start that fails leaves no run folder behind (issue 16, defect 8). Throws
// dancepro::Error for a missing or doubled choice (neither or both of run_dir and resume_dir; a
// config file with --resume), a run_dir that already holds a run, or a resume_dir that holds
// none.
struct RunStart {
  RunDirectory run;
  std::string config_yaml;  // the resolved config, as config.yaml will hold it
  bool resume = false;
};
RunStart start_run(const io::ConfigSchema& schema, const std::string& config_file,
                   const std::string& run_dir, const std::string& resume_dir,
                   std::span<const std::string> overrides, const std::function<void()>& check);

// Makes the run directory real: a new run's folder with its config.yaml (create_run_directory),
// or, for a resumed one, its config.yaml rewritten when the overrides changed it (so that the
// next --resume keeps them).
void prepare_run_directory(const RunDirectory& run, const std::string& config_yaml, bool resume);

}  // namespace dancepro::train
