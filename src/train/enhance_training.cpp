#include "dancepro/train/enhance_training.hpp"

#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "dancepro/data/batch.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/nn/losses.hpp"
#include "dancepro/nn/network_file.hpp"
#include "dancepro/train/alignment_paths.hpp"
#include "dancepro/train/autocast.hpp"
#include "dancepro/train/batch_prefetcher.hpp"
#include "dancepro/train/batch_shard.hpp"
#include "dancepro/train/gradient_reducer.hpp"
#include "dancepro/train/finetune_cells.hpp"
#include "dancepro/train/layout_losses.hpp"
#include "dancepro/train/run_setup.hpp"
#include "dancepro/train/validation.hpp"

namespace dancepro::train {
namespace {

const char* method_name(nn::EnhanceAlignment kind) {
  switch (kind) {
    case nn::EnhanceAlignment::Dtw: return "dtw";
    case nn::EnhanceAlignment::BestMatch: return "best_match";
    case nn::EnhanceAlignment::None: return "none";
  }
  return "";
}

}  // namespace

LoopEnd train_enhancement(const EnhanceTrainingConfig& config, const std::string& config_yaml,
                          const RunDirectory& run, bool resume, Communicator* communicator) {
  const auto started = std::chrono::steady_clock::now();  // time_limit_s counts loading too
  validate(config);
  // Everything a start can fail on is checked before the run directory exists or anything is
  // printed (begin_run): the device, the data, the alignment network, the checkpoint.
  auto [leader, rank, world, report, device, data] = start_stage(config.training, config.data, communicator);
  const auto& schedule = config.training;
  const nn::EnhanceAlignment kind = nn::enhance_alignment(config.model);
  const std::string method = method_name(kind);

  nn::EnhanceNet net(config.model);
  net->to(device);
  const auto optimiser = make_optimiser(net->parameters(), config.optimiser);
  std::optional<GradientReducer> reducer;
  if (communicator) reducer.emplace(net->parameters(), *communicator);

  // The alignment network, for the pipeline's validation and for fine-tuning (not for W/O
  // Alignment, which warps by the identity throughout).
  std::optional<nn::LoadedAlignNet> aligner;
  const DtwPlace dtw = parse_dtw_place(config.finetune.dtw, device);
  if (!config.finetune.alignment_model.empty()) aligner = nn::load_align_net(config.finetune.alignment_model, device);

  LoopContext context;
  context.model = net.ptr().get();
  context.optimizer = optimiser.get();
  context.generators = default_generators(device);
  context.run = run;
  context.config_yaml = config_yaml;
  context.schedule = schedule;
  context.save_model = [&] { nn::save_enhance_net(net, config.model, run.model()); };
  context.started = started;
  context.communicator = communicator;

  // A new run (or one resumed before its first checkpoint) may start from a model's weights
  // (rank 0 reads them; restore_progress gives them to the others).
  if (leader && !config.training.init_model.empty() && !(resume && std::filesystem::exists(run.last_checkpoint())))
    init_from_model(*net, config.training.init_model, "enhance", report);
  MetricsLog log(run.metrics());
  TrainingProgress progress = restore_progress(context, "enhance", resume, device, log, report);
  apply_optimiser_config(*optimiser, config.optimiser);
  if (leader) {
    check_model_will_exist(progress, schedule.epochs + config.finetune.epochs, run);
    begin_run(run, config_yaml, resume, report);
  }

  // The pipeline's alignments of the val copies: what the network is scored through.
  std::vector<data::SparseAlignment> val_pipeline;
  std::string pipeline_metric;
  if (data.val.size() > 0 && kind == nn::EnhanceAlignment::None) {
    val_pipeline = identity_alignments(data.val);
    pipeline_metric = "val_pose_error_identity";
  } else if (data.val.size() > 0 && aligner && kind == nn::EnhanceAlignment::Dtw) {
    const auto paths = predict_paths(aligner->net, data.val, device, schedule.bf16, dtw, "val DTW paths");
    std::fprintf(stderr, "val: TimeError of the alignment network's paths %.3f frames\n", mean_time_error(paths, data.val));
    val_pipeline = path_alignments(paths, data.val);
    pipeline_metric = "val_pose_error_dtw";
  } else if (data.val.size() > 0 && aligner && kind == nn::EnhanceAlignment::BestMatch) {
    const auto matches = predict_best_matches(aligner->net, data.val, device, schedule.bf16, "val best matches");
    std::fprintf(stderr, "val: TimeError of the alignment network's best matches %.3f frames\n",
                 mean_time_error(matches, data.val));
    val_pipeline = best_match_alignments(matches, data.val);
    pipeline_metric = "val_pose_error_best_match";
  }

  const int factor = net->downsampling();
  const data::BatchingOptions batching = batching_options(config.data, schedule);
  const std::int64_t batches = data::batches_per_epoch(data.train.size(), schedule.batch_size);
  // Stage 1 warps by the ground truth (zero on the padding), W/O Alignment by the identity; stage
  // 2 by the alignment network's paths or best matches (the identity on the padding).
  const std::vector<data::SparseAlignment> train_identity =
      kind == nn::EnhanceAlignment::None ? identity_alignments(data.train) : std::vector<data::SparseAlignment>{};
  std::vector<data::SparseAlignment> train_finetune;
  // One prefetcher per stage: the same (epoch, batch) differs between them (alignment, padding).
  // Each rank makes its slice of the single-process run's batch (batch_shard.hpp).
  const auto make_batches = [&, batch_threads = device.is_cuda() ? 8 : 1](bool finetuning) {
    return [&, batch_threads, finetuning](std::int64_t epoch, std::int64_t b) {
      const data::BatchPlan plan = data::plan_batch(data.train, static_cast<std::uint64_t>(schedule.seed), epoch, b, batching,
                                                    [&](int frames) { return net->padding_independent_length(frames); },
                                                    factor);
      const bool identity_padding = finetuning || kind == nn::EnhanceAlignment::None;
      data::BatchRequest request = data::enhance_request(plan.padded_length, factor, identity_padding);
      request.threads = batch_threads;
      request.warped_directions = net->residual();
      const std::vector<data::SparseAlignment>& alignments = finetuning ? train_finetune : train_identity;
      return make_shard_batch(data.train, plan, rank, world, request, alignments);
    };
  };

  const auto train_batch = [&](const ShardBatch& item) -> NamedValues {
    const data::Batch& batch = item.batch;
    optimiser->zero_grad();
    if (reducer) reducer->prepare();
    torch::Tensor rec, vel, loss;
    if (item.shard.size > 0) {
      const torch::Tensor padding = batch.padding.to(device);
      const torch::Tensor target = batch.professional_directions.to(device);
      {
        AutocastScope autocast(device, schedule.bf16);
        const torch::Tensor warped = batch.warped_directions.defined() ? batch.warped_directions.to(device) : torch::Tensor();
        const torch::Tensor output =
            net->forward(batch.amateur_directions.to(device), batch.alignment.to(device), padding, warped)
                .to(torch::kFloat32);
        // The authors' loss at T̄ = data.total_length whatever the batch's own T̄ (layout_losses.hpp).
        rec = reference_reconstruction_loss(output, target, padding, config.data.total_length);
        vel = reference_velocity_loss(output, target, batch.bone_lengths.to(device), padding, config.data.total_length);
      }
      // Both are means over the batch's pairs: a slice's share of the global batch's mean is its
      // mean weighted by its part of the pairs (×1 exactly for the whole batch).
      if (communicator) {
        rec = rec * item.shard.mean_weight();
        vel = vel * item.shard.mean_weight();
      }
      loss = config.loss.rec_w * rec + config.loss.velo_w * vel;
    }
    const auto value_of = [](const torch::Tensor& t) { return t.defined() ? t.item<double>() : 0.0; };
    std::vector<double> sums = {value_of(loss), value_of(rec), value_of(vel), static_cast<double>(batch.real_frames),
                                static_cast<double>(batch.padding.numel())};
    if (communicator) communicator->sum(sums);  // the global batch's values, on every rank
    const double value = sums[0];
    if (!std::isfinite(value)) return {{"loss", value}};  // run_epochs stops the run; no step
    if (loss.defined()) loss.backward();
    if (reducer) reducer->finish();
    optimiser->step();
    return {{"loss", value}, {"rec", sums[1]}, {"vel", sums[2]}, {"frames", sums[3]}, {"padded_frames", sums[4]}};
  };
  const auto validate_now = [&]() -> NamedValues {
    NamedValues metrics;
    if (!val_pipeline.empty())
      metrics.emplace_back(pipeline_metric, mean_pose_error(net, data.val, val_pipeline, true, device, schedule.bf16));
    if (kind != nn::EnhanceAlignment::None)
      metrics.emplace_back("val_pose_error_gt", mean_pose_error(net, data.val, {}, false, device, schedule.bf16));
    return metrics;
  };

  StageHooks stage1;
  stage1.stage = "enhance";
  stage1.end_epoch = schedule.epochs;
  stage1.batches_per_epoch = batches;
  Prefetcher<ShardBatch> first_stage_batches(make_batches(false), batches);
  stage1.train_batch = [&](std::int64_t epoch, std::int64_t b) { return train_batch(first_stage_batches.get(epoch, b)); };
  if (data.val.size() > 0) stage1.validate = validate_now;

  LoopEnd end = LoopEnd::Finished;
  if (progress.stage == "enhance") end = run_epochs(stage1, context, progress, log);
  if (end == LoopEnd::Finished && config.finetune.epochs > 0) {
    progress.stage = "finetune";
    if (kind == nn::EnhanceAlignment::None) {
      train_finetune = train_identity;
    } else {
      const auto cells_file = run.root / "finetune_paths.safetensors";
      auto cells = read_cells(cells_file, data.train, method);
      if (!cells && !config.finetune.paths_file.empty()) {
        cells = read_cells(config.finetune.paths_file, data.train, method);
        if (cells && leader) write_cells(cells_file, *cells, data.train, config.finetune.alignment_model, method);
        else if (!cells && leader) std::fprintf(stderr, "%s: not made for these copies by %s: computing them\n", config.finetune.paths_file.c_str(), method.c_str());
      }
      if (!cells) {
        if (!aligner) throw Error("finetune.alignment_model: fine-tuning needs the alignment network");
        cells = kind == nn::EnhanceAlignment::Dtw
                    ? predict_paths(aligner->net, data.train, device, schedule.bf16, dtw, "train DTW paths")
                    : cells_of(predict_best_matches(aligner->net, data.train, device, schedule.bf16, "train best matches"));
        // Every rank computes the same paths (eval mode, no dropout); rank 0 keeps them.
        if (leader) write_cells(cells_file, *cells, data.train, config.finetune.alignment_model, method);
      }
      if (kind == nn::EnhanceAlignment::Dtw) {
        if (leader)
          std::fprintf(stderr, "fine-tuning on the DTW paths (train TimeError %.3f frames)\n", mean_time_error(*cells, data.train));
        train_finetune = path_alignments(*cells, data.train);
      } else {
        const auto matches = matches_of(*cells);
        if (leader)
          std::fprintf(stderr, "fine-tuning on the best matches (train TimeError %.3f frames)\n",
                       mean_time_error(matches, data.train));
        train_finetune = best_match_alignments(matches, data.train);
      }
    }
    StageHooks stage2 = stage1;
    stage2.stage = "finetune";
    stage2.end_epoch = schedule.epochs + config.finetune.epochs;
    Prefetcher<ShardBatch> finetune_batches(make_batches(true), batches);
    stage2.train_batch = [&](std::int64_t epoch, std::int64_t b) { return train_batch(finetune_batches.get(epoch, b)); };
    end = run_epochs(stage2, context, progress, log);
  }
  if (!leader) return end;
  if (end == LoopEnd::Stopped)
    std::fprintf(stderr, "stopped in %s at epoch %lld, batch %lld: continue with --resume %s\n",
                 progress.stage.c_str(), static_cast<long long>(progress.epoch), static_cast<long long>(progress.next_batch),
                 run.root.c_str());
  else
    std::fprintf(stderr, "done: best val PoseError %.4f at epoch %lld; model %s\n", progress.best_score,
                 static_cast<long long>(progress.best_epoch), run.model().c_str());
  return end;
}

}  // namespace dancepro::train
