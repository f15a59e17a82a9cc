// A skeleton as plain arrays: joint names, parents (every parent precedes its children) and rest
// offsets from the parent, in file units. Built from a BvhFile's hierarchy: its joints in file
// order, one root (joint 0). End Sites are not joints, but a skeleton remembers them: the tip of a
// hand or a foot is often only an End Site, and a joint map may give it a canonical role.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dancepro::motion {

struct BvhFile;

struct Skeleton {
  std::vector<std::string> names;
  std::vector<int> parents;              // -1 for the root
  std::vector<Eigen::Vector3d> offsets;  // rest offset from the parent (file units)
  // Per joint, the offset of its End Site, if it has one; may be left empty (no End Sites).
  std::vector<std::optional<Eigen::Vector3d>> end_sites;

  int joint_count() const { return static_cast<int>(names.size()); }
  // Joint j's End Site offset, or nullopt.
  std::optional<Eigen::Vector3d> end_site(int j) const;
  // The same where it has length: an End Site a bone can be aimed at (exporters also write
  // `OFFSET 0 0 0` End Sites, which only mark where a chain ends).
  std::optional<Eigen::Vector3d> tip_end_site(int j) const;
  // Index of the joint called `name`, or -1.
  int find(std::string_view name) const;
};

// Throws dancepro::Error if the file has no joint or several roots (a Motion has one root track).
Skeleton skeleton_from_bvh(const BvhFile& bvh);

}  // namespace dancepro::motion
