#include "dancepro/train/epoch_loop.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "dancepro/io/error.hpp"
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

// Values a batch reports that are counts, not losses: summed for the rates, never averaged.
bool is_count(const std::string& name) { return name == "frames" || name == "padded_frames" || name == "seconds"; }

std::string status_line(const NamedValues& sums, std::int64_t batches) {
  std::ostringstream out;
  out.precision(4);
  for (const auto& [name, value] : sums)
    if (!is_count(name)) out << name << ' ' << value / std::max<std::int64_t>(1, batches) << "  ";
  return out.str();
}

// Where a checkpoint stands, for the message of a run that diverges.
struct Saved {
  bool exists = false;
  std::int64_t epoch = 0, next_batch = 0, step = 0;
};

Saved saved_at(const TrainingProgress& p) { return {true, p.epoch, p.next_batch, p.step}; }

[[noreturn]] void diverged(const std::string& stage, const std::string& name, double value,
                           const TrainingProgress& at, const Saved& saved, const RunDirectory& run) {
  std::ostringstream out;
  out << "training diverged: the " << stage << " loss '" << name << "' is " << value << " at step " << at.step + 1
      << " (epoch " << at.epoch + 1 << ", batch " << at.next_batch + 1 << "); the run stopped there. ";
  if (saved.exists)
    out << run.last_checkpoint().string() << " keeps the last good state (after step " << saved.step << ": "
        << saved.epoch << " epochs and " << saved.next_batch << " batches done): continue with --resume "
        << run.root.string() << " and a lower optimiser.lr=...";
  else
    out << "No checkpoint was written before it: start it again with --resume " << run.root.string()
        << " and a lower optimiser.lr=...";
  throw Error(out.str());
}

}  // namespace

LoopEnd run_epochs(const StageHooks& hooks, LoopContext& context, TrainingProgress& progress,
                   MetricsLog& log) {
  const ScheduleConfig& schedule = context.schedule;
  Communicator* const group = context.communicator;
  const bool leader = group == nullptr || group->leader();
  const auto save = [&](const std::filesystem::path& path) {
    if (!leader) return;
    save_checkpoint(path, *context.model, *context.optimizer, progress, context.config_yaml,
                    context.generators);
  };
  // `last` is written as a pending checkpoint first and becomes last.ckpt once the next step's
  // loss — the loss of exactly the state it holds — came out finite (or the stage ends), so that
  // a run that diverges keeps a last.ckpt it can resume from with a lower learning rate: the
  // state of the first non-finite loss never replaces it (issue 16, defect 7). A kill between
  // the two loses at most that one step's promotion (the older last.ckpt resumes exactly too).
  const std::filesystem::path pending = context.run.pending_checkpoint();
  if (leader) std::filesystem::remove(pending);  // a kill's leftover: its state was never checked
  Saved saved, pending_at;
  if (std::filesystem::exists(context.run.last_checkpoint())) saved = saved_at(progress);
  const auto save_last = [&] {
    save(pending);
    pending_at = saved_at(progress);
  };
  const auto promote = [&] {
    if (!pending_at.exists) return;
    if (leader) std::filesystem::rename(pending, context.run.last_checkpoint());
    saved = pending_at;
    pending_at = {};
  };
  const auto must_stop = [&] {
    const bool out_of_time = schedule.time_limit_s > 0 && seconds_since(context.started) >= schedule.time_limit_s;
    const bool stop = out_of_time || (schedule.stop_after_steps > 0 && context.steps_taken >= schedule.stop_after_steps);
    // Every rank stops at the same step, or the others would wait in the next step's sums.
    return group != nullptr && schedule.time_limit_s > 0 ? group->any(stop) : stop;
  };
  // The others wait here while rank 0 validates and writes (so that a checkpoint is whole
  // before any rank goes on).
  const auto wait_for_leader = [&] {
    if (group != nullptr) group->barrier();
  };

  const std::int64_t remaining = std::max<std::int64_t>(
      0, (hooks.end_epoch - progress.epoch) * hooks.batches_per_epoch - progress.next_batch);
  // Only rank 0 shows the bar: the others' would interleave with it on the same terminal.
  std::optional<io::Progress> bar;
  if (leader) bar.emplace(hooks.stage, remaining, "batches");
  const auto finish_bar = [&] {
    if (bar) bar->finish();
  };
  auto last_save = Clock::now();

  while (progress.epoch < hooks.end_epoch) {
    context.model->train();
    while (progress.next_batch < hooks.batches_per_epoch) {
      if (must_stop()) {
        save_last();
        promote();  // the state to resume exactly from
        wait_for_leader();
        finish_bar();
        return LoopEnd::Stopped;
      }
      const auto batch_started = Clock::now();
      NamedValues values = hooks.train_batch(progress.epoch, progress.next_batch);
      // A non-finite loss means the run diverged (e.g. optimiser.lr=1e10): stop at once, with a
      // message, and never let it reach last.ckpt, the metrics or a validation (whose DTW would
      // fail on a NaN affinity). The hooks check the loss before their optimiser step.
      for (const auto& [name, value] : values) {
        if (std::isfinite(value)) continue;
        if (leader) {
          std::filesystem::remove(pending);
          log.truncate(saved.epoch);  // the rows of epochs after the kept state go with it
        }
        diverged(hooks.stage, name, value, progress, saved, context.run);
      }
      promote();
      const double seconds = seconds_since(batch_started);
      values.emplace_back("seconds", seconds);
      add_to(progress.epoch_sums, values);
      progress.train_seconds += seconds;
      ++progress.next_batch;
      ++progress.step;
      ++context.steps_taken;
      if (bar) {
        bar->advance();
        bar->set_status(status_line(progress.epoch_sums, progress.next_batch));
      }
      if (seconds_since(last_save) >= schedule.checkpoint_every_s) {
        save_last();
        last_save = Clock::now();
      }
    }

    // The epoch is done: its row of metrics, validation when due, checkpoints.
    const std::int64_t finished = progress.epoch + 1;
    MetricsRow row{hooks.stage, finished, progress.step, progress.train_seconds, {}};
    const std::int64_t batches = progress.next_batch;
    for (const auto& [name, sum] : progress.epoch_sums)
      if (!is_count(name)) row.values.emplace_back("train_" + name, sum / batches);
    const double epoch_seconds = value_of(progress.epoch_sums, "seconds");
    if (epoch_seconds > 0) {
      row.values.emplace_back("frames_per_s", value_of(progress.epoch_sums, "frames") / epoch_seconds);
      // What the networks computed, padding included: the padded layout's rate.
      if (const double padded = value_of(progress.epoch_sums, "padded_frames"); padded > 0)
        row.values.emplace_back("padded_frames_per_s", padded / epoch_seconds);
    }

    const bool last_of_stage = finished == hooks.end_epoch;
    const bool due = schedule.validate_every > 0 && finished % schedule.validate_every == 0;
    bool best = false;
    if ((due || last_of_stage) && hooks.validate && leader) {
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
    if (leader) {
      log.append(row);
      if (best) save(context.run.best_checkpoint());
      // Without validation there is no best: the model file follows the latest epoch.
      if ((best || !hooks.validate) && context.save_model) context.save_model();
    }
    save_last();
    wait_for_leader();
    last_save = Clock::now();
  }
  promote();  // the end of the stage: nothing follows to check it by
  finish_bar();
  return LoopEnd::Finished;
}

}  // namespace dancepro::train
