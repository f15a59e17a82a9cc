#include "dancepro/augment/augment_dance.hpp"

#include <gtest/gtest.h>

#include "support/float_tolerance.hpp"
#include <nlohmann/json.hpp>

#include <fstream>

#include "dancepro/augment/temporal_disturbance.hpp"
#include "dancepro/eval/pose_error.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "dancepro/motion/canonical.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "shared_inputs.hpp"
#include "support/test_paths.hpp"

namespace dancepro::augment {
namespace {

motion::Motion professional(const std::string& name) {
  return motion::motion_from_bvh(
      motion::read_bvh(professional_bvh_dir() / (name + ".bvh")));
}

// The 20 non-root canonical joints of the AIST++ skeleton (DESIGN §6.7's PoseError joints).
std::vector<int> canonical_bone_joints() {
  return {motion::kAistppCanonicalJoints.begin() + 1, motion::kAistppCanonicalJoints.end()};
}

// A short val dance (426 frames) keeps the IK tests quick.
const std::string kDance = "gHO_sBM_cAll_d20_mHO5_ch01";

TEST(AnalyseDance, BeatsAndKeyPointsAreTheAuthorsOnEveryValDance) {
  const auto manifest = amateur_val_manifest();
  for (const auto& item : manifest["items"]) {
    if (item["k"] != 1) continue;  // the four copies share beats and key points
    const auto analysis = analyse_dance(professional(item["professional"]), AugmentConfig{});
    EXPECT_EQ(analysis.beats, item["kinematic_beats"].get<std::vector<int>>()) << item["name"];
    EXPECT_EQ(analysis.keys.frames, item["keypoints"].get<std::vector<int>>()) << item["name"];
    EXPECT_TRUE(analysis.keys.snapped);
  }
}

// The authors' amateur BVH of `name` (unpacked from the shared archive into the test's folder).
motion::Motion authors_amateur(const std::string& name) {
  const auto dir = test::output_dir("amateur_val");
  const std::string command = "tar -xJf '" +
                              (test::shared_dir() / "data/amateur_val/bvh.tar.xz").string() +
                              "' -C '" + dir.string() + "' '" + name + ".bvh'";
  if (test::run_command(command) != 0) throw Error(command, "failed");
  return motion::motion_from_bvh(motion::read_bvh(dir / (name + ".bvh")));
}

TEST(AugmentDance, TheAuthorsStreamAndQuirksRemakeTheAuthorsAmateur) {
  const auto manifest = amateur_val_manifest();
  for (const auto& item : manifest["items"]) {
    if (item["professional"] != kDance || item["k"] != 2) continue;
    AugmentConfig config;
    config.quirks = "authors";
    config.rng = "numpy";
    auto stream = UniformStream::numpy_seeded(item["seed"].get<std::uint32_t>());
    const auto pro = professional(kDance);
    const auto amateur = augment_dance(pro, config, stream);
    // Tolerances: the manifest prints shifts and weights to 6 decimals (±0.5e-6), and ours
    // are float64 values of a tanh (≤ 50 frames: a few roundings at 50).
    const double printed = 0.5e-6 + dancepro::test::rounding_bound(50, {4}, dancepro::test::kFloat64Roundoff);
    for (std::size_t n = 0; n < amateur.keys.frames.size(); ++n) {
      EXPECT_NEAR(amateur.shifts[n], item["keypoint_shifts"][n].get<double>(), printed);
      for (int j = 0; j < 27; ++j)
        EXPECT_NEAR(amateur.key_weights[n * 27 + j], item["keypoint_weights"][n][j].get<double>(), printed);
    }
    EXPECT_EQ(amateur.hemisphere_flips, item["lerp_sign_flip_frames"].get<int>());
    const auto gt = io::read_npy(test::shared_dir() / "data/amateur_val" /
                                 item["gt_index"].get<std::string>()).to<double>();
    ASSERT_EQ(gt.size(), amateur.gt_index.size());
    // Tolerance: the same float64 inverse warp as the authors', in another order of operations
    // at frame numbers < 720 (a few roundings, 1e-13); 1e-9 keeps their float64 matrix() route.
    for (std::size_t j = 0; j < gt.size(); ++j) ASSERT_NEAR(amateur.gt_index[j], gt[j], 1e-9) << j;

    // Their file holds Euler angles at 4 decimals of their IK's output; ours goes through our IK.
    const auto theirs = motion::global_positions(authors_amateur(item["name"]));
    const auto ours = motion::global_positions(amateur.motion);
    const double pe = eval::pose_error(ours, theirs, pro.joint_count(), canonical_bone_joints());
    RecordProperty("mean_position_difference", std::to_string(pe));
    // Tolerance from their file's precision: 4 decimals of a degree (±8.7e-7 rad) per channel,
    // 3 channels a joint, along chains of 9 joints of the 44-unit reach: 9 · 3 · 8.7e-7 · 44 ≈
    // 1.0e-3 at most (their positions and ours differ by that rounding, our IK's own being far
    // smaller).
    EXPECT_LT(pe, 9 * 3 * (0.5e-4 * 3.14159 / 180) * 44);
    return;
  }
  FAIL() << kDance << " copy 2 not in the manifest";
}

TEST(AugmentDance, KeyPointsAreStrictlyIncreasingAndInsideTheClip) {
  const auto pro = professional(kDance);
  AugmentConfig config;
  config.spatial.enabled = false;
  auto stream = UniformStream::seeded(1);
  const auto amateur = augment_dance(pro, config, stream);
  const auto& keys = amateur.keys.frames;
  ASSERT_GE(keys.size(), 4u);
  EXPECT_EQ(keys.front(), 0);
  EXPECT_EQ(keys.back(), pro.frames - 1);
  for (std::size_t n = 1; n < keys.size(); ++n) EXPECT_LT(keys[n - 1], keys[n]);
  for (std::size_t n = 1; n < keys.size(); ++n)
    EXPECT_LT(keys[n - 1] + amateur.shifts[n - 1], keys[n] + amateur.shifts[n]);
}

TEST(AugmentDance, WithoutTheTemporalPartTheGroundTruthIsTheIdentity) {
  const auto pro = professional(kDance);
  AugmentConfig config;
  config.temporal.enabled = false;
  config.spatial.enabled = false;
  auto stream = UniformStream::seeded(2);
  const auto amateur = augment_dance(pro, config, stream);
  for (int j = 0; j < pro.frames; ++j) ASSERT_EQ(amateur.gt_index[j], j);
  EXPECT_EQ(amateur.motion.rotations, pro.rotations);
}

TEST(AugmentDance, UnitWeightsAndZeroShiftsGiveTheInputBack) {
  // The full path, IK included: weights alpha·tanh + beta with alpha 0, beta 1 are all 1, and
  // shifts 50·0 + 0 are 0.
  const auto pro = professional(kDance);
  AugmentConfig config;
  config.spatial.alpha = 0;
  config.spatial.beta = 1;
  config.temporal.alpha = 0;
  auto stream = UniformStream::seeded(3);
  const auto amateur = augment_dance(pro, config, stream);
  for (double w : amateur.key_weights) ASSERT_EQ(w, 1.0);
  for (double s : amateur.shifts) ASSERT_EQ(s, 0.0);
  const auto a = motion::global_positions(amateur.motion), b = motion::global_positions(pro);
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  // Not a rounding bound: IK from the professional's own positions stops after its iterations
  // at the damped solver's residual, a few 1e-7 units (not an exact zero), so 1e-6 of the
  // 44-unit reach; float64 rounding adds ~1e-12.
  EXPECT_LT(worst, 1e-6);
}

TEST(AugmentDance, WarpingTheAmateurByItsGroundTruthGivesTheProfessionalBack) {
  const auto pro = professional(kDance);
  AugmentConfig config;
  config.spatial.enabled = false;
  const auto joints = canonical_bone_joints();
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    auto stream = UniformStream::seeded(seed);
    const auto amateur = augment_dance(pro, config, stream);
    const auto back = sample_frames(amateur.motion, amateur.gt_index, RotationBlend::Slerp);
    const double pe = eval::pose_error(motion::root_relative_positions(back),
                                       motion::root_relative_positions(pro), pro.joint_count(), joints);
    // Not a rounding bound: sampling the warped frames back at fractional sources interpolates
    // twice (slerp of slerps), which differs from the original by the poses' curvature between
    // frames, a few hundredths of a unit; 0.05 against the untouched copy's ≥ 0.5 (below).
    EXPECT_LE(pe, 0.05) << "seed " << seed;
    const double untouched = eval::pose_error(motion::root_relative_positions(amateur.motion),
                                              motion::root_relative_positions(pro), pro.joint_count(), joints);
    EXPECT_GT(untouched, 10 * pe) << "seed " << seed;  // the warp did move the poses
  }
}

TEST(AugmentDance, TheSameStreamGivesTheSameAmateur) {
  const auto pro = professional(kDance);
  const AugmentConfig config;
  auto a = UniformStream::seeded(9), b = UniformStream::seeded(9);
  const auto first = augment_dance(pro, config, a, 2);
  const auto second = augment_dance(pro, config, b, 1);
  EXPECT_EQ(first.gt_index, second.gt_index);
  EXPECT_EQ(first.motion.root_positions, second.motion.root_positions);
  ASSERT_EQ(first.motion.rotations.size(), second.motion.rotations.size());
  for (std::size_t i = 0; i < first.motion.rotations.size(); ++i)
    ASSERT_EQ(first.motion.rotations[i].coeffs(), second.motion.rotations[i].coeffs()) << i;
}

TEST(AnalyseDance, RejectsADanceTooShortForItsKeyPoints) {
  auto pro = professional(kDance);
  pro.frames = 3;
  pro.rotations.resize(3 * static_cast<std::size_t>(pro.joint_count()));
  pro.root_positions.resize(3);
  EXPECT_THROW(analyse_dance(pro, AugmentConfig{}), Error);
}

TEST(AnalyseDance, RejectsASkeletonWithoutTheJointsToBlend) {
  auto pro = professional(kDance);
  pro.skeleton.names[19] = "LeftElbow";  // was LeftForeArm
  try {
    analyse_dance(pro, AugmentConfig{});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("LeftForeArm"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dancepro::augment
