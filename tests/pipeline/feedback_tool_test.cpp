// The feedback flags of the tools, run as a user runs them: `enhance --feedback F.json
// --feedback-plot F.svg` (one dance), `--feedbacks` (a batch), `eval --feedback DIR` (a set);
// bad input is one line, exit code 2 and no file.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "dancepro/pipeline/enhance_jobs.hpp"
#include "feedback_dances.hpp"
#include "support/amateur_val.hpp"
#include "support/dancer_files.hpp"
#include "support/test_paths.hpp"

namespace dancepro::pipeline {
namespace {

using dancepro::test::quoted;

namespace fs = std::filesystem;

std::string feedback_enhance_command(const std::string& arguments) {
  const test::SharedDance d = test::val_dance(0);
  return quoted(test::tool_path("enhance")) + " --threads 2 --dance " + quoted(d.bvh) + " --music " + quoted(d.song) +
         " " + arguments;
}

std::string feedback_eval_command(const fs::path& manifest, const std::string& arguments) {
  return quoted(test::tool_path("eval")) + " --manifest " + quoted(manifest) + " --amateur-dir " +
         quoted(test::amateur_val_bvh_dir()) + " --no-fid-g " + arguments;
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

void expect_feedback_refused(const std::string& command, const std::vector<fs::path>& absent, const std::string& says) {
  std::string output;
  EXPECT_EQ(test::run_command(command, &output), 2) << output;
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
  EXPECT_EQ(output.rfind("error: ", 0), 0u) << output;
  EXPECT_NE(output.find(says), std::string::npos) << output;
  for (const fs::path& file : absent) EXPECT_FALSE(fs::exists(file)) << file;
}

TEST(FeedbackTool, EnhanceWritesTheFeedbackAndItsPicture) {
  const fs::path out = test::output_dir("feedback_one");
  std::string output;
  ASSERT_EQ(test::run_command(feedback_enhance_command("--out " + quoted(out / "b.bvh") + " --feedback " + quoted(out / "f.json") +
                                              " --feedback-plot " + quoted(out / "f.svg") + " --report " +
                                              quoted(out / "r.json")),
                              &output),
            0)
      << output;
  const nlohmann::json feedback = nlohmann::json::parse(std::ifstream(out / "f.json"));
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(out / "r.json"));
  EXPECT_EQ(feedback["schema"], "dancepro.feedback");
  // The beats are the report's, the "before" offsets its path offsets (to 0.01 ms).
  const nlohmann::json& beats = report["timing"]["beats"];
  ASSERT_EQ(feedback["beats"].size(), beats.size());
  ASSERT_GT(beats.size(), 4u);
  for (std::size_t i = 0; i < beats.size(); ++i)
    EXPECT_NEAR(feedback["beats"][i]["offset_ms_before"].get<double>(), beats[i]["path_ms"].get<double>(), 0.005) << i;
  ASSERT_EQ(feedback["limbs"].size(), 5u);
  for (const nlohmann::json& limb : feedback["limbs"]) EXPECT_EQ(limb["intervals"].size(), beats.size() - 1);
  // The picture: a beat line and a "before" dot per beat.
  const std::string svg = text_of(out / "f.svg");
  EXPECT_EQ(count_of(svg, "<line class=\"beat\""), beats.size());
  EXPECT_EQ(count_of(svg, "<circle class=\"before\""), beats.size());
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 4);  // no temporaries
}

TEST(FeedbackTool, EnhanceRefusesBadFeedbackOutputsBeforeWritingAnything) {
  const fs::path out = test::output_dir("feedback_bad");
  const std::string bvh = " --out " + quoted(out / "b.bvh");
  expect_feedback_refused(feedback_enhance_command(bvh + " --feedback-plot " + quoted(out / "f.png")), {out / "b.bvh", out / "f.png"},
                 "a feedback plot is .svg");
  expect_feedback_refused(feedback_enhance_command(bvh + " --feedback " + quoted(test::val_dance(0).bvh)), {out / "b.bvh"},
                 "never overwrites an input");
  expect_feedback_refused(feedback_enhance_command(bvh + " --feedbacks"), {out / "b.bvh"}, "--feedbacks are for batches");
  expect_feedback_refused(quoted(test::tool_path("enhance")) + " --input " + quoted(out) + " --music-dir " + quoted(out) +
                     " --out " + quoted(out / "o") + " --feedback " + quoted(out / "f.json"),
                 {out / "o", out / "f.json"}, "are for one dance");
}

TEST(FeedbackTool, ABatchWritesNameFeedbackJsonWithFeedbacks) {
  BatchOutputs outputs;
  outputs.folder = "o";
  EnhanceJob job;
  job.name = "a";
  EXPECT_TRUE(job_outputs(outputs, job).feedback.empty());
  outputs.feedbacks = true;
  EXPECT_EQ(job_outputs(outputs, job).feedback, fs::path("o/a.feedback.json"));
}

TEST(FeedbackTool, EvalWritesAFilePerDanceAndTheSetSummary) {
  const fs::path dir = test::output_dir("feedback_eval");
  const fs::path manifest = testing::small_amateur_manifest(dir, 2);
  testing::professional_predictions(manifest, dir / "pred");
  std::string output;
  ASSERT_EQ(test::run_command(feedback_eval_command(manifest, "--pred " + quoted(dir / "pred") + " --feedback " + quoted(dir / "fb")),
                              &output),
            0)
      << output;
  EXPECT_NE(output.find("feedback for 2 dances"), std::string::npos) << output;
  const nlohmann::json set = nlohmann::json::parse(std::ifstream(dir / "fb" / "feedback_set.json"));
  EXPECT_EQ(set["dances"], 2);
  for (const nlohmann::json& item : set["items"]) {
    const nlohmann::json one = nlohmann::json::parse(std::ifstream(dir / "fb" / item["feedback"].get<std::string>()));
    EXPECT_EQ(one["schema"], "dancepro.feedback");
    EXPECT_EQ(one["summary"]["before"], item["before"]);
  }
}

TEST(FeedbackTool, EvalRefusesFeedbackItCannotTell) {
  const fs::path dir = test::output_dir("feedback_eval_bad");
  const fs::path manifest = testing::small_amateur_manifest(dir, 1);
  testing::professional_predictions(manifest, dir / "pred");
  const std::string pred = " --pred " + quoted(dir / "pred");
  expect_feedback_refused(feedback_eval_command(manifest, "--feedback " + quoted(dir / "fb")), {dir / "fb"}, "give --pred DIR or --model DIR");
  expect_feedback_refused(feedback_eval_command(manifest, pred + " --no-beat-align --feedback " + quoted(dir / "fb")), {dir / "fb"},
                 "needs the songs' beats");
  std::ofstream(dir / "a_file") << "x";
  expect_feedback_refused(feedback_eval_command(manifest, pred + " --feedback " + quoted(dir / "a_file")), {}, "is not a folder");
}

}  // namespace
}  // namespace dancepro::pipeline
