#include "dancepro/data/network_inputs.hpp"

#include <Eigen/Core>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/bone_directions.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/motion_features.hpp"

namespace dancepro::data {

DanceArrays dance_arrays(const motion::Motion& motion, const motion::CanonicalJoints& canonical) {
  DanceArrays d;
  d.frames = motion.frames;
  // One FK pass serves the directions and the root track (bone_directions(motion, …) in two steps).
  const std::vector<Eigen::Vector3d> relative =
      motion::select_canonical(motion::root_relative_positions(motion), motion.joint_count(), canonical);
  const motion::BoneLengths lengths = motion::canonical_bone_lengths(motion.skeleton, canonical);
  d.directions.reserve(static_cast<std::size_t>(motion.frames) * kDirectionChannels);
  for (const auto& v : motion::bone_directions(relative, lengths))
    d.directions.insert(d.directions.end(), {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())});
  // The root track is the hips' world position: the file's root track where the hips are its
  // root (AIST++: they are 0 from it), wherever FK puts them below a reference root.
  d.root_positions.reserve(static_cast<std::size_t>(motion.frames) * 3);
  for (int t = 0; t < motion.frames; ++t) {
    const Eigen::Vector3d r = motion.root_positions[t] + relative[static_cast<std::size_t>(t) * motion::kCanonicalJointCount];
    d.root_positions.insert(d.root_positions.end(), {static_cast<float>(r.x()), static_cast<float>(r.y()), static_cast<float>(r.z())});
  }
  for (int b = 0; b < kBoneCount; ++b) d.bone_lengths[b] = static_cast<float>(lengths[b + 1]);
  return d;
}

std::vector<float> motion_features(std::span<const float> directions, std::span<const float> root_positions,
                                   const std::array<float, kBoneCount>& lengths) {
  const std::size_t frames = root_positions.size() / 3;
  if (root_positions.size() != 3 * frames || directions.size() != frames * kDirectionChannels)
    throw Error("motion features: " + std::to_string(directions.size()) + " direction values and " +
                std::to_string(root_positions.size()) + " root values are not the same whole frames");
  std::vector<Eigen::Vector3d> d(frames * kBoneCount);
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = Eigen::Vector3f(&directions[3 * i]).cast<double>();
  motion::BoneLengths bone_lengths{};
  for (int b = 0; b < kBoneCount; ++b) bone_lengths[b + 1] = lengths[b];
  std::vector<Eigen::Vector3d> positions = motion::positions_from_directions(d, bone_lengths);
  for (std::size_t t = 0; t < frames; ++t) {
    const Eigen::Vector3d root = Eigen::Vector3f(&root_positions[3 * t]).cast<double>();
    for (int j = 0; j < motion::kCanonicalJointCount; ++j) positions[t * motion::kCanonicalJointCount + j] += root;
  }
  const std::vector<double> features = motion::motion_features(positions);
  return {features.begin(), features.end()};
}

}  // namespace dancepro::data
