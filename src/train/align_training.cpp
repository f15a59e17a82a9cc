#include "dancepro/train/align_training.hpp"

#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "dancepro/data/batch.hpp"
#include "dancepro/nn/losses.hpp"
#include "dancepro/nn/network_file.hpp"
#include "dancepro/train/alignment_paths.hpp"
#include "dancepro/train/autocast.hpp"
#include "dancepro/train/batch_prefetcher.hpp"
#include "dancepro/train/batch_shard.hpp"
#include "dancepro/train/gradient_reducer.hpp"
#include "dancepro/train/layout_losses.hpp"
#include "dancepro/train/run_setup.hpp"
#include "dancepro/train/validation.hpp"

namespace dancepro::train {

LoopEnd train_alignment(const AlignTrainingConfig& config, const std::string& config_yaml,
                        const RunDirectory& run, bool resume, Communicator* communicator) {
  const auto started = std::chrono::steady_clock::now();  // time_limit_s counts loading too
  validate(config);
  // Everything a start can fail on is checked before the run directory exists or anything is
  // printed (begin_run): the device, the data, the checkpoint.
  auto [leader, rank, world, report, device, data] = start_stage(config.training, config.data, communicator);

  nn::AlignNet net(config.model);
  net->to(device);
  const auto optimiser = make_optimiser(net->parameters(), config.optimiser);
  std::optional<GradientReducer> reducer;
  if (communicator) reducer.emplace(net->parameters(), *communicator);
  // The triplet negatives have their own generator (nn::triplet_alignment_loss), so that they
  // do not depend on how many numbers dropout drew.
  at::Generator negatives = at::detail::createCPUGenerator(static_cast<std::uint64_t>(config.training.seed) + 1);

  LoopContext context;
  context.model = net.ptr().get();
  context.optimizer = optimiser.get();
  context.generators = default_generators(device);
  context.generators.emplace_back("triplet.negatives", negatives);
  context.run = run;
  context.config_yaml = config_yaml;
  context.schedule = config.training;
  context.save_model = [&] { nn::save_align_net(net, config.model, run.model()); };
  context.started = started;
  context.communicator = communicator;

  // A new run (or one resumed before its first checkpoint) may start from a model's weights
  // (rank 0 reads them; restore_progress gives them to the others).
  if (leader && !config.training.init_model.empty() && !(resume && std::filesystem::exists(run.last_checkpoint())))
    init_from_model(*net, config.training.init_model, "align", report);
  MetricsLog log(run.metrics());
  TrainingProgress progress = restore_progress(context, "align", resume, device, log, report);
  apply_optimiser_config(*optimiser, config.optimiser);
  if (leader) {
    check_model_will_exist(progress, config.training.epochs, run);
    begin_run(run, config_yaml, resume, report);
  }

  const auto& schedule = config.training;
  const data::BatchingOptions batching = batching_options(config.data, schedule);
  const std::int64_t batches = data::batches_per_epoch(data.train.size(), schedule.batch_size);
  // Each rank makes its slice of the single-process run's batch (batch_shard.hpp).
  Prefetcher<ShardBatch> prefetcher(
      [&, batch_threads = device.is_cuda() ? 8 : 1](std::int64_t epoch, std::int64_t b) {
        const data::BatchPlan plan = data::plan_batch(data.train, static_cast<std::uint64_t>(schedule.seed), epoch, b,
                                                      batching, [&](int frames) { return net->padding_independent_length(frames); });
        data::BatchRequest request = data::align_request(plan.padded_length);
        request.threads = batch_threads;
        return make_shard_batch(data.train, plan, rank, world, request);
      },
      batches);

  StageHooks hooks;
  hooks.stage = "align";
  hooks.end_epoch = schedule.epochs;
  hooks.batches_per_epoch = batches;
  hooks.train_batch = [&](std::int64_t epoch, std::int64_t b) -> NamedValues {
    const ShardBatch item = prefetcher.get(epoch, b);
    const data::Batch& batch = item.batch;
    const BatchShard& shard = item.shard;
    optimiser->zero_grad();
    if (reducer) reducer->prepare();
    // The triplet loss sums over the batch's pairs: a slice's loss is its share of the global
    // batch's as it is. Its negatives are the draws of its rows in the global batch.
    if (communicator) skip_negative_draws(negatives, shard.offset, config.data.total_length);
    torch::Tensor loss;
    if (shard.size > 0) {
      AutocastScope autocast(device, schedule.bf16);
      const nn::AlignLatents latents =
          net->forward(batch.motion_features.to(device), batch.music.to(device), batch.padding.to(device));
      // The authors' loss at T̄ = data.total_length whatever the batch's own T̄ (layout_losses.hpp).
      loss = config.loss.corr_w * reference_triplet_loss(latents.motion.to(torch::kFloat32), latents.music.to(torch::kFloat32),
                                                         batch.anchors.to(device), negatives,
                                                         {.margin = config.loss.margin, .eps = config.loss.eps},
                                                         config.data.total_length);
    }
    if (communicator)
      skip_negative_draws(negatives, shard.global_size - shard.offset - shard.size, config.data.total_length);
    std::vector<double> sums = {loss.defined() ? loss.item<double>() : 0.0, static_cast<double>(batch.real_frames),
                                static_cast<double>(batch.padding.numel())};
    if (communicator) communicator->sum(sums);  // the global batch's values, on every rank
    const double value = sums[0];
    if (!std::isfinite(value)) return {{"loss", value}};  // run_epochs stops the run; no step
    if (loss.defined()) loss.backward();
    if (reducer) reducer->finish();
    optimiser->step();
    return {{"loss", value}, {"frames", sums[1]}, {"padded_frames", sums[2]}};
  };
  if (data.val.size() > 0) {
    hooks.validate = [&]() -> NamedValues {
      const DtwPlace dtw = parse_dtw_place("auto", device);
      const auto paths = predict_paths(net, data.val, device, schedule.bf16, dtw, "validation");
      return {{"val_time_error", mean_time_error(paths, data.val)}};
    };
  }

  const LoopEnd end = run_epochs(hooks, context, progress, log);
  if (!leader) return end;
  if (end == LoopEnd::Stopped)
    std::fprintf(stderr, "stopped at epoch %lld, batch %lld: continue with --resume %s\n",
                 static_cast<long long>(progress.epoch), static_cast<long long>(progress.next_batch), run.root.c_str());
  else
    std::fprintf(stderr, "done: best val TimeError %.3f at epoch %lld; model %s\n", progress.best_score,
                 static_cast<long long>(progress.best_epoch), run.model().c_str());
  return end;
}

}  // namespace dancepro::train
