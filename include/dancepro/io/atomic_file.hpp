// Output files that are either complete or absent.
//
// Every tool writes through AtomicFile: the bytes go to a temporary file beside the target
// (same directory, so the final rename is atomic), which replaces the target only on commit().
// A temporary that is never committed is removed — on an exception (the destructor), and on
// SIGINT/SIGTERM (a handler unlinks every pending temporary, then re-raises the signal).
#pragma once

#include <filesystem>
#include <fstream>
#include <string_view>

namespace dancepro::io {

class AtomicFile {
 public:
  // Creates the temporary; throws dancepro::Error("TARGET: …") if it cannot be created
  // (e.g. the directory is missing or read-only).
  explicit AtomicFile(std::filesystem::path target, bool binary = true);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return stream_; }
  const std::filesystem::path& target() const { return target_; }

  // Flushes, closes and renames over the target; throws dancepro::Error on any write failure.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream stream_;
  int slot_ = -1;  // index in the signal handler's table of pending temporaries
  bool committed_ = false;
};

void write_file_atomically(const std::filesystem::path& target, std::string_view bytes);

// Installs the SIGINT/SIGTERM handler that removes pending temporaries (idempotent; AtomicFile
// calls it itself, tools may call it early).
void install_interrupt_cleanup();

}  // namespace dancepro::io
