// The `augment` tool end to end: arguments, exit codes, and interruption.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "dancepro/motion/bvh.hpp"
#include "support/test_paths.hpp"

namespace dancepro::augment {
namespace {

using dancepro::test::quoted;

namespace fs = std::filesystem;

std::string augment_command(const std::string& arguments) {
  return "'" + test::tool_path("augment").string() + "' --no-progress " + arguments;
}

const fs::path kShared = test::shared_dir() / "data/aistpp";

TEST(AugmentTool, ASplitRunWritesCopiesAndExitsZero) {
  const auto dir = test::output_dir("tool");
  std::ofstream(dir / "list.txt") << "gHO_sBM_cAll_d20_mHO5_ch01\ngBR_sBM_cAll_d99_mBR0_ch01\n";
  std::string output;
  const int rc = test::run_command(
      augment_command("--split " + quoted(dir / "list.txt") + " --bvh-dir " + quoted(kShared / "bvh") +
                      " --music-dir " + quoted(kShared / "music") + " --out " + quoted(dir / "out") +
                      " --copies 2 --seed 5 ik.iterations=2"),
      &output);
  ASSERT_EQ(rc, 0) << output;
  EXPECT_NE(output.find("skipped gBR_sBM_cAll_d99_mBR0_ch01"), std::string::npos) << output;
  std::ifstream in(dir / "out/manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  EXPECT_EQ(manifest["seed"], 5);
  ASSERT_EQ(manifest["items"].size(), 2u);
  EXPECT_EQ(manifest["items"][0]["song"], "mHO5");
  EXPECT_TRUE(fs::exists(dir / "out/gHO_sBM_cAll_d20_mHO5_ch01_2.bvh"));
}

TEST(AugmentTool, ExitsTwoWhenNothingCouldBeMade) {
  const auto dir = test::output_dir("nothing");
  fs::create_directories(dir / "in");
  std::ofstream(dir / "in/broken.bvh") << "HIERARCHY\nROOT Hips\n{\n";
  std::string output;
  const int rc = test::run_command(
      augment_command("--input " + quoted(dir / "in") + " --out " + quoted(dir / "out")), &output);
  EXPECT_EQ(rc, 2) << output;
  EXPECT_NE(output.find("skipped broken"), std::string::npos) << output;
  EXPECT_NE(output.find("error: nothing could be made"), std::string::npos) << output;
  EXPECT_TRUE(fs::exists(dir / "out/manifest.json"));
}

TEST(AugmentTool, DumpConfigShowsOverrides) {
  std::string output;
  ASSERT_EQ(test::run_command(augment_command("--dump-config temporal.alpha=7 quirks=authors"), &output), 0)
      << output;
  EXPECT_NE(output.find("alpha: 7.0"), std::string::npos) << output;
  EXPECT_NE(output.find("quirks: authors"), std::string::npos) << output;
}

TEST(AugmentTool, BadArgumentsExitTwo) {
  std::string output;
  EXPECT_EQ(test::run_command(augment_command("--out /tmp/x"), &output), 2) << output;
  EXPECT_EQ(test::run_command(augment_command("--input /tmp --out /tmp/x spatial.nope=1"), &output), 2)
      << output;
}

TEST(AugmentTool, AnInterruptedRunLeavesOnlyCompleteFiles) {
  // 20 dances × 12 copies take several seconds; SIGINT arrives after one, mid-write somewhere.
  const auto dir = test::output_dir("interrupt");
  const std::string run =
      augment_command("--split " + quoted(kShared / "splits/val.txt") + " --bvh-dir " +
                      quoted(kShared / "bvh") + " --out " + quoted(dir / "out") + " --threads 2 --copies 12");
  std::string output;
  test::run_command("(" + run + " & pid=$!; sleep 1; kill -INT $pid; wait $pid; echo rc=$?)", &output);
  EXPECT_NE(output.find("rc=130"), std::string::npos) << output;  // killed by SIGINT
  ASSERT_TRUE(fs::exists(dir / "out"));
  EXPECT_FALSE(fs::exists(dir / "out/manifest.json"));
  for (const auto& entry : fs::directory_iterator(dir / "out")) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
    if (entry.path().extension() == ".bvh") {
      EXPECT_NO_THROW(motion::read_bvh(entry.path())) << name;
    }
  }
}

}  // namespace
}  // namespace dancepro::augment
