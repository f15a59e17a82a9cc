// The working form of a dance: a skeleton, one local rotation per joint per frame, and the root
// translation track. Rotations are unit quaternions (Hamilton, w x y z); a joint's local rotation
// maps child-space vectors into parent space, so FK is G_j = G_parent · R_j,
// p_j = p_parent + G_parent · offset_j (DESIGN §5.1).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/skeleton.hpp"

namespace dancepro::motion {

struct Motion {
  Skeleton skeleton;
  double fps = 60.0;
  int frames = 0;
  // frames × joints, row-major: rotations[t * joint_count + j].
  std::vector<Eigen::Quaterniond> rotations;
  // One per frame: the root joint's position channels (file units); the rest offset where the
  // file has no position channels.
  std::vector<Eigen::Vector3d> root_positions;

  int joint_count() const { return skeleton.joint_count(); }
  Eigen::Quaterniond& rotation(int t, int j) { return rotations[static_cast<std::size_t>(t) * joint_count() + j]; }
  const Eigen::Quaterniond& rotation(int t, int j) const { return rotations[static_cast<std::size_t>(t) * joint_count() + j]; }
};

// Euler channels become quaternions in the file's channel order (intrinsic: the first channel is
// the outermost factor, so for Z Y X the X rotation acts on a vector first).
Motion motion_from_bvh(const BvhFile& bvh);

// Writes `motion` back into `layout`'s hierarchy and channel orders (same skeleton), as Euler
// angles in degrees. Position channels of non-root joints keep the layout's rest offsets.
BvhFile bvh_from_motion(const Motion& motion, const BvhFile& layout);

}  // namespace dancepro::motion
