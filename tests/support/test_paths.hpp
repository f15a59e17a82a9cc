// Where the tests find data and put their outputs.
#pragma once

#include <filesystem>
#include <string>

namespace dancepro::test {

// The checkout's root (configs/, data/).
std::filesystem::path source_dir();
// ../shared beside the checkout (read-only).
std::filesystem::path shared_dir();
// The full AIST++ export (build/data/aistpp-full); may not exist.
std::filesystem::path full_data_dir();
bool have_full_data();
// A fresh, empty folder under build/test-output/ for one test.
std::filesystem::path output_dir(const std::string& name);
// build/bin/<tool>
std::filesystem::path tool_path(const std::string& tool);

// A path in single quotes, for a shell command line (the test paths hold no quote).
std::string quoted(const std::filesystem::path& path);

// Runs a shell command, returns its exit code; stdout+stderr go to `output` when given.
int run_command(const std::string& command, std::string* output = nullptr);

}  // namespace dancepro::test

// Skips the current test with a clear message when the full data set is absent.
#define DANCEPRO_REQUIRE_FULL_DATA()                                                   \
  do {                                                                                 \
    if (!::dancepro::test::have_full_data())                                           \
      GTEST_SKIP() << "full AIST++ set absent at " << ::dancepro::test::full_data_dir() \
                   << " (README, Data: ../shared/data/aistpp/get-full.sh GIT_DIR build/data/aistpp-full)"; \
  } while (0)
