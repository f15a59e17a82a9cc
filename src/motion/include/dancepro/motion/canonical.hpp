// The canonical 21-joint skeleton (DESIGN §4.2, §5.1): the paper's J = 21 joints, their tree and
// their bone lengths. Every learned representation (bone directions, MotionEnc features) and every
// metric is taken over these joints, whatever skeleton a dance was captured on; a joint map
// (joint_map.hpp) says which joint of a skeleton plays each role.
//
// Canonical joint c ≥ 1 ends "bone c", which starts at its canonical parent; the root (c = 0,
// the hips) ends no bone. Arrays indexed by canonical joint have 21 entries; bone arrays are
// indexed the same way and leave entry 0 unused, so that bone c is always entry c.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dancepro::motion {

struct Skeleton;

inline constexpr int kCanonicalJointCount = 21;
inline constexpr int kCanonicalBoneCount = kCanonicalJointCount - 1;

// Role names in canonical order. Each is the AIST++/CMU joint that plays it, in snake case,
// except `neck` (AIST++ "Neck1", the mid-neck joint above the zero-length "Neck") and the toes
// and hand tips (AIST++ "LeftToeBase", "LeftHandIndex1"). `left_arm` is the shoulder joint, so
// bone 13 (spine1 → left_arm) is the clavicle, bone 14 (left_arm → left_fore_arm) the upper arm.
// clang-format off
inline constexpr std::array<std::string_view, kCanonicalJointCount> kCanonicalRoles = {
    "hips",
    "left_up_leg",  "left_leg",       "left_foot",  "left_toe",
    "right_up_leg", "right_leg",      "right_foot", "right_toe",
    "spine",        "spine1",         "neck",       "head",
    "left_arm",     "left_fore_arm",  "left_hand",  "left_hand_index",
    "right_arm",    "right_fore_arm", "right_hand", "right_hand_index"};
// clang-format on

// Parent of each canonical joint, in canonical numbering (DESIGN §5.1; −1 for the hips).
inline constexpr std::array<int, kCanonicalJointCount> kCanonicalParents = {
    -1, 0, 1, 2, 3, 0, 5, 6, 7, 0, 9, 10, 11, 10, 13, 14, 15, 10, 17, 18, 19};

// The canonical joints of the AIST++ 27-joint skeleton (DESIGN §4.2, the authors' chosen_joints):
// what configs/skeletons/aistpp.yaml resolves to on an AIST++ file.
inline constexpr std::array<int, kCanonicalJointCount> kAistppCanonicalJoints = {
    0, 2, 3, 4, 5, 7, 8, 9, 10, 12, 13, 15, 16, 18, 19, 20, 21, 23, 24, 25, 26};

// Index into one skeleton of each canonical joint, in canonical order.
using CanonicalJoints = std::array<int, kCanonicalJointCount>;

// ℓ_c: the length of bone c (canonical joint c to its canonical parent), in skeleton units;
// entry 0 is 0.
using BoneLengths = std::array<double, kCanonicalJointCount>;

// The canonical role whose name is `role`, or −1.
int canonical_role_index(std::string_view role);
// The names of `roles` for messages: "left_fore_arm, left_hand".
std::string canonical_role_list(std::span<const int> roles);

// Whether canonical joint c ends a chain (no canonical joint has it as parent): the toes, the
// head and the hand tips — the roles that a skeleton may carry only as End Sites.
constexpr bool is_tip_role(int c) {
  for (const int parent : kCanonicalParents)
    if (parent == c) return false;
  return c >= 0 && c < kCanonicalJointCount;
}

// Bone lengths of `skeleton` in its rest pose (all rotations identity): the distance between the
// rest positions of each canonical joint and its canonical parent. Where the joints skipped
// between them have zero offsets (AIST++, CMU) this is |offset| of the canonical joint, the ℓ of
// the DESIGN §5.1 table; elsewhere (Mixamo's Spine1, SMPL's Spine2) it is the rest-pose chord.
BoneLengths canonical_bone_lengths(const Skeleton& skeleton, const CanonicalJoints& canonical);

// The canonical joints' rows of a frames × joint_count array (positions, FK output): frames × 21,
// row-major. `values.size()` must be a multiple of `joint_count`.
std::vector<Eigen::Vector3d> select_canonical(std::span<const Eigen::Vector3d> values,
                                              int joint_count, const CanonicalJoints& canonical);

}  // namespace dancepro::motion
