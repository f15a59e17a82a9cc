#include "amateur_val.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/test_paths.hpp"

namespace dancepro::eval::test {

std::filesystem::path amateur_val_folder() { return dancepro::test::shared_dir() / "data" / "amateur_val"; }

std::filesystem::path amateur_val_bvh_dir() {
  static const std::filesystem::path dir = [] {
    const auto out = dancepro::test::output_dir("amateur_val");
    std::string output;
    const int status = dancepro::test::run_command(
        "tar -xJf '" + (amateur_val_folder() / "bvh.tar.xz").string() + "' -C '" + out.string() + "'", &output);
    EXPECT_EQ(status, 0) << output;
    return out;
  }();
  return dir;
}

const nlohmann::json& amateur_val_reference() {
  static const nlohmann::json metrics = nlohmann::json::parse(std::ifstream(amateur_val_folder() / "metrics.json"));
  return metrics;
}

}  // namespace dancepro::eval::test
