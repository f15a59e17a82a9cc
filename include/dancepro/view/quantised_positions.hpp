// Positions as a page carries them: one int16 per coordinate on a grid of one step `scale` around
// an `origin`, p ≈ origin + scale · q, with one scale and origin per dance.
//
// The origin is the middle of the dance's bounding box and the scale its largest half-extent over
// 32767, so q fills [−32767, 32767] on the widest axis. Rounding to the nearest step bounds the
// error by half a step per coordinate, scale / 2 (√3 · scale / 2 per point): 0.6 ‰ of a
// 40-unit-wide dance floor is 0.0006 units, far below what a screen shows.
//
// Packed, frame t holds q[t] − q[t − 1] (q[−1] = 0) in 16-bit two's complement, little-endian:
// the difference wraps modulo 2^16 and the running sum unwraps it, so the step is exact whatever
// the motion, while slow joints make long runs of small values that gzip shrinks about 3×
// (an AIST++ dance: 0.22 bytes per coordinate instead of 0.7 for q itself; docs/view.md).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

namespace dancepro::view {

struct QuantisedPositions {
  int frames = 0;
  int points = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double scale = 1;                 // file units per step, > 0
  std::vector<std::int16_t> steps;  // frames × points × 3, row-major (x y z per point)

  // The largest |p − dequantised p| of a coordinate: half a step.
  double error_bound() const { return scale / 2; }
};

// `positions` is frames × points, row-major (frames = positions.size() / points). Throws
// std::invalid_argument for points < 1, a size that is not whole frames, or a non-finite value.
QuantisedPositions quantise_positions(std::span<const Eigen::Vector3d> positions, int points);

// origin + scale · q for every coordinate, frames × points.
std::vector<Eigen::Vector3d> dequantise_positions(const QuantisedPositions& quantised);

// The packed bytes (frame differences, int16 little-endian): 6 bytes per point per frame.
std::vector<std::uint8_t> pack_steps(const QuantisedPositions& quantised);
// The steps back from pack_steps' bytes; throws std::invalid_argument for a byte count that is
// not frames × points × 6.
std::vector<std::int16_t> unpack_steps(std::span<const std::uint8_t> bytes, int frames, int points);

}  // namespace dancepro::view
