// What the report says about a result.
#include "dancepro/pipeline/enhance_report.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pipeline_fixtures.hpp"

namespace dancepro::pipeline {
namespace {

TEST(EnhanceReport, JsonHoldsInputsModelsSettingsSkeletonTimingsAndBeats) {
  const testing::ValInputs& v = testing::val_inputs();
  const EnhanceResult result = testing::shipped_enhancer().enhance_files(v.files.bvh, v.files.song, {});
  ReportContext context;
  context.dance = v.files.bvh;
  context.song = v.files.song;
  context.output = "out.bvh";
  context.threads = 2;
  const nlohmann::json report = nlohmann::json::parse(enhance_report_json(context, result, testing::shipped_enhancer().models()));
  EXPECT_EQ(report["inputs"]["dance"]["frames"], v.bvh.frame_count);
  EXPECT_EQ(report["inputs"]["song"]["file"], v.files.song.string());
  EXPECT_EQ(report["models"]["align"]["network"], "align");
  EXPECT_NE(report["models"]["enhance"]["training_run"].get<std::string>().find("docs/training.md"), std::string::npos);
  EXPECT_EQ(report["config"]["mode"], "full");
  EXPECT_EQ(report["config"]["threads"], 2);
  EXPECT_EQ(report["skeleton"]["map"], "aistpp");
  EXPECT_EQ(report["skeleton"]["roles"].size(), 21u);
  EXPECT_EQ(report["skeleton"]["roles"][16]["joint"], "LeftHandIndex1");
  EXPECT_EQ(report["skeleton"]["roles"][16]["source"], "joint");
  // Stages from reading the files to the output, each timed.
  const auto& stages = report["timings_s"]["stages"];
  ASSERT_GE(stages.size(), 7u);
  EXPECT_EQ(stages[0]["stage"], "read the dance");
  double total = 0;
  for (const auto& s : stages) total += s["seconds"].get<double>();
  EXPECT_DOUBLE_EQ(report["timings_s"]["total"].get<double>(), total);
  EXPECT_EQ(report["music"]["beat_frames"].size(), result.music_beats.size());
  EXPECT_EQ(report["timing"]["beats"].size(), result.beats.size());
  EXPECT_TRUE(report["timing"]["beats"][0].contains("before_ms"));
  EXPECT_GT(report["alignment"]["mean_shift_frames"].get<double>(), 0);
}

TEST(EnhanceReport, TheSummaryNamesTheFilesAndWhatWasAssumed) {
  const testing::ValInputs& v = testing::val_inputs();
  const motion::BvhFile h36m = test::h36m17(v.bvh);
  const EnhanceResult result = testing::shipped_enhancer().enhance(h36m, "h36m.bvh", v.song, "song.mp3", {});
  ReportContext context;
  context.dance = "h36m.bvh";
  context.song = "song.mp3";
  context.output = "out.bvh";
  const std::string summary = enhance_summary(context, result);
  EXPECT_NE(summary.find("h36m.bvh -> out.bvh"), std::string::npos) << summary;
  EXPECT_NE(summary.find("assumed left_toe: synthesised below LFoot"), std::string::npos) << summary;
  EXPECT_NE(summary.find("on the beats"), std::string::npos) << summary;
}

TEST(EnhanceReport, RetimingIsTheMeanAndLargestShift) {
  EnhanceResult result;
  result.matched = {0, 2, 2, 3};
  const RetimingSummary s = retiming_summary(result);
  EXPECT_DOUBLE_EQ(s.mean_shift_frames, 0.25);
  EXPECT_DOUBLE_EQ(s.max_shift_frames, 1);
}

}  // namespace
}  // namespace dancepro::pipeline
