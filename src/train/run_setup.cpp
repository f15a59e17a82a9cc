#include "dancepro/train/run_setup.hpp"

#include <torch/torch.h>

#include <cstdio>

#include "dancepro/data/cache.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/nn/model_file.hpp"
#include "dancepro/nn/device.hpp"
#include "dancepro/train/validation.hpp"

namespace dancepro::train {
namespace {

// Every k-th copy so that `max` copies remain, in the set's order (0: all).
data::DanceSet spread_copies(data::DanceSet set, int max) {
  const int n = static_cast<int>(set.amateurs.size());
  if (max <= 0 || max >= n) return set;
  std::vector<data::AmateurCopy> kept;
  for (int k = 0; k < max; ++k) kept.push_back(std::move(set.amateurs[static_cast<long>(k) * n / max]));
  set.amateurs = std::move(kept);
  return set;
}

std::string formatted(const char* format, auto... values) {
  char line[512];
  std::snprintf(line, sizeof line, format, values...);
  return line;
}

}  // namespace

c10::Device start_training(const ScheduleConfig& schedule, StartReport& report) {
  const c10::Device device = nn::parse_device(schedule.device);
  const int threads = nn::set_torch_threads(schedule.threads);
  torch::manual_seed(static_cast<std::uint64_t>(schedule.seed));
  report.push_back(formatted("training on %s with %d CPU thread%s, seed %lld", device.str().c_str(), threads,
                             threads == 1 ? "" : "s", static_cast<long long>(schedule.seed)));
  return device;
}

StageData load_stage_data(const DataConfig& config, int threads, StartReport& report) {
  StageData data;
  data.train = data::prepare_training_set(
      data::select_subset(data::read_cache(config.train), config.max_dances, config.max_copies), threads);
  std::int64_t frames = 0;
  for (int e = 0; e < data.train.size(); ++e) frames += data.train.frames(e);
  report.push_back(formatted("train: %d copies of %zu dances, %lld frames (%s); %s layout", data.train.size(),
                             data.train.dances.professionals.size(), static_cast<long long>(frames),
                             config.train.c_str(), config.layout.c_str()));
  if (!config.val.empty()) {
    data.val = data::prepare_training_set(spread_copies(data::read_cache(config.val), config.max_val_copies), threads);
    report.push_back(formatted("val: %d copies; untouched input: TimeError %.3f frames, PoseError %.4f (%s)",
                               data.val.size(), input_time_error(data.val), input_pose_error(data.val),
                               config.val.c_str()));
  }
  return data;
}

data::BatchingOptions batching_options(const DataConfig& data, const ScheduleConfig& schedule) {
  data::BatchingOptions options;
  options.batch_size = schedule.batch_size;
  options.total_length = data.total_length;
  options.random_crop = data.random_crop;
  options.layout = data::parse_batch_layout(data.layout);
  options.pool_batches = data.bucket_pool;
  return options;
}

TrainingProgress restore_progress(LoopContext& context, const std::string& first_stage, bool resume,
                                  const c10::Device& device, MetricsLog& log, StartReport& report) {
  TrainingProgress progress;
  progress.stage = first_stage;
  if (resume && std::filesystem::exists(context.run.last_checkpoint())) {
    progress = load_checkpoint(context.run.last_checkpoint(), *context.model, *context.optimizer, context.generators, device);
    report.push_back(formatted("resuming %s (%s) at epoch %lld, batch %lld (step %lld)", context.run.root.c_str(),
                               progress.stage.c_str(), static_cast<long long>(progress.epoch),
                               static_cast<long long>(progress.next_batch), static_cast<long long>(progress.step)));
  }
  log.resume(progress.epoch);
  return progress;
}

void init_from_model(torch::nn::Module& net, const std::string& path, const std::string& kind, StartReport& report) {
  const auto metadata = nn::read_model_metadata(path);
  const auto network = metadata.find(nn::kNetworkKey);
  if (network == metadata.end() || network->second != kind)
    throw Error(path, "training.init_model: not a dancepro " + kind + " network file");
  nn::load_module(net, path);
  report.push_back("weights from " + path);
}

void check_model_will_exist(const TrainingProgress& progress, std::int64_t end_epoch, const RunDirectory& run) {
  if (progress.epoch < end_epoch || std::filesystem::exists(run.model())) return;
  throw Error(run.root.string(), "the run has finished " + std::to_string(progress.epoch) +
                                     " epochs and the schedule ends at epoch " + std::to_string(end_epoch) +
                                     ", so there is nothing to train, and it has no model file yet (no validation "
                                     "has run): raise training.epochs");
}

void begin_run(const RunDirectory& run, const std::string& config_yaml, bool resume, const StartReport& report) {
  prepare_run_directory(run, config_yaml, resume);
  for (const auto& line : report) std::fprintf(stderr, "%s\n", line.c_str());
}

std::unique_ptr<torch::optim::Adam> make_optimiser(std::vector<torch::Tensor> parameters,
                                                   const OptimiserConfig& config) {
  torch::optim::AdamOptions options(config.lr);
  options.betas({config.beta1, config.beta2}).eps(config.eps).weight_decay(config.weight_decay);
  return std::make_unique<torch::optim::Adam>(std::move(parameters), options);
}

void apply_optimiser_config(torch::optim::Adam& optimiser, const OptimiserConfig& config) {
  for (auto& group : optimiser.param_groups()) {
    auto& options = static_cast<torch::optim::AdamOptions&>(group.options());
    options.lr(config.lr).betas({config.beta1, config.beta2}).eps(config.eps).weight_decay(config.weight_decay);
  }
}

}  // namespace dancepro::train
