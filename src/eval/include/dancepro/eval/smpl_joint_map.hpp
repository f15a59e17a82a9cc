// Which canonical joint (motion/canonical.hpp) plays each of the 24 SMPL joints that the
// geometric (FID_g) features are written for (DESIGN §6.5), and the scale that brings skeleton
// units to SMPL metres. Going through the canonical roles makes FID_g work on every skeleton that
// has a joint map (AIST++, CMU, Mixamo, …).
//
// The map is a config (YAML, `smpl.<SMPL joint>: <canonical role>`), because it is an
// approximation worth reporting: e.g. both `spine` and `chest` are the canonical spine1.
// configs/eval/fid_g_joints.yaml is the default written out.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include "dancepro/io/config.hpp"
#include "dancepro/motion/canonical.hpp"

namespace dancepro::eval {

inline constexpr int kSmplJointCount = 24;

// SMPL-24 in the order of the AIST++ manual features (`SMPL_JOINT_NAMES`).
inline constexpr std::array<std::string_view, kSmplJointCount> kSmplJointNames = {
    "root",      "lhip",      "rhip",   "belly",  "lknee",       "rknee",       "spine", "lankle",
    "rankle",    "chest",     "ltoes",  "rtoes",  "neck",        "linshoulder", "rinshoulder", "head",
    "lshoulder", "rshoulder", "lelbow", "relbow", "lwrist",      "rwrist",      "lhand", "rhand"};

// Canonical role names (motion::kCanonicalRoles), one per SMPL joint in kSmplJointNames order.
struct SmplRoles {
  std::array<std::string, kSmplJointCount> role;
};

// DESIGN §6.5's AIST++ map expressed in roles (root→hips, lknee→left_leg, belly→spine, spine and
// chest→spine1, neck→neck, lshoulder→left_arm, lwrist→left_hand, lhand→left_hand_index, …).
// §6.5 maps the inner shoulders to AIST++'s zero-length LeftShoulder/RightShoulder, which sit
// exactly on Spine1, so spine1 plays them here; no feature reads them anyway.
SmplRoles default_smpl_roles();

// The config schema over `roles` (paths `smpl.root`, …), for io::load_config / dump_config.
io::ConfigSchema smpl_role_schema(SmplRoles& roles);

// The default overridden by `file` (io::load_config rules: an unknown key or role is an error).
SmplRoles read_smpl_roles(const std::filesystem::path& file);

// Index into a skeleton's joints per SMPL joint.
struct SmplJointMap {
  std::array<int, kSmplJointCount> joint{};
};

// The skeleton joints of `roles` through the skeleton's canonical joints. Throws
// dancepro::Error for a name that is not a canonical role.
SmplJointMap resolve_smpl_joints(const SmplRoles& roles, const motion::CanonicalJoints& canonical);

// Metres per skeleton unit: the SMPL template's leg length (hip → knee → ankle, mean of both
// sides: 0.8129 m) over the skeleton's (ℓ_leg + ℓ_foot of the canonical bones, mean of both
// sides): 0.0592 for AIST++ (13.73 units), which DESIGN §6.5 rounds to ≈ 0.06.
double smpl_scale_by_leg_length(const motion::BoneLengths& bone_lengths);

}  // namespace dancepro::eval
