// Joint maps (DESIGN §4.2): for one family of skeletons, which joint plays each of the 21
// canonical roles of canonical.hpp. A map is a small YAML file; presets for AIST++, CMU mocap BVH,
// Mixamo and SMPL-24 ship in configs/skeletons/:
//
//   name: mixamo
//   ignore_namespace: true        # optional: "mixamorig:Hips" matches "Hips"
//   joints:
//     hips: Hips
//     left_up_leg: LeftUpLeg
//     spine1: [Spine2, Chest]     # several names: the first one the skeleton has wins
//     ...                         # every one of the 21 roles, each once
//
// Applying a map to a skeleton either reports what it found (match_joint_map, for `inspect
// --skeleton`) or returns the 21 joint indices that the representations need
// (resolve_canonical_joints), throwing a dancepro::Error that names the role and the files.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dancepro/motion/canonical.hpp"

namespace dancepro::motion {

struct Skeleton;

struct JointMap {
  std::string name;    // the map's `name` (a preset's file stem)
  std::string source;  // the file it was read from, for error messages
  // Per canonical role (canonical order), the joint names that may play it, in preference order.
  std::array<std::vector<std::string>, kCanonicalJointCount> candidates;
  // Compare joint names after dropping everything up to the last ':' of the skeleton's name.
  bool ignore_namespace = false;
};

// Parses a map. Errors (dancepro::Error with `source` and the 1-based line): YAML syntax, an
// unknown key or role, a role given twice or missing, an empty name list.
JointMap parse_joint_map(std::string_view yaml_text, const std::string& source = "<joint map>");
JointMap read_joint_map(const std::filesystem::path& path);

// The folder holding the preset maps (configs/skeletons/ of the source tree this library was
// built from), and the preset names in it ("aistpp", "cmu", "mixamo", "smpl24").
std::filesystem::path joint_map_preset_dir();
std::vector<std::string> joint_map_presets();
// A preset name ("mixamo") or a path to a YAML map.
JointMap load_joint_map(std::string_view preset_or_path);

// What one map finds in one skeleton.
struct JointMapMatch {
  CanonicalJoints joints;  // skeleton index per role, −1 where the skeleton has none of the names
  // Roles that were found but sit in the wrong place: the nearest found ancestor of the role's
  // joint is not the joint of its canonical parent (kCanonicalParents), so bone c would not be a
  // bone of this skeleton's tree.
  std::vector<int> misplaced;

  std::vector<int> missing() const;  // roles with no joint, canonical order
  bool complete() const;             // every role found, none misplaced
};

// Never throws: reports found, missing and misplaced roles.
JointMapMatch match_joint_map(const JointMap& map, const Skeleton& skeleton);

// The 21 canonical joints of `skeleton` under `map`. Throws dancepro::Error naming
// `skeleton_source` (e.g. the BVH path), the first missing or misplaced role, the names looked
// for and the map's file: "a.bvh: no joint for canonical role 'left_toe' (joint map
// configs/skeletons/cmu.yaml looks for LeftToeBase)".
CanonicalJoints resolve_canonical_joints(const JointMap& map, const Skeleton& skeleton,
                                         const std::string& skeleton_source = "<skeleton>");

// The first preset (in joint_map_presets() order) that matches `skeleton` completely.
std::optional<JointMap> detect_joint_map(const Skeleton& skeleton);

}  // namespace dancepro::motion
