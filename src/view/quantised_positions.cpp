#include "dancepro/view/quantised_positions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dancepro::view {
namespace {

constexpr double kMaxStep = 32767;  // symmetric, so that −q is always representable

}  // namespace

QuantisedPositions quantise_positions(std::span<const Eigen::Vector3d> positions, int points) {
  if (points < 1 || positions.size() % static_cast<std::size_t>(points) != 0)
    throw std::invalid_argument("quantise_positions: positions are not whole frames of the points");
  QuantisedPositions q;
  q.points = points;
  q.frames = static_cast<int>(positions.size() / static_cast<std::size_t>(points));
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d high = -low;
  for (const Eigen::Vector3d& p : positions) {
    if (!p.allFinite()) throw std::invalid_argument("quantise_positions: a position is not finite");
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  if (positions.empty()) return q;
  q.origin = (low + high) / 2;
  const double half_extent = ((high - low) / 2).maxCoeff();
  // A motionless single point has no extent; any step represents it exactly.
  q.scale = half_extent > 0 ? half_extent / kMaxStep : 1;
  q.steps.resize(positions.size() * 3);
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      // |p − origin| ≤ half_extent, so the quotient lies in [−32767, 32767] up to rounding;
      // the clamp keeps a last-ulp overshoot from wrapping.
      const double v = std::round((positions[i][c] - q.origin[c]) / q.scale);
      q.steps[i * 3 + static_cast<std::size_t>(c)] = static_cast<std::int16_t>(std::clamp(v, -kMaxStep, kMaxStep));
    }
  return q;
}

std::vector<Eigen::Vector3d> dequantise_positions(const QuantisedPositions& quantised) {
  std::vector<Eigen::Vector3d> positions(quantised.steps.size() / 3);
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (int c = 0; c < 3; ++c)
      positions[i][c] = quantised.origin[c] + quantised.scale * quantised.steps[i * 3 + static_cast<std::size_t>(c)];
  return positions;
}

std::vector<std::uint8_t> pack_steps(const QuantisedPositions& quantised) {
  const std::size_t frames = static_cast<std::size_t>(quantised.frames);
  const std::size_t channels = static_cast<std::size_t>(quantised.points) * 3;
  const std::size_t n = frames * channels;
  std::vector<std::uint8_t> bytes(2 * n);
  // Channel by channel (each coordinate's track over time), low bytes first, then high bytes.
  for (std::size_t c = 0, k = 0; c < channels; ++c) {
    std::int16_t previous = 0;
    for (std::size_t t = 0; t < frames; ++t, ++k) {
      const std::int16_t step = quantised.steps[t * channels + c];
      // Two's complement wrap-around: the difference of two int16 modulo 2^16.
      const auto delta = static_cast<std::uint16_t>(step - previous);
      bytes[k] = static_cast<std::uint8_t>(delta & 0xff);
      bytes[n + k] = static_cast<std::uint8_t>(delta >> 8);
      previous = step;
    }
  }
  return bytes;
}

std::vector<std::int16_t> unpack_steps(std::span<const std::uint8_t> bytes, int frames, int points) {
  const std::size_t channels = static_cast<std::size_t>(points) * 3;
  if (frames < 0 || points < 1 || bytes.size() != static_cast<std::size_t>(frames) * channels * 2)
    throw std::invalid_argument("unpack_steps: the byte count is not frames x points x 6");
  const std::size_t n = bytes.size() / 2;
  std::vector<std::int16_t> steps(n);
  for (std::size_t c = 0, k = 0; c < channels; ++c) {
    std::uint16_t running = 0;
    for (std::size_t t = 0; t < static_cast<std::size_t>(frames); ++t, ++k) {
      running = static_cast<std::uint16_t>(running + (bytes[k] | (bytes[n + k] << 8)));
      steps[t * channels + c] = static_cast<std::int16_t>(running);
    }
  }
  return steps;
}

}  // namespace dancepro::view
