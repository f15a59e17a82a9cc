// The command line the two training tools share (train-align.cpp, train-enhance.cpp); it lives
// beside them so that CLI11 stays out of the libraries' public headers:
//   TOOL --config FILE.yaml --run-dir DIR [key=value ...]   a new run
//   TOOL --resume DIR [key=value ...]                        continue it exactly where it stopped
//   TOOL --dump-config                                       the commented reference config
//   TOOL --nproc N (--config … | --resume …)                 N data-parallel ranks on this host
// --device and --threads are short for the training.device and training.threads overrides.
// Started with the torchrun environment (WORLD_SIZE, RANK, …; distributed.hpp) the process is
// one rank of a data-parallel run.
// Exit status: 0 when the schedule is done, kExitStopped when a time or step limit stopped the
// run cleanly (resume it), 2 for bad input (io::run_tool).
#pragma once

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "dancepro/io/config.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/tool.hpp"
#include "dancepro/nn/device.hpp"
#include "dancepro/train/distributed.hpp"
#include "dancepro/train/epoch_loop.hpp"
#include "dancepro/train/process_launcher.hpp"
#include "dancepro/train/run_directory.hpp"
#include "dancepro/train/training_config.hpp"

namespace dancepro::train {

inline constexpr int kExitStopped = 75;  // sysexits' EX_TEMPFAIL: try again (--resume)

// Throws dancepro::Error when `resume_dir` holds the other training tool's run.
inline void check_run_kind(const std::string& resume_dir, const std::string& kind) {
  const RunDirectory run{resume_dir};
  if (!std::filesystem::is_regular_file(run.config())) return;  // start_run says what is missing
  const std::string found = training_kind_of_run_config(run.config());
  if (found.empty() || found == kind) return;
  throw Error(resume_dir, "is a train-" + found + " run, not a train-" + kind + " one (its config.yaml has the " +
                              (found == "align" ? "alignment" : "enhancement") + " network's keys): continue it with train-" +
                              found + " --resume " + resume_dir);
}

// `kind` is the tool's stage ("align" or "enhance"): --resume of the other tool's run names the
// mismatch instead of failing on the first key its config does not know.
template <class Config>
int run_training_tool(int argc, char** argv, const std::string& kind, const std::string& description,
                      io::ConfigSchema (*schema_of)(Config&), void (*check)(const Config&),
                      LoopEnd (*train)(const Config&, const std::string&, const RunDirectory&, bool, Communicator*)) {
  CLI::App app{description + "\nA run directory keeps config.yaml, metrics.csv, last/best checkpoints and "
                             "model.safetensors; exit " + std::to_string(kExitStopped) +
               " means stopped by training.time_limit_s or stop_after_steps: continue with --resume."};
  std::string config_file, run_dir, resume_dir, device;
  int threads = -1, nproc = 0;
  std::vector<std::string> overrides;
  bool dump = false;
  app.add_option("--config", config_file, "YAML config (keys left out keep the authors' defaults)");
  app.add_option("--run-dir", run_dir, "folder for a new run");
  app.add_option("--resume", resume_dir, "continue the run in this folder exactly where it stopped");
  app.add_flag("--dump-config", dump, "print the commented reference config and exit");
  app.add_option("--device", device, "cpu, cuda or cuda:N (training.device)");
  app.add_option("--threads", threads, "LibTorch CPU threads, 0: all cores (training.threads)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--nproc", nproc,
                 "start N data-parallel ranks on this host (Gloo on the CPU, NCCL on CUDA: cuda:0 … cuda:N-1); "
                 "torchrun's environment (WORLD_SIZE, RANK, MASTER_ADDR, …) works too")
      ->check(CLI::PositiveNumber);
  app.add_option("overrides", overrides, "key=value overrides, e.g. training.epochs=10 training.device=cuda");
  return io::run_tool(app, argc, argv, [&] {
    Config config;
    const io::ConfigSchema schema = schema_of(config);
    if (dump) {
      std::cout << io::dump_config(schema);
      return 0;
    }
    if (!resume_dir.empty()) check_run_kind(resume_dir, kind);
    if (!device.empty()) overrides.push_back("training.device=" + device);
    if (threads >= 0) overrides.push_back("training.threads=" + std::to_string(threads));
    const DistributedEnv env = distributed_env_from_environment();
    if (nproc > 0 && env.launched)
      throw Error("--nproc: this process is already rank " + std::to_string(env.rank) + " of " +
                  std::to_string(env.world_size) + " (WORLD_SIZE is set): leave the launching to one of them");
    const RunStart start = start_run(schema, config_file, run_dir, resume_dir, overrides, [&] { check(config); });
    // The launcher checks the command first, so that a bad one says so once, not once per rank.
    if (nproc > 0) return launch_local_ranks(nproc, arguments_without_nproc(argc, argv), kExitStopped);
    std::unique_ptr<Communicator> group;
    // Every rank has checked the run directory (start_run) before joining: rank 0 creates it only
    // after the rendezvous, so no rank sees it half made.
    if (env.launched)
      group = std::make_unique<Communicator>(
          env, nn::parse_device(rank_device(config.training.device, env)),
          std::chrono::milliseconds(static_cast<std::int64_t>(config.training.dist_timeout_s * 1000)));
    return train(config, start.config_yaml, start.run, start.resume, group.get()) == LoopEnd::Finished ? 0
                                                                                                         : kExitStopped;
  });
}

}  // namespace dancepro::train
