// The authors' damped Jacobian IK (DESIGN §5.1 "Jacobian IK"; Holden's
// JacobianInverseKinematics with translate = False), per frame: XYZ-decomposed Euler unknowns
// for every joint, all joint positions as targets (weight 1), and per iteration
// Δθ = (JᵀJ + λ²I)⁻¹ Jᵀ (p* − p) with λ = damping / (1 + 0.001). Used by the augmentation
// (20 iterations, damping 4, DESIGN §5.3 step 6) so that dancepro reproduces the authors'
// amateur data; for writing a network's output on a skeleton prefer rotations_from_directions.hpp.
//
// Exactly their iteration: θ = (θx, θy, θz) per joint from the initial quaternion by
// θx = atan2(2(wx + yz), 1 − 2(x² + y²)), θy = asin(clip(2(wy − zx))),
// θz = atan2(2(wz + xy), 1 − 2(y² + z²)); R = R_z(θz) R_y(θy) R_x(θx); DOF axes
// e_x = G_π R_z R_y x̂, e_y = G_π R_z ŷ, e_z = G_π ẑ (G_π = I for the root); Jacobian block
// e × (p_k − p_j) for every strict descendant k of j; the root position fixed, every rotation
// (the root's included) free; joints without descendants keep their initial rotations. Between
// iterations the angles are brought back into the ranges of that decomposition, as the authors'
// quaternion round trip does, so that the final quaternion — its sign included, which their
// temporal lerp depends on — is theirs.
//
// It is computed differently: J and JᵀJ are never formed. Each iteration's step minimises
// |J Δθ − e|² + λ²|Δθ|², and since the ancestors of a joint move its whole subtree rigidly, the
// best cost of a subtree is a quadratic in one 6-D twist; a pass from the leaves up and one back
// down (dynamic programming over the tree, as in Featherstone's articulated-body algorithm)
// gives the exact minimiser in O(joints) 3×3 products, where the dense solve of the authors is an
// 81×81 product and LU per iteration. It equals the dense solve to rounding, the sign of the
// quaternions included (tests/motion/jacobian_ik_test.cpp), and costs about 70 µs per frame for
// 20 iterations on the 27-joint skeleton (bench/RESULTS.md).
#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "dancepro/motion/motion.hpp"

namespace dancepro::motion {

struct JacobianIkSettings {
  int iterations = 20;  // the augmentation's setting (inference post-processing uses 50)
  double damping = 4.0;
};

// One frame. `targets`: joint_count() target positions (file units, global). `rotations`:
// joint_count() local rotations, the initial guess on input and the result on output (unit
// quaternions, R_z R_y R_x of the final angles). The root position is not an unknown (the
// authors' translate = False).
void jacobian_ik_frame(const Skeleton& skeleton, std::span<const Eigen::Vector3d> targets,
                       const Eigen::Vector3d& root_position,
                       std::span<Eigen::Quaterniond> rotations,
                       const JacobianIkSettings& settings = {});

// Every frame of `initial` (which gives the skeleton, the root track and the initial rotations)
// against `targets` (frames × joints, global). Frames are independent and run on `threads`
// threads (0: all cores); the result does not depend on the thread count. Throws
// dancepro::Error if `targets` is not frames × joints or the settings are out of range
// (iterations < 0, damping < 0).
Motion jacobian_ik(const Motion& initial, std::span<const Eigen::Vector3d> targets,
                   const JacobianIkSettings& settings = {}, int threads = 0);

}  // namespace dancepro::motion
