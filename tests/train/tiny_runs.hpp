// Training runs small enough for the CPU test suite: made-up dances in a cache, and networks a
// few thousand parameters big, so that a run takes about a second and can be overfitted.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "dancepro/train/run_directory.hpp"
#include "dancepro/train/training_config.hpp"

namespace dancepro::train::tiny {

// A cache of `dances` made-up dances of `frames` frames with `copies` copies each (recipes).
std::filesystem::path write_cache(const std::filesystem::path& dir, int dances, int frames, int copies,
                                  std::uint32_t seed);
// The same with one length per dance.
std::filesystem::path write_cache(const std::filesystem::path& dir, const std::vector<int>& lengths, int copies,
                                  std::uint32_t seed);

// `schema`'s config as a YAML file in `dir` (what --config reads), for the tool tests.
std::filesystem::path write_config(const std::filesystem::path& dir, const io::ConfigSchema& schema);

// The alignment / enhancement configs of a tiny run on `cache` (also its validation set): one
// thread, no dropout, T̄ = 128, batches of 2, lr 2e-3 (5e-3 for the enhancement), no validation
// before the last epoch.
AlignTrainingConfig align_config(const std::filesystem::path& cache, int epochs);
EnhanceTrainingConfig enhance_config(const std::filesystem::path& cache, int epochs);

// Starts a new run of `schema`'s config in `root` (start_run with no file and no overrides).
RunStart new_run(const io::ConfigSchema& schema, const std::filesystem::path& root);

// The train_loss column of a run's metrics.csv.
std::vector<double> train_losses(const RunDirectory& run);

}  // namespace dancepro::train::tiny
