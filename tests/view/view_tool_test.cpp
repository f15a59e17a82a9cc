// The `view` tool (tools/view.cpp), run as a user runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dancepro/audio/decode.hpp"
#include "support/test_paths.hpp"
#include "view_fixtures.hpp"

namespace dancepro::view {
namespace {

namespace fs = std::filesystem;

TEST(ViewTool, WritesAPageOfTheSampleDanceWithItsSong) {
  if (!audio::have_decoder()) GTEST_SKIP() << "this build has no audio decoder";
  const fs::path out = dancepro::test::output_dir("sample") / "page.html";
  const test::ToolRun run = test::run_view({"--dance", test::sample_dance().string(), "--music",
                                            test::sample_song().string(), "--out", out.string()});
  ASSERT_EQ(run.code, 0) << run.output;
  // The 320 kb/s MP3 goes in re-encoded (page_song.hpp), cut to the page and a second.
  EXPECT_NE(run.output.find("page.html: 1 dance, 7.10 s, song mHO5.mp3 (Ogg/Opus, 64 kb/s, mono, first 8.1 s), "),
            std::string::npos)
      << run.output;
  const nlohmann::json data = test::page_data(test::read_text(out));
  EXPECT_EQ(data["song"]["mime"], "audio/ogg;codecs=opus");
  EXPECT_FALSE(data["beats"].empty());
  for (const auto& beat : data["beats"]) EXPECT_LE(beat.get<double>(), data["duration_s"].get<double>());
  // --skeleton auto finds the AIST++ map and colours the limbs.
  EXPECT_EQ(data["dances"][0]["limbs"].size(), 32u);
}

TEST(ViewTool, ShowsDancesOfDifferentRatesAndLengthsToTheLongest) {
  const fs::path dir = dancepro::test::output_dir("compare");
  const fs::path fast = test::write_resampled(test::sample_dance(), 120, dir / "fast.bvh");
  const test::ToolRun run = test::run_view({"--dance", test::val_dance().string(), "--compare", fast.string(),
                                            "--feedback", test::example_feedback().string(), "--out",
                                            (dir / "page.html").string()});
  ASSERT_EQ(run.code, 0) << run.output;
  const nlohmann::json data = test::page_data(test::read_text(dir / "page.html"));
  ASSERT_EQ(data["dances"].size(), 2u);
  EXPECT_EQ(data["dances"][1]["frame_time"].get<double>(), 1.0 / 120);
  // 480 frames at 59.9988 fps (8.0002 s) against 851 at 120 fps (7.09 s).
  EXPECT_EQ(data["duration_s"].get<double>(), data["dances"][0]["frames"].get<int>() * data["dances"][0]["frame_time"].get<double>());
  EXPECT_EQ(data["feedback"]["beats"].size(), 15u);
}

TEST(ViewTool, ShowsASkeletonNoPresetKnowsInOneColour) {
  const fs::path dir = dancepro::test::output_dir("odd");
  std::ofstream(dir / "arm.bvh") << "HIERARCHY\nROOT Base\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n"
                                    " JOINT Elbow\n {\n  OFFSET 0 0 3\n  CHANNELS 1 Xrotation\n"
                                    "  End Site\n  {\n   OFFSET 0 0 2\n  }\n }\n}\n"
                                    "MOTION\nFrames: 3\nFrame Time: 0.04\n0 0 0 0\n10 0 0 20\n20 0 0 40\n";
  const test::ToolRun run = test::run_view({"--dance", (dir / "arm.bvh").string(), "--out", (dir / "page.html").string()});
  ASSERT_EQ(run.code, 0) << run.output;
  const nlohmann::json dance = test::page_data(test::read_text(dir / "page.html"))["dances"][0];
  EXPECT_EQ(dance["points"], nlohmann::json::array({"Base", "Elbow", "Elbow End Site"}));
  EXPECT_TRUE(dance["limbs"].is_null());
  EXPECT_EQ(dance["frame_time"].get<double>(), 0.04);
}

// A run that must fail: exit 2, one line `error: …` naming `names`, and no page.
void expect_rejected(const std::vector<std::string>& arguments, const fs::path& out, const std::string& names) {
  const test::ToolRun run = test::run_view(arguments);
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_EQ(run.output.rfind("error: ", 0), 0u) << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  EXPECT_NE(run.output.find(names), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
  // …nor a temporary beside it: the page's folder holds nothing.
  if (fs::exists(out.parent_path())) {
    EXPECT_TRUE(fs::is_empty(out.parent_path()));
  }
}

class ViewToolBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = dancepro::test::output_dir("bad");
    out_ = dir_ / "out" / "page.html";
    fs::create_directories(out_.parent_path());
    fs::create_directories(dir_ / "inputs");
  }
  fs::path input(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / "inputs" / name;
    std::ofstream(path) << text;
    return path;
  }
  std::vector<std::string> with_out(std::vector<std::string> arguments) {
    arguments.insert(arguments.end(), {"--out", out_.string()});
    return arguments;
  }
  fs::path dir_;
  fs::path out_;
};

TEST_F(ViewToolBadInput, AMissingDance) {
  expect_rejected(with_out({"--dance", (dir_ / "none.bvh").string()}), out_, "none.bvh");
}

TEST_F(ViewToolBadInput, ABrokenBvh) {
  const fs::path bvh = input("broken.bvh", "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0\n}\n");
  expect_rejected(with_out({"--dance", bvh.string()}), out_, "broken.bvh:5: ");
}

TEST_F(ViewToolBadInput, ABrokenCompareDance) {
  const fs::path bvh = input("empty.bvh", "");
  expect_rejected(with_out({"--dance", test::val_dance().string(), "--compare", bvh.string()}), out_, "empty.bvh");
}

TEST_F(ViewToolBadInput, AFeedbackFileOfAnotherSchema) {
  const fs::path feedback = input("F.json", R"({"schema": "dancepro.eval", "version": 1})");
  expect_rejected(with_out({"--dance", test::val_dance().string(), "--feedback", feedback.string()}), out_,
                  "error: " + feedback.string() + ": ");
}

TEST_F(ViewToolBadInput, AnUnknownSkeletonPreset) {
  expect_rejected(with_out({"--dance", test::val_dance().string(), "--skeleton", "robot"}), out_, "robot");
}

TEST_F(ViewToolBadInput, ASkeletonMapThatDoesNotFit) {
  expect_rejected(with_out({"--dance", test::val_dance().string(), "--skeleton", "smpl24"}), out_,
                  test::val_dance().string());
}

TEST_F(ViewToolBadInput, ASongThatIsNotAudio) {
  const fs::path song = input("song.mp3", "not audio at all");
  expect_rejected(with_out({"--dance", test::val_dance().string(), "--music", song.string()}), out_, "song.mp3");
}

TEST_F(ViewToolBadInput, AnOriginalSongBrowsersCannotPlay) {
  if (!audio::have_decoder()) GTEST_SKIP() << "this build has no audio decoder";
  const fs::path song = dir_ / "inputs" / "song.aiff";
  fs::copy_file(test::sample_song(), song);  // decodable (libsndfile goes by content), not playable
  expect_rejected(with_out({"--dance", test::val_dance().string(), "--music", song.string(), "--song-format",
                            "original"}),
                  out_, "browsers do not play .aiff");
}

TEST_F(ViewToolBadInput, AnUpAxisThatIsNoAxis) {
  expect_rejected(with_out({"--dance", test::val_dance().string(), "--up", "w"}), out_, "--up");
}

TEST_F(ViewToolBadInput, ABitrateOutsideOpusRange) {
  expect_rejected(with_out({"--dance", test::val_dance().string(), "--song-kbps", "500"}), out_, "--song-kbps");
}

TEST_F(ViewToolBadInput, NoOutput) {
  const test::ToolRun run = test::run_view({"--dance", test::val_dance().string()});
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_EQ(run.output.rfind("error: ", 0), 0u) << run.output;
}

TEST_F(ViewToolBadInput, AnOutputFolderThatDoesNotExist) {
  const fs::path out = dir_ / "missing" / "page.html";
  expect_rejected({"--dance", test::val_dance().string(), "--out", out.string()}, out, "page.html");
}

}  // namespace
}  // namespace dancepro::view
