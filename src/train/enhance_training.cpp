#include "dancepro/train/enhance_training.hpp"

#include <torch/torch.h>

#include <cstdio>
#include <optional>

#include "dancepro/data/batch.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/nn/losses.hpp"
#include "dancepro/nn/network_file.hpp"
#include "dancepro/nn/safetensors.hpp"
#include "dancepro/train/alignment_paths.hpp"
#include "dancepro/train/autocast.hpp"
#include "dancepro/train/batch_prefetcher.hpp"
#include "dancepro/train/run_setup.hpp"
#include "dancepro/train/validation.hpp"

namespace dancepro::train {
namespace {

std::string names_of(const data::TrainingSet& set) {
  std::string names;
  for (const auto& a : set.dances.amateurs) names += a.name + '\n';
  return names;
}

void write_paths(const std::filesystem::path& path, const std::vector<align::Path>& paths,
                 const data::TrainingSet& set, const std::string& model) {
  std::vector<std::int32_t> cells;
  std::vector<std::int64_t> lengths;
  for (const auto& p : paths) {
    lengths.push_back(static_cast<std::int64_t>(p.size()));
    for (const auto& step : p) cells.insert(cells.end(), {static_cast<std::int32_t>(step.row), static_cast<std::int32_t>(step.col)});
  }
  nn::TensorFile file;
  file.tensors.emplace_back("cells", torch::tensor(cells, torch::kInt32).reshape({-1, 2}));
  file.tensors.emplace_back("lengths", torch::tensor(lengths, torch::kInt64));
  file.metadata = {{"alignment_model", model}, {"copies", names_of(set)}};
  nn::write_tensor_file(path, file);
}

// The stored paths, if they were made for exactly this set's copies.
std::optional<std::vector<align::Path>> read_paths(const std::filesystem::path& path, const data::TrainingSet& set) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  const nn::TensorFile file = nn::read_tensor_file(path);
  const auto copies = file.metadata.find("copies");
  if (copies == file.metadata.end() || copies->second != names_of(set)) return std::nullopt;
  torch::Tensor cells, lengths;
  for (const auto& [name, t] : file.tensors) (name == "cells" ? cells : lengths) = t;
  std::vector<align::Path> paths;
  const auto* c = cells.data_ptr<std::int32_t>();
  for (std::int64_t i = 0, at = 0; i < lengths.numel(); ++i) {
    align::Path p(static_cast<std::size_t>(lengths[i].item<std::int64_t>()));
    for (auto& step : p) {
      step = {c[2 * at], c[2 * at + 1]};
      ++at;
    }
    paths.push_back(std::move(p));
  }
  return paths;
}

}  // namespace

LoopEnd train_enhancement(const EnhanceTrainingConfig& config, const std::string& config_yaml,
                          const RunDirectory& run, bool resume) {
  const auto started = std::chrono::steady_clock::now();  // time_limit_s counts loading too
  validate(config);
  const c10::Device device = start_training(config.training);
  const StageData data = load_stage_data(config.data, config.training.threads);
  const auto& schedule = config.training;

  nn::EnhanceNet net(config.model);
  net->to(device);
  const auto optimiser = make_optimiser(net->parameters(), config.optimiser);

  // The alignment network, for the pipeline's validation and for fine-tuning.
  std::optional<nn::LoadedAlignNet> aligner;
  std::vector<data::SparseAlignment> val_dtw;
  const DtwPlace dtw = parse_dtw_place(config.finetune.dtw, device);
  if (!config.finetune.alignment_model.empty()) {
    aligner = nn::load_align_net(config.finetune.alignment_model, device);
    if (data.val.size() > 0) {
      const auto paths = predict_paths(aligner->net, data.val, device, schedule.bf16, dtw, "val DTW paths");
      std::fprintf(stderr, "val: TimeError of the alignment network's paths %.3f frames\n", mean_time_error(paths, data.val));
      val_dtw = path_alignments(paths, data.val);
    }
  }

  LoopContext context;
  context.model = net.ptr().get();
  context.optimizer = optimiser.get();
  context.generators = default_generators(device);
  context.run = run;
  context.config_yaml = config_yaml;
  context.schedule = schedule;
  context.save_model = [&] { nn::save_enhance_net(net, config.model, run.model()); };
  context.started = started;

  MetricsLog log(run.metrics());
  TrainingProgress progress = restore_progress(context, "enhance", resume, device, log);
  apply_optimiser_config(*optimiser, config.optimiser);

  const int examples = data.train.size();
  const int factor = net->downsampling();
  const std::int64_t batches = (examples + schedule.batch_size - 1) / schedule.batch_size;
  std::vector<data::SparseAlignment> train_dtw;  // stage 2's alignments (empty in stage 1)
  // One prefetcher per stage: the same (epoch, batch) differs between them (alignment, padding).
  const auto make_batches = [&, batch_threads = device.is_cuda() ? 8 : 1](bool finetuning) {
    return [&, batch_threads, finetuning](std::int64_t epoch, std::int64_t b) {
      const data::BatchPlan plan = data::plan_batch(data.train, static_cast<std::uint64_t>(schedule.seed), epoch, b,
                                                    schedule.batch_size, config.data.total_length, config.data.random_crop);
      data::BatchRequest request = data::enhance_request(config.data.total_length, factor, finetuning);
      request.threads = batch_threads;
      return data::make_batch(
          data.train, plan.examples, plan.windows, request,
          finetuning ? std::span<const data::SparseAlignment>(train_dtw) : std::span<const data::SparseAlignment>());
    };
  };

  const auto train_batch = [&](const data::Batch& batch) -> NamedValues {
    const torch::Tensor padding = batch.padding.to(device);
    const torch::Tensor target = batch.professional_directions.to(device);
    optimiser->zero_grad();
    torch::Tensor rec, vel;
    {
      AutocastScope autocast(device, schedule.bf16);
      const torch::Tensor output =
          net->forward(batch.amateur_directions.to(device), batch.alignment.to(device), padding).to(torch::kFloat32);
      rec = nn::reconstruction_loss(output, target, padding);
      vel = nn::velocity_loss(output, target, batch.bone_lengths.to(device), padding);
    }
    const torch::Tensor loss = config.loss.rec_w * rec + config.loss.velo_w * vel;
    loss.backward();
    optimiser->step();
    return {{"loss", loss.item<double>()}, {"rec", rec.item<double>()}, {"vel", vel.item<double>()},
            {"frames", static_cast<double>(batch.real_frames)}};
  };
  const auto validate_now = [&]() -> NamedValues {
    NamedValues metrics;
    if (!val_dtw.empty())
      metrics.emplace_back("val_pose_error_dtw", mean_pose_error(net, data.val, val_dtw, true, device, schedule.bf16));
    metrics.emplace_back("val_pose_error_gt", mean_pose_error(net, data.val, {}, false, device, schedule.bf16));
    return metrics;
  };

  StageHooks stage1;
  stage1.stage = "enhance";
  stage1.end_epoch = schedule.epochs;
  stage1.batches_per_epoch = batches;
  BatchPrefetcher ground_truth_batches(make_batches(false), batches);
  stage1.train_batch = [&](std::int64_t epoch, std::int64_t b) { return train_batch(ground_truth_batches.get(epoch, b)); };
  if (data.val.size() > 0) stage1.validate = validate_now;

  LoopEnd end = LoopEnd::Finished;
  if (progress.stage == "enhance") end = run_epochs(stage1, context, progress, log);
  if (end == LoopEnd::Finished && config.finetune.epochs > 0) {
    progress.stage = "finetune";
    const auto paths_file = run.root / "finetune_paths.safetensors";
    auto paths = read_paths(paths_file, data.train);
    if (!paths) {
      if (!aligner) throw Error("finetune.alignment_model: fine-tuning needs the alignment network");
      paths = predict_paths(aligner->net, data.train, device, schedule.bf16, dtw, "train DTW paths");
      write_paths(paths_file, *paths, data.train, config.finetune.alignment_model);
    }
    std::fprintf(stderr, "fine-tuning on the DTW paths (train TimeError %.3f frames)\n", mean_time_error(*paths, data.train));
    train_dtw = path_alignments(*paths, data.train);
    StageHooks stage2 = stage1;
    stage2.stage = "finetune";
    stage2.end_epoch = schedule.epochs + config.finetune.epochs;
    BatchPrefetcher path_batches(make_batches(true), batches);
    stage2.train_batch = [&](std::int64_t epoch, std::int64_t b) { return train_batch(path_batches.get(epoch, b)); };
    end = run_epochs(stage2, context, progress, log);
  }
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
