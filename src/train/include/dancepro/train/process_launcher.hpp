// `--nproc N`: data-parallel training on one host without torchrun. The launcher starts N copies
// of this program with the torchrun environment (RANK = LOCAL_RANK = 0 … N−1, WORLD_SIZE = N,
// MASTER_ADDR = 127.0.0.1, MASTER_PORT = $MASTER_PORT or a free port) and waits for them. When a
// rank dies (a signal) or fails (an exit status other than 0 and the tools' "stopped, resume"
// status), it stops the others — they would wait for the dead one until their collectives time
// out — and says which rank it was.
#pragma once

#include <string>
#include <vector>

namespace dancepro::train {

// Runs `arguments` (argv[0] and the tool's arguments, --nproc taken out) as `nproc` ranks of
// /proc/self/exe. Returns the exit status for the launcher: 0 when every rank finished,
// `stopped_status` when they all stopped at a limit (resume), else 2 after printing
// `error: rank R (pid P) …: stopped the other ranks` to stderr.
int launch_local_ranks(int nproc, const std::vector<std::string>& arguments, int stopped_status);

// argv without `--nproc N` / `--nproc=N`.
std::vector<std::string> arguments_without_nproc(int argc, char** argv);

// A TCP port on 127.0.0.1 that nothing listens on now (the kernel's choice for port 0).
int free_local_port();

}  // namespace dancepro::train
