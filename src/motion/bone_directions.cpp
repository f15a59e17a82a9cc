// Bone directions from canonical positions, and back (`get_glb`).
#include "dancepro/motion/bone_directions.hpp"

#include "dancepro/io/error.hpp"

namespace dancepro::motion {
namespace {

std::size_t frames_of(std::span<const Eigen::Vector3d> values, int per_frame, const char* what) {
  if (values.size() % static_cast<std::size_t>(per_frame) != 0) {
    throw Error(std::string(what) + ": " + std::to_string(values.size()) +
                " vectors are not a whole number of frames of " + std::to_string(per_frame));
  }
  return values.size() / static_cast<std::size_t>(per_frame);
}

void check_lengths(const BoneLengths& lengths) {
  for (int c = 1; c < kCanonicalJointCount; ++c) {
    if (!(lengths[c] > 0)) {
      throw Error("bone " + std::string(kCanonicalRoles[c]) + " has length " +
                  std::to_string(lengths[c]) + "; bone directions need positive lengths");
    }
  }
}

}  // namespace

std::vector<Eigen::Vector3d> bone_directions(std::span<const Eigen::Vector3d> canonical_positions,
                                             const BoneLengths& lengths) {
  const std::size_t frames =
      frames_of(canonical_positions, kCanonicalJointCount, "bone_directions");
  check_lengths(lengths);
  std::vector<Eigen::Vector3d> directions(frames * kCanonicalBoneCount);
  for (std::size_t t = 0; t < frames; ++t) {
    const Eigen::Vector3d* p = canonical_positions.data() + t * kCanonicalJointCount;
    Eigen::Vector3d* d = directions.data() + t * kCanonicalBoneCount;
    for (int c = 1; c < kCanonicalJointCount; ++c) {
      d[c - 1] = (p[c] - p[kCanonicalParents[c]]) / lengths[c];
    }
  }
  return directions;
}

std::vector<Eigen::Vector3d> bone_directions(const Motion& motion, const CanonicalJoints& canonical,
                                             QuaternionMatrix conversion) {
  const std::vector<Eigen::Vector3d> positions = root_relative_positions(motion, conversion);
  return bone_directions(select_canonical(positions, motion.joint_count(), canonical),
                         canonical_bone_lengths(motion.skeleton, canonical));
}

std::vector<Eigen::Vector3d> positions_from_directions(std::span<const Eigen::Vector3d> directions,
                                                       const BoneLengths& lengths) {
  const std::size_t frames =
      frames_of(directions, kCanonicalBoneCount, "positions_from_directions");
  std::vector<Eigen::Vector3d> positions(frames * kCanonicalJointCount);
  for (std::size_t t = 0; t < frames; ++t) {
    const Eigen::Vector3d* d = directions.data() + t * kCanonicalBoneCount;
    Eigen::Vector3d* p = positions.data() + t * kCanonicalJointCount;
    p[0].setZero();
    for (int c = 1; c < kCanonicalJointCount; ++c) {
      const double norm = d[c - 1].norm();
      // DESIGN §5.1: a zero norm is replaced by 1e-9 (so the bone collapses to its parent).
      p[c] = p[kCanonicalParents[c]] + d[c - 1] * (lengths[c] / (norm == 0 ? 1e-9 : norm));
    }
  }
  return positions;
}

}  // namespace dancepro::motion
