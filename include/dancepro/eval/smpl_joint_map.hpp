// Which joint of a skeleton plays each of the 24 SMPL joints that the geometric (FID_g)
// features are written for (DESIGN §6.5), and the scale that brings its units to SMPL metres.
//
// The map is a config (YAML, `smpl.<smpl name>: <skeleton joint name>`), because it is an
// approximation worth reporting: the AIST++ default maps e.g. both `spine` and `chest` to
// Spine1. configs/eval/smpl_joints_aistpp27.yaml is the default written out.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include "dancepro/io/config.hpp"
#include "dancepro/motion/skeleton.hpp"

namespace dancepro::eval {

inline constexpr int kSmplJointCount = 24;

// SMPL-24 in the order of the AIST++ manual features (`SMPL_JOINT_NAMES`).
inline constexpr std::array<std::string_view, kSmplJointCount> kSmplJointNames = {
    "root",  "lhip",        "rhip",        "belly",  "lknee",     "rknee",     "spine",  "lankle",
    "rankle", "chest",      "ltoes",       "rtoes",  "neck",      "linshoulder", "rinshoulder", "head",
    "lshoulder", "rshoulder", "lelbow",    "relbow", "lwrist",    "rwrist",    "lhand",  "rhand"};

// Skeleton joint names, one per SMPL joint in kSmplJointNames order.
struct SmplJointNames {
  std::array<std::string, kSmplJointCount> skeleton_joint;
};

// DESIGN §6.5's map for the 27-joint AIST++ skeleton.
SmplJointNames aistpp_smpl_joint_names();

// The config schema over `names` (paths `smpl.root`, …), for io::load_config / dump_config.
io::ConfigSchema smpl_joint_schema(SmplJointNames& names);

// The AIST++ default overridden by `file` (io::load_config rules: unknown keys are errors).
SmplJointNames read_smpl_joint_names(const std::filesystem::path& file);

// Skeleton joint index per SMPL joint. Throws dancepro::Error naming a joint the skeleton lacks.
struct SmplJointMap {
  std::array<int, kSmplJointCount> joint{};
};
SmplJointMap resolve_smpl_joints(const motion::Skeleton& skeleton, const SmplJointNames& names);

// Metres per skeleton unit: the SMPL template's leg length (hip → knee → ankle, mean of both
// sides; 0.8129 m) over the skeleton's, measured between the mapped joints in the rest pose.
// 0.0592 for AIST++ (leg 13.73 units), which DESIGN §6.5 rounds to ≈ 0.06.
double smpl_scale_by_leg_length(const motion::Skeleton& skeleton, const SmplJointMap& map);

}  // namespace dancepro::eval
