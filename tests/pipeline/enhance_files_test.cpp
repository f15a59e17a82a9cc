// `enhance` on dancers' files as they come (tests/support/dancer_files.hpp): skeletons, names,
// channel orders, axes, units and rates that no training file has. Each output keeps its input's
// layout, poses its extra joints as the input did, and imports in Blender with the pose that its
// FK gives.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <ostream>
#include <string>

#include "dancepro/motion/motion.hpp"
#include "dancepro/pipeline/enhance.hpp"
#include "pipeline_fixtures.hpp"
#include "support/test_paths.hpp"

namespace dancepro::pipeline {
namespace {

namespace fs = std::filesystem;
using testing::frame_distance;
using testing::positions;
using testing::shipped_enhancer;
using testing::val_inputs;

struct DancerFile {
  std::string name;
  std::function<motion::BvhFile(const motion::BvhFile&)> make;
  std::string map;  // the preset `auto` must choose
};

// gtest names the parameter in each test's listing (ctest shows it): the file's name, not its bytes.
void PrintTo(const DancerFile& file, std::ostream* os) { *os << file.name; }

std::vector<DancerFile> dancer_files() {
  return {
      {"collar19_30fps_zxy", [](const motion::BvhFile& a) { return test::at_rate(test::collar19(a), 30); }, "collar19"},
      {"h36m17", [](const motion::BvhFile& a) { return test::h36m17(a); }, "h36m"},
      {"smpl24_names", [](const motion::BvhFile& a) { return test::smpl_named(a); }, "smpl24"},
      {"mixamo_names", [](const motion::BvhFile& a) { return test::mixamo_named(a); }, "mixamo"},
      {"cmu_fingers_120fps",
       [](const motion::BvhFile& a) {
         return test::at_rate(test::with_extra_joints(a, "LeftHand", {"LThumb", "LeftFingerBase"}), 120);
       },
       "aistpp"},
      {"z_up_centimetres_xyz",
       [](const motion::BvhFile& a) {
         return test::with_rotation_order(test::scaled(test::z_up(a), 100 * 0.82 / 13.7347), "XYZ");
       },
       "aistpp"},
      {"one_spine", [](const motion::BvhFile& a) { return test::one_spine(a); }, "aistpp"},
      {"facing_x", [](const motion::BvhFile& a) { return test::turned(a, 90); }, "aistpp"},
      {"humanoid_reference_root_30fps", [](const motion::BvhFile& a) { return test::at_rate(test::humanoid_suffixed(a), 30); },
       "humanoid"},
      {"prop_in_hand_yxz",
       [](const motion::BvhFile& a) { return test::with_rotation_order(test::with_extra_joints(a, "RightHand", {"Fan"}), "YXZ"); },
       "aistpp"},
  };
}

EnhanceResult enhance_dancer_file(const motion::BvhFile& bvh, EnhanceMode mode) {
  EnhanceOptions options;
  options.mode = mode;
  return shipped_enhancer().enhance(bvh, "dance.bvh", val_inputs().song, "song.mp3", options);
}

class DancerFiles : public ::testing::TestWithParam<DancerFile> {};

TEST_P(DancerFiles, EnhanceWritesTheDanceOnItsOwnSkeleton) {
  const motion::BvhFile input = GetParam().make(val_inputs().bvh);
  const EnhanceResult result = enhance_dancer_file(input, EnhanceMode::Full);
  EXPECT_EQ(result.rig.map_name, GetParam().map);
  testing::expect_same_layout(result.bvh, input);
  EXPECT_EQ(result.bvh.frame_count, input.frame_count);
  EXPECT_EQ(result.bvh.frame_time, input.frame_time);
  for (const double v : result.bvh.values) ASSERT_TRUE(std::isfinite(v));
  // Joints the networks do not know keep their own rotations, retimed: at an output frame that
  // shows a whole input frame, their local rotation is that frame's.
  const motion::Motion in = motion::motion_from_bvh(input), out = motion::motion_from_bvh(result.bvh);
  for (const char* extra : {"LThumb", "Fan"}) {
    const int j = in.skeleton.find(extra);
    if (j < 0) continue;
    for (std::size_t i = 0; i < result.alignment.size(); ++i) {
      const double source = result.alignment[i];
      if (source != std::floor(source)) continue;
      ASSERT_LT(out.rotation(static_cast<int>(i), j).angularDistance(in.rotation(static_cast<int>(source), j)), 1e-9);
    }
  }
}

TEST_P(DancerFiles, AlignModeKeepsThePosesOfTheInput) {
  const motion::BvhFile input = GetParam().make(val_inputs().bvh);
  const EnhanceResult result = enhance_dancer_file(input, EnhanceMode::Align);
  const auto a = positions(input), b = positions(result.bvh);
  int checked = 0;
  for (std::size_t i = 0; i < result.alignment.size(); ++i) {
    const double source = result.alignment[i];
    if (source != std::floor(source)) continue;
    ++checked;
    // float64 round-off over the Euler round trip, × the file's scale (up to ~100 units).
    ASSERT_LT(frame_distance(b, static_cast<int>(i), a, static_cast<int>(source), input.joint_count()), 1e-7)
        << "frame " << i;
  }
  EXPECT_GT(checked, 0);
}

// Blender imports the output, and poses it where its FK says. Skipped without Debian's blender.
TEST_P(DancerFiles, BlenderImportsTheOutputWithItsPose) {
  if (test::run_command("command -v blender") != 0) GTEST_SKIP() << "blender is not installed";
  const motion::BvhFile input = GetParam().make(val_inputs().bvh);
  const EnhanceResult result = enhance_dancer_file(input, EnhanceMode::Full);
  const fs::path file = test::output_dir("blender") / (GetParam().name + ".bvh");
  motion::write_bvh(file, result.bvh);
  const int last = static_cast<int>(result.bvh.frame_count - 1);
  const std::vector<int> frames = {0, last / 2, last};
  std::string command = "blender -b --factory-startup --python-exit-code 3 --python '" +
                        (fs::path(__FILE__).parent_path() / "blender_pose_bvh.py").string() + "' -- '" + file.string() + "'";
  for (const int f : frames) command += " " + std::to_string(f);
  std::string output;
  ASSERT_EQ(test::run_command(command, &output), 0) << output;
  const auto at = output.find("POSES ");
  ASSERT_NE(at, std::string::npos) << output;
  const nlohmann::json poses = nlohmann::json::parse(output.substr(at + 6, output.find('\n', at) - at - 6));
  const motion::BvhFile written = motion::read_bvh(file);
  const auto fk = positions(written);
  const int joints = written.joint_count();
  // Blender works in float32: ~1e-7 relative of positions up to ~150 units.
  double scale = 0;
  for (const auto& p : fk) scale = std::max(scale, p.norm());
  for (const int f : frames) {
    const auto& pose = poses.at(std::to_string(f));
    ASSERT_EQ(pose.size(), static_cast<std::size_t>(joints));
    for (int j = 0; j < joints; ++j) {
      const auto& head = pose.at(written.joints[j].name);
      const Eigen::Vector3d blender(head[0].get<double>(), head[1].get<double>(), head[2].get<double>());
      EXPECT_LT((blender - fk[static_cast<std::size_t>(f) * joints + j]).norm(), 1e-5 * std::max(scale, 1.0))
          << written.joints[j].name << " at frame " << f;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Enhance, DancerFiles, ::testing::ValuesIn(dancer_files()),
                         [](const ::testing::TestParamInfo<DancerFile>& file) { return file.param.name; });

}  // namespace
}  // namespace dancepro::pipeline
