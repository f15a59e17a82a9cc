#include "dancepro/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::io {
namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::size_t entries(const std::filesystem::path& dir) {
  return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir), {}));
}

TEST(AtomicFile, TargetAppearsOnlyOnCommit) {
  const auto dir = test::output_dir("atomic");
  const auto target = dir / "out.txt";
  {
    AtomicFile file(target);
    file.stream() << "hello";
    EXPECT_FALSE(std::filesystem::exists(target));
    file.commit();
  }
  EXPECT_EQ(read_all(target), "hello");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, AbandonedFileLeavesNothingAndKeepsTheOldTarget) {
  const auto dir = test::output_dir("atomic");
  const auto target = dir / "out.txt";
  write_file_atomically(target, "old");
  try {
    AtomicFile file(target);
    file.stream() << "half-written";
    throw std::runtime_error("interrupted");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_all(target), "old");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, ASymbolicLinkIsWrittenThroughAndStays) {
  // Issue 16, defect 1: an --out that is a link used to be replaced by a plain file.
  const auto dir = test::output_dir("atomic");
  write_file_atomically(dir / "real.txt", "old");
  std::filesystem::create_symlink("real.txt", dir / "link.txt");
  write_file_atomically(dir / "link.txt", "new");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.txt"));
  EXPECT_EQ(std::filesystem::read_symlink(dir / "link.txt"), "real.txt");
  EXPECT_EQ(read_all(dir / "real.txt"), "new");
  EXPECT_EQ(entries(dir), 2u);
}

TEST(AtomicFile, ADanglingLinkCreatesItsTarget) {
  const auto dir = test::output_dir("atomic");
  std::filesystem::create_directories(dir / "sub");
  std::filesystem::create_symlink("sub/made.txt", dir / "link.txt");
  write_file_atomically(dir / "link.txt", "made");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.txt"));
  EXPECT_EQ(read_all(dir / "sub/made.txt"), "made");
}

TEST(AtomicFile, AFifoIsWrittenThroughNotReplaced) {
  // A named pipe gets the bytes in order, and stays a pipe (a rename would have put a plain file
  // in its place). The reader is `cat` under `timeout`, so that a writer that never opens the
  // pipe fails the test instead of hanging it.
  const auto dir = test::output_dir("atomic");
  const auto fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread reader([&] {
    test::run_command("timeout 20 cat '" + fifo.string() + "' > '" + (dir / "received").string() + "'");
  });
  write_file_atomically(fifo, "through the pipe");
  reader.join();
  struct stat info {};
  ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  EXPECT_EQ(read_all(dir / "received"), "through the pipe");
}

TEST(AtomicFile, ACharacterDeviceIsWrittenThroughNotReplaced) {
  // As root, renaming over /dev/null (or /dev/full) replaced the device node with a plain file.
  write_file_atomically("/dev/null", "discarded");
  struct stat info {};
  ASSERT_EQ(::lstat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
}

TEST(AtomicFile, AWriteErrorOnADeviceIsReported) {
  // /dev/full fails every write with ENOSPC: the error reaches the caller, the node stays.
  try {
    write_file_atomically("/dev/full", std::string(1 << 16, 'x'));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "/dev/full");
    EXPECT_NE(e.message().find("write failed"), std::string::npos) << e.what();
  }
  struct stat info {};
  ASSERT_EQ(::lstat("/dev/full", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
}

TEST(AtomicFile, AFolderIsRefusedAsATarget) {
  const auto dir = test::output_dir("atomic");
  std::filesystem::create_directories(dir / "folder");
  try {
    write_file_atomically(dir / "folder", "x");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("is a folder"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::filesystem::is_directory(dir / "folder"));
}

TEST(AtomicFile, AReplacedFileKeepsItsPermissions) {
  const auto dir = test::output_dir("atomic");
  write_file_atomically(dir / "script.sh", "old");
  std::filesystem::permissions(dir / "script.sh", std::filesystem::perms(0750));
  write_file_atomically(dir / "script.sh", "new");
  EXPECT_EQ(std::filesystem::status(dir / "script.sh").permissions(), std::filesystem::perms(0750));
}

TEST(AtomicFile, FinishedFilesAppearOnlyOnCommit) {
  const auto dir = test::output_dir("atomic");
  AtomicFile first(dir / "a.txt");
  AtomicFile second(dir / "b.txt");
  first.stream() << "a";
  second.stream() << "b";
  first.finish();
  second.finish();
  EXPECT_FALSE(std::filesystem::exists(dir / "a.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "b.txt"));
  first.commit();
  second.commit();
  EXPECT_EQ(read_all(dir / "a.txt"), "a");
  EXPECT_EQ(read_all(dir / "b.txt"), "b");
  EXPECT_EQ(entries(dir), 2u);
}

// The temporaries of `target` in its folder.
std::vector<std::string> temporaries_of(const std::filesystem::path& target) {
  std::vector<std::string> names;
  const std::string prefix = "." + target.filename().string() + ".tmp-";
  for (const auto& entry : std::filesystem::directory_iterator(target.parent_path()))
    if (entry.path().filename().string().starts_with(prefix)) names.push_back(entry.path().filename());
  return names;
}

TEST(AtomicFile, TheNextWriterRemovesTheTemporaryOfAKilledOne) {
  // Issue 16, defect 1: a 16.9 MB .last.ckpt.tmp-… stayed after kill -9 and a resume. A child
  // writes half a file and is killed with SIGKILL (no handler runs); the next writer of the same
  // target removes what it left.
  const auto dir = test::output_dir("atomic");
  const auto target = dir / "last.ckpt";
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    AtomicFile file(target);
    file.stream() << std::string(1 << 20, 'x');
    file.stream().flush();
    const char byte = 1;
    [[maybe_unused]] const auto wrote = ::write(ready[1], &byte, 1);
    ::pause();  // killed here, mid-write
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(ready[0]);
  ::close(ready[1]);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(temporaries_of(target).size(), 1u);

  write_file_atomically(target, "resumed");
  EXPECT_TRUE(temporaries_of(target).empty());
  EXPECT_EQ(read_all(target), "resumed");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, TemporariesOfLiveProcessesAndOtherTargetsStay) {
  // pid 1 is always alive; another target's temporary is not this writer's to remove, even when
  // its process is gone (pid 2^22 + 1 is above Linux's largest pid).
  const auto dir = test::output_dir("atomic");
  std::ofstream(dir / ".out.txt.tmp-1-123") << "someone else's";
  std::ofstream(dir / ".other.txt.tmp-4194305-1") << "another target's";
  write_file_atomically(dir / "out.txt", "mine");
  EXPECT_TRUE(std::filesystem::exists(dir / ".out.txt.tmp-1-123"));
  EXPECT_TRUE(std::filesystem::exists(dir / ".other.txt.tmp-4194305-1"));
}

TEST(AtomicFile, MissingDirectoryIsAnErrorNamingTheTarget) {
  try {
    AtomicFile file("/nonexistent-dir/out.txt");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "/nonexistent-dir/out.txt");
  }
}

}  // namespace
}  // namespace dancepro::io
