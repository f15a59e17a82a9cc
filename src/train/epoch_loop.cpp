#include "dancepro/train/epoch_loop.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "dancepro/io/progress.hpp"

namespace dancepro::train {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void add_to(NamedValues& sums, const NamedValues& values) {
  for (const auto& [name, value] : values) {
    const auto it = std::find_if(sums.begin(), sums.end(), [&](const auto& s) { return s.first == name; });
    if (it == sums.end()) sums.emplace_back(name, value);
    else it->second += value;
  }
}

double value_of(const NamedValues& values, const std::string& name) {
  for (const auto& [n, v] : values)
    if (n == name) return v;
  return 0.0;
}

std::string status_line(const NamedValues& sums, std::int64_t batches) {
  std::ostringstream out;
  out.precision(4);
  for (const auto& [name, value] : sums)
    if (name != "frames" && name != "seconds") out << name << ' ' << value / std::max<std::int64_t>(1, batches) << "  ";
  return out.str();
}

}  // namespace

LoopEnd run_epochs(const StageHooks& hooks, LoopContext& context, TrainingProgress& progress,
                   MetricsLog& log) {
  const ScheduleConfig& schedule = context.schedule;
  const auto save = [&](const std::filesystem::path& path) {
    save_checkpoint(path, *context.model, *context.optimizer, progress, context.config_yaml,
                    context.generators);
  };
  const auto must_stop = [&] {
    return (schedule.time_limit_s > 0 && seconds_since(context.started) >= schedule.time_limit_s) ||
           (schedule.stop_after_steps > 0 && context.steps_taken >= schedule.stop_after_steps);
  };

  const std::int64_t remaining = std::max<std::int64_t>(
      0, (hooks.end_epoch - progress.epoch) * hooks.batches_per_epoch - progress.next_batch);
  io::Progress bar(hooks.stage, remaining, "batches");
  auto last_save = Clock::now();

  while (progress.epoch < hooks.end_epoch) {
    context.model->train();
    while (progress.next_batch < hooks.batches_per_epoch) {
      if (must_stop()) {
        save(context.run.last_checkpoint());
        bar.finish();
        return LoopEnd::Stopped;
      }
      const auto batch_started = Clock::now();
      NamedValues values = hooks.train_batch(progress.epoch, progress.next_batch);
      const double seconds = seconds_since(batch_started);
      values.emplace_back("seconds", seconds);
      add_to(progress.epoch_sums, values);
      progress.train_seconds += seconds;
      ++progress.next_batch;
      ++progress.step;
      ++context.steps_taken;
      bar.advance();
      bar.set_status(status_line(progress.epoch_sums, progress.next_batch));
      if (seconds_since(last_save) >= schedule.checkpoint_every_s) {
        save(context.run.last_checkpoint());
        last_save = Clock::now();
      }
    }

    // The epoch is done: its row of metrics, validation when due, checkpoints.
    const std::int64_t finished = progress.epoch + 1;
    MetricsRow row{hooks.stage, finished, progress.step, progress.train_seconds, {}};
    const std::int64_t batches = progress.next_batch;
    for (const auto& [name, sum] : progress.epoch_sums)
      if (name != "frames" && name != "seconds") row.values.emplace_back("train_" + name, sum / batches);
    const double epoch_seconds = value_of(progress.epoch_sums, "seconds");
    if (epoch_seconds > 0) row.values.emplace_back("frames_per_s", value_of(progress.epoch_sums, "frames") / epoch_seconds);

    const bool last_of_stage = finished == hooks.end_epoch;
    const bool due = schedule.validate_every > 0 && finished % schedule.validate_every == 0;
    bool best = false;
    if ((due || last_of_stage) && hooks.validate) {
      const auto validation_started = Clock::now();
      context.model->eval();
      const NamedValues metrics = hooks.validate();
      context.model->train();
      progress.train_seconds += seconds_since(validation_started);
      row.seconds = progress.train_seconds;
      row.values.insert(row.values.end(), metrics.begin(), metrics.end());
      // The first metric picks the best. A run resumed with another first metric (fine-tuning
      // given an alignment model only now scores the whole pipeline) starts its best afresh:
      // scores of different metrics do not compare.
      if (!metrics.empty()) {
        const auto& [metric, score] = metrics.front();
        const bool other_metric = !progress.best_metric.empty() && metric != progress.best_metric;
        if (other_metric || score < progress.best_score) {
          progress.best_metric = metric;
          progress.best_score = score;
          progress.best_epoch = finished;
          best = true;
        }
      }
    }
    progress.epoch = finished;
    progress.next_batch = 0;
    progress.epoch_sums.clear();
    log.append(row);
    if (best) save(context.run.best_checkpoint());
    // Without validation there is no best: the model file follows the latest epoch.
    if ((best || !hooks.validate) && context.save_model) context.save_model();
    save(context.run.last_checkpoint());
    last_save = Clock::now();
  }
  bar.finish();
  return LoopEnd::Finished;
}

}  // namespace dancepro::train
