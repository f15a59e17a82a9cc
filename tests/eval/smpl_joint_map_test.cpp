#include "dancepro/eval/smpl_joint_map.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/skeleton.hpp"
#include "support/test_paths.hpp"

namespace dancepro::eval {
namespace {

const std::filesystem::path kShippedConfig = std::filesystem::path(DANCEPRO_CONFIG_DIR) / "eval" / "fid_g_joints.yaml";

motion::Skeleton aistpp_skeleton() {
  return motion::skeleton_from_bvh(motion::read_bvh(
      dancepro::test::shared_dir() / "data" / "aistpp" / "bvh" / "gBR_sBM_cAll_d04_mBR0_ch01.bvh"));
}

TEST(SmplJointMap, ShippedConfigIsTheDefault) {
  EXPECT_EQ(read_smpl_roles(kShippedConfig).role, default_smpl_roles().role);
}

TEST(SmplJointMap, DefaultOnAistppIsTheDesignMap) {
  // DESIGN §6.5's map from the 27-joint skeleton, by SMPL joint (the inner shoulders, which
  // §6.5 puts on the zero-length LeftShoulder/RightShoulder, coincide with Spine1).
  const motion::Skeleton skeleton = aistpp_skeleton();
  const SmplJointMap map = resolve_smpl_joints(default_smpl_roles(), motion::kAistppCanonicalJoints);
  const char* expected[kSmplJointCount] = {
      "Hips",     "LeftUpLeg",   "RightUpLeg",     "Spine",           "LeftLeg",   "RightLeg",
      "Spine1",   "LeftFoot",    "RightFoot",      "Spine1",          "LeftToeBase", "RightToeBase",
      "Neck1",    "Spine1",      "Spine1",         "Head",            "LeftArm",   "RightArm",
      "LeftForeArm", "RightForeArm", "LeftHand",   "RightHand",       "LeftHandIndex1", "RightHandIndex1"};
  for (int i = 0; i < kSmplJointCount; ++i)
    EXPECT_EQ(skeleton.names[static_cast<std::size_t>(map.joint[static_cast<std::size_t>(i)])], expected[i])
        << kSmplJointNames[static_cast<std::size_t>(i)];
  EXPECT_EQ(skeleton.offsets[static_cast<std::size_t>(skeleton.find("LeftShoulder"))], Eigen::Vector3d::Zero());
}

TEST(SmplJointMap, LegLengthScaleOfAistppIsAboutSixCentimetresPerUnit) {
  // SMPL leg 0.8129 m (hip → knee → ankle, both sides) over AIST++'s 6.3958 + 7.3389 units.
  const motion::Skeleton skeleton = aistpp_skeleton();
  const double scale =
      smpl_scale_by_leg_length(motion::canonical_bone_lengths(skeleton, motion::kAistppCanonicalJoints));
  // Tolerance: the printed constants' precision (±0.5e-5 of the SMPL leg, ±0.5e-4 of the AIST++
  // one): the quotient is known to about 6e-7, and 1e-5 keeps a margin for the leg's sum.
  EXPECT_NEAR(scale, 0.81291 / 13.7347, 1e-5);
}

TEST(SmplJointMap, ConfigOverridesOneJoint) {
  const auto file = dancepro::test::output_dir("smpl") / "roles.yaml";
  std::ofstream(file) << "smpl:\n  belly: hips\n";
  const SmplRoles roles = read_smpl_roles(file);
  EXPECT_EQ(roles.role[3], "hips");
  EXPECT_EQ(roles.role[0], "hips");
  EXPECT_EQ(roles.role[4], "left_leg");
}

TEST(SmplJointMap, ConfigRejectsAnUnknownRoleOrJoint) {
  const auto dir = dancepro::test::output_dir("smpl");
  std::ofstream(dir / "role.yaml") << "smpl:\n  belly: tail\n";
  std::ofstream(dir / "joint.yaml") << "smpl:\n  tail: hips\n";
  EXPECT_THROW(read_smpl_roles(dir / "role.yaml"), Error);
  EXPECT_THROW(read_smpl_roles(dir / "joint.yaml"), Error);
}

TEST(SmplJointMap, ResolveRejectsANonCanonicalRole) {
  SmplRoles roles = default_smpl_roles();
  roles.role[5] = "tail";
  EXPECT_THROW(resolve_smpl_joints(roles, motion::kAistppCanonicalJoints), Error);
}

}  // namespace
}  // namespace dancepro::eval
