#include "dancepro/view/dance_frame.hpp"

#include <optional>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/canonical_rig.hpp"
#include "dancepro/motion/motion.hpp"
#include "dancepro/view/limbs.hpp"

namespace dancepro::view {
namespace {

// The unit vector of an axis name, for a file no joint map fits (the rig does this otherwise).
Eigen::Vector3d axis_of(const std::string& up, const std::string& source) {
  const bool negative = up.size() == 2 && up[0] == '-';
  const std::string name = negative ? up.substr(1) : up;
  if (name.size() != 1 || name.find_first_of("xyz") != 0)
    throw Error(source, "--up: expected auto, x, y, z, -x, -y or -z, got '" + up + "'");
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  axis[name[0] - 'x'] = negative ? -1 : 1;
  return axis;
}

}  // namespace

DanceFrame frame_dance(const motion::BvhFile& bvh, const DancePoints& points, const std::string& skeleton,
                       const std::string& up, const std::string& source) {
  const motion::Motion motion = motion::motion_from_bvh(bvh);
  motion::RigOptions options;
  options.skeleton = skeleton;
  options.up = up;
  std::optional<motion::CanonicalRig> rig;
  try {
    rig = motion::make_rig(motion.skeleton, options, source);
  } catch (const Error&) {
    if (skeleton != "auto") throw;  // a named map must fit; `auto` shows any skeleton
  }
  DanceFrame frame;
  if (!rig) {
    if (up != "auto") {
      frame.up_axis = up;
      frame.to_y_up = Eigen::Quaterniond::FromTwoVectors(axis_of(up, source), Eigen::Vector3d::UnitY());
    }
    return frame;
  }
  motion::frame_rig(*rig, motion, options, source);
  frame.up_axis = rig->up_axis;
  frame.up_detected = rig->up_detected;
  frame.to_y_up = rig->to_y_up;
  // Roles played by the file's own joints; an added joint (an End Site tip, a synthesised spine or
  // neck) plays none here, and the points below it take the limb of the role above.
  motion::CanonicalJoints canonical;
  for (int r = 0; r < motion::kCanonicalJointCount; ++r) {
    const int joint = rig->canonical[static_cast<std::size_t>(r)];
    canonical[static_cast<std::size_t>(r)] = joint < 0 ? -1 : rig->file_joint[static_cast<std::size_t>(joint)];
  }
  frame.limbs = point_limbs(points, canonical);
  return frame;
}

void turn_y_up(DancePoints& points, const Eigen::Quaterniond& to_y_up) {
  if (to_y_up.coeffs() == Eigen::Quaterniond::Identity().coeffs()) return;
  const Eigen::Matrix3d rotation = to_y_up.toRotationMatrix();
  for (Eigen::Vector3d& p : points.positions) p = rotation * p;
}

}  // namespace dancepro::view
