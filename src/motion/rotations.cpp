// Euler angles of the six orders, quaternions, and the authors' unnormalised quaternion matrix.
#include "dancepro/motion/rotations.hpp"

#include <cmath>
#include <numbers>

namespace dancepro::motion {
namespace {

constexpr double kPi = std::numbers::pi;

// +1 if (i, j, k) is an even permutation of (0, 1, 2) (XYZ, YZX, ZXY), −1 if odd.
double parity(int i, int j, int k) {
  return ((j - i + 3) % 3 == 1 && (k - j + 3) % 3 == 1) ? 1.0 : -1.0;
}

// `angle` + 2πn closest to `target`.
double nearest_turn(double angle, double target) {
  return target + std::remainder(angle - target, 2 * kPi);
}

}  // namespace

std::array<int, 3> euler_axes(EulerOrder order) {
  switch (order) {
    case EulerOrder::XYZ: return {0, 1, 2};
    case EulerOrder::XZY: return {0, 2, 1};
    case EulerOrder::YXZ: return {1, 0, 2};
    case EulerOrder::YZX: return {1, 2, 0};
    case EulerOrder::ZXY: return {2, 0, 1};
    case EulerOrder::ZYX: return {2, 1, 0};
  }
  return {2, 1, 0};
}

std::optional<EulerOrder> euler_order_of_axes(int first, int second, int third) {
  for (const EulerOrder order : {EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ, EulerOrder::YZX,
                                 EulerOrder::ZXY, EulerOrder::ZYX}) {
    if (euler_axes(order) == std::array<int, 3>{first, second, third}) return order;
  }
  return std::nullopt;
}

Eigen::Quaterniond axis_rotation(int axis, double angle) {
  Eigen::Quaterniond q(std::cos(angle / 2), 0, 0, 0);
  q.vec()[axis] = std::sin(angle / 2);
  return q;
}

Eigen::Quaterniond quaternion_from_euler(const Eigen::Vector3d& angles, EulerOrder order) {
  const auto axes = euler_axes(order);
  return axis_rotation(axes[0], angles[0]) * axis_rotation(axes[1], angles[1]) *
         axis_rotation(axes[2], angles[2]);
}

// For R = R_i(a) R_j(b) R_k(c) with parity s: column k of R is R_i(a) R_j(b) e_k, whose i-th
// entry is s·sin b and whose j and k entries give a; so b = atan2(s R_ik, |(R_ii, R_ij)|) and
// a = atan2(−s R_jk, R_kk). Rather than reading c off row i (ill-conditioned near cos b = 0),
// take it from R_i(a)ᵀ R = R_j(b) R_k(c), whose row j is row j of R_k(c): (cos c, s sin c) at
// columns (j, i). That row is cos a · R_j· + s sin a · R_k·, so c absorbs whatever a missed and
// the triple reproduces R even at gimbal lock, where a = atan2(0, 0) = 0.
Eigen::Vector3d euler_from_matrix(const Eigen::Matrix3d& m, EulerOrder order) {
  const auto [i, j, k] = euler_axes(order);
  const double s = parity(i, j, k);
  const double a = std::atan2(-s * m(j, k), m(k, k));
  const double b = std::atan2(s * m(i, k), std::hypot(m(i, i), m(i, j)));
  const double ca = std::cos(a), sa = s * std::sin(a);
  const double c = std::atan2(s * (ca * m(j, i) + sa * m(k, i)), ca * m(j, j) + sa * m(k, j));
  return {a, b, c};
}

Eigen::Vector3d euler_from_quaternion(const Eigen::Quaterniond& q, EulerOrder order) {
  return euler_from_matrix(q.normalized().toRotationMatrix(), order);
}

Eigen::Vector3d nearest_euler(const Eigen::Vector3d& angles, const Eigen::Vector3d& previous) {
  auto closest = [&](const Eigen::Vector3d& candidate) {
    Eigen::Vector3d out;
    for (int a = 0; a < 3; ++a) out[a] = nearest_turn(candidate[a], previous[a]);
    return out;
  };
  const Eigen::Vector3d first = closest(angles);
  const Eigen::Vector3d second =
      closest(Eigen::Vector3d(angles[0] + kPi, kPi - angles[1], angles[2] + kPi));
  return (second - previous).squaredNorm() < (first - previous).squaredNorm() ? second : first;
}

Eigen::Matrix3d matrix_as_stored(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  Eigen::Matrix3d m;
  // clang-format off
  m << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
       2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
       2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  // clang-format on
  return m;
}

}  // namespace dancepro::motion
