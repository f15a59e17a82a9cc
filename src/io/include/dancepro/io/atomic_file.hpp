// Output files that are either complete or absent.
//
// Every tool writes through AtomicFile. For a regular file (or a new one) the bytes go to a
// temporary `.NAME.tmp-PID-N` beside the target (same folder, so the rename is atomic); commit()
// flushes it, fsyncs it, renames it over the target and fsyncs the folder, so that after a crash
// or power loss the target is the old file or the whole new one. A temporary that is never
// committed is removed — on an exception (the destructor), and on SIGINT/SIGTERM (a handler
// unlinks every pending temporary, then re-raises the signal). A temporary that survives its
// process (SIGKILL, power loss) is removed by the next writer of the same target: the name
// carries the writer's pid, and a temporary whose process is gone (kill(pid, 0) fails with
// ESRCH) is stale. Each process looks at a folder once, when it first writes there.
//
// Targets that are not regular files:
//   - a symbolic link is followed (to its final target, even one that does not exist yet): the
//     file it points to is replaced, the link stays;
//   - a character device or a FIFO (/dev/null, /dev/stdout, a named pipe) is written through,
//     without a temporary or a rename: there is no file to replace, and renaming over a device
//     node (which root may do) would destroy it. Such a write is not atomic; a write error
//     (/dev/full: no space left) is still reported by commit();
//   - a folder, a block device or a socket is refused with an Error.
#pragma once

#include <filesystem>
#include <fstream>
#include <string_view>

namespace dancepro::io {

class AtomicFile {
 public:
  // Creates the temporary (or opens the device or FIFO; opening a FIFO waits for a reader, as a
  // shell redirection does); throws dancepro::Error("TARGET: …") if it cannot (a missing or
  // read-only folder, a target that is a folder, …).
  explicit AtomicFile(std::filesystem::path target, bool binary = true);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return stream_; }
  // The target as given (a symbolic link stays named as such).
  const std::filesystem::path& target() const { return target_; }

  // Flushes, closes and fsyncs the temporary without moving it into place; throws
  // dancepro::Error on any write failure. commit() calls it; call it on several files first to
  // move them into place only once all are written (augment's .bvh and .gt_index.npy pairs).
  void finish();
  // finish() if not done, then renames over the target and fsyncs the folder; throws
  // dancepro::Error on any failure (then the target is untouched and the temporary removed).
  void commit();

 private:
  std::filesystem::path target_;       // as given
  std::filesystem::path destination_;  // target_ with symbolic links followed
  std::filesystem::path temporary_;    // empty when writing through (a device or a FIFO)
  std::ofstream stream_;
  int slot_ = -1;  // index in the signal handler's table of pending temporaries
  bool finished_ = false;
  bool committed_ = false;
};

void write_file_atomically(const std::filesystem::path& target, std::string_view bytes);

// Installs the SIGINT/SIGTERM handler that removes pending temporaries (idempotent; AtomicFile
// calls it itself, tools may call it early).
void install_interrupt_cleanup();

}  // namespace dancepro::io
