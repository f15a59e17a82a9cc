// Rotations: Euler angles in the six BVH channel orders, unit quaternions (Eigen, Hamilton,
// w x y z), and the authors' quaternion-to-matrix formula for quaternions that are not unit.
//
// Euler angles are intrinsic and in channel order: for order ABC and angles (a, b, c),
// R = R_A(a) · R_B(b) · R_C(c), so the last channel's rotation acts on a vector first. For the
// AIST++ channels "Zrotation Yrotation Xrotation" that is q = q_z ⊗ q_y ⊗ q_x (DESIGN §5.1).
// Angles here are radians; BVH files hold degrees (motion.hpp converts).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>

namespace dancepro::motion {

enum class EulerOrder : std::uint8_t { XYZ, XZY, YXZ, YZX, ZXY, ZYX };

// The three axes (0 = x, 1 = y, 2 = z) of `order`, in channel order: ZYX → {2, 1, 0}.
std::array<int, 3> euler_axes(EulerOrder order);
// The order whose axes are (first, second, third); nullopt unless they are distinct and in 0..2.
std::optional<EulerOrder> euler_order_of_axes(int first, int second, int third);

// Rotation by `angle` radians about axis 0, 1 or 2.
Eigen::Quaterniond axis_rotation(int axis, double angle);

Eigen::Quaterniond quaternion_from_euler(const Eigen::Vector3d& angles, EulerOrder order);

// The angles, in channel order, of the rotation `m` (a rotation matrix): the middle angle in
// [−π/2, π/2], the other two in [−π, π]. quaternion_from_euler(euler_from_matrix(m)) reproduces
// m to rounding for every rotation, gimbal lock (middle angle ±π/2, where only the sum or
// difference of the other two is defined) included.
Eigen::Vector3d euler_from_matrix(const Eigen::Matrix3d& m, EulerOrder order);
// The same for a quaternion of any non-zero norm (it is normalised first).
Eigen::Vector3d euler_from_quaternion(const Eigen::Quaterniond& q, EulerOrder order);

// Of all Euler triples of the same order that give the same rotation as `angles` — the two
// solutions (a, b, c) and (a + π, π − b, c + π), each with any multiple of 2π added per angle —
// the one closest to `previous` (sum of squared differences). Writing every frame this way keeps
// channel curves continuous (no ±180° jumps), as animation packages' "Euler filter" does.
Eigen::Vector3d nearest_euler(const Eigen::Vector3d& angles, const Eigen::Vector3d& previous);

// DESIGN §5.1: the unit-quaternion formula applied to q as stored, without normalising
// (`utils/Quaternions.transforms()`). For q = √s · q̂ it is s·R(q̂) + (1 − s)·I: not a rotation
// unless s = 1. It reproduces the authors' FK of their non-unit amateur quaternions (§5.3).
Eigen::Matrix3d matrix_as_stored(const Eigen::Quaterniond& q);

}  // namespace dancepro::motion
