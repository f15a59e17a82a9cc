#include "dancepro/eval/smpl_joint_map.hpp"

#include <Eigen/Core>
#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

int smpl_index(std::string_view name) {
  for (int i = 0; i < kSmplJointCount; ++i)
    if (kSmplJointNames[static_cast<std::size_t>(i)] == name) return i;
  return -1;
}

// SMPL's kinematic-tree offsets (metres) of the knees and ankles from their parents, as the
// AIST++-trained generators' visualisers carry them (`smpl_offsets` indices 4, 5, 7, 8).
const Eigen::Vector3d kSmplLeftKnee(0.04345142, -0.38646945, 0.008037);
const Eigen::Vector3d kSmplRightKnee(-0.04325663, -0.38368791, -0.00484304);
const Eigen::Vector3d kSmplLeftAnkle(-0.01479032, -0.42687458, -0.037428);
const Eigen::Vector3d kSmplRightAnkle(0.01905555, -0.4200455, -0.03456167);

}  // namespace

SmplJointNames aistpp_smpl_joint_names() {
  // DESIGN §6.5: hips and legs one to one; belly→Spine, spine and chest→Spine1, neck→Neck1;
  // the inner shoulders are the clavicle joints, the SMPL shoulders the upper-arm joints.
  return {{"Hips",         "LeftUpLeg",     "RightUpLeg",     "Spine",       "LeftLeg",
           "RightLeg",     "Spine1",        "LeftFoot",       "RightFoot",   "Spine1",
           "LeftToeBase",  "RightToeBase",  "Neck1",          "LeftShoulder", "RightShoulder",
           "Head",         "LeftArm",       "RightArm",       "LeftForeArm", "RightForeArm",
           "LeftHand",     "RightHand",     "LeftHandIndex1", "RightHandIndex1"}};
}

io::ConfigSchema smpl_joint_schema(SmplJointNames& names) {
  io::ConfigSchema schema;
  for (int i = 0; i < kSmplJointCount; ++i) {
    const std::string smpl(kSmplJointNames[static_cast<std::size_t>(i)]);
    schema.emplace_back("smpl." + smpl, &names.skeleton_joint[static_cast<std::size_t>(i)],
                        "skeleton joint that plays SMPL '" + smpl + "'");
  }
  return schema;
}

SmplJointNames read_smpl_joint_names(const std::filesystem::path& file) {
  SmplJointNames names = aistpp_smpl_joint_names();
  io::load_config(smpl_joint_schema(names), file, {});
  return names;
}

SmplJointMap resolve_smpl_joints(const motion::Skeleton& skeleton, const SmplJointNames& names) {
  SmplJointMap map;
  for (int i = 0; i < kSmplJointCount; ++i) {
    const std::string& name = names.skeleton_joint[static_cast<std::size_t>(i)];
    const int found = skeleton.find(name);
    if (found < 0)
      throw Error("SMPL joint map: '" + std::string(kSmplJointNames[static_cast<std::size_t>(i)]) +
                  "' is mapped to '" + name + "', which the skeleton does not have");
    map.joint[static_cast<std::size_t>(i)] = found;
  }
  return map;
}

double smpl_scale_by_leg_length(const motion::Skeleton& skeleton, const SmplJointMap& map) {
  // Rest pose: every rotation the identity, so each joint sits at its parent plus its offset.
  std::vector<Eigen::Vector3d> rest(static_cast<std::size_t>(skeleton.joint_count()));
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const int parent = skeleton.parents[static_cast<std::size_t>(j)];
    const Eigen::Vector3d& offset = skeleton.offsets[static_cast<std::size_t>(j)];
    rest[static_cast<std::size_t>(j)] =
        parent < 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(rest[static_cast<std::size_t>(parent)] + offset);
  }
  const auto at = [&](std::string_view smpl) -> const Eigen::Vector3d& {
    return rest[static_cast<std::size_t>(map.joint[static_cast<std::size_t>(smpl_index(smpl))])];
  };
  const double skeleton_leg = 0.5 * ((at("lknee") - at("lhip")).norm() + (at("lankle") - at("lknee")).norm() +
                                     (at("rknee") - at("rhip")).norm() + (at("rankle") - at("rknee")).norm());
  if (!(skeleton_leg > 0)) throw Error("SMPL joint map: the mapped legs have zero length");
  const double smpl_leg = 0.5 * (kSmplLeftKnee.norm() + kSmplLeftAnkle.norm() + kSmplRightKnee.norm() +
                                 kSmplRightAnkle.norm());
  return smpl_leg / skeleton_leg;
}

}  // namespace dancepro::eval
