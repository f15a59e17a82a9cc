// The tools agree with the library: `enhance` over the 80 amateur copies of the validation split
// (../shared/data/amateur_val), then `eval --pred`, give the numbers tests/train/shipped_models_test.cpp
// pins for the shipped models (docs/training.md §5); `eval --model` gives them in one go. Both with
// `--facing z`: the library reads the dances as they are, while the tools by default turn a
// dancer who faces mostly another way (one val dance, gJB_sBM_cAll_d08) to face +z — the
// figures of that default are pinned too.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "dancepro/eval/amateur_manifest.hpp"
#include "support/amateur_val.hpp"
#include "support/test_paths.hpp"

namespace dancepro::pipeline {
namespace {

using dancepro::test::quoted;

namespace fs = std::filesystem;

// The pinned figures and their tolerances (shipped_models_test.cpp). PoseError from the written
// BVHs differs from the library's by the BVH's 6 printed decimals (≈ 1e−6 units), far inside it.
constexpr double kTimeError = 20.089, kTimeErrorTolerance = 0.005;
constexpr double kPoseError = 2.4121, kPoseErrorTolerance = 0.0005;
// With the dancers facing +z (docs/skeletons.md §3), the same tolerances.
constexpr double kFacingTimeError = 20.033, kFacingPoseError = 2.4081;

std::string eval_command(const std::string& arguments) {
  return quoted(test::tool_path("eval")) + " --manifest " + quoted(test::amateur_val_folder() / "manifest.json") +
         " --amateur-dir " + quoted(test::amateur_val_bvh_dir()) + " --no-fid-g --no-beat-align " + arguments;
}

void expect_pinned_row(const fs::path& json, double time_error = kTimeError, double pose_error = kPoseError) {
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(json));
  ASSERT_EQ(report["rows"].size(), 2u);
  EXPECT_NEAR(report["rows"][0]["metrics"]["time_error"]["value"].get<double>(), 23.635, 0.001);  // the input
  const auto& enhanced = report["rows"][1]["metrics"];
  EXPECT_NEAR(enhanced["time_error"]["value"].get<double>(), time_error, kTimeErrorTolerance);
  EXPECT_NEAR(enhanced["pose_error"]["value"].get<double>(), pose_error, kPoseErrorTolerance);
}

TEST(Agreement, EnhanceThenEvalGiveThePinnedValidationNumbers) {
  // The list of the 80 copies with their songs, as the manifest pairs them.
  const eval::AmateurManifest manifest =
      eval::read_amateur_manifest(test::amateur_val_folder() / "manifest.json", test::amateur_val_bvh_dir());
  const fs::path dir = test::output_dir("agreement");
  {
    std::ofstream list(dir / "pairs.txt");
    for (const auto& item : manifest.dances) list << item.bvh.string() << '\t' << item.song_file.string() << '\n';
  }
  std::string output;
  ASSERT_EQ(test::run_command(quoted(test::tool_path("enhance")) + " --list " + quoted(dir / "pairs.txt") + " --out " +
                                  quoted(dir / "out") + " --facing z --jobs 2 --threads 2",
                              &output),
            0)
      << output;
  ASSERT_EQ(test::run_command(eval_command("--pred " + quoted(dir / "out") + " --json " + quoted(dir / "eval.json") +
                                           " --markdown " + quoted(dir / "table.md")),
                              &output),
            0)
      << output;
  expect_pinned_row(dir / "eval.json");
  std::ifstream table(dir / "table.md");
  const std::string markdown((std::istreambuf_iterator<char>(table)), std::istreambuf_iterator<char>());
  EXPECT_NE(markdown.find("| Input | 23.63"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| Enhanced | 20.0"), std::string::npos) << markdown;
}

// `eval --model data/models` with `arguments`, its JSON report in output_dir(name).
fs::path eval_with_the_model(const std::string& name, const std::string& arguments) {
  const fs::path json = test::output_dir(name) / "eval.json";
  std::string output;
  EXPECT_EQ(test::run_command(eval_command("--model " + quoted(test::source_dir() / "data/models") + " " + arguments +
                                           " --jobs 2 --threads 2 --json " + quoted(json)),
                              &output),
            0)
      << output;
  return json;
}

TEST(Agreement, EvalWithTheModelGivesTheSameNumbers) {
  expect_pinned_row(eval_with_the_model("model", "--facing z"));
}

TEST(Agreement, ByDefaultADancerIsTurnedToFaceTheWayTheNetworksKnow) {
  expect_pinned_row(eval_with_the_model("model_facing", ""), kFacingTimeError, kFacingPoseError);
}

}  // namespace
}  // namespace dancepro::pipeline
