// The `eval` tool (tools/eval.cpp), run as a user runs it, on the shared amateur_val set.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/amateur_val.hpp"
#include "support/test_paths.hpp"

namespace dancepro::eval {
namespace {

using dancepro::test::quoted;

std::string eval_command(const std::string& arguments) {
  return quoted(dancepro::test::tool_path("eval")) + " --manifest " +
         quoted(test::amateur_val_folder() / "manifest.json") + " --amateur-dir " +
         quoted(test::amateur_val_bvh_dir()) + " " + arguments;
}

TEST(EvalTool, PrintsAndWritesTheSetMetricsOfAmateurVal) {
  const auto json_path = dancepro::test::output_dir("eval") / "report.json";
  std::string output;
  ASSERT_EQ(dancepro::test::run_command(eval_command("--no-fid-g --no-beat-align --json " + quoted(json_path)), &output), 0) << output;
  EXPECT_NE(output.find("80 amateur dances"), std::string::npos) << output;
  EXPECT_NE(output.find("23.6345"), std::string::npos) << output;  // TimeError
  EXPECT_NE(output.find("3.3153"), std::string::npos) << output;   // PoseError, root-centred, 20 joints
  EXPECT_NE(output.find("14.9965"), std::string::npos) << output;  // FID_k
  const auto report = nlohmann::json::parse(std::ifstream(json_path));
  const auto& reference = test::amateur_val_reference();
  const double fid_k = reference["fid_k"]["amateur80_vs_proval20"]["21joints"]["gt_norm"];
  // kFidRelative of set_metrics_test.cpp: scipy's sqrtm against ours, a fixed difference.
  EXPECT_NEAR(report["metrics"]["fid_k"].get<double>(), fid_k, 5e-6 * fid_k);
  EXPECT_EQ(report["dances"].size(), 80u);
  EXPECT_EQ(report["options"]["fid_g"], false);
}

TEST(EvalTool, OptionsSelectTheVariants) {
  std::string output;
  ASSERT_EQ(dancepro::test::run_command(
                eval_command("--no-fid-g --no-beat-align --pose-space global --joints 21 --norm union --per-dance"), &output),
            0)
      << output;
  EXPECT_NE(output.find("PoseError (global, 21 joints)"), std::string::npos) << output;
  EXPECT_NE(output.find("3.4172"), std::string::npos) << output;
  EXPECT_NE(output.find("7.5556"), std::string::npos) << output;
  EXPECT_NE(output.find("gPO_sBM_cAll_d10_mPO1_ch01_4"), std::string::npos) << output;
}

TEST(EvalTool, BadInputIsOneErrorLineAndExitCode2) {
  const auto dir = dancepro::test::output_dir("eval");
  std::ofstream(dir / "manifest.json") << R"({"schema": "amateur_val", "version": 1, "items": [{"name": "x"}]})";
  std::string output;
  const std::string tool = quoted(dancepro::test::tool_path("eval"));
  EXPECT_EQ(dancepro::test::run_command(tool + " --manifest " + quoted(dir / "manifest.json"), &output), 2);
  EXPECT_EQ(output.rfind("error: ", 0), 0u) << output;
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
  EXPECT_NE(output.find("missing 'bvh'"), std::string::npos) << output;

  EXPECT_EQ(dancepro::test::run_command(eval_command("--joints 19"), &output), 2) << output;
  EXPECT_EQ(dancepro::test::run_command(tool + " --manifest " + quoted(dir / "absent.json"), &output), 2) << output;
}

TEST(EvalTool, TheJsonReportStaysValidForAManifestPathThatIsNotUtf8) {
  // Issue 16, defect 3: a manifest in a folder named in Latin-1 stopped --json with a JSON type
  // error (exit 1) after the metrics were computed. Its first 4 items, paths made absolute.
  const auto folder = dancepro::test::output_dir("eval") / "caf\xe9";
  std::filesystem::create_directories(folder);
  nlohmann::json manifest = nlohmann::json::parse(std::ifstream(test::amateur_val_folder() / "manifest.json"));
  nlohmann::json items = nlohmann::json::array();
  for (std::size_t i = 0; i < 4; ++i) {
    nlohmann::json item = manifest["items"][i];
    for (const char* key : {"professional_bvh", "gt_index"})
      item[key] = (test::amateur_val_folder() / item[key].get<std::string>()).lexically_normal().string();
    items.push_back(item);
  }
  manifest["items"] = items;
  std::ofstream(folder / "manifest.json") << manifest.dump();
  const auto json_path = folder.parent_path() / "report.json";
  std::string output;
  ASSERT_EQ(dancepro::test::run_command(quoted(dancepro::test::tool_path("eval")) + " --manifest " +
                                            quoted(folder / "manifest.json") + " --amateur-dir " +
                                            quoted(test::amateur_val_bvh_dir()) + " --no-fid-g --no-beat-align --json " +
                                            quoted(json_path),
                                        &output),
            0)
      << output;
  const auto report = nlohmann::json::parse(std::ifstream(json_path));
  const std::string named = report["manifest"];
  EXPECT_NE(named.find("caf\\xE9/manifest.json"), std::string::npos) << named;
  EXPECT_EQ(report["dances"].size(), 4u);
}

TEST(EvalTool, AMissingAmateurBvhNamesTheFile) {
  std::string output;
  const auto empty = dancepro::test::output_dir("eval");
  EXPECT_EQ(dancepro::test::run_command(quoted(dancepro::test::tool_path("eval")) + " --manifest " +
                                            quoted(test::amateur_val_folder() / "manifest.json") +
                                            " --amateur-dir " + quoted(empty),
                                        &output),
            2);
  EXPECT_NE(output.find("gLH_sBM_cAll_d17_mLH4_ch01_1.bvh"), std::string::npos) << output;
}

}  // namespace
}  // namespace dancepro::eval
