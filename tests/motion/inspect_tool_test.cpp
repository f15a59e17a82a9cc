// The `inspect` tool (tools/inspect.cpp), run as a user runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bvh_comparison.hpp"
#include "support/float_tolerance.hpp"
#include "dancepro/motion/bvh.hpp"
#include "support/dancer_files.hpp"
#include "support/test_paths.hpp"

namespace dancepro::motion {
namespace {

namespace fs = std::filesystem;

const fs::path kDance = test::shared_dir() / "data/aistpp/bvh/gBR_sBM_cAll_d04_mBR0_ch01.bvh";

// Runs inspect with `arguments`, each quoted for the shell.
std::string inspect(const std::vector<std::string>& arguments, int* status = nullptr) {
  std::string command = test::tool_path("inspect").string();
  for (const std::string& argument : arguments) {
    command += " '";
    command += argument;
    command += '\'';
  }
  std::string output;
  const int code = test::run_command(command, &output);
  if (status) *status = code;
  return output;
}

TEST(InspectTool, SummarisesAnAistppDance) {
  int status = -1;
  const std::string output = inspect({kDance.string()}, &status);
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("joints: 27 (1 root, 5 End Sites)"), std::string::npos) << output;
  EXPECT_NE(output.find("channels: 84 per frame"), std::string::npos) << output;
  EXPECT_NE(output.find("frames: 720 at 59.999 fps (Frame Time 0.016667 s), duration 12.000 s"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("\n   0  Hips "), std::string::npos) << output;
  EXPECT_NE(output.find(" Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"), std::string::npos);
  EXPECT_NE(output.find("\n  21                  LeftHandIndex1   Zrotation Yrotation Xrotation  (End Site)\n"),
            std::string::npos)
      << output;
}

TEST(InspectTool, ShowsWhichJointPlaysEachCanonicalRole) {
  int status = -1;
  const std::string output = inspect({kDance.string(), "--skeleton", "aistpp"}, &status);
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("skeleton map aistpp ("), std::string::npos) << output;
  EXPECT_NE(output.find("): complete, 0 of 21 roles missing, 0 misplaced, 0 from End Sites, 0 synthesised\n"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("\nassumed: up axis y (detected)\n"), std::string::npos) << output;
  EXPECT_NE(output.find("\n  neck               Neck1\n"), std::string::npos) << output;
}

TEST(InspectTool, ReportsMissingRoles) {
  const fs::path small = test::output_dir("small") / "two_joints.bvh";
  std::ofstream(small) << "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 3 Zrotation Yrotation Xrotation\n"
                          "\tJOINT Spine\n\t{\n\t\tOFFSET 0 1 0\n\t\tCHANNELS 0\n\t}\n}\n"
                          "MOTION\nFrames: 1\nFrame Time: 0.04\n1 2 3\n";
  int status = -1;
  const std::string output = inspect({small.string(), "--skeleton", "aistpp"}, &status);
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("incomplete, 19 of 21 roles missing"), std::string::npos) << output;
  EXPECT_NE(output.find("\n  head               -  (missing)\n"), std::string::npos) << output;
}

TEST(InspectTool, SaysWhichTipsAreEndSitesAndWhichRolesAreSynthesised) {
  const fs::path dir = test::output_dir("dancers");
  write_bvh(dir / "collar19.bvh", test::collar19(read_bvh(kDance)));
  write_bvh(dir / "h36m.bvh", test::h36m17(read_bvh(kDance)));
  int status = -1;
  const std::string collar = inspect({(dir / "collar19.bvh").string(), "--skeleton", "auto"}, &status);
  EXPECT_EQ(status, 0) << collar;
  EXPECT_NE(collar.find("skeleton map collar19"), std::string::npos) << collar;
  EXPECT_NE(collar.find("\n  left_toe           LeftAnkle  (its End Site)\n"), std::string::npos) << collar;
  const auto h36m = nlohmann::json::parse(inspect({(dir / "h36m.bvh").string(), "--json", "--skeleton", "auto"}));
  EXPECT_EQ(h36m["skeleton"]["map"], "h36m");
  EXPECT_EQ(h36m["skeleton"]["complete"], true);
  EXPECT_EQ(h36m["skeleton"]["roles"][4]["state"], "synthesised");
  EXPECT_EQ(h36m["skeleton"]["roles"][4]["joint"], "LFoot");
  EXPECT_EQ(h36m["skeleton"]["up_axis"], "y");
}

TEST(InspectTool, DetectsTheSkeletonPresetInJson) {
  const auto summary = nlohmann::json::parse(inspect({kDance.string(), "--json", "--skeleton", "auto"}));
  EXPECT_EQ(summary["skeleton"]["map"], "aistpp");
  EXPECT_EQ(summary["skeleton"]["complete"], true);
  EXPECT_EQ(summary["skeleton"]["roles"][11]["role"], "neck");
  EXPECT_EQ(summary["skeleton"]["roles"][11]["joint"], "Neck1");
}

TEST(InspectTool, RejectsAnUnknownSkeletonPresetWithExitCode2) {
  int status = -1;
  const std::string output = inspect({kDance.string(), "--skeleton", "no_such_preset"}, &status);
  EXPECT_EQ(status, 2);
  EXPECT_EQ(output.rfind("error: ", 0), 0u) << output;  // and nothing else before it
}

TEST(InspectTool, PrintsJson) {
  const auto summary = nlohmann::json::parse(inspect({"--json", kDance.string()}));
  EXPECT_EQ(summary["joints"].size(), 27u);
  EXPECT_EQ(summary["joints"][5]["name"], "LeftToeBase");
  EXPECT_EQ(summary["joints"][5]["parent"], 4);
  EXPECT_EQ(summary["joints"][5]["channels"][0], "Zrotation");
  EXPECT_TRUE(summary["joints"][5]["end_site"].is_array());
  EXPECT_TRUE(summary["joints"][4]["end_site"].is_null());
  EXPECT_EQ(summary["frames"], 720);
  EXPECT_EQ(summary["channels"], 84);
  EXPECT_EQ(summary["frame_time"], 0.016667);
}

TEST(InspectTool, RewritesTheFile) {
  const fs::path out = test::output_dir("rewrite") / "dance.bvh";
  int status = -1;
  const std::string output =
      inspect({kDance.string(), "--rewrite", out.string(), "--decimals", "4"}, &status);
  ASSERT_EQ(status, 0) << output;
  const BvhFile original = read_bvh(kDance);
  const BvhFile rewritten = read_bvh(out);
  EXPECT_TRUE(test::same_hierarchy(original, rewritten));
  // Tolerance: 4 decimals round by ≤ 0.5e-4; reading the text back rounds once at ≤ 360.
  EXPECT_LE(test::max_value_difference(original, rewritten), 0.5e-4 + test::rounding_bound(360, {2}, test::kFloat64Roundoff));
  EXPECT_GT(test::max_value_difference(original, rewritten), 0.0);  // 4 decimals, not 6
}

TEST(InspectTool, ReportsMalformedInputAndExitsWith2) {
  const fs::path bad = test::output_dir("bad") / "bad.bvh";
  std::ofstream(bad) << "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0\n";
  int status = -1;
  const std::string output = inspect({bad.string()}, &status);
  EXPECT_EQ(status, 2);
  EXPECT_EQ(output.rfind("error: " + bad.string() + ":4: the text ends inside OFFSET of joint 'Hips'", 0), 0u)
      << output;
}

TEST(InspectTool, AMissingFileIsNamedNotAPlaceholder) {
  // Issue 16, defect 11: CLI11's check printed "error: FILE: File does not exist: …".
  int status = -1;
  const std::string output = inspect({"/nonexistent/dance.bvh"}, &status);
  EXPECT_EQ(status, 2);
  EXPECT_EQ(output.rfind("error: /nonexistent/dance.bvh: cannot open", 0), 0u) << output;
  EXPECT_EQ(inspect({}, &status).rfind("error: give the BVH file", 0), 0u);
  EXPECT_EQ(status, 2);
}

// A chain of `depth` joints, each the child of the one before, with one frame.
fs::path deep_chain(const fs::path& dir, int depth) {
  std::string text = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n";
  for (int j = 1; j < depth; ++j) text += "JOINT J" + std::to_string(j) + "\n{\nOFFSET 0 1 0\nCHANNELS 0\n";
  text += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (int j = 0; j < depth; ++j) text += "}\n";
  text += "MOTION\nFrames: 1\nFrame Time: 0.04\n0 0 0\n";
  const fs::path path = dir / "deep.bvh";
  std::ofstream(path) << text;
  return path;
}

TEST(InspectTool, ADeepHierarchyPrintsInLinearSize) {
  // Issue 16, defect 12: two spaces per level and a name column as wide as the deepest name made
  // a 100,000-level chain print ~20 GB in 55 s. 5,000 levels printed 50 MB; now ~100 bytes a joint.
  const int depth = 5000;
  int status = -1;
  const std::string output = inspect({deep_chain(test::output_dir("deep"), depth).string()}, &status);
  ASSERT_EQ(status, 0) << output.substr(0, 400);
  EXPECT_LT(output.size(), static_cast<std::size_t>(depth) * 100);
  // Past 16 levels the indentation stops and the depth is written instead; J4999 has no channels.
  EXPECT_NE(output.find("\n4999  " + std::string(32, ' ') + "[depth 4999] J4999    (End Site)\n"), std::string::npos)
      << output.substr(output.size() - 400);
  EXPECT_NE(output.find("\n   3        J3"), std::string::npos) << output.substr(0, 800);
}

TEST(InspectTool, JsonStaysValidWithAJointNameThatIsNotUtf8) {
  // Issue 16, defect 3: a Latin-1 joint name ("Tête") stopped --json with a JSON type error.
  const fs::path path = test::output_dir("latin1") / "latin1.bvh";
  std::ofstream(path) << "HIERARCHY\nROOT T\xeate\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Yrotation Xrotation\n"
                         "End Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.04\n1 2 3\n";
  int status = -1;
  const std::string output = inspect({"--json", path.string()}, &status);
  ASSERT_EQ(status, 0) << output;
  EXPECT_EQ(nlohmann::json::parse(output)["joints"][0]["name"], "T\\xEAte");
}

}  // namespace
}  // namespace dancepro::motion
