#include "support/test_paths.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>

namespace dancepro::test {

std::filesystem::path source_dir() { return DANCEPRO_SOURCE_DIR; }

std::filesystem::path shared_dir() { return DANCEPRO_SHARED_DIR; }

std::filesystem::path full_data_dir() { return DANCEPRO_FULL_DATA_DIR; }

bool have_full_data() { return std::filesystem::exists(full_data_dir() / ".complete"); }

std::filesystem::path output_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string leaf = name;
  if (info) leaf = std::string(info->test_suite_name()) + "." + info->name() + "." + name;
  const auto dir = std::filesystem::path(DANCEPRO_TEST_OUTPUT_DIR) / leaf;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path tool_path(const std::string& tool) {
  return std::filesystem::path(DANCEPRO_BIN_DIR) / tool;
}

// Built by appending: GCC 12's -Wrestrict misfires on "'" + std::string (GCC bug 105329).
std::string quoted(const std::filesystem::path& path) {
  std::string text(1, '\'');
  text += path.string();
  text += '\'';
  return text;
}

int run_command(const std::string& command, std::string* output) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buffer{};
  std::string text;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) text.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  if (output) *output = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace dancepro::test
