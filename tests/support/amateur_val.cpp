#include "support/amateur_val.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "support/test_paths.hpp"

namespace dancepro::test {

std::filesystem::path amateur_val_folder() { return shared_dir() / "data" / "amateur_val"; }

// ctest runs every test in its own process, so the archive is unpacked once per build tree, not
// once per test: into a private folder that is then renamed into place (atomic, so parallel
// tests never see half a folder; the loser of a race drops its copy).
std::filesystem::path amateur_val_bvh_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path outputs(DANCEPRO_TEST_OUTPUT_DIR);
    const auto target = outputs / "amateur_val_bvh";
    if (std::filesystem::exists(target)) return target;
    const auto staging = outputs / ("amateur_val_bvh.tmp" + std::to_string(::getpid()));
    std::filesystem::remove_all(staging);
    std::filesystem::create_directories(staging);
    std::string output;
    const int status = run_command(
        "tar -xJf '" + (amateur_val_folder() / "bvh.tar.xz").string() + "' -C '" + staging.string() + "'", &output);
    EXPECT_EQ(status, 0) << output;
    std::error_code ec;
    if (status == 0) std::filesystem::rename(staging, target, ec);
    if (status != 0 || ec) std::filesystem::remove_all(staging);
    return target;
  }();
  return dir;
}

const nlohmann::json& amateur_val_reference() {
  static const nlohmann::json metrics = nlohmann::json::parse(std::ifstream(amateur_val_folder() / "metrics.json"));
  return metrics;
}

}  // namespace dancepro::test
