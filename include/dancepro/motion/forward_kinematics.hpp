// Forward kinematics (DESIGN §5.1): G_0 = R_0, p_0 = root; for j > 0 with parent π:
// p_j = p_π + G_π · offset_j, G_j = G_π · R_j. Positions are in file units.
#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "dancepro/motion/motion.hpp"

namespace dancepro::motion {

// One frame: `local` holds joint_count() local rotations; writes joint_count() positions and,
// if `global` is not empty, joint_count() global rotations.
void forward_kinematics(const Skeleton& skeleton, std::span<const Eigen::Quaterniond> local,
                        const Eigen::Vector3d& root_position, std::span<Eigen::Vector3d> positions,
                        std::span<Eigen::Quaterniond> global = {});

// All frames, frames × joints row-major. Global: root translation included.
std::vector<Eigen::Vector3d> global_positions(const Motion& motion);
// Root translation removed, root rotation kept (the authors' "local positions", p_0 = 0).
std::vector<Eigen::Vector3d> root_relative_positions(const Motion& motion);

}  // namespace dancepro::motion
