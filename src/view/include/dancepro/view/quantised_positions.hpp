// Positions as a page carries them: one int16 per coordinate on a grid of one step `scale` around
// an `origin`, p ≈ origin + scale · q, with one scale and origin per dance.
//
// The origin is the middle of the dance's bounding box and the scale its largest half-extent over
// 32767, so q fills [−32767, 32767] on the widest axis. Rounding to the nearest step bounds the
// error by half a step per coordinate, scale / 2 (√3 · scale / 2 per point): 0.6 ‰ of a
// 40-unit-wide dance floor is 0.0006 units, far below what a screen shows.
//
// Packed, each coordinate's track over time (channel c = 3 · point + axis) holds
// q[t] − q[t − 1] (q[−1] = 0) in 16-bit two's complement: the difference wraps modulo 2^16 and
// the running sum unwraps it, so the grid is kept exactly whatever the motion. The tracks come
// one after the other, all low bytes first and then all high bytes (byte planes): mocap moves
// little from frame to frame, so the high plane is mostly 0x00 and 0xff and each plane holds
// runs that gzip finds. On an AIST++ dance that is 0.84 bytes per coordinate after gzip, against
// 1.46 for q itself as int16 and 1.25 for the differences frame by frame (docs/view.md).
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

// The packed bytes (per-channel differences in two byte planes): 6 bytes per point per frame.
std::vector<std::uint8_t> pack_steps(const QuantisedPositions& quantised);
// The steps back from pack_steps' bytes; throws std::invalid_argument for a byte count that is
// not frames × points × 6.
std::vector<std::int16_t> unpack_steps(std::span<const std::uint8_t> bytes, int frames, int points);

}  // namespace dancepro::view
