// The MotionEnc input (DESIGN §4.3, §5.1 "MotionEnc input"): per canonical joint and axis the
// absolute per-axis speed and the absolute change of that speed, each divided by its maximum over
// the whole sequence. Exactly the authors' definition, quirks included: the signs of velocity
// are lost, and the "acceleration" is the change of |speed| per axis, not of the velocity.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "dancepro/motion/canonical.hpp"

namespace dancepro::motion {

inline constexpr int kMotionFeatureChannels = 6 * kCanonicalJointCount;  // 126

// `global_positions`: frames × 21 canonical positions in the world frame, root translation
// included (FK's global_positions, then select_canonical), file units, T ≥ 2 frames.
//   V_{t,j,a} = |P_{t,j,a} − P_{t−1,j,a}| for t ≥ 1, V_0 = V_1;
//   A_{t,j,a} = |V_{t,j,a} − V_{t−1,j,a}| for t ≥ 1, A_0 = A_1 (= 0, since V_0 = V_1);
//   V̂ = V / max V, Â = A / max A, each maximum over all t, j, a of the sequence passed in (the
//   authors take it over the full, uncropped dance: pass the whole dance, crop afterwards).
// Returns frames × 126 values, row-major (time-major; the networks' [126, T] is its transpose):
// element t · 126 + 6j + 2a + k holds V̂ (k = 0) or Â (k = 1) of canonical joint j, axis a.
// Where a maximum is 0 (a motionless dance) that half is 0 rather than the authors' 0/0 = NaN.
// Throws dancepro::Error for fewer than 2 frames or positions that are not whole frames.
std::vector<double> motion_features(std::span<const Eigen::Vector3d> global_positions);

}  // namespace dancepro::motion
