// Progress of long work on stderr: a redrawn bar with rate and ETA on a terminal, and plain
// lines (at most one every few seconds, plus the last) when stderr is a file or a pipe.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace dancepro::io {

class Progress {
 public:
  // `total` units of work (items, steps, frames); `unit` names them in the rate ("dances").
  Progress(std::string label, std::int64_t total, std::string unit = "items",
           std::FILE* out = stderr);
  ~Progress();  // finishes the line if finish() was not called

  void advance(std::int64_t n = 1);
  void set(std::int64_t done);
  // Extra text after the bar (e.g. "loss 0.123").
  void set_status(std::string status);
  void finish();

  // Whether `out` is a terminal (decides the bar vs plain lines).
  static bool is_terminal(std::FILE* out);

 private:
  void draw(bool final);

  std::string label_, unit_, status_;
  std::int64_t total_, done_ = 0;
  std::FILE* out_;
  bool terminal_, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

// "1h02m", "3m05s", "12.3s"
std::string format_duration(double seconds);

}  // namespace dancepro::io
