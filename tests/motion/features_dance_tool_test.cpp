// The `features --dance` mode (tools/features.cpp), run as a user runs it, against the library.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "dancepro/eval/kinetic_features.hpp"
#include "dancepro/io/npy.hpp"
#include "dancepro/motion/bone_directions.hpp"
#include "dancepro/motion/joint_map.hpp"
#include "dancepro/motion/motion_features.hpp"
#include "support/test_paths.hpp"

namespace dancepro::motion {
namespace {

const std::filesystem::path kDance =
    test::shared_dir() / "data/aistpp/bvh/gBR_sBM_cAll_d04_mBR0_ch01.bvh";

int features(const std::string& arguments, std::string* output) {
  return test::run_command(test::tool_path("features").string() + " --dance " + kDance.string() +
                               " " + arguments,
                           output);
}

struct Reference {
  Motion dance = motion_from_bvh(read_bvh(kDance));
  CanonicalJoints canonical =
      resolve_canonical_joints(load_joint_map("aistpp"), dance.skeleton);
  std::vector<Eigen::Vector3d> positions =
      select_canonical(global_positions(dance), dance.joint_count(), canonical);
};

void expect_equal_as_float(const io::NpyArray& array, std::span<const double> expected) {
  const std::vector<float> ours = array.to<float>();
  ASSERT_EQ(ours.size(), expected.size());
  for (std::size_t i = 0; i < ours.size(); ++i)
    ASSERT_EQ(ours[i], static_cast<float>(expected[i])) << "element " << i;
}

TEST(FeaturesDanceTool, WritesBoneDirectionsAsFramesBySixtyChannels) {
  const Reference ref;
  const auto out = test::output_dir("directions") / "d.npy";
  std::string log;
  ASSERT_EQ(features("--kind directions --out " + out.string(), &log), 0) << log;
  const io::NpyArray array = io::read_npy(out);
  EXPECT_EQ(array.dtype, io::DType::Float32);
  EXPECT_EQ(array.shape, (std::vector<std::int64_t>{ref.dance.frames, 60}));
  const auto directions =
      bone_directions(ref.positions, canonical_bone_lengths(ref.dance.skeleton, ref.canonical));
  expect_equal_as_float(array, {directions.front().data(), 3 * directions.size()});
}

TEST(FeaturesDanceTool, WritesMotionEncFeaturesAsFramesBy126Channels) {
  const Reference ref;
  const auto out = test::output_dir("motion") / "m.npy";
  std::string log;
  ASSERT_EQ(features("--kind motion --skeleton aistpp --out " + out.string(), &log), 0) << log;
  const io::NpyArray array = io::read_npy(out);
  EXPECT_EQ(array.shape, (std::vector<std::int64_t>{ref.dance.frames, 126}));
  expect_equal_as_float(array, motion_features(ref.positions));
}

TEST(FeaturesDanceTool, WritesThe63KineticFeatures) {
  const Reference ref;
  const auto out = test::output_dir("kinetic") / "k.npy";
  std::string log;
  ASSERT_EQ(features("--kind kinetic --out " + out.string(), &log), 0) << log;
  const io::NpyArray array = io::read_npy(out);
  EXPECT_EQ(array.shape, (std::vector<std::int64_t>{63}));
  std::vector<int> joints(kCanonicalJointCount);
  for (int j = 0; j < kCanonicalJointCount; ++j) joints[j] = j;
  eval::KineticFeatureOptions options;
  options.frame_time = 1.0 / ref.dance.fps;
  const Eigen::VectorXd expected =
      eval::kinetic_features(ref.positions, kCanonicalJointCount, joints, options);
  expect_equal_as_float(array, {expected.data(), static_cast<std::size_t>(expected.size())});
}

TEST(FeaturesDanceTool, RejectsAMusicKindAndWritesNothing) {
  const auto out = test::output_dir("bad") / "x.npy";
  std::string log;
  EXPECT_EQ(features("--kind beats --out " + out.string(), &log), 2);
  EXPECT_EQ(log, "error: --kind beats: not a kind of this input\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

// kDance with its `line`-th line (1-based) starting with `value` instead of its first number.
std::filesystem::path dance_with_value(const std::filesystem::path& dir, int line, const std::string& value) {
  std::ifstream in(kDance);
  std::ofstream out(dir / "edited.bvh");
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    if (n == line) text = value + text.substr(text.find(' '));
    out << text << '\n';
  }
  return dir / "edited.bvh";
}

TEST(FeaturesDanceTool, RefusesFeaturesThatOverflowAndNamesTheDance) {
  // Issue 16, defect 5: a root X of 1e308 (a valid double) gave velocities of inf and NaN,
  // written with exit 0. Line 200 is a frame line; its first value is the root's Xposition.
  const auto dir = test::output_dir("overflow");
  const auto bvh = dance_with_value(dir, 200, "1e308");
  std::string log;
  const int code = test::run_command(test::tool_path("features").string() + " --dance " + bvh.string() +
                                         " --kind kinetic --out " + (dir / "x.npy").string(),
                                     &log);
  EXPECT_EQ(code, 2) << log;
  EXPECT_EQ(log.rfind("error: " + bvh.string() + ": kinetic value ", 0), 0u) << log;
  EXPECT_NE(log.find("too large for float32"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.npy"));
  // The MotionEnc features are root-relative differences: the same dance gives finite ones.
  EXPECT_EQ(test::run_command(test::tool_path("features").string() + " --dance " + bvh.string() +
                                  " --kind motion --out " + (dir / "m.npy").string(),
                              &log),
            0)
      << log;
}

TEST(FeaturesDanceTool, ATooShortDanceIsNamedInTheError) {
  // Issue 16, defect 11: "error: kinetic features: need at least 3 frames" named no file.
  const auto dir = test::output_dir("short");
  std::ifstream in(kDance);
  std::ofstream out(dir / "two.bvh");
  std::string text;
  for (int n = 1; std::getline(in, text) && n <= 161; ++n) out << (n == 158 ? "Frames: 2" : text) << '\n';
  out.close();
  std::string log;
  const int code = test::run_command(test::tool_path("features").string() + " --dance " + (dir / "two.bvh").string() +
                                         " --kind kinetic --out " + (dir / "x.npy").string(),
                                     &log);
  EXPECT_EQ(code, 2) << log;
  EXPECT_EQ(log, "error: " + (dir / "two.bvh").string() + ": kinetic features: need at least 3 frames\n");
}

TEST(FeaturesDanceTool, ReportsAMissingDanceWithItsPath) {
  const auto out = test::output_dir("missing") / "x.npy";
  std::string log;
  const int code = test::run_command(
      test::tool_path("features").string() + " --dance /nonexistent/a.bvh --out " + out.string(),
      &log);
  EXPECT_EQ(code, 2);
  EXPECT_EQ(log.rfind("error: /nonexistent/a.bvh: ", 0), 0u) << log;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace dancepro::motion
