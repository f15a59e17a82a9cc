#include "dancepro/motion/rotations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "kinematics_fixtures.hpp"

namespace dancepro::motion {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr EulerOrder kOrders[] = {EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ,
                                  EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::ZYX};

Eigen::Vector3d unit(int axis) { return Eigen::Vector3d::Unit(axis); }

TEST(Rotations, OrderOfAxesInvertsEulerAxes) {
  for (const EulerOrder order : kOrders) {
    const auto axes = euler_axes(order);
    EXPECT_EQ(euler_order_of_axes(axes[0], axes[1], axes[2]), order);
  }
  EXPECT_FALSE(euler_order_of_axes(2, 2, 0).has_value());
  EXPECT_FALSE(euler_order_of_axes(0, 1, 3).has_value());
}

TEST(Rotations, TheLastChannelActsFirst) {
  // DESIGN §5.1: for Z Y X channels q = q_z ⊗ q_y ⊗ q_x, so X rotates a vector first.
  const Eigen::Vector3d angles(0.3, -0.7, 1.1);
  const Eigen::Vector3d v(0.2, -1.5, 0.8);
  for (const EulerOrder order : kOrders) {
    const auto axes = euler_axes(order);
    Eigen::Vector3d expected = v;
    for (int i = 2; i >= 0; --i) expected = Eigen::AngleAxisd(angles[i], unit(axes[i])) * expected;
    // Tolerance: three axis rotations of a vector of length 1.7, composed in two ways.
    EXPECT_LT((quaternion_from_euler(angles, order) * v - expected).norm(), 1.7 * test::angle_tolerance(3));
  }
}

TEST(Rotations, EulerFromMatrixInvertsEveryOrder) {
  std::mt19937 rng(7);
  for (const EulerOrder order : kOrders) {
    for (int trial = 0; trial < 500; ++trial) {
      const Eigen::Quaterniond q = test::random_rotation(rng);
      const Eigen::Vector3d angles = euler_from_matrix(q.toRotationMatrix(), order);
      // asin's result lies in [−π/2, π/2] up to the rounding of π/2 itself (an ulp, 2.2e-16).
      EXPECT_LE(std::abs(angles[1]), kPi / 2 + 1e-15);
      EXPECT_LE(std::abs(angles[0]), kPi);
      EXPECT_LE(std::abs(angles[2]), kPi);
      // Tolerance: quaternion → matrix → Euler (asin, atan2) → quaternion: ≤ 6 steps at 1.
      EXPECT_LT(test::rotation_angle(quaternion_from_euler(angles, order), q), test::angle_tolerance(6));
    }
  }
}

TEST(Rotations, EulerFromMatrixSurvivesGimbalLock) {
  for (const EulerOrder order : kOrders) {
    for (const double middle : {kPi / 2, -kPi / 2, kPi / 2 - 1e-9, -kPi / 2 + 1e-11}) {
      const Eigen::Quaterniond q = quaternion_from_euler({0.4, middle, -1.2}, order);
      const Eigen::Vector3d angles = euler_from_quaternion(q, order);
      // Tolerance: at gimbal lock only the sum (or difference) of the outer angles is defined,
      // and it is what the composition uses: the same ≤ 6 steps as away from it.
      EXPECT_LT(test::rotation_angle(quaternion_from_euler(angles, order), q), test::angle_tolerance(6));
    }
  }
}

TEST(Rotations, EulerFromQuaternionNormalisesFirst) {
  const Eigen::Quaterniond q = quaternion_from_euler({0.5, 0.25, -2.0}, EulerOrder::ZYX);
  Eigen::Quaterniond scaled = q;
  scaled.coeffs() *= 0.3;
  EXPECT_LT(
      (euler_from_quaternion(scaled, EulerOrder::ZYX) - Eigen::Vector3d(0.5, 0.25, -2.0)).norm(),
      test::angle_tolerance(6));  // Euler → quaternion → normalise → Euler
}

TEST(Rotations, NearestEulerContinuesAcrossTheWrap) {
  // Just past +180° about z the principal angle jumps to −179°; the nearest triple continues.
  const Eigen::Vector3d previous(kPi - 0.01, 0.1, 0.2);
  const Eigen::Quaterniond q = quaternion_from_euler({kPi + 0.01, 0.1, 0.2}, EulerOrder::ZYX);
  const Eigen::Vector3d principal = euler_from_quaternion(q, EulerOrder::ZYX);
  ASSERT_LT(principal[0], 0);
  const Eigen::Vector3d continued = nearest_euler(principal, previous);
  // Tolerance: a round trip through a quaternion, then a 2π added (one rounding at ≤ 2π).
  EXPECT_LT((continued - Eigen::Vector3d(kPi + 0.01, 0.1, 0.2)).norm(), 2 * kPi * test::angle_tolerance(6));
}

TEST(Rotations, NearestEulerMayTakeTheSecondSolution) {
  // (a, b, c) and (a + π, π − b, c + π) are the same rotation; near b = 90° the second can be
  // the continuous one.
  const Eigen::Vector3d previous(0.3 + kPi, kPi - 1.5, 0.2 + kPi);
  const Eigen::Vector3d angles(0.3, 1.52, 0.2);
  const Eigen::Vector3d chosen = nearest_euler(angles, previous);
  // Tolerances: π added or subtracted (one rounding at ≤ 2π each), and two compositions.
  EXPECT_LT((chosen - Eigen::Vector3d(0.3 + kPi, kPi - 1.52, 0.2 + kPi)).norm(),
            test::rounding_bound(2 * kPi, {3}, test::kFloat64Roundoff));
  EXPECT_LT(test::rotation_angle(quaternion_from_euler(chosen, EulerOrder::YXZ),
                                 quaternion_from_euler(angles, EulerOrder::YXZ)),
            test::angle_tolerance(6));
}

TEST(Rotations, MatrixAsStoredIsTheRotationOfAUnitQuaternion) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Quaterniond q = test::random_rotation(rng);
    // Tolerance: two formulas for the same 9 entries (products and sums of 4 unit components).
    EXPECT_LT((matrix_as_stored(q) - q.toRotationMatrix()).norm(), 3 * test::angle_tolerance(1));
  }
}

TEST(Rotations, MatrixAsStoredBlendsTowardIdentityForShortQuaternions) {
  // DESIGN §5.1: for q = √s·q̂ the formula gives s·R(q̂) + (1 − s)·I.
  std::mt19937 rng(4);
  for (const double s : {0.014, 0.25, 0.8, 1.3}) {
    const Eigen::Quaterniond unit_q = test::random_rotation(rng);
    Eigen::Quaterniond q = unit_q;
    q.coeffs() *= std::sqrt(s);
    const Eigen::Matrix3d expected =
        s * unit_q.toRotationMatrix() + (1 - s) * Eigen::Matrix3d::Identity();
    // Tolerance: as above, at the scale s ≤ 1.3 (and √s squared again).
    EXPECT_LT((matrix_as_stored(q) - expected).norm(), 1.3 * 3 * test::angle_tolerance(2));
  }
}

}  // namespace
}  // namespace dancepro::motion
