// Spatial disturbance (DESIGN §5.3 steps 4–5): per-key-point weights, interpolated over time, by
// which limb and spine bones are blended toward (weight < 1) or away from (weight > 1) the
// standing direction. The result is a set of joint positions; IK turns them into rotations.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "dancepro/augment/config.hpp"
#include "dancepro/augment/random_stream.hpp"
#include "dancepro/motion/skeleton.hpp"

namespace dancepro::augment {

enum class BoneClass : std::uint8_t {
  Fixed,  // keeps its global bone vector (root, pelvis, clavicles, zero-length joints, ...)
  Limb,   // blended toward −up
  Spine,  // blended toward +up
};

// One class per joint of `skeleton`, from the joint names in `settings`. Throws dancepro::Error
// naming the joints the skeleton lacks (or a root that is listed).
std::vector<BoneClass> bone_classes(const motion::Skeleton& skeleton,
                                    const SpatialSettings& settings);

// Key-point weights, keys × joints, key-major (weights[n·joints + j]). Draws joints × keys values
// s = alpha·tanh(U(−3,3)) + beta in joint-major order (the authors' array [J, K], C order), then
// the sign trick: per key σ_n = sign(Σ_j sign(s_{j,n} − beta)), and S = beta + σ_n·|s − beta|, so
// that at one key every joint lies on the same side of beta.
std::vector<double> draw_spatial_weights(UniformStream& stream, int joints, int keys, double alpha,
                                         double beta);

// Per-frame weights, frames × joints: linear between consecutive key frames, evaluated as the
// authors' Vandermonde solve does (S_n + (t − k_n)·((S_{n+1} − S_n) / (k_{n+1} − k_n))).
// `key_frames` strictly increasing from 0 to frames − 1; `key_weights` as draw_spatial_weights.
std::vector<double> frame_weights(std::span<const int> key_frames,
                                  std::span<const double> key_weights, int joints, int frames);

// The authors' `modi_angle_w_seq`, per frame, top-down: Y_root = X_root; for a joint j with parent
// p, e = X_j − X_p (the original global bone) and ℓ = |e|; a Limb or Spine bone becomes
// Y_j = Y_p + ℓ·unit(S_{t,j}·e + (1 − S_{t,j})·ℓ·u) with u = −up or +up, every other bone
// Y_j = Y_p + e. Bone lengths are kept; a subtree moves rigidly with its blended parent.
// A zero-length bone, or a blend that cancels exactly (S = 0.5 against u), keeps e.
// `positions`, result: frames × joints global positions (file units); `weights` frames × joints.
std::vector<Eigen::Vector3d> blend_positions(std::span<const Eigen::Vector3d> positions,
                                             std::span<const int> parents,
                                             std::span<const double> weights,
                                             std::span<const BoneClass> classes,
                                             const Eigen::Vector3d& up);

}  // namespace dancepro::augment
