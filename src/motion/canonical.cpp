// The canonical 21 joints in a skeleton: role names, bone lengths, selecting their rows.
#include "dancepro/motion/canonical.hpp"

#include <algorithm>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/skeleton.hpp"

namespace dancepro::motion {

int canonical_role_index(std::string_view role) {
  const auto it = std::find(kCanonicalRoles.begin(), kCanonicalRoles.end(), role);
  return it == kCanonicalRoles.end() ? -1 : static_cast<int>(it - kCanonicalRoles.begin());
}

std::string canonical_role_list(std::span<const int> roles) {
  std::string out;
  for (const int c : roles) out += (out.empty() ? "" : ", ") + std::string(kCanonicalRoles[c]);
  return out;
}

BoneLengths canonical_bone_lengths(const Skeleton& skeleton, const CanonicalJoints& canonical) {
  const std::vector<Eigen::Vector3d> rest = rest_positions(skeleton);
  BoneLengths lengths{};
  for (int c = 1; c < kCanonicalJointCount; ++c) {
    lengths[c] = (rest[canonical[c]] - rest[canonical[kCanonicalParents[c]]]).norm();
  }
  return lengths;
}

std::vector<Eigen::Vector3d> select_canonical(std::span<const Eigen::Vector3d> values,
                                              int joint_count, const CanonicalJoints& canonical) {
  if (joint_count <= 0 || values.size() % static_cast<std::size_t>(joint_count) != 0) {
    throw Error("select_canonical: " + std::to_string(values.size()) +
                " values are not a whole number of frames of " + std::to_string(joint_count) +
                " joints");
  }
  const std::size_t frames = values.size() / static_cast<std::size_t>(joint_count);
  std::vector<Eigen::Vector3d> out(frames * kCanonicalJointCount);
  for (std::size_t t = 0; t < frames; ++t) {
    for (int c = 0; c < kCanonicalJointCount; ++c) {
      out[t * kCanonicalJointCount + c] = values[t * joint_count + canonical[c]];
    }
  }
  return out;
}

}  // namespace dancepro::motion
