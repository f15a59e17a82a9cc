#include "tiny_runs.hpp"

#include <fstream>

#include "../data/synthetic_dances.hpp"
#include "dancepro/data/cache.hpp"
#include "dancepro/train/metrics_log.hpp"

namespace dancepro::train::tiny {

std::filesystem::path write_cache(const std::filesystem::path& dir, int dances, int frames, int copies,
                                  std::uint32_t seed) {
  return write_cache(dir, std::vector<int>(dances, frames), copies, seed);
}

std::filesystem::path write_cache(const std::filesystem::path& dir, const std::vector<int>& lengths, int copies,
                                  std::uint32_t seed) {
  const auto path = dir / "tiny.safetensors";
  data::CacheOptions options;
  options.direction_bits = 16;
  options.amateurs = data::AmateurStorage::Recipes;
  data::write_cache(path, data::synthetic::dance_set(lengths, copies, seed), options);
  return path;
}

std::filesystem::path write_config(const std::filesystem::path& dir, const io::ConfigSchema& schema) {
  const auto path = dir / "config.yaml";
  std::ofstream(path) << io::dump_config(schema, /*with_comments=*/false);
  return path;
}

namespace {

void tiny_schedule(ScheduleConfig& s, DataConfig& d, OptimiserConfig& o, const std::filesystem::path& cache,
                   int epochs) {
  d.train = d.val = cache.string();
  d.total_length = 128;
  s.epochs = epochs;
  s.batch_size = 2;
  s.validate_every = 0;
  s.threads = 1;
  s.seed = 5;
  o.lr = 2e-3;
}

}  // namespace

AlignTrainingConfig align_config(const std::filesystem::path& cache, int epochs) {
  AlignTrainingConfig c;
  c.model.motion_enc = {126, {24, 24}, {1, 1}, 8, "none", "leaky_relu", 0.2};
  c.model.music_enc = {80, {24, 24}, {1, 1}, 8, "none", "leaky_relu", 0.2};
  c.model.transformer = {1, 2, 24, 0.0, "relu"};
  c.model.attention.delta = 16;
  tiny_schedule(c.training, c.data, c.optimiser, cache, epochs);
  return c;
}

EnhanceTrainingConfig enhance_config(const std::filesystem::path& cache, int epochs) {
  EnhanceTrainingConfig c;
  c.model.dance_enc = {60, {32, 48, 48}, {2, 2, 2}, 8, "none", "relu", 0.2};
  c.model.transformer = {1, 2, 48, 0.0, "relu"};
  c.model.attention.delta = 8;
  c.model.decoder = {{48, 32, 60}, {2, 2, 2}};
  c.finetune.epochs = 0;
  tiny_schedule(c.training, c.data, c.optimiser, cache, epochs);
  c.optimiser.lr = 5e-3;  // the decoder learns the directions' scale slowly at 2e-3
  return c;
}

RunStart new_run(const io::ConfigSchema& schema, const std::filesystem::path& root) {
  return start_run(schema, "", root.string(), "", {}, [] {});
}

std::vector<double> train_losses(const RunDirectory& run) {
  MetricsLog log(run.metrics());
  log.resume(1'000'000);
  std::vector<double> losses;
  for (const auto& row : log.rows())
    for (const auto& [name, value] : row.values)
      if (name == "train_loss") losses.push_back(value);
  return losses;
}

}  // namespace dancepro::train::tiny
