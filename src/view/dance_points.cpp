#include "dancepro/view/dance_points.hpp"

#include <algorithm>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/motion.hpp"

namespace dancepro::view {

int DancePoints::joint_count() const {
  return static_cast<int>(std::count(is_tip.begin(), is_tip.end(), false));
}

DancePoints dance_points(const motion::BvhFile& bvh, const std::string& source) {
  if (bvh.frame_count < 1) throw Error(source, "the file has no frames to show");
  motion::Motion motion;
  try {
    motion = motion::motion_from_bvh(bvh);
  } catch (const Error& e) {
    throw Error(source, e.message());
  }
  const int joints = motion.joint_count();
  DancePoints points;
  points.frame_time = bvh.frame_time;
  points.frames = motion.frames;
  points.names = motion.skeleton.names;
  points.parents = motion.skeleton.parents;
  points.is_tip.assign(static_cast<std::size_t>(joints), false);
  std::vector<int> tip_joints;
  for (int j = 0; j < joints; ++j) {
    if (!bvh.joints[static_cast<std::size_t>(j)].end_site) continue;
    tip_joints.push_back(j);
    points.names.push_back(bvh.joints[static_cast<std::size_t>(j)].name + " End Site");
    points.parents.push_back(j);
    points.is_tip.push_back(true);
  }

  const int count = points.point_count();
  points.positions.resize(static_cast<std::size_t>(motion.frames) * static_cast<std::size_t>(count));
  std::vector<Eigen::Quaterniond> global(static_cast<std::size_t>(joints));
  for (int t = 0; t < motion.frames; ++t) {
    const std::span<Eigen::Vector3d> frame(points.positions.data() + static_cast<std::size_t>(t) * count,
                                           static_cast<std::size_t>(count));
    motion::forward_kinematics(motion, t, frame.first(static_cast<std::size_t>(joints)), global);
    for (std::size_t k = 0; k < tip_joints.size(); ++k) {
      const auto j = static_cast<std::size_t>(tip_joints[k]);
      frame[static_cast<std::size_t>(joints) + k] = frame[j] + global[j] * *bvh.joints[j].end_site;
    }
  }
  return points;
}

}  // namespace dancepro::view
