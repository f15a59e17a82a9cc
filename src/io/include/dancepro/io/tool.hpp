// The frame every executable in tools/ runs in, so that all of them fail the same way:
// bad input or arguments print one line `error: …` on stderr and exit 2; an unexpected internal
// failure prints `internal error: …` and exits 1; `--help` and `--version` exit 0.
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace dancepro::io {

inline constexpr int kExitBadInput = 2;

// Parses argv into `app` (CLI11) and runs `body`, whose return value is the exit code. An
// argument `app` does not know is reported before any other parse error (a missing required
// option among them). Messages are printed whole on one line, with control characters and
// bytes that are not UTF-8 written as \xNN (io/utf8.hpp).
int run_tool(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// The worker-thread count a tool should use: `requested` if > 0, else the number of cores.
// LibTorch starts with one thread on these machines, so every tool that uses it passes this
// to at::set_num_threads explicitly.
int resolve_threads(int requested);

}  // namespace dancepro::io
