// The golden helpers are checked against the golden README before the DTW tests rely on them.
#include "golden_dtw.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace dancepro::align::test {
namespace {

TEST(GoldenDtw, Splitmix64GivesTheReadmesFirstOutputs) {
  const nlohmann::json check = []() {
    std::ifstream in(golden_dtw_dir() / "golden.json");
    return nlohmann::json::parse(in)["generator"]["check"];
  }();
  std::uint64_t state = check["seed"].get<std::uint64_t>();
  for (const auto& expected : check["first5"])
    EXPECT_EQ(std::to_string(splitmix64(state)), expected.get<std::string>());
}

TEST(GoldenDtw, RegeneratesTheStoredMatrices) {
  int checked = 0;
  for (nlohmann::json golden_case : golden_dtw_cases()) {
    if (!golden_case["matrix"].contains("file") || golden_case["matrix"]["generator"].is_null())
      continue;
    SCOPED_TRACE(golden_case["name"].get<std::string>());
    const CostMatrix<double> stored = golden_cost(golden_case);
    golden_case["matrix"].erase("file");
    EXPECT_EQ(golden_cost(golden_case), stored);
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
}  // namespace dancepro::align::test
