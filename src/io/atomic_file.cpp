#include "dancepro/io/atomic_file.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>
#include <mutex>
#include <random>

#include "dancepro/io/error.hpp"

namespace dancepro::io {
namespace {

// A fixed table of C strings, because a signal handler may only call async-signal-safe
// functions (unlink) and read memory that no allocation moves.
constexpr int kSlots = 256;
constexpr std::size_t kPathMax = 4096;
std::array<std::array<char, kPathMax>, kSlots> g_paths{};
std::array<std::atomic<bool>, kSlots> g_used{};
std::mutex g_slot_mutex;

void on_signal(int signo) {
  for (int i = 0; i < kSlots; ++i)
    if (g_used[i].load(std::memory_order_acquire)) ::unlink(g_paths[i].data());
  std::signal(signo, SIG_DFL);
  std::raise(signo);
}

int claim_slot(const std::filesystem::path& path) {
  const std::string text = path.string();
  if (text.size() >= kPathMax) return -1;
  std::lock_guard lock(g_slot_mutex);
  for (int i = 0; i < kSlots; ++i) {
    if (!g_used[i].load(std::memory_order_relaxed)) {
      std::memcpy(g_paths[i].data(), text.c_str(), text.size() + 1);
      g_used[i].store(true, std::memory_order_release);
      return i;
    }
  }
  return -1;  // more than kSlots files open at once: still atomic, just not signal-safe
}

void release_slot(int slot) {
  if (slot >= 0) g_used[slot].store(false, std::memory_order_release);
}

std::filesystem::path temporary_for(const std::filesystem::path& target) {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  const auto name = "." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                    "-" + std::to_string(rng() % 1000000000);
  return target.parent_path() / name;
}

}  // namespace

void install_interrupt_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
  });
}

AtomicFile::AtomicFile(std::filesystem::path target, bool binary)
    : target_(std::move(target)), temporary_(temporary_for(target_)) {
  install_interrupt_cleanup();
  slot_ = claim_slot(temporary_);
  stream_.open(temporary_, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
  if (!stream_) {
    release_slot(slot_);
    slot_ = -1;
    throw Error(target_.string(), std::string("cannot create output file: ") +
                                      std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  stream_.close();
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
  release_slot(slot_);
}

void AtomicFile::commit() {
  stream_.flush();
  const bool ok = static_cast<bool>(stream_);
  stream_.close();
  if (!ok || stream_.fail())
    throw Error(target_.string(), "write failed (disk full?)");
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) throw Error(target_.string(), "cannot move output into place: " + ec.message());
  committed_ = true;
  release_slot(slot_);
}

void write_file_atomically(const std::filesystem::path& target, std::string_view bytes) {
  AtomicFile file(target);
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

}  // namespace dancepro::io
