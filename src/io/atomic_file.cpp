#include "dancepro/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::io {
namespace {

namespace fs = std::filesystem;

// A fixed table of C strings, because a signal handler may only call async-signal-safe
// functions (unlink) and read memory that no allocation moves.
constexpr int kSlots = 256;
constexpr std::size_t kPathMax = 4096;
std::array<std::array<char, kPathMax>, kSlots> g_paths{};
std::array<std::atomic<bool>, kSlots> g_used{};
std::mutex g_slot_mutex;
// Every temporary this process has open (guarded by g_slot_mutex), complete even when the signal
// table is full: a temporary named with this process's own pid is stale only if it is not here.
std::set<std::string> g_live;

void on_signal(int signo) {
  for (int i = 0; i < kSlots; ++i)
    if (g_used[i].load(std::memory_order_acquire)) ::unlink(g_paths[i].data());
  std::signal(signo, SIG_DFL);
  std::raise(signo);
}

int claim_slot(const fs::path& path) {
  const std::string text = path.string();
  std::lock_guard lock(g_slot_mutex);
  g_live.insert(text);
  if (text.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    if (!g_used[i].load(std::memory_order_relaxed)) {
      std::memcpy(g_paths[i].data(), text.c_str(), text.size() + 1);
      g_used[i].store(true, std::memory_order_release);
      return i;
    }
  }
  return -1;  // more than kSlots files open at once: still atomic, just not signal-safe
}

void release_slot(int slot, const fs::path& path) {
  if (slot >= 0) g_used[slot].store(false, std::memory_order_release);
  std::lock_guard lock(g_slot_mutex);
  g_live.erase(path.string());
}

std::string temporary_prefix(const fs::path& target) {
  return "." + target.filename().string() + ".tmp-";
}

fs::path temporary_for(const fs::path& target) {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  return target.parent_path() / (temporary_prefix(target) + std::to_string(::getpid()) + "-" +
                                 std::to_string(rng() % 1000000000));
}

// The pid in a temporary's name ".NAME.tmp-PID-N" (the part after `prefix`), or -1 if the rest
// is not "PID-N" in digits.
pid_t owner_of(std::string_view name, std::size_t prefix_size) {
  const std::string_view rest = name.substr(prefix_size);
  const auto dash = rest.find('-');
  if (dash == 0 || dash == std::string_view::npos || dash + 1 == rest.size() || dash > 9) return -1;
  for (std::size_t k = 0; k < rest.size(); ++k)
    if (k != dash && (rest[k] < '0' || rest[k] > '9')) return -1;
  return static_cast<pid_t>(std::stol(std::string(rest.substr(0, dash))));
}

bool is_stale(const fs::path& temporary, pid_t owner) {
  if (owner == ::getpid()) {
    std::lock_guard lock(g_slot_mutex);
    return !g_live.contains(temporary.string());  // ours from an earlier process with this pid
  }
  // ESRCH: no such process. EPERM means it exists under another user: not ours to remove.
  return owner > 0 && ::kill(owner, 0) != 0 && errno == ESRCH;
}

// Stale temporaries per folder, by the target file name they belong to. A folder is listed once
// per process (keyed by device and inode), so that writing thousands of files into one folder
// (augment) does not list it thousands of times.
struct FolderKey {
  dev_t device;
  ino_t inode;
  auto operator<=>(const FolderKey&) const = default;
};
std::mutex g_folder_mutex;
std::map<FolderKey, std::map<std::string, std::vector<fs::path>>> g_stale;

std::map<std::string, std::vector<fs::path>> list_stale(const fs::path& folder) {
  std::map<std::string, std::vector<fs::path>> stale;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() < 2 || name[0] != '.') continue;
    const auto marker = name.rfind(".tmp-");
    if (marker == std::string::npos || marker < 2) continue;
    const std::string target = name.substr(1, marker - 1);
    const pid_t owner = owner_of(name, marker + 5);
    if (owner > 0 && is_stale(it->path(), owner)) stale[target].push_back(it->path());
  }
  return stale;
}

// Removes the temporaries that crashed writers of `target` left behind.
void remove_stale_temporaries(const fs::path& target) {
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0) return;  // the temporary's creation will say why
  std::vector<fs::path> doomed;
  {
    std::lock_guard lock(g_folder_mutex);
    const FolderKey key{info.st_dev, info.st_ino};
    auto listed = g_stale.find(key);
    if (listed == g_stale.end()) listed = g_stale.emplace(key, list_stale(folder)).first;
    const auto mine = listed->second.find(target.filename().string());
    if (mine == listed->second.end()) return;
    doomed = std::move(mine->second);
    listed->second.erase(mine);
  }
  std::error_code ignored;
  for (const fs::path& path : doomed) fs::remove(path, ignored);
}

// `target` with symbolic links followed to the file they finally name (which need not exist):
// the file to replace, so that a link given as --out stays a link.
fs::path follow_links(const fs::path& target) {
  fs::path path = target;
  for (int hops = 0; hops < 40; ++hops) {  // Linux's MAXSYMLINKS
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(path, ec))) return path;
    const fs::path link = fs::read_symlink(path, ec);
    if (ec) throw Error(target.string(), "cannot read the symbolic link: " + ec.message());
    path = link.is_absolute() ? link : path.parent_path() / link;
  }
  throw Error(target.string(), "too many levels of symbolic links");
}

enum class TargetKind { Replace, WriteThrough };

TargetKind kind_of(const fs::path& destination, const fs::path& target, mode_t* mode) {
  struct stat info {};
  if (::stat(destination.c_str(), &info) != 0) return TargetKind::Replace;  // new (or unreachable)
  *mode = info.st_mode & 07777;
  if (S_ISREG(info.st_mode)) return TargetKind::Replace;
  if (S_ISCHR(info.st_mode) || S_ISFIFO(info.st_mode)) return TargetKind::WriteThrough;
  const char* what = S_ISDIR(info.st_mode)   ? "a folder"
                     : S_ISBLK(info.st_mode) ? "a block device"
                     : S_ISSOCK(info.st_mode) ? "a socket"
                                              : "not a regular file";
  throw Error(target.string(), std::string("is ") + what + ", not a file to write");
}

// fsync of a path (a file we have closed, or a folder). Linux syncs the inode through any
// descriptor, so a read-only one serves.
int sync_path(const fs::path& path, int flags) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | flags);
  if (fd < 0) return errno;
  const int result = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  return result;
}

}  // namespace

void install_interrupt_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
  });
}

AtomicFile::AtomicFile(fs::path target, bool binary)
    : target_(std::move(target)), destination_(follow_links(target_)) {
  install_interrupt_cleanup();
  mode_t mode = 0;
  const TargetKind kind = kind_of(destination_, target_, &mode);
  const auto open_mode = binary ? std::ios::binary | std::ios::trunc : std::ios::trunc;
  if (kind == TargetKind::WriteThrough) {
    stream_.open(destination_, open_mode);
    if (!stream_)
      throw Error(target_.string(), std::string("cannot open for writing: ") + std::strerror(errno));
    return;
  }
  remove_stale_temporaries(destination_);
  temporary_ = temporary_for(destination_);
  slot_ = claim_slot(temporary_);
  stream_.open(temporary_, open_mode);
  if (!stream_) {
    const int error = errno;
    release_slot(slot_, temporary_);
    slot_ = -1;
    throw Error(target_.string(), std::string("cannot create output file: ") + std::strerror(error));
  }
  // A replaced file keeps its permissions (a file made read-only stays so).
  if (mode != 0) ::chmod(temporary_.c_str(), mode);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  stream_.close();
  if (temporary_.empty()) return;
  std::error_code ignored;
  fs::remove(temporary_, ignored);
  release_slot(slot_, temporary_);
}

void AtomicFile::finish() {
  if (finished_) return;
  stream_.flush();
  const bool ok = static_cast<bool>(stream_);
  const int write_error = errno;
  stream_.close();
  if (!ok || stream_.fail())
    throw Error(target_.string(), std::string("write failed: ") +
                                      (write_error ? std::strerror(write_error) : "disk full?"));
  // Data on disk before the rename makes it visible: otherwise a power loss can leave the new
  // name pointing at an empty file.
  if (!temporary_.empty()) {
    if (const int error = sync_path(temporary_, 0))
      throw Error(target_.string(), std::string("cannot sync to disk: ") + std::strerror(error));
  }
  finished_ = true;
}

void AtomicFile::commit() {
  finish();
  if (temporary_.empty()) {  // written through: nothing to move
    committed_ = true;
    return;
  }
  std::error_code ec;
  fs::rename(temporary_, destination_, ec);
  if (ec) throw Error(target_.string(), "cannot move output into place: " + ec.message());
  committed_ = true;
  release_slot(slot_, temporary_);
  // The rename is durable once the folder is synced. A failure here cannot be undone and the
  // file is in place, so it is not reported (some file systems do not sync folders at all).
  const fs::path folder = destination_.parent_path().empty() ? fs::path(".") : destination_.parent_path();
  sync_path(folder, O_DIRECTORY);
}

void write_file_atomically(const fs::path& target, std::string_view bytes) {
  AtomicFile file(target);
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

}  // namespace dancepro::io
