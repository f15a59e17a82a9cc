#include "dancepro/data/octahedral.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dancepro::data {
namespace {

// Double precision throughout: at 16 bits the grid is finer than what float dot products can
// tell apart (cos θ ≈ 1 − θ²/2 resolves θ only down to ~3e−4 rad in float).
double sign_not_zero(double v) { return v >= 0.0 ? 1.0 : -1.0; }

// The point of the unit square [−1, 1]² that the octahedral map sends `d` to.
Eigen::Vector2d to_square(const Eigen::Vector3d& d) {
  const double l1 = std::abs(d.x()) + std::abs(d.y()) + std::abs(d.z());
  Eigen::Vector2d p(d.x() / l1, d.y() / l1);
  if (d.z() < 0.0) {  // fold the lower hemisphere over the diagonals
    p = Eigen::Vector2d((1.0 - std::abs(p.y())) * sign_not_zero(p.x()),
                        (1.0 - std::abs(p.x())) * sign_not_zero(p.y()));
  }
  return p;
}

Eigen::Vector3d from_square(const Eigen::Vector2d& p) {
  Eigen::Vector3d d(p.x(), p.y(), 1.0 - std::abs(p.x()) - std::abs(p.y()));
  if (d.z() < 0.0) {
    const double x = d.x();
    d.x() = (1.0 - std::abs(d.y())) * sign_not_zero(x);
    d.y() = (1.0 - std::abs(x)) * sign_not_zero(d.y());
  }
  return d.normalized();
}

double grid_scale(int bits) { return static_cast<double>((1 << (bits - 1)) - 1); }

}  // namespace

OctahedralCode encode_octahedral(const Eigen::Vector3f& direction, int bits) {
  assert(bits >= kMinOctahedralBits && bits <= kMaxOctahedralBits);
  const double scale = grid_scale(bits);
  const Eigen::Vector3d d = direction.cast<double>();
  const Eigen::Vector3d unit = d.norm() > 0.0 ? d.normalized() : Eigen::Vector3d::UnitZ();
  const Eigen::Vector2d p = to_square(unit) * scale;
  // Rounding each axis alone is not the nearest code on the sphere (the map is not isometric):
  // try the four grid corners around p and keep the one whose decoded direction is closest.
  OctahedralCode best{};
  double best_cos = -2.0;
  for (const double u : {std::floor(p.x()), std::ceil(p.x())}) {
    for (const double v : {std::floor(p.y()), std::ceil(p.y())}) {
      const double cu = std::clamp(u, -scale, scale), cv = std::clamp(v, -scale, scale);
      const double c = from_square(Eigen::Vector2d(cu, cv) / scale).dot(unit);
      if (c > best_cos) {
        best_cos = c;
        best = {static_cast<std::int16_t>(cu), static_cast<std::int16_t>(cv)};
      }
    }
  }
  return best;
}

Eigen::Vector3f decode_octahedral(OctahedralCode code, int bits) {
  assert(bits >= kMinOctahedralBits && bits <= kMaxOctahedralBits);
  const double scale = grid_scale(bits);
  return from_square(Eigen::Vector2d(code[0], code[1]) / scale).cast<float>();
}

}  // namespace dancepro::data
