// The authors' damped Jacobian IK (DESIGN §5.1 "Jacobian IK"), per frame: XYZ-decomposed Euler
// unknowns for every joint, all joint positions as targets, Δθ = (JᵀJ + λ²I)⁻¹ Jᵀ (p* − p) with
// λ = damping / (1 + 0.001). Used by the augmentation (20 iterations, damping 4, root position
// fixed) so that dancepro reproduces the authors' amateur data.
#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "dancepro/motion/motion.hpp"

namespace dancepro::motion {

struct JacobianIkSettings {
  int iterations = 20;   // the augmentation's setting (inference post-processing uses 50)
  double damping = 4.0;
};

// One frame. `targets`: joint_count() target positions (file units, global). `rotations`:
// joint_count() local rotations, the initial guess on input and the result on output. The root
// position is not an unknown (the authors' translate = False).
void jacobian_ik_frame(const Skeleton& skeleton, std::span<const Eigen::Vector3d> targets,
                       const Eigen::Vector3d& root_position,
                       std::span<Eigen::Quaterniond> rotations,
                       const JacobianIkSettings& settings = {});

// Every frame of `initial` (which gives the skeleton, the root track and the initial rotations)
// against `targets` (frames × joints, global). Frames are independent and run on `threads`
// threads (0: all cores).
Motion jacobian_ik(const Motion& initial, std::span<const Eigen::Vector3d> targets,
                   const JacobianIkSettings& settings = {}, int threads = 0);

}  // namespace dancepro::motion
