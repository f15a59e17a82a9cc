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
//     left_toe: [LeftToeBase, {end_site: LeftAnkle}]   # a tip role may be a joint's End Site
//     ...                         # every one of the 21 roles, each once
//
// Joint names are compared exactly first, then ignoring case. Only the tip roles (the toes, the
// head, the hand tips: canonical joints without canonical children) may be End Sites; a joint
// named for the role wins over an End Site. What a map cannot find, canonical_rig.hpp may still
// supply (a tip from its parent's End Site, a synthesised tip or middle spine joint).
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
  // Per tip role, the joints whose End Site may play it, in preference order (after candidates).
  std::array<std::vector<std::string>, kCanonicalJointCount> end_site_candidates;
  // Compare joint names after dropping everything up to the last ':' of the skeleton's name.
  bool ignore_namespace = false;
};

// Parses a map. Errors (dancepro::Error with `source` and the 1-based line): YAML syntax, an
// unknown key or role, a role given twice or missing, an empty name list, an End Site for a role
// that is not a tip.
JointMap parse_joint_map(std::string_view yaml_text, const std::string& source = "<joint map>");
JointMap read_joint_map(const std::filesystem::path& path);

// The folder holding the preset maps (configs/skeletons/ of the source tree this library was
// built from), the preset names in it ("aistpp", "cmu", …), and those names as one list for
// messages and help ("aistpp, cmu, …").
std::filesystem::path joint_map_preset_dir();
std::vector<std::string> joint_map_presets();
std::string joint_map_preset_list();
// A preset name ("mixamo") or a path to a YAML map.
JointMap load_joint_map(std::string_view preset_or_path);

// What one map finds in one skeleton.
struct JointMapMatch {
  CanonicalJoints joints;  // skeleton index per role, −1 where the skeleton has none of the names
  // Per role without a joint: the skeleton joint whose End Site the map names for it, else −1.
  CanonicalJoints end_sites;
  // Roles that were found but sit in the wrong place: the nearest found ancestor of the role's
  // joint is not the joint of its canonical parent (kCanonicalParents), so bone c would not be a
  // bone of this skeleton's tree.
  std::vector<int> misplaced;

  std::vector<int> missing() const;  // roles with neither a joint nor an End Site, canonical order
  bool complete() const;             // every role found (as a joint or End Site), none misplaced
};

// Never throws: reports found, missing and misplaced roles.
JointMapMatch match_joint_map(const JointMap& map, const Skeleton& skeleton);

// The 21 canonical joints of `skeleton` under `map`, all of them joints of the skeleton (no End
// Site, nothing synthesised: canonical_rig.hpp handles those). Throws dancepro::Error naming
// `skeleton_source` (e.g. the BVH path), the first missing or misplaced role, the names looked
// for and the map's file: "a.bvh: no joint for canonical role 'left_toe' (joint map
// configs/skeletons/cmu.yaml looks for LeftToeBase)".
CanonicalJoints resolve_canonical_joints(const JointMap& map, const Skeleton& skeleton,
                                         const std::string& skeleton_source = "<skeleton>");

// The names a map looks for in one role, for messages: "LeftToeBase or End Site of LeftAnkle".
std::string role_candidates_text(const JointMap& map, int role);

// The first preset (in joint_map_presets() order) that matches `skeleton` completely.
std::optional<JointMap> detect_joint_map(const Skeleton& skeleton);

// The preset that finds most of `skeleton`'s roles as joints or End Sites with none misplaced
// (ties: joint_map_presets() order), with its match; nullopt when every preset misplaces a role
// or finds fewer than half of them. What canonical_rig.hpp starts from for `--skeleton auto`.
std::optional<std::pair<JointMap, JointMapMatch>> best_joint_map(const Skeleton& skeleton);

// The error for a skeleton no preset fits (best_joint_map gave nullopt), for a dancer to act on:
// the presets tried, the closest one and the roles it could not find, and how to write a map.
std::string no_preset_fits(const Skeleton& skeleton);

}  // namespace dancepro::motion
