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

// Runs augment on a split list of `names` (2 copies, seed 5, quick IK) into dir/out.
int run_split(const fs::path& dir, const std::string& names, std::string* output) {
  std::ofstream(dir / "list.txt") << names;
  return test::run_command(
      augment_command("--split " + quoted(dir / "list.txt") + " --bvh-dir " + quoted(kShared / "bvh") +
                      " --music-dir " + quoted(kShared / "music") + " --out " + quoted(dir / "out") +
                      " --copies 2 --seed 5 ik.iterations=2"),
      output);
}

TEST(AugmentTool, ASplitRunWritesCopiesAndExitsZero) {
  const auto dir = test::output_dir("tool");
  std::string output;
  const int rc = run_split(dir, "gHO_sBM_cAll_d20_mHO5_ch01\n", &output);
  ASSERT_EQ(rc, 0) << output;
  std::ifstream in(dir / "out/manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  EXPECT_EQ(manifest["seed"], 5);
  ASSERT_EQ(manifest["items"].size(), 2u);
  EXPECT_EQ(manifest["items"][0]["song"], "mHO5");
  EXPECT_TRUE(manifest["skipped"].empty());
  EXPECT_TRUE(fs::exists(dir / "out/gHO_sBM_cAll_d20_mHO5_ch01_2.bvh"));
}

TEST(AugmentTool, ARunThatSkipsAListedDanceExitsThree) {
  // Issue 16, defect 10: a run that skipped listed dances exited 0, as if the set were whole.
  const auto dir = test::output_dir("tool");
  std::string output;
  const int rc = run_split(dir, "gHO_sBM_cAll_d20_mHO5_ch01\ngBR_sBM_cAll_d99_mBR0_ch01\n", &output);
  ASSERT_EQ(rc, 3) << output;
  EXPECT_NE(output.find("skipped gBR_sBM_cAll_d99_mBR0_ch01"), std::string::npos) << output;
  std::ifstream in(dir / "out/manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  EXPECT_EQ(manifest["items"].size(), 2u);
  ASSERT_EQ(manifest["skipped"].size(), 1u);
  EXPECT_EQ(manifest["skipped"][0]["name"], "gBR_sBM_cAll_d99_mBR0_ch01");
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
  EXPECT_NE(output.find("nothing could be made"), std::string::npos) << output;
  // Issue 16, defect 10: an empty manifest.json was left behind.
  EXPECT_FALSE(fs::exists(dir / "out/manifest.json"));
}

TEST(AugmentTool, HelpDocumentsTheExitCodes) {
  std::string output;
  ASSERT_EQ(test::run_command(augment_command("--help"), &output), 0) << output;
  EXPECT_NE(output.find("Exit status: 0 every listed dance gave all its copies; 3 some dances or copies were skipped"),
            std::string::npos)
      << output;
}

TEST(AugmentTool, TheCopiesRangeIsPrintedInPlainNumbers) {
  // Issue 16, defect 11: CLI::PositiveNumber printed its upper bound, DBL_MAX, in 309 digits.
  std::string output;
  EXPECT_EQ(test::run_command(augment_command("--input /tmp --out /tmp/x --copies 0"), &output), 2);
  EXPECT_EQ(output, "error: --copies: Value 0 not in range 1 to 10000\n");
}

TEST(AugmentTool, AnInputNameThatIsNotUtf8IsSkippedAndTheManifestStaysJson) {
  // Issue 16, defect 3: "internal error: [json.exception.type_error.316] invalid UTF-8 byte", exit
  // 1, after the copies were written.
  const auto dir = test::output_dir("latin1");
  fs::create_directories(dir / "in");
  fs::copy_file(kShared / "bvh/gHO_sBM_cAll_d20_mHO5_ch01.bvh", dir / "in/gHO_sBM_cAll_d20_mHO5_ch01.bvh");
  fs::copy_file(kShared / "bvh/gHO_sBM_cAll_d20_mHO5_ch01.bvh", dir / "in/caf\xe9.bvh");
  std::string output;
  const int rc = test::run_command(
      augment_command("--input " + quoted(dir / "in") + " --out " + quoted(dir / "out") + " --copies 1 ik.iterations=2"),
      &output);
  EXPECT_EQ(rc, 3) << output;
  EXPECT_NE(output.find("skipped caf\\xE9: its name is not valid UTF-8"), std::string::npos) << output;
  std::ifstream in(dir / "out/manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  EXPECT_EQ(manifest["items"].size(), 1u);
  ASSERT_EQ(manifest["skipped"].size(), 1u);
  EXPECT_EQ(manifest["skipped"][0]["name"], "caf\\xE9");
  EXPECT_FALSE(fs::exists(dir / "out/caf\xe9_1.bvh"));
}

TEST(AugmentTool, AKilledRunLeavesNoManifestAndNoCopyWithoutItsGroundTruth) {
  // Issue 16, defect 10. SIGKILL runs no handler: the run dies with temporaries and copies on
  // disk. A manifest from an earlier run must not survive to describe the new files, and no
  // .bvh may be there without its .gt_index.npy. Running again cleans the temporaries up.
  const auto dir = test::output_dir("kill");
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out/manifest.json") << "{\"schema\": \"an earlier run\"}\n";
  const std::string run =
      augment_command("--split " + quoted(kShared / "splits/val.txt") + " --bvh-dir " + quoted(kShared / "bvh") +
                      " --out " + quoted(dir / "out") + " --threads 2 --copies 3 ik.iterations=2");
  std::string output;
  test::run_command("(" + run + " & pid=$!; while kill -0 $pid 2>/dev/null && ! ls " + quoted(dir / "out") +
                        " | grep -q '[.]bvh$'; do sleep 0.01; done; kill -KILL $pid; wait $pid; echo rc=$?)",
                    &output);
  ASSERT_NE(output.find("rc=137"), std::string::npos) << output;  // killed by SIGKILL
  EXPECT_FALSE(fs::exists(dir / "out/manifest.json"));
  for (const auto& entry : fs::directory_iterator(dir / "out")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".bvh" && name[0] != '.') {
      const std::string stem = entry.path().stem().string();
      EXPECT_TRUE(fs::exists(dir / "out" / (stem + ".gt_index.npy"))) << name;
    }
  }
  ASSERT_EQ(test::run_command(run, &output), 0) << output;
  EXPECT_TRUE(fs::exists(dir / "out/manifest.json"));
  for (const auto& entry : fs::directory_iterator(dir / "out"))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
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
