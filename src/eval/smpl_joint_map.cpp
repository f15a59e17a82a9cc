#include "dancepro/eval/smpl_joint_map.hpp"

#include <Eigen/Core>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

// SMPL's kinematic-tree offsets (metres) of the knees and ankles from their parents, as the
// AIST++-trained generators' visualisers carry them (`smpl_offsets` rows 4, 5, 7, 8).
const Eigen::Vector3d kSmplLeftKnee(0.04345142, -0.38646945, 0.008037);
const Eigen::Vector3d kSmplRightKnee(-0.04325663, -0.38368791, -0.00484304);
const Eigen::Vector3d kSmplLeftAnkle(-0.01479032, -0.42687458, -0.037428);
const Eigen::Vector3d kSmplRightAnkle(0.01905555, -0.4200455, -0.03456167);

int role_index(const std::string& role, std::string_view smpl) {
  const int c = motion::canonical_role_index(role);
  if (c < 0)
    throw Error("FID_g joints: SMPL '" + std::string(smpl) + "' is mapped to '" + role +
                "', which is not a canonical role");
  return c;
}

}  // namespace

SmplRoles default_smpl_roles() {
  return {{"hips",      "left_up_leg", "right_up_leg", "spine",         "left_leg",       "right_leg",
           "spine1",    "left_foot",   "right_foot",   "spine1",        "left_toe",       "right_toe",
           "neck",      "spine1",      "spine1",       "head",          "left_arm",       "right_arm",
           "left_fore_arm", "right_fore_arm", "left_hand", "right_hand", "left_hand_index", "right_hand_index"}};
}

io::ConfigSchema smpl_role_schema(SmplRoles& roles) {
  std::vector<std::string> choices(motion::kCanonicalRoles.begin(), motion::kCanonicalRoles.end());
  io::ConfigSchema schema;
  for (std::size_t i = 0; i < kSmplJointNames.size(); ++i) {
    const std::string smpl(kSmplJointNames[i]);
    schema.emplace_back("smpl." + smpl, &roles.role[i], "canonical role that plays SMPL '" + smpl + "'", choices);
  }
  return schema;
}

SmplRoles read_smpl_roles(const std::filesystem::path& file) {
  SmplRoles roles = default_smpl_roles();
  io::load_config(smpl_role_schema(roles), file, {});
  return roles;
}

SmplJointMap resolve_smpl_joints(const SmplRoles& roles, const motion::CanonicalJoints& canonical) {
  SmplJointMap map;
  for (std::size_t i = 0; i < kSmplJointNames.size(); ++i)
    map.joint[i] = canonical[static_cast<std::size_t>(role_index(roles.role[i], kSmplJointNames[i]))];
  return map;
}

double smpl_scale_by_leg_length(const motion::BoneLengths& bone_lengths) {
  const auto length = [&](std::string_view role) {
    return bone_lengths[static_cast<std::size_t>(motion::canonical_role_index(role))];
  };
  // Bone left_leg runs hip → knee and bone left_foot knee → ankle (motion/canonical.hpp).
  const double skeleton_leg =
      0.5 * (length("left_leg") + length("left_foot") + length("right_leg") + length("right_foot"));
  if (!(skeleton_leg > 0)) throw Error("FID_g scale: the skeleton's legs have zero length");
  const double smpl_leg =
      0.5 * (kSmplLeftKnee.norm() + kSmplLeftAnkle.norm() + kSmplRightKnee.norm() + kSmplRightAnkle.norm());
  return smpl_leg / skeleton_leg;
}

}  // namespace dancepro::eval
