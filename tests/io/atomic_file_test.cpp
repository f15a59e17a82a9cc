#include "dancepro/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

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
