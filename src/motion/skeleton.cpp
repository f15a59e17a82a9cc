// Skeleton lookups and the skeleton of a BVH hierarchy.
#include "dancepro/motion/skeleton.hpp"

#include <algorithm>

#include "dancepro/io/error.hpp"
#include "dancepro/motion/bvh.hpp"

namespace dancepro::motion {

int Skeleton::find(std::string_view name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::optional<Eigen::Vector3d> Skeleton::end_site(int j) const {
  if (j < 0 || static_cast<std::size_t>(j) >= end_sites.size()) return std::nullopt;
  return end_sites[static_cast<std::size_t>(j)];
}

std::optional<Eigen::Vector3d> Skeleton::tip_end_site(int j) const {
  const std::optional<Eigen::Vector3d> site = end_site(j);
  return site && site->squaredNorm() > 0 ? site : std::nullopt;
}

Skeleton skeleton_from_bvh(const BvhFile& bvh) {
  if (bvh.joints.empty()) throw Error("the BVH hierarchy has no joint");
  const auto roots = std::count_if(bvh.joints.begin(), bvh.joints.end(),
                                   [](const BvhJoint& joint) { return joint.parent < 0; });
  if (roots != 1) {
    throw Error("the BVH hierarchy has " + std::to_string(roots) +
                " roots; a motion needs exactly one (one root track)");
  }
  Skeleton skeleton;
  skeleton.names.reserve(bvh.joints.size());
  skeleton.parents.reserve(bvh.joints.size());
  skeleton.offsets.reserve(bvh.joints.size());
  skeleton.end_sites.reserve(bvh.joints.size());
  for (const BvhJoint& joint : bvh.joints) {
    skeleton.names.push_back(joint.name);
    skeleton.parents.push_back(joint.parent);
    skeleton.offsets.push_back(joint.offset);
    skeleton.end_sites.push_back(joint.end_site);
  }
  return skeleton;
}

}  // namespace dancepro::motion
