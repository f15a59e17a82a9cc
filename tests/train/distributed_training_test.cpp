// Data-parallel training as a user starts it (issue 18): train-align / train-enhance with
// --nproc N or the torchrun environment, Gloo on 127.0.0.1, on tiny runs (tiny_runs.hpp).
// 2 ranks × half a batch train the weights of 1 rank × the whole batch; world size 1 through
// c10d is the plain run bit for bit; a rank that dies makes the others fail with a clear error
// instead of hanging; a 2-rank checkpoint resumes with 1 rank.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "dancepro/nn/safetensors.hpp"
#include "dancepro/train/process_launcher.hpp"
#include "dancepro/train/training_config.hpp"
#include "support/test_paths.hpp"
#include "tiny_runs.hpp"

namespace dancepro::train {
namespace {

using test::quoted;

struct ToolRun {
  int status = 0;
  std::string output;
};

// `tool` with `arguments`; the ranks of --nproc write to the same output.
ToolRun run_tool(const std::string& tool, const std::string& arguments) {
  ToolRun r;
  r.status = test::run_command(quoted(test::tool_path(tool)) + " " + arguments, &r.output);
  return r;
}

// Five pairs of different lengths (one copy each), batches of 3: every epoch has a batch of 3
// (2 + 1 pairs on 2 ranks) and one of 2 (1 + 1); seven pairs give a batch of 1, where rank 1's
// slice is empty. The bucketed layout pads each batch to its longest pair: the slices are
// padded to the global batch's length, as the single-process batch is.
constexpr int kPairsPerBatch = 3;

// A tiny run's config (tiny_runs.hpp) as a file in `dir` (what --config reads), with Adam's
// ε = 1 (see below), no dropout (tiny_runs.hpp: the ranks' dropout masks are their own) and a
// 30 s collective timeout.
template <class Config>
std::filesystem::path parallel_config(const std::filesystem::path& dir, Config c, io::ConfigSchema (*schema_of)(Config&)) {
  c.training.batch_size = kPairsPerBatch;
  c.optimiser.eps = 1.0;
  c.training.dist_timeout_s = 30;
  return tiny::write_config(dir, schema_of(c));
}

std::filesystem::path parallel_align_config(const std::filesystem::path& dir, const std::vector<int>& lengths, int epochs) {
  return parallel_config(dir, tiny::align_config(tiny::write_cache(dir, lengths, 1, 41), epochs), &align_training_schema);
}

std::filesystem::path parallel_enhance_config(const std::filesystem::path& dir, const std::vector<int>& lengths, int epochs) {
  return parallel_config(dir, tiny::enhance_config(tiny::write_cache(dir, lengths, 1, 43), epochs),
                         &enhance_training_schema);
}

const std::vector<int> kFivePairs = {128, 96, 112, 80, 120};
const std::vector<int> kSevenPairs = {128, 96, 112, 80, 120, 104, 88};

// One training command: `run`'s folder, --nproc (0: the plain process) and key=value overrides.
struct Training {
  std::filesystem::path run;
  int nproc = 0;
  std::string overrides;
};

// Runs `trainings` of `tool` with `config` at the same time (each is mostly LibTorch's start-up,
// a second or two: together they keep the suite fast) and returns their outputs; each must exit
// with `expected` (0: finished). A 120 s limit makes a hang fail the test.
std::vector<std::string> train_together(const std::string& tool, const std::filesystem::path& config,
                                        const std::vector<Training>& trainings, int expected = 0) {
  std::ostringstream script;
  for (std::size_t i = 0; i < trainings.size(); ++i) {
    const Training& t = trainings[i];
    script << quoted(test::tool_path(tool)) << " --config " << quoted(config) << " --run-dir " << quoted(t.run)
           << (t.nproc > 0 ? " --nproc " + std::to_string(t.nproc) : "") << " " << t.overrides << " > "
           << quoted(t.run.string() + ".log") << " 2>&1 & pid" << i << "=$!\n";
  }
  for (std::size_t i = 0; i < trainings.size(); ++i) script << "wait $pid" << i << "; echo \"status " << i << " $?\"\n";
  const auto path = config.parent_path() / "train_together.sh";
  std::ofstream(path) << script.str();
  std::string statuses;
  test::run_command("timeout 120 bash " + quoted(path), &statuses);
  std::vector<std::string> outputs;
  for (std::size_t i = 0; i < trainings.size(); ++i) {
    std::ifstream in(trainings[i].run.string() + ".log");
    std::ostringstream text;
    text << in.rdbuf();
    outputs.push_back(text.str());
    EXPECT_NE(statuses.find("status " + std::to_string(i) + " " + std::to_string(expected) + "\n"), std::string::npos)
        << trainings[i].run << ":\n" << statuses << outputs.back();
  }
  return outputs;
}

nn::TensorFile model_weights(const std::filesystem::path& run) { return nn::read_tensor_file(run / "model.safetensors"); }

// The weights the runs start from (training.seed's init) are those of the config trained one
// epoch at lr 1e-30, which moves no weight by as much as float32 resolves.
constexpr const char* kNoMovement = "training.epochs=1 optimiser.lr=1e-30";

// How far `run`'s weights lie from `reference`'s, against the float32 rounding the two
// computations may differ by.
//
// The ranks compute their slices' forward and backward passes as the single process computes
// the same pairs, but in batches of another size (kernels may block the work differently) and
// with each weight's gradient summed in two parts (Gloo adds the ranks' sums): the same terms,
// associated differently. A sum of n terms in another order differs by at most γ_n = n·u/(1 − n·u)
// of the sum of their magnitudes (u = 2⁻²⁴, float32's unit roundoff; Higham, Accuracy and
// Stability of Numerical Algorithms, §4.2); here a weight's gradient sums over the batch's pairs and
// frames (n ≤ 3 × 128) and, through the backward pass, the reductions of each layer (kernel 8 ×
// at most 126 channels, 3 layers and the attention's 2 × 24), n ≈ 3 × 128 + 3 × 8 × 126 + 48 ≈
// 3,500. Adam with ε = 1 moves a weight by lr·m̂/(1 + √v̂), at most lr times the gradient and
// 1-Lipschitz in it (times lr), so the gradients' relative error γ_n carries over to each step's
// movement; the largest gradient of a tensor bounds its terms' magnitudes, and its largest
// movement over the run, M, bounds lr × the gradients over the run: the movements differ by at
// most γ_n·M per run, twice that for two computations each off by γ_n from the exact one. The
// weights themselves are rounded once per step (u × |w| at most each, `steps` steps). The
// weights change the gradients of later steps too, by lr × curvature × the difference — second
// order over the few steps here.
//
// Adam's default ε (1e-8) would make the step lr·sign(g) whatever the gradient's scale, so a
// gradient summed with a wrong weight (averaged by the world size, a slice's mean taken as the
// batch's) would move the weights as much as the right one; with ε = 1 the step follows the
// gradient's size, and such a weight shows as a difference of the order of M.
void expect_same_weights(const nn::TensorFile& run, const nn::TensorFile& reference, const nn::TensorFile& start,
                         int steps, const std::string& what) {
  constexpr double u = std::numeric_limits<float>::epsilon() / 2;  // 2⁻²⁴
  constexpr double n = 3500;
  constexpr double gamma = n * u / (1 - n * u);
  ASSERT_EQ(run.tensors.size(), reference.tensors.size());
  double largest_movement = 0;
  for (std::size_t t = 0; t < run.tensors.size(); ++t) {
    const auto& [name, w] = run.tensors[t];
    ASSERT_EQ(name, reference.tensors[t].first);
    const torch::Tensor w1 = reference.tensors[t].second.to(torch::kFloat64), w2 = w.to(torch::kFloat64);
    const torch::Tensor w0 = start.tensors[t].second.to(torch::kFloat64);
    const double movement = (w1 - w0).abs().max().item<double>();
    const double magnitude = w1.abs().max().item<double>();
    const double tolerance = 2 * gamma * movement + 2 * steps * u * magnitude;
    const double difference = (w2 - w1).abs().max().item<double>();
    EXPECT_LE(difference, tolerance) << what << ": " << name << " moved by up to " << movement;
    largest_movement = std::max(largest_movement, movement);
  }
  // The runs trained: the weights moved by far more than the tolerance allows them to differ.
  EXPECT_GT(largest_movement, 1e-4) << what;
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// metrics.csv without its wall-time columns (seconds, frames per second).
std::vector<std::vector<std::string>> metrics_without_times(const std::filesystem::path& run) {
  std::ifstream in(run / "metrics.csv");
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> timed;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    if (timed.empty())
      for (const auto& name : cells) timed.push_back(name == "seconds" || name.ends_with("_per_s"));
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (i >= timed.size() || !timed[i]) kept.push_back(cells[i]);
    rows.push_back(kept);
  }
  return rows;
}

// One tool on 7 pairs in batches of 3 (6 steps): 2 ranks train the plain run's weights within
// float32 rounding, and world size 1 through c10d (--nproc 1: a Gloo group of one, the
// reducer's buckets, slice weights of exactly 1) computes them bit for bit, with the same log.
void expect_ranks_train_the_plain_runs_weights(const std::string& tool, const std::filesystem::path& dir,
                                               const std::filesystem::path& config) {
  const auto outputs = train_together(tool, config, {{dir / "plain", 0, ""}, {dir / "start", 0, kNoMovement},
                                                     {dir / "two", 2, ""}, {dir / "c10d", 1, ""}});
  EXPECT_NE(outputs[2].find("data-parallel: 2 ranks (gloo); each step's 3 pairs cut into 2 slices of 1 or one more"),
            std::string::npos) << outputs[2];
  EXPECT_NE(outputs[3].find("data-parallel: 1 rank (gloo)"), std::string::npos) << outputs[3];
  expect_same_weights(model_weights(dir / "two"), model_weights(dir / "plain"), model_weights(dir / "start"), 6, tool);
  EXPECT_EQ(file_bytes(dir / "c10d" / "model.safetensors"), file_bytes(dir / "plain" / "model.safetensors")) << tool;
  EXPECT_EQ(metrics_without_times(dir / "c10d"), metrics_without_times(dir / "plain")) << tool;
}

TEST(DistributedTraining, AlignmentRanksTrainThePlainRunsWeights) {
  const auto dir = test::output_dir("distributed_align");
  expect_ranks_train_the_plain_runs_weights("train-align", dir, parallel_align_config(dir, kSevenPairs, 2));
}

TEST(DistributedTraining, EnhancementRanksTrainThePlainRunsWeights) {
  const auto dir = test::output_dir("distributed_enhance");
  expect_ranks_train_the_plain_runs_weights("train-enhance", dir, parallel_enhance_config(dir, kSevenPairs, 2));
}

// Stopped by stop_after_steps on 2 ranks mid-epoch, the run continues on 1: the checkpoint
// holds rank 0's state only, which is all of it (the ranks' weights and Adam states are equal).
TEST(DistributedTraining, ATwoRankCheckpointResumesWithOneRank) {
  const auto dir = test::output_dir("distributed_resume");
  const auto config = parallel_align_config(dir, kFivePairs, 2);  // 2 batches (3, 2) per epoch: 4 steps
  train_together("train-align", config, {{dir / "plain", 0, ""}, {dir / "start", 0, kNoMovement}});
  // Every rank stopped: the launcher says "resume" (75), as one process does.
  train_together("train-align", config, {{dir / "resumed", 2, "training.stop_after_steps=3"}}, 75);
  EXPECT_FALSE(std::filesystem::exists(dir / "resumed" / "model.safetensors"));
  const ToolRun resumed = run_tool("train-align", "--resume " + quoted(dir / "resumed"));
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("at epoch 1, batch 1 (step 3)"), std::string::npos) << resumed.output;
  expect_same_weights(model_weights(dir / "resumed"), model_weights(dir / "plain"), model_weights(dir / "start"), 4, "resumed");
}

// Runs a bash script (in a file: it quotes paths itself) under a 120 s limit, so that a hang
// fails the test instead of the suite.
std::string run_script(const std::filesystem::path& dir, const std::string& script) {
  const auto path = dir / "script.sh";
  std::ofstream(path) << script;
  std::string output;
  test::run_command("timeout 120 bash " + quoted(path), &output);
  return output;
}

// A run long enough to be killed in the middle of: 5,000 epochs of 2 steps.
std::filesystem::path long_run_config(const std::filesystem::path& dir) { return parallel_align_config(dir, kFivePairs, 5000); }

// Rank 1, started by hand with the torchrun environment, is killed while training: rank 0 fails
// with the collective's error instead of waiting for it, well within its timeout.
TEST(DistributedTraining, ARankThatDiesMakesTheOtherFailWithAClearError) {
  const auto dir = test::output_dir("distributed_dead_rank");
  const auto config = long_run_config(dir);
  const auto tool = quoted(test::tool_path("train-align"));
  const std::string args = " --config " + quoted(config) + " --run-dir " + quoted(dir / "run");
  // Training is under way once rank 0 has written its first epoch's row.
  const std::string script =
      "export WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=" + std::to_string(free_local_port()) + "; " +
      "RANK=0 " + tool + args + " > " + quoted(dir / "rank0.log") + " 2>&1 & rank0=$!; " +
      "RANK=1 " + tool + args + " > " + quoted(dir / "rank1.log") + " 2>&1 & rank1=$!; " +
      "for i in $(seq 1200); do [ -s " + quoted(dir / "run" / "metrics.csv") + " ] && break; sleep 0.05; done; " +
      "kill -9 $rank1; start=$EPOCHREALTIME; wait $rank0; echo \"rank0 $? $start $EPOCHREALTIME\"\n";
  const std::string output = run_script(dir, script);
  double start = 0, end = 0;
  int status = -1;
  const auto at = output.find("rank0 ");
  ASSERT_NE(at, std::string::npos) << output;
  std::istringstream(output.substr(at + 6)) >> status >> start >> end;
  const double seconds = end - start;
  const std::string log = file_bytes(dir / "rank0.log");
  EXPECT_EQ(status, 2) << output << log;
  EXPECT_NE(log.find("error: rank 0 of 2: a collective with the other ranks failed"), std::string::npos) << log;
  EXPECT_LT(seconds, 30.0) << "training.dist_timeout_s is 30";
  EXPECT_GE(seconds, 0.0);
}

// With --nproc, the launcher sees a rank die, stops the other and says which one it was.
TEST(DistributedTraining, TheLauncherStopsTheOtherRanksWhenOneDies) {
  const auto dir = test::output_dir("distributed_launcher_dead_rank");
  const auto config = long_run_config(dir);
  const std::string script =
      quoted(test::tool_path("train-align")) + " --nproc 2 --config " + quoted(config) + " --run-dir " +
      quoted(dir / "run") + " > " + quoted(dir / "launcher.log") + " 2>&1 & launcher=$!; " +
      "for i in $(seq 1200); do [ -s " + quoted(dir / "run" / "metrics.csv") + " ] && break; sleep 0.05; done; " +
      "ranks=$(ps -o pid= --ppid $launcher); kill -9 $(echo $ranks | cut -d' ' -f2); wait $launcher; " +
      "echo \"launcher $?\"; sleep 0.2; for r in $ranks; do kill -0 $r 2>/dev/null && echo \"alive $r\"; done; true\n";
  const std::string output = run_script(dir, script);
  const std::string log = file_bytes(dir / "launcher.log");
  EXPECT_NE(output.find("launcher 2"), std::string::npos) << output << log;
  EXPECT_EQ(output.find("alive"), std::string::npos) << output;
  EXPECT_NE(log.find("error: rank 1 of 2 (pid "), std::string::npos) << log;
  EXPECT_NE(log.find("was killed by signal 9"), std::string::npos) << log;
  EXPECT_NE(log.find("stopped the other 1 rank"), std::string::npos) << log;
}

}  // namespace
}  // namespace dancepro::train
