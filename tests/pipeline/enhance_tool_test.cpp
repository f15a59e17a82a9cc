// The `enhance` tool (tools/enhance.cpp), run as a user runs it: one dance with every output, many
// dances, and the inputs it refuses with one line, exit code 2 and no output file.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "dancepro/io/npy.hpp"
#include "dancepro/motion/bvh.hpp"
#include "pipeline_fixtures.hpp"
#include "support/test_paths.hpp"

namespace dancepro::pipeline {
namespace {

using dancepro::test::quoted;

namespace fs = std::filesystem;

std::string enhance(const std::string& arguments) { return quoted(test::tool_path("enhance")) + " --threads 2 " + arguments; }

// The dance and song of the first validation dance, by path.
std::string one_dance() {
  const test::SharedDance d = test::val_dance(0);
  return "--dance " + quoted(d.bvh) + " --music " + quoted(d.song);
}

// A command's exit code and output.
struct ToolRun {
  int status;
  std::string output;
};
ToolRun run_tool(const std::string& command) {
  ToolRun r;
  r.status = test::run_command(command, &r.output);
  return r;
}

void expect_refused(const std::string& command, const fs::path& output, const std::string& says) {
  const ToolRun r = run_tool(command);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_EQ(r.output.rfind("error: ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find(says), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(output)) << output;
}

TEST(EnhanceTool, WritesTheDanceAndEveryOutputAskedFor) {
  const fs::path out = test::output_dir("one");
  const ToolRun r = run_tool(enhance(one_dance() + " --out " + quoted(out / "b.bvh") + " --alignment-out " + quoted(out / "b.npy") +
                            " --report " + quoted(out / "b.json") + " --plot " + quoted(out / "b.svg")));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("-> " + (out / "b.bvh").string()), std::string::npos) << r.output;
  const motion::BvhFile written = motion::read_bvh(out / "b.bvh");
  EXPECT_EQ(written.frame_count, testing::val_inputs().bvh.frame_count);
  EXPECT_EQ(io::read_npy(out / "b.npy").size(), written.frame_count);
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(out / "b.json"));
  EXPECT_EQ(report["output"]["file"], (out / "b.bvh").string());
  std::ifstream svg(out / "b.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<polyline class=\"path\""), std::string::npos);
  // Nothing but the outputs in the folder: no temporaries left.
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 4);
}

TEST(EnhanceTool, TheDefaultOutputIsBesideTheInput) {
  const fs::path dir = test::output_dir("default");
  fs::copy_file(test::val_dance(0).bvh, dir / "dance.bvh");
  const ToolRun r = run_tool(enhance("--dance " + quoted(dir / "dance.bvh") + " --music " + quoted(test::val_dance(0).song) +
                            " --mode align --plot " + quoted(dir / "a.png")));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "dance.enhanced.bvh"));
  std::ifstream png(dir / "a.png", std::ios::binary);
  char signature[8] = {};
  png.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
}

TEST(EnhanceTool, BadInputIsOneErrorLineExitCode2AndNoOutput) {
  const fs::path out = test::output_dir("bad");
  const test::SharedDance d = test::val_dance(0);
  const std::string target = " --out " + quoted(out / "b.bvh");
  // A song shorter than the dance: another, shorter val song.
  expect_refused(enhance("--dance " + quoted(d.bvh) + " --music " + quoted(d.song) + " --music-offset 1000" + target),
                 out / "b.bvh", "shorter than the dance");
  // The output may not be the input.
  expect_refused(enhance(one_dance() + " --out " + quoted(d.bvh)), d.bvh.string() + ".never", "never overwrites an input");
  // A model of the wrong network.
  const fs::path swapped = test::output_dir("swapped");
  fs::copy_file(default_model_dir() / "enhance.safetensors", swapped / "align.safetensors");
  fs::copy_file(default_model_dir() / "enhance.safetensors", swapped / "enhance.safetensors");
  expect_refused(enhance(one_dance() + " --model " + quoted(swapped) + target), out / "b.bvh", "not a dancepro align network");
  // Music features the model was not trained on.
  expect_refused(enhance(one_dance() + " --preset official" + target), out / "b.bvh", "trained on the exact preset");
  // An unreadable song, an unmappable skeleton, an unknown mode.
  std::ofstream(out / "noise.mp3") << "not audio";
  expect_refused(enhance("--dance " + quoted(d.bvh) + " --music " + quoted(out / "noise.mp3") + target), out / "b.bvh",
                 "noise.mp3");
  motion::write_bvh(out / "legless.bvh", test::keep_joints(testing::val_inputs().bvh, {"Hips", "Spine", "Spine1", "Head"}));
  expect_refused(enhance("--dance " + quoted(out / "legless.bvh") + " --music " + quoted(d.song) + target), out / "b.bvh",
                 "legless.bvh");
  expect_refused(enhance(one_dance() + " --mode loud" + target), out / "b.bvh", "--mode");
  expect_refused(enhance("--dance " + quoted(d.bvh) + target), out / "b.bvh", "--music");
}

TEST(EnhanceTool, ABatchWritesEveryGoodDanceAndSaysWhichFailed) {
  const fs::path in = test::output_dir("batch_in"), out = test::output_dir("batch_out");
  fs::copy_file(test::val_dance(0).bvh, in / (test::val_dance(0).name + ".bvh"));
  fs::copy_file(test::val_dance(4).bvh, in / (test::val_dance(4).name + ".bvh"));
  const ToolRun good = run_tool(enhance("--input " + quoted(in) + " --music-dir " + quoted(test::val_dance(0).song.parent_path()) +
                               " --out " + quoted(out) + " --jobs 2 --reports"));
  ASSERT_EQ(good.status, 0) << good.output;
  EXPECT_NE(good.output.find("2 dances: 2 written, 0 failed"), std::string::npos) << good.output;
  EXPECT_TRUE(fs::exists(out / (test::val_dance(4).name + ".report.json")));
  std::ofstream(in / "zz_mBR0_broken.bvh") << "HIERARCHY\n";
  const ToolRun mixed = run_tool(enhance("--input " + quoted(in) + " --music-dir " + quoted(test::val_dance(0).song.parent_path()) +
                                " --out " + quoted(out)));
  EXPECT_EQ(mixed.status, 3) << mixed.output;
  EXPECT_NE(mixed.output.find("error: " + (in / "zz_mBR0_broken.bvh").string()), std::string::npos) << mixed.output;
  EXPECT_NE(mixed.output.find("3 dances: 2 written, 1 failed"), std::string::npos) << mixed.output;
  // A list of pairs with an offset.
  std::ofstream(in / "pairs.txt") << test::val_dance(0).bvh.string() << '\t' << test::val_dance(0).song.string() << "\t0.5\n";
  const ToolRun listed = run_tool(enhance("--list " + quoted(in / "pairs.txt") + " --out " + quoted(out / "listed")));
  EXPECT_EQ(listed.status, 0) << listed.output;
  EXPECT_TRUE(fs::exists(out / "listed" / (test::val_dance(0).name + ".alignment.npy")));
}

}  // namespace
}  // namespace dancepro::pipeline
