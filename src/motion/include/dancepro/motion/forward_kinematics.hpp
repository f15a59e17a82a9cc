// Forward kinematics (DESIGN §5.1): G_0 = R_0, p_0 = root; for j > 0 with parent π:
// p_j = p_π + G_π · offset_j, G_j = G_π · R_j. Positions are in file units, in the world frame
// of the BVH (y up for AIST++). For a motion, offset_j is its translation of that frame where the
// file keys one (Motion::translations).
//
// Arrays are frames × joints, row-major: element t · joint_count + j.
#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "dancepro/motion/motion.hpp"

namespace dancepro::motion {

// How FK turns a stored quaternion q into a joint's local matrix R_j.
enum class QuaternionMatrix {
  // R(q / |q|): always a rotation, so bones keep their lengths. dancepro's choice; for the unit
  // quaternions a Motion normally holds it is the same as AsStored.
  Normalised,
  // The unit-quaternion formula applied to q as it is (rotations.hpp, matrix_as_stored), chained
  // as matrices: what the authors' training code computes on their non-unit amateur
  // quaternions (DESIGN §5.1, §5.3; augment's `quirks: authors`). Bones may stretch or shrink.
  AsStored,
};

// One frame. `local` holds joint_count() local rotations (normalised here); writes joint_count()
// global positions and, if `global` is not empty, joint_count() global rotations. The bones are
// the skeleton's offsets.
void forward_kinematics(const Skeleton& skeleton, std::span<const Eigen::Quaterniond> local,
                        const Eigen::Vector3d& root_position, std::span<Eigen::Vector3d> positions,
                        std::span<Eigen::Quaterniond> global = {});
// Frame t of `motion`, its joint translations included (Motion::offsets).
void forward_kinematics(const Motion& motion, int t, std::span<Eigen::Vector3d> positions,
                        std::span<Eigen::Quaterniond> global = {});

// All frames, frames × joints. Global: the root translation included.
std::vector<Eigen::Vector3d> global_positions(
    const Motion& motion, QuaternionMatrix conversion = QuaternionMatrix::Normalised);
// Root translation removed, root rotation kept (the authors' "local positions", p_0 = 0).
std::vector<Eigen::Vector3d> root_relative_positions(
    const Motion& motion, QuaternionMatrix conversion = QuaternionMatrix::Normalised);

// The rest pose (every rotation identity) with the root at the origin: joint_count() positions.
std::vector<Eigen::Vector3d> rest_positions(const Skeleton& skeleton);

}  // namespace dancepro::motion
