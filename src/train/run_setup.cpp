#include "dancepro/train/run_setup.hpp"

#include <torch/torch.h>

#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>

#include "dancepro/data/cache.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/hashing.hpp"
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

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open the checkpoint");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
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

StageData load_stage_data(const DataConfig& config, int threads, StartReport& report, bool with_val) {
  StageData data;
  data::DanceSet train = data::select_subset(data::read_cache(config.train), config.max_dances, config.max_copies);
  if (config.professional_copies) data::add_professional_copies(train);
  data.train = data::prepare_training_set(std::move(train), threads);
  std::int64_t frames = 0;
  for (int e = 0; e < data.train.size(); ++e) frames += data.train.frames(e);
  report.push_back(formatted("train: %d copies of %zu dances, %lld frames (%s); %s layout", data.train.size(),
                             data.train.dances.professionals.size(), static_cast<long long>(frames),
                             config.train.c_str(), config.layout.c_str()));
  if (!config.val.empty() && with_val) {
    data.val = data::prepare_training_set(spread_copies(data::read_cache(config.val), config.max_val_copies), threads);
    report.push_back(formatted("val: %d copies; untouched input: TimeError %.3f frames, PoseError %.4f (%s)",
                               data.val.size(), input_time_error(data.val), input_pose_error(data.val),
                               config.val.c_str()));
  }
  return data;
}

StageStart start_stage(const ScheduleConfig& schedule, const DataConfig& data, Communicator* communicator) {
  StageStart start;
  start.leader = communicator == nullptr || communicator->leader();
  start.rank = communicator ? communicator->rank() : 0;
  start.world = communicator ? communicator->world_size() : 1;
  start.device = start_training(rank_schedule(schedule, communicator), start.report);
  start.data = load_stage_data(data, schedule.threads, start.report, /*with_val=*/start.leader);
  if (communicator) start.report.push_back(data_parallel_line(*communicator, schedule.batch_size));
  return start;
}

ScheduleConfig rank_schedule(const ScheduleConfig& schedule, const Communicator* communicator) {
  ScheduleConfig own = schedule;
  if (communicator != nullptr) own.device = communicator->device().str();
  return own;
}

std::string data_parallel_line(const Communicator& communicator, int batch_size) {
  const int world = communicator.world_size();
  return formatted("data-parallel: %d rank%s (%s); each step's %d pairs cut into %d slices of %d%s", world,
                   world == 1 ? "" : "s", communicator.backend().c_str(), batch_size, world, batch_size / world,
                   batch_size % world == 0 ? "" : " or one more");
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
  Communicator* const group = context.communicator;
  const bool leader = group == nullptr || group->leader();
  const auto resuming = [&] {
    report.push_back(formatted("resuming %s (%s) at epoch %lld, batch %lld (step %lld)", context.run.root.c_str(),
                               progress.stage.c_str(), static_cast<long long>(progress.epoch),
                               static_cast<long long>(progress.next_batch), static_cast<long long>(progress.step)));
  };
  const bool have_checkpoint = leader && resume && std::filesystem::exists(context.run.last_checkpoint());
  if (group == nullptr) {
    if (have_checkpoint) {
      progress = load_checkpoint(context.run.last_checkpoint(), *context.model, *context.optimizer, context.generators, device);
      resuming();
    }
  } else {
    // Rank 0's checkpoint, whatever world size wrote it (it holds no per-rank state), on every
    // rank: the others need not see the run directory (several hosts).
    std::string bytes;
    if (have_checkpoint) bytes = read_bytes(context.run.last_checkpoint());
    group->broadcast_from_leader(bytes);
    if (!bytes.empty()) {
      progress = load_checkpoint_bytes(bytes, context.run.last_checkpoint(), *context.model, *context.optimizer,
                                       context.generators, device);
      resuming();
    }
    // Rank 0's weights (training.init_model was read there alone) and buffers everywhere, as DDP
    // starts; from here on the summed gradients keep the ranks' weights and Adam states equal.
    std::vector<torch::Tensor> state;
    for (const auto& p : context.model->parameters()) state.push_back(p.detach());
    for (const auto& b : context.model->buffers()) state.push_back(b.detach());
    group->broadcast_from_leader(state);
    // Dropout draws from LibTorch's default generators: ranks other than 0 draw masks of their
    // own (rank 0 keeps the checkpoint's stream), a function of (seed, rank, step).
    if (!leader)
      for (auto& [name, generator] : context.generators) {
        if (name.rfind("torch.", 0) != 0) continue;  // the triplet negatives stay rank 0's (batch_shard.hpp)
        std::lock_guard<std::mutex> lock(generator.mutex());
        generator.set_current_seed(io::derive_seed(static_cast<std::uint64_t>(context.schedule.seed),
                                                   {static_cast<std::uint64_t>(group->rank()),
                                                    static_cast<std::uint64_t>(progress.step)}));
      }
  }
  if (leader) log.resume(progress.epoch);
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
