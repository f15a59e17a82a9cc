// The working form of a dance: a skeleton, one local rotation per joint per frame, and the root
// translation track. Rotations are unit quaternions (Hamilton, w x y z); a joint's local rotation
// maps child-space vectors into parent space, so FK is G_j = G_parent · R_j,
// p_j = p_parent + G_parent · offset_j (DESIGN §5.1). The authors' amateur data holds non-unit
// quaternions; a Motion may carry them too, and FK says how it treats them
// (forward_kinematics.hpp, QuaternionMatrix).
#pragma once

#include <Eigen/Geometry>
#include <span>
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
  // Frames × joints, like rotations: each joint's translation from its parent, where the file
  // keys position channels on joints other than the root (some exporters key every joint; a
  // static reference root above the hips leaves the dancer's whole track on the hips). Empty when
  // it keys none: every joint sits at its skeleton offset. The root's entry is its offset (its
  // track is root_positions).
  std::vector<Eigen::Vector3d> translations;

  int joint_count() const { return skeleton.joint_count(); }
  std::size_t index(int t, int j) const {
    return static_cast<std::size_t>(t) * static_cast<std::size_t>(joint_count()) +
           static_cast<std::size_t>(j);
  }
  Eigen::Quaterniond& rotation(int t, int j) { return rotations[index(t, j)]; }
  const Eigen::Quaterniond& rotation(int t, int j) const { return rotations[index(t, j)]; }
  // The joint_count() local rotations of frame t.
  std::span<Eigen::Quaterniond> frame(int t) {
    return {rotations.data() + index(t, 0), static_cast<std::size_t>(joint_count())};
  }
  std::span<const Eigen::Quaterniond> frame(int t) const {
    return {rotations.data() + index(t, 0), static_cast<std::size_t>(joint_count())};
  }
  // The joint_count() translations from the parents of frame t: its row of `translations`, or
  // the skeleton's offsets.
  std::span<const Eigen::Vector3d> offsets(int t) const {
    if (translations.empty()) return skeleton.offsets;
    return {translations.data() + index(t, 0), static_cast<std::size_t>(joint_count())};
  }
};

// Euler channels become quaternions in the file's channel order (intrinsic: the first channel is
// the outermost factor, so for Z Y X the X rotation acts on a vector first). Any number of
// rotation channels per joint is read (their product in file order). The root's position
// channels give the root track (a missing axis takes the root offset); position channels of
// other joints give their translations (Motion::translations, a missing axis again taking the
// offset), which replace the OFFSETs as BVH readers such as Blender's take them.
// Throws dancepro::Error for a file with several roots.
Motion motion_from_bvh(const BvhFile& bvh);

// Writes `motion` back into `layout`'s hierarchy and channel orders (same joint names in the same
// order, else dancepro::Error), as Euler angles in degrees, frame time 1 / motion.fps. Each
// frame's angles are the triple nearest to the previous frame's (rotations.hpp, nearest_euler),
// so the channel curves have no ±180° jumps. A joint with fewer than three rotation channels
// gets the angles of the complete order that starts with its channels, the missing ones dropped
// (exact for rotations about those axes only). Position channels of non-root joints get the
// motion's translations, or the layout's offsets where it has none.
BvhFile bvh_from_motion(const Motion& motion, const BvhFile& layout);

}  // namespace dancepro::motion
