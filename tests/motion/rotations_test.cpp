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
    EXPECT_LT((quaternion_from_euler(angles, order) * v - expected).norm(), 1e-14);
  }
}

TEST(Rotations, EulerFromMatrixInvertsEveryOrder) {
  std::mt19937 rng(7);
  for (const EulerOrder order : kOrders) {
    for (int trial = 0; trial < 500; ++trial) {
      const Eigen::Quaterniond q = test::random_rotation(rng);
      const Eigen::Vector3d angles = euler_from_matrix(q.toRotationMatrix(), order);
      EXPECT_LE(std::abs(angles[1]), kPi / 2 + 1e-15);
      EXPECT_LE(std::abs(angles[0]), kPi);
      EXPECT_LE(std::abs(angles[2]), kPi);
      EXPECT_LT(test::rotation_angle(quaternion_from_euler(angles, order), q), 1e-12);
    }
  }
}

TEST(Rotations, EulerFromMatrixSurvivesGimbalLock) {
  for (const EulerOrder order : kOrders) {
    for (const double middle : {kPi / 2, -kPi / 2, kPi / 2 - 1e-9, -kPi / 2 + 1e-11}) {
      const Eigen::Quaterniond q = quaternion_from_euler({0.4, middle, -1.2}, order);
      const Eigen::Vector3d angles = euler_from_quaternion(q, order);
      EXPECT_LT(test::rotation_angle(quaternion_from_euler(angles, order), q), 1e-12);
    }
  }
}

TEST(Rotations, EulerFromQuaternionNormalisesFirst) {
  const Eigen::Quaterniond q = quaternion_from_euler({0.5, 0.25, -2.0}, EulerOrder::ZYX);
  Eigen::Quaterniond scaled = q;
  scaled.coeffs() *= 0.3;
  EXPECT_LT(
      (euler_from_quaternion(scaled, EulerOrder::ZYX) - Eigen::Vector3d(0.5, 0.25, -2.0)).norm(),
      1e-12);
}

TEST(Rotations, NearestEulerContinuesAcrossTheWrap) {
  // Just past +180° about z the principal angle jumps to −179°; the nearest triple continues.
  const Eigen::Vector3d previous(kPi - 0.01, 0.1, 0.2);
  const Eigen::Quaterniond q = quaternion_from_euler({kPi + 0.01, 0.1, 0.2}, EulerOrder::ZYX);
  const Eigen::Vector3d principal = euler_from_quaternion(q, EulerOrder::ZYX);
  ASSERT_LT(principal[0], 0);
  const Eigen::Vector3d continued = nearest_euler(principal, previous);
  EXPECT_LT((continued - Eigen::Vector3d(kPi + 0.01, 0.1, 0.2)).norm(), 1e-12);
}

TEST(Rotations, NearestEulerMayTakeTheSecondSolution) {
  // (a, b, c) and (a + π, π − b, c + π) are the same rotation; near b = 90° the second can be
  // the continuous one.
  const Eigen::Vector3d previous(0.3 + kPi, kPi - 1.5, 0.2 + kPi);
  const Eigen::Vector3d angles(0.3, 1.52, 0.2);
  const Eigen::Vector3d chosen = nearest_euler(angles, previous);
  EXPECT_LT((chosen - Eigen::Vector3d(0.3 + kPi, kPi - 1.52, 0.2 + kPi)).norm(), 1e-12);
  EXPECT_LT(test::rotation_angle(quaternion_from_euler(chosen, EulerOrder::YXZ),
                                 quaternion_from_euler(angles, EulerOrder::YXZ)),
            1e-12);
}

TEST(Rotations, MatrixAsStoredIsTheRotationOfAUnitQuaternion) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Quaterniond q = test::random_rotation(rng);
    EXPECT_LT((matrix_as_stored(q) - q.toRotationMatrix()).norm(), 1e-14);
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
    EXPECT_LT((matrix_as_stored(q) - expected).norm(), 1e-14);
  }
}

}  // namespace
}  // namespace dancepro::motion
