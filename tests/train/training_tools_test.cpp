// train-align and train-enhance as a user runs them (issue 16, defects 6, 7, 8 and the train-*
// messages of 11): a start that fails prints one `error:` line, exits 2 and leaves no run
// folder; zero epochs are refused; a diverging run stops at the step with a message and keeps
// its last good checkpoint; --resume of the other tool's run names the mismatch.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "dancepro/train/metrics_log.hpp"
#include "dancepro/train/training_config.hpp"
#include "support/test_paths.hpp"
#include "tiny_runs.hpp"

namespace dancepro::train {
namespace {

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

struct Result {
  int status = 0;
  std::string output;
  std::vector<std::string> lines() const {
    std::vector<std::string> out;
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
};

Result run(const std::string& tool, const std::string& arguments) {
  Result r;
  r.status = test::run_command(quoted(test::tool_path(tool)) + " " + arguments, &r.output);
  return r;
}

// A tiny alignment config (tiny_runs.hpp) as a file in `dir`, with its cache.
std::filesystem::path tiny_align_config(const std::filesystem::path& dir, int epochs) {
  AlignTrainingConfig c = tiny::align_config(tiny::write_cache(dir, 2, 96, 1, 31), epochs);
  return tiny::write_config(dir, align_training_schema(c));
}

std::string bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(TrainingTools, ZeroEpochsIsRefusedWithItsRangeAndNamesNoModel) {
  const auto dir = test::output_dir("tools_zero_epochs");
  const Result r = run("train-align", "--config " + quoted(tiny_align_config(dir, 1)) + " --run-dir " +
                                          quoted(dir / "run") + " training.epochs=0");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output, "error: training.epochs: must be in [1, 1000000], got 0\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "run"));
  const Result big = run("train-align", "--config " + quoted(tiny_align_config(dir, 1)) + " --run-dir " +
                                            quoted(dir / "run") + " training.batch_size=100000");
  EXPECT_EQ(big.output, "error: training.batch_size: must be in [1, 65536], got 100000\n");
}

TEST(TrainingTools, AFailedStartPrintsOneErrorLineAndLeavesNoRunFolder) {
  const auto dir = test::output_dir("tools_failed_start");
  const auto config = tiny_align_config(dir, 1);
  const Result missing = run("train-align", "--config " + quoted(config) + " --run-dir " + quoted(dir / "run") +
                                                " data.val=" + quoted(dir / "absent.safetensors"));
  EXPECT_EQ(missing.status, 2);
  ASSERT_EQ(missing.lines().size(), 1u) << missing.output;  // no banner before it
  EXPECT_EQ(missing.lines()[0].rfind("error: ", 0), 0u) << missing.output;
  EXPECT_NE(missing.output.find("absent.safetensors"), std::string::npos) << missing.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "run"));
  // A second try is a new start, not "already holds a run".
  const Result again = run("train-align", "--config " + quoted(config) + " --run-dir " + quoted(dir / "run") +
                                              " data.val=" + quoted(dir / "absent.safetensors"));
  EXPECT_EQ(again.output, missing.output);

  const Result cuda = run("train-align", "--config " + quoted(config) + " --run-dir " + quoted(dir / "run") + " --device cuda");
  if (cuda.status == 2) {  // no GPU here (the CPU build, or a CUDA build without one)
    ASSERT_EQ(cuda.lines().size(), 1u) << cuda.output;
    EXPECT_NE(cuda.output.find("CUDA is not available"), std::string::npos) << cuda.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "run"));
  }
}

TEST(TrainingTools, ADivergingRunStopsAtTheStepAndKeepsItsLastGoodCheckpoint) {
  const auto dir = test::output_dir("tools_diverging");
  const auto run_dir = dir / "run";
  ASSERT_EQ(run("train-align", "--config " + quoted(tiny_align_config(dir, 1)) + " --run-dir " + quoted(run_dir)).status, 0);
  const std::string good = bytes_of(run_dir / "last.ckpt");
  const Result r = run("train-align", "--resume " + quoted(run_dir) + " training.epochs=4 optimiser.lr=1e10");
  EXPECT_EQ(r.status, 2) << r.output;
  const auto lines = r.lines();
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("error: training diverged: the align loss 'loss' is ", 0), 0u) << r.output;
  // The state of step 2 gave a finite loss, was stepped at lr 1e10 and saved after epoch 2; its
  // own loss (step 3) is NaN, so last.ckpt stays the state after step 1.
  EXPECT_NE(lines.back().find("keeps the last good state (after step 1: 1 epochs and 0 batches done)"), std::string::npos)
      << r.output;
  EXPECT_EQ(bytes_of(run_dir / "last.ckpt"), good);
  MetricsLog log(run_dir / "metrics.csv");
  log.resume(100);
  ASSERT_EQ(log.rows().size(), 1u);  // no epoch of NaN losses was logged
  for (const auto& [name, value] : log.rows()[0].values) EXPECT_TRUE(std::isfinite(value)) << name;
}

TEST(TrainingTools, AResumedRunWithNothingLeftToTrainAndNoModelIsAnError) {
  const auto dir = test::output_dir("tools_nothing_left");
  const auto run_dir = dir / "run";
  // Epochs of one batch (2 pairs, batch 2), validated only after the last (epoch 3): stopped
  // after 2 steps, the run has finished 2 epochs and has no model file.
  const Result stopped = run("train-align", "--config " + quoted(tiny_align_config(dir, 3)) + " --run-dir " +
                                                quoted(run_dir) + " training.batch_size=2 training.stop_after_steps=2");
  ASSERT_EQ(stopped.status, 75) << stopped.output;
  ASSERT_FALSE(std::filesystem::exists(run_dir / "model.safetensors"));
  const Result r = run("train-align", "--resume " + quoted(run_dir) + " training.epochs=1");
  EXPECT_EQ(r.status, 2) << r.output;
  ASSERT_EQ(r.lines().size(), 1u) << r.output;
  EXPECT_NE(r.output.find("nothing to train"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("done:"), std::string::npos) << r.output;
}

TEST(TrainingTools, ResumingTheOtherToolsRunNamesTheMismatch) {
  const auto dir = test::output_dir("tools_other_kind");
  const auto run_dir = dir / "run";
  ASSERT_EQ(run("train-align", "--config " + quoted(tiny_align_config(dir, 1)) + " --run-dir " + quoted(run_dir)).status, 0);
  const Result r = run("train-enhance", "--resume " + quoted(run_dir));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output, "error: " + run_dir.string() + ": is a train-align run, not a train-enhance one (its config.yaml "
                      "has the alignment network's keys): continue it with train-align --resume " + run_dir.string() + "\n");
}

}  // namespace
}  // namespace dancepro::train
