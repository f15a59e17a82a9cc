#include "dancepro/eval/kinetic_features.hpp"

#include <gtest/gtest.h>

#include "support/float_tolerance.hpp"

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "dancepro/eval/frechet_distance.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/canonical.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "dancepro/motion/motion.hpp"
#include "support/amateur_val.hpp"
#include "support/test_paths.hpp"

namespace dancepro::eval {
namespace {

// ≤ 16 float64 roundings at the squared speed (1.2 units per frame at 60 fps) of the uniform
// trajectories below.
constexpr double kUniformSpeedTolerance = dancepro::test::rounding_bound(72.0 * 72.0, {16}, dancepro::test::kFloat64Roundoff);

using Eigen::Vector3d;

constexpr double kDt = 1.0 / 60;
const std::vector<int> kJoint0 = {0};

// One joint following `f(t)` for `frames` frames.
template <class F>
std::vector<Vector3d> trajectory(int frames, F f) {
  std::vector<Vector3d> p;
  for (int t = 0; t < frames; ++t) p.push_back(f(static_cast<double>(t)));
  return p;
}

TEST(KineticFeatures, AreZeroForAStillJoint) {
  const auto still = trajectory(10, [](double) { return Vector3d(1, 2, 3); });
  EXPECT_EQ(kinetic_features(still, 1, kJoint0), Eigen::Vector3d::Zero());
}

TEST(KineticFeatures, SplitUniformVelocityIntoHorizontalAndVerticalEnergy) {
  // 0.1 units per frame in x, 0.05 in y (up): v = (6, 3, 0) units/s at every frame.
  const auto moving = trajectory(12, [](double t) { return Vector3d(0.1 * t, 0.05 * t, 0); });
  const Eigen::VectorXd f = kinetic_features(moving, 1, kJoint0);
  // Tolerance (kUniformSpeedTolerance): speeds are differences of positions ≤ 1.2 units over
  // Δt = 1/60, squared and averaged over the frames: ≤ 16 float64 roundings at (1.2 · 60)².
  EXPECT_NEAR(f[0], 36.0, kUniformSpeedTolerance);  // E_h = ‖(v_x, v_z)‖²
  EXPECT_NEAR(f[1], 9.0, kUniformSpeedTolerance);   // E_v = v_y²
  EXPECT_NEAR(f[2], 0.0, kUniformSpeedTolerance);   // no acceleration
}

TEST(KineticFeatures, UpAxisChoosesTheVerticalComponent) {
  const auto moving = trajectory(12, [](double t) { return Vector3d(0.1 * t, 0.05 * t, 0); });
  KineticFeatureOptions z_up;
  z_up.up_axis = 2;
  const Eigen::VectorXd f = kinetic_features(moving, 1, kJoint0, z_up);
  EXPECT_NEAR(f[0], 45.0, kUniformSpeedTolerance);
  EXPECT_NEAR(f[1], 0.0, kUniformSpeedTolerance);
}

TEST(KineticFeatures, EnergyExpenditureIsTheAccelerationMagnitude) {
  // p = ½ a (tΔt)² has the exact second difference a Δt² at every window term.
  const Vector3d a(3, -4, 0);
  const auto falling = trajectory(20, [&](double t) { return Vector3d(0.5 * a * (t * kDt) * (t * kDt)); });
  // Tolerance: a second difference of positions ≤ ½ a (20Δt)² over Δt² cancels to a·Δt² / Δt²:
  // rounding at the positions (≤ 2 units, 1.1e-16 · 2 each) over Δt² = 1/3600, about 1e-12,
  // averaged; 1e-6 holds for any summation order.
  EXPECT_NEAR(kinetic_features(falling, 1, kJoint0)[2], 5.0, 1e-6);
}

TEST(KineticFeatures, WindowAveragesOnlyTheTermsInsideTheClip) {
  // Three frames, steps of 1 then 3 units in x. The window w = 2 holds both steps for frame 1
  // (k = 0, 1) and for frame 2 (k = −1, 0); the other terms need frames outside the clip. Both
  // average 2 units per frame, so E_h = (2/Δt)².
  const std::vector<Vector3d> p = {{0, 0, 0}, {1, 0, 0}, {4, 0, 0}};
  const Eigen::VectorXd f = kinetic_features(p, 1, kJoint0);
  // Tolerance: values of 4 · 3600 from differences of unit positions: float64 roundings of
  // 14,400 (≈ 1e-12 each).
  EXPECT_NEAR(f[0], 4.0 / (kDt * kDt), 1e-6);
  // One second difference lies inside, centred on frame 1: (3 − 1)/Δt². Frame 1 reaches it with
  // k = 0 and frame 2 with k = −1, so both see 2/Δt².
  EXPECT_NEAR(f[2], 2.0 / (kDt * kDt), 1e-6);
}

TEST(KineticFeatures, CorrectedTermIsTranslationInvariant) {
  const auto dance = trajectory(30, [](double t) { return Vector3d(std::sin(0.3 * t), std::cos(0.2 * t), 0.1 * t); });
  auto shifted = dance;
  for (auto& p : shifted) p += Vector3d(100, 0, -50);
  // Tolerance: a shift changes only the rounding of the positions (≤ 112 units, u · 112 each),
  // which a second difference over Δt² turns into ≤ 4 · u · 112 · 3600² ≈ 6.5e-7 at most.
  EXPECT_LT((kinetic_features(dance, 1, kJoint0) - kinetic_features(shifted, 1, kJoint0)).norm(), 1e-6);
}

TEST(KineticFeatures, LegacyTermMeasuresDistanceFromTheOrigin) {
  // DESIGN §6.4: for a still joint the bugged term is (p/Δt − p)/Δt = 59·60·p = 3540·p.
  const auto still = trajectory(10, [](double) { return Vector3d(0, 2, 0); });
  KineticFeatureOptions legacy;
  legacy.legacy_energy_expenditure = true;
  const Eigen::VectorXd f = kinetic_features(still, 1, kJoint0, legacy);
  // Tolerance: (p/Δt − p)/Δt of p = 2: float64 roundings of 7,080 (≈ 1e-12).
  EXPECT_NEAR(f[2], 3540.0 * 2.0, 1e-6);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_EQ(f[1], 0.0);
}

TEST(KineticFeatures, OrdersFeaturesByTheSelectedJoints) {
  // Joint 0 still, joint 1 moving: selecting {1, 0} puts the moving joint's features first.
  std::vector<Vector3d> p;
  for (int t = 0; t < 8; ++t) {
    p.emplace_back(0, 0, 0);
    p.emplace_back(0.1 * t, 0, 0);
  }
  const Eigen::VectorXd f = kinetic_features(p, 2, std::vector<int>{1, 0});
  ASSERT_EQ(f.size(), 6);
  EXPECT_NEAR(f[0], 36.0, kUniformSpeedTolerance);
  EXPECT_EQ(f.tail(3), Eigen::Vector3d::Zero());
}

TEST(KineticFeatures, RejectsTooFewFramesAndBadOptions) {
  const std::vector<Vector3d> two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_THROW(kinetic_features(two, 1, kJoint0), Error);
  const auto ten = trajectory(10, [](double t) { return Vector3d(t, 0, 0); });
  KineticFeatureOptions bad;
  bad.up_axis = 3;
  EXPECT_THROW(kinetic_features(ten, 1, kJoint0, bad), Error);
  EXPECT_THROW(kinetic_features(ten, 1, std::vector<int>{1}), Error);
  EXPECT_THROW(kinetic_features(ten, 3, kJoint0), Error);
}

// The 63-dim features (21 canonical joints, global positions) of the professional dances of one
// split (../shared/data/aistpp/splits).
Eigen::MatrixXd split_features(const std::string& split) {
  const auto data = dancepro::test::shared_dir() / "data" / "aistpp";
  std::ifstream names(data / "splits" / (split + ".txt"));
  std::vector<Eigen::VectorXd> rows;
  for (std::string name; std::getline(names, name);) {
    const motion::Motion m = motion::motion_from_bvh(motion::read_bvh(data / "bvh" / (name + ".bvh")));
    rows.push_back(kinetic_features(motion::global_positions(m), m.joint_count(), motion::kAistppCanonicalJoints));
  }
  Eigen::MatrixXd features(static_cast<Eigen::Index>(rows.size()), rows.front().size());
  for (std::size_t i = 0; i < rows.size(); ++i) features.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  return features;
}

// DESIGN §6.7's different-dance baseline: the 20 professional test dances against the 20 val
// dances, both normalisations, as ../shared/data/amateur_val/metrics.json gives them (5e-6: see
// set_metrics_test.cpp on scipy's sqrtm, a fixed difference between two algorithms; our
// side is compiled float64 code, the same on every x86-64 CPU).
TEST(KineticFeatures, ProfessionalTestAgainstValGivesTheReferenceFid) {
  const Eigen::MatrixXd test_set = split_features("test");
  const Eigen::MatrixXd val_set = split_features("val");
  ASSERT_EQ(test_set.rows(), 20);
  ASSERT_EQ(test_set.cols(), 63);
  const auto& expected = test::amateur_val_reference()["fid_k"]["protest20_vs_proval20"]["21joints"];
  const double reference_norm = expected["gt_norm"];
  const double union_norm = expected["union_norm"];
  EXPECT_NEAR(frechet_feature_distance(test_set, val_set, FeatureNormalisation::Reference), reference_norm,
              5e-6 * reference_norm);
  EXPECT_NEAR(frechet_feature_distance(test_set, val_set, FeatureNormalisation::Union), union_norm, 5e-6 * union_norm);
  EXPECT_NEAR(reference_norm, 20.73, 0.005);  // DESIGN §6.7 as printed: half the last digit
}

}  // namespace
}  // namespace dancepro::eval
