// Kinetic features of a whole dance (DESIGN §6.4), the input of FID_k: per joint, the mean
// horizontal kinetic energy, the mean vertical kinetic energy and the mean energy expenditure of
// the AIST++ extractor (`aist_plusplus/features/kinetic.py`, from fairmotion), with no mass and
// no ½; the root is a joint like any other.
//
// Positions are frames × joints, row-major, global (root trajectory included), in skeleton
// units; dancepro uses the 21 canonical joints, giving 63 dimensions. Units and frame rate only
// scale dimensions, which FID's normalisation removes.
#pragma once

#include <Eigen/Core>
#include <span>

namespace dancepro::eval {

inline constexpr int kKineticFeaturesPerJoint = 3;  // E_h, E_v, E_a

struct KineticFeatureOptions {
  double frame_time = 1.0 / 60;  // Δt, seconds
  int window = 2;                // w: terms k = −w … w are averaged around each frame
  int up_axis = 1;               // 0 = x, 1 = y (AIST++ and these BVHs), 2 = z
  // DESIGN §6.4 "known bug": the public code before its fix (AIST++ API, fairmotion, Bailando)
  // computes v⁻ = p_{t+k} − p_{t+k−1}/Δt, so E_a measures the joint's distance from the origin.
  // false: the corrected acceleration (default); true: that legacy term, for comparison with
  // numbers computed before the fix.
  bool legacy_energy_expenditure = false;
};

// Features of `joints` (indices into the joint axis), in that order: element 3i + c is feature c
// (E_h, E_v, E_a) of joints[i]. Needs at least 3 frames (the acceleration window of frame 1 is
// empty otherwise). Throws dancepro::Error on bad shapes or options.
Eigen::VectorXd kinetic_features(std::span<const Eigen::Vector3d> positions, int joint_count,
                                 std::span<const int> joints,
                                 const KineticFeatureOptions& options = {});

}  // namespace dancepro::eval
