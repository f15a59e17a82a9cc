// The points a `view` page draws for one dance: every joint of the BVH file (file order, so that
// point j is joint j of motion_from_bvh's skeleton), then one tip per End Site (in the order of
// their joints), with their FK positions at every frame of the file.
//
// Joint positions are global FK (forward_kinematics.hpp: root track included, file units, the
// file's world frame); an End Site's tip is its joint's position plus the joint's global rotation
// applied to the End Site offset, which is where FK would put a joint there.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "dancepro/motion/bvh.hpp"

namespace dancepro::view {

struct DancePoints {
  std::vector<std::string> names;  // joints' names; a tip is "<joint> End Site"
  std::vector<int> parents;        // −1 for the root; a tip's parent is its joint
  std::vector<bool> is_tip;        // true for End Site tips
  double frame_time = 1.0 / 60;    // seconds, the file's Frame Time
  int frames = 0;
  std::vector<Eigen::Vector3d> positions;  // frames × point_count(), row-major

  int point_count() const { return static_cast<int>(names.size()); }
  int joint_count() const;  // points that are joints (the leading ones)
};

// Throws dancepro::Error for a file motion_from_bvh rejects (several roots, no joint) and for a
// file without frames.
DancePoints dance_points(const motion::BvhFile& bvh, const std::string& source = "<bvh>");

}  // namespace dancepro::view
