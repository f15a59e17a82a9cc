#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bvh_comparison.hpp"
#include "bvh_samples.hpp"
#include "support/float_tolerance.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/bvh.hpp"
#include "support/test_paths.hpp"

namespace dancepro::motion {
namespace {

namespace fs = std::filesystem;
using test::read_text;

std::vector<fs::path> bvh_files_in(const fs::path& dir) {
  std::vector<fs::path> paths;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".bvh") paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::vector<fs::path> shared_files() { return bvh_files_in(test::shared_dir() / "data/aistpp/bvh"); }

// The 80 amateur dances (DESIGN §3.1), unpacked once per test run under the build tree.
std::vector<fs::path> amateur_files() {
  static const std::vector<fs::path> paths = [] {
    const fs::path dir = test::output_dir("amateur_val");
    const fs::path archive = test::shared_dir() / "data/amateur_val/bvh.tar.xz";
    std::string output;
    const int status = test::run_command("tar -xJf '" + archive.string() + "' -C '" + dir.string() + "'", &output);
    EXPECT_EQ(status, 0) << output;
    return bvh_files_in(dir);
  }();
  return paths;
}

// The text with each line's trailing spaces removed (the AIST++ files end lines with a space).
std::string without_trailing_spaces(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    line.erase(line.find_last_not_of(" \t\r") + 1);
    out += line;
    out += '\n';
  }
  return out;
}

// A hierarchy with every Euler order, position channels in odd places, a joint without
// channels, End Sites with and without children, and two roots.
BvhFile every_layout() {
  using C = ChannelType;
  BvhFile bvh;
  const std::vector<std::vector<C>> orders = {
      {C::Xposition, C::Yposition, C::Zposition, C::Xrotation, C::Yrotation, C::Zrotation},
      {C::Xrotation, C::Zrotation, C::Yrotation},
      {C::Yrotation, C::Xrotation, C::Zrotation},
      {C::Yrotation, C::Zrotation, C::Xrotation},
      {C::Zrotation, C::Xrotation, C::Yrotation},
      {C::Zrotation, C::Yrotation, C::Xrotation, C::Zposition},
      {},
      {C::Yposition}};
  const std::vector<int> parents = {-1, 0, 1, 0, 3, 4, -1, 6};
  for (std::size_t j = 0; j < orders.size(); ++j) {
    BvhJoint joint;
    joint.name = "joint_" + std::to_string(j);
    joint.parent = parents[j];
    joint.offset = Eigen::Vector3d(0.1 * static_cast<double>(j), -1.0 / 3, 2.5e-7);
    joint.channels = orders[j];
    bvh.joints.push_back(joint);
  }
  bvh.joints[2].end_site = Eigen::Vector3d(0, 1, 0);
  bvh.joints[4].end_site = Eigen::Vector3d(0, 0, -1);  // has a child as well
  bvh.joints[7].end_site = Eigen::Vector3d(1e-9, 0, 0);
  bvh.frame_count = 3;
  bvh.frame_time = 1.0 / 30;
  for (int i = 0; i < 3 * bvh.channel_count(); ++i) bvh.values.push_back(i * 1.25 - 7);
  return bvh;
}

// --- round trips on the real files --------------------------------------------------------

// read → write (default 6 decimals) → read keeps the hierarchy, and the values within `tolerance`.
void expect_round_trips(const std::vector<fs::path>& paths, double tolerance) {
  for (const fs::path& path : paths) {
    const BvhFile bvh = read_bvh(path);
    const BvhFile back = parse_bvh(format_bvh(bvh));
    EXPECT_TRUE(test::same_hierarchy(bvh, back)) << path;
    EXPECT_LE(test::max_value_difference(bvh, back), tolerance) << path;
  }
}

TEST(BvhWriter, RoundTripsEveryValAndTestFileExactly) {
  const auto paths = shared_files();
  ASSERT_EQ(paths.size(), 40u);
  expect_round_trips(paths, 0.0);  // 6 decimals in, 6 out
}

TEST(BvhWriter, ReproducesTheAistppTextLineForLine) {
  for (const fs::path& path : shared_files()) {
    const std::string text = read_text(path);
    EXPECT_EQ(format_bvh(parse_bvh(text)), without_trailing_spaces(text)) << path;
  }
}

TEST(BvhWriter, RoundTripsEveryAmateurFileWithinAMicro) {
  const auto paths = amateur_files();
  ASSERT_EQ(paths.size(), 80u);
  // Tolerance: the writer's 6 decimals keep any value given with ≤ 6 exactly (the same decimal
  // string reads back to the same double); 0.5e-6 covers one with more, plus a rounding at 360.
  expect_round_trips(paths, 0.5e-6 + test::rounding_bound(360, {2}, test::kFloat64Roundoff));
}

TEST(BvhWriter, ReproducesTheAmateurTextWithFourDecimals) {
  for (const fs::path& path : amateur_files()) {
    const std::string text = read_text(path);
    EXPECT_EQ(format_bvh(parse_bvh(text), {.decimals = 4}), without_trailing_spaces(text)) << path;
  }
}

// --- what the writer keeps --------------------------------------------------------------------

TEST(BvhWriter, KeepsEveryChannelOrderEndSiteAndRoot) {
  const BvhFile bvh = every_layout();
  const BvhFile back = parse_bvh(format_bvh(bvh, {.decimals = kShortestRoundTrip}));
  EXPECT_TRUE(test::same_hierarchy(bvh, back));
  EXPECT_EQ(back.values, bvh.values);
}

TEST(BvhWriter, ShortestRoundTripIsLossless) {
  BvhFile bvh = every_layout();
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-360, 360);
  for (double& v : bvh.values) v = angle(random);
  bvh.values[0] = 1e300;
  bvh.values[1] = -4.9e-324;
  EXPECT_EQ(parse_bvh(format_bvh(bvh, {.decimals = kShortestRoundTrip})).values, bvh.values);
}

TEST(BvhWriter, RoundsValuesToTheRequestedDecimals) {
  BvhFile bvh = every_layout();
  bvh.values[0] = 1.23456;
  bvh.values[1] = -0.5;
  const std::string text = format_bvh(bvh, {.decimals = 2});
  EXPECT_NE(text.find("\n1.23 -0.50 "), std::string::npos) << text;
  const BvhFile back = parse_bvh(text);
  // Tolerance: 2 decimals round by ≤ 0.005, and reading back by a rounding of ≤ 100.
  EXPECT_LE(test::max_value_difference(bvh, back), 0.005 + test::rounding_bound(100, {2}, test::kFloat64Roundoff));
}

TEST(BvhWriter, WritesFrameTimeThatReadsBackExactly) {
  BvhFile bvh = every_layout();
  bvh.frame_time = 0.016667;  // as the AIST++ files say
  EXPECT_NE(format_bvh(bvh).find("\nFrame Time: 0.016667\n"), std::string::npos);
  bvh.frame_time = 1.0 / 60;  // not exact in 6 decimals
  const std::string text = format_bvh(bvh);
  EXPECT_NE(text.find("\nFrame Time: 0.016666666666666666\n"), std::string::npos) << text;
  EXPECT_EQ(parse_bvh(text).frame_time, 1.0 / 60);
}

TEST(BvhWriter, WritesOffsetsThatReadBackExactly) {
  const BvhFile bvh = every_layout();  // offsets of 1/3 and 2.5e-7 do not fit 6 decimals
  const BvhFile back = parse_bvh(format_bvh(bvh));
  for (int j = 0; j < bvh.joint_count(); ++j) EXPECT_EQ(back.joints[j].offset, bvh.joints[j].offset);
}

TEST(BvhWriter, WritesTheLineLayoutBlenderReads) {
  // Blender's importer: the name line, "{", OFFSET, CHANNELS, each on its own line.
  std::istringstream text(format_bvh(every_layout()));
  std::vector<std::string> lines;
  for (std::string line; std::getline(text, line);) lines.push_back(line.substr(line.find_first_not_of('\t')));
  int joints = 0;
  for (std::size_t i = 0; i + 3 < lines.size(); ++i) {
    if (lines[i].rfind("ROOT ", 0) != 0 && lines[i].rfind("JOINT ", 0) != 0) continue;
    ++joints;
    EXPECT_EQ(lines[i + 1], "{");
    EXPECT_EQ(lines[i + 2].rfind("OFFSET ", 0), 0u) << lines[i + 2];
    EXPECT_EQ(lines[i + 3].rfind("CHANNELS ", 0), 0u) << lines[i + 3];
  }
  EXPECT_EQ(joints, 8);
  EXPECT_NE(std::find(lines.begin(), lines.end(), "CHANNELS 0"), lines.end());
  EXPECT_NE(std::find(lines.begin(), lines.end(), "Frames: 3"), lines.end());
}

// Blender's own importer (DESIGN §4.1) reads what the writer wrote: the bones and the frame count.
// Skipped where Debian's `blender` is not installed (it is no build dependency).
void expect_blender_imports(const BvhFile& bvh, const std::string& name) {
  if (test::run_command("command -v blender") != 0) GTEST_SKIP() << "blender is not installed";
  const fs::path file = test::output_dir("blender") / (name + ".bvh");
  write_bvh(file, bvh);
  const fs::path script = fs::path(__FILE__).parent_path() / "blender_import_bvh.py";
  std::string command = "blender -b --factory-startup --python-exit-code 3 --python '" + script.string() +
                        "' -- '" + file.string() + "' " + std::to_string(bvh.frame_count);
  for (const BvhJoint& joint : bvh.joints) {
    command += ' ';
    command += joint.name;
  }
  std::string output;
  EXPECT_EQ(test::run_command(command, &output), 0) << output;
}

TEST(BvhWriter, WritesAnAistppDanceThatBlenderImports) {
  expect_blender_imports(read_bvh(shared_files().front()), "aistpp");
}

TEST(BvhWriter, WritesEveryLayoutSoThatBlenderImportsIt) {
  expect_blender_imports(every_layout(), "every_layout");
}

// --- what the writer refuses ------------------------------------------------------------------

TEST(BvhWriter, RejectsJointsOutOfDepthFirstOrder) {
  BvhFile bvh = every_layout();
  bvh.joints[5].parent = 1;  // joint_1's subtree was closed by joint_3, a sibling of it
  EXPECT_THROW(format_bvh(bvh), std::invalid_argument);
}

TEST(BvhWriter, RejectsAValueCountThatDoesNotMatchTheFrames) {
  BvhFile bvh = every_layout();
  bvh.values.pop_back();
  EXPECT_THROW(format_bvh(bvh), std::invalid_argument);
}

TEST(BvhWriter, RejectsNamesThatWouldNotReadBack) {
  BvhFile bvh = every_layout();
  bvh.joints[1].name = "left arm";
  EXPECT_THROW(format_bvh(bvh), std::invalid_argument);
}

TEST(BvhWriter, RejectsAnUnprintableDecimalsOption) {
  EXPECT_THROW(format_bvh(every_layout(), {.decimals = 18}), std::invalid_argument);
}

// --- files ---------------------------------------------------------------------------------------

TEST(BvhWriter, WritesAFileThatReadsBack) {
  const fs::path out = test::output_dir("write") / "dance.bvh";
  const BvhFile bvh = read_bvh(shared_files().front());
  write_bvh(out, bvh);
  EXPECT_TRUE(test::same_hierarchy(read_bvh(out), bvh));
}

TEST(BvhWriter, LeavesNothingBehindWhenTheFolderIsMissing) {
  const fs::path dir = test::output_dir("missing");
  EXPECT_THROW(write_bvh(dir / "absent" / "dance.bvh", every_layout()), Error);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace dancepro::motion
