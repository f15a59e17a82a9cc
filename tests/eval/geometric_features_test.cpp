#include "dancepro/eval/geometric_features.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>
#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

using Eigen::Vector3d;

// Features by 0-based index in DESIGN §6.5's list (1-based there).
constexpr int kRightElbowBent = 6;
constexpr int kRightWristFast = 12;
constexpr int kLyingDown = 28;
constexpr int kRightHandNearFloor = 29;
constexpr int kRootFast = 31;
// Every move/nmove/fast feature: relative or absolute velocities.
const std::vector<int> kVelocityFeatures = {0, 1, 4, 5, 9, 10, 11, 12, 13, 21, 22, 31};

// A person standing, arms hanging, in SMPL-24 order (metres, y up).
std::vector<Vector3d> standing_pose() {
  return {{0, 0.9, 0},      {0.06, 0.85, 0},  {-0.06, 0.85, 0}, {0, 1.0, 0},      {0.08, 0.5, 0},
          {-0.08, 0.5, 0},  {0, 1.1, 0},      {0.08, 0.08, 0},  {-0.08, 0.08, 0}, {0, 1.2, 0},
          {0.08, 0.02, 0.1}, {-0.08, 0.02, 0.1}, {0, 1.45, 0},  {0.07, 1.4, 0},   {-0.07, 1.4, 0},
          {0, 1.6, 0},      {0.18, 1.4, 0},   {-0.18, 1.4, 0},  {0.2, 1.15, 0},   {-0.2, 1.15, 0},
          {0.2, 0.9, 0},    {-0.2, 0.9, 0},   {0.2, 0.85, 0},   {-0.2, 0.85, 0}};
}

SmplJointMap identity_map() {
  SmplJointMap map;
  for (int i = 0; i < kSmplJointCount; ++i) map.joint[static_cast<std::size_t>(i)] = i;
  return map;
}

// `frames` copies of `pose`, frame t translated by t·step.
std::vector<Vector3d> clip(const std::vector<Vector3d>& pose, int frames, const Vector3d& step = Vector3d::Zero()) {
  std::vector<Vector3d> p;
  for (int t = 0; t < frames; ++t)
    for (const auto& q : pose) p.push_back(q + t * step);
  return p;
}

Eigen::VectorXd features(const std::vector<Vector3d>& positions, double scale = 1.0) {
  return geometric_features(positions, kSmplJointCount, identity_map(), scale);
}

TEST(GeometricFeatures, AStillPoseHasNoVelocityRelation) {
  const Eigen::VectorXd f = features(clip(standing_pose(), 5));
  ASSERT_EQ(f.size(), kGeometricFeatureCount);
  for (const int i : kVelocityFeatures) EXPECT_EQ(f[i], 0.0) << "feature " << i;
}

TEST(GeometricFeatures, TranslatingFastSetsTheFastFeaturesButNoRelativeMotion) {
  // 1 cm per frame at τ = 1/120 s is 1.2 m/s, above 2.5 hl = 0.64 and 2.3 hl = 0.59 m/s.
  const Eigen::VectorXd f = features(clip(standing_pose(), 5, Vector3d(0.01, 0, 0)));
  for (const int i : {12, 13, 21, 22, 31}) EXPECT_EQ(f[i], 1.0) << "feature " << i;
  for (const int i : {0, 1, 4, 5, 9, 10, 11}) EXPECT_EQ(f[i], 0.0) << "feature " << i;
}

TEST(GeometricFeatures, AveragesOverTheFramesAfterTheFirst) {
  // The root moves fast on 1 of the 4 frame steps.
  std::vector<Vector3d> p = clip(standing_pose(), 5);
  for (std::size_t k = 2 * kSmplJointCount; k < p.size(); ++k) p[k] += Vector3d(0.01, 0, 0);
  // Within 4 ulps (here and below): small binary fractions and one division or root at most.
  EXPECT_DOUBLE_EQ(features(p)[kRootFast], 0.25);
}

TEST(GeometricFeatures, DetectsABentElbow) {
  EXPECT_EQ(features(clip(standing_pose(), 2))[kRightElbowBent], 0.0);  // straight arm: 180°
  std::vector<Vector3d> bent = standing_pose();
  bent[21] = Vector3d(-0.2, 1.15, 0.25);  // right wrist forward of the elbow: 90°
  EXPECT_EQ(features(clip(bent, 2))[kRightElbowBent], 1.0);
}

TEST(GeometricFeatures, DetectsLyingDown) {
  EXPECT_EQ(features(clip(standing_pose(), 2))[kLyingDown], 0.0);
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(std::numbers::pi / 2, Vector3d::UnitX()).toRotationMatrix();
  std::vector<Vector3d> lying;
  for (const auto& q : standing_pose()) lying.push_back(tilt * q + Vector3d(0, 0.2, 0));
  EXPECT_EQ(features(clip(lying, 2))[kLyingDown], 1.0);
}

TEST(GeometricFeatures, DetectsAHandNearTheFloor) {
  EXPECT_EQ(features(clip(standing_pose(), 2))[kRightHandNearFloor], 0.0);
  std::vector<Vector3d> reaching = standing_pose();
  reaching[21] = Vector3d(-0.2, 0.1, 0.3);  // 8 cm above the toes, below 1.2 hl = 0.31 m
  EXPECT_EQ(features(clip(reaching, 2))[kRightHandNearFloor], 1.0);
}

TEST(GeometricFeatures, ScalesSkeletonUnitsToMetres) {
  // The same fast translation in centimetres, scaled by 0.01, gives the same features.
  std::vector<Vector3d> centimetres;
  for (const auto& q : clip(standing_pose(), 5, Vector3d(0.01, 0, 0))) centimetres.push_back(100 * q);
  EXPECT_EQ(features(centimetres, 0.01)[kRightWristFast], 1.0);
  EXPECT_EQ(features(centimetres, 0.01), features(clip(standing_pose(), 5, Vector3d(0.01, 0, 0))));
}

TEST(GeometricFeatures, RejectsBadShapesAndMaps) {
  EXPECT_THROW(features(standing_pose()), Error);  // one frame
  SmplJointMap bad = identity_map();
  bad.joint[3] = 24;
  EXPECT_THROW(geometric_features(clip(standing_pose(), 3), kSmplJointCount, bad, 1.0), Error);
  EXPECT_THROW(features(clip(standing_pose(), 3), 0.0), Error);
}

}  // namespace
}  // namespace dancepro::eval
