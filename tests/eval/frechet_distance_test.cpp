#include "dancepro/eval/frechet_distance.hpp"

#include <gtest/gtest.h>

#include "support/float_tolerance.hpp"

#include <Eigen/Dense>
#include <random>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

Eigen::MatrixXd random_samples(int rows, int cols, unsigned seed, double scale = 1.0, double shift = 0.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(shift, scale);
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = normal(rng);
  return m;
}

Eigen::MatrixXd random_spd(int n, unsigned seed) {
  const Eigen::MatrixXd x = random_samples(n, n, seed);
  return x * x.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
}

// Tr of the principal square root of a general matrix with positive eigenvalues, by the
// Denman–Beavers iteration: an independent route to the quantity trace_sqrt_product computes.
double denman_beavers_trace_sqrt(const Eigen::MatrixXd& m) {
  Eigen::MatrixXd y = m;
  Eigen::MatrixXd z = Eigen::MatrixXd::Identity(m.rows(), m.cols());
  for (int i = 0; i < 100; ++i) {
    const Eigen::MatrixXd y_next = 0.5 * (y + z.inverse());
    z = 0.5 * (z + y.inverse());
    y = y_next;
  }
  return y.trace();
}

TEST(FitGaussian, UsesTheUnbiasedCovariance) {
  Eigen::MatrixXd samples(2, 1);
  samples << 0.0, 2.0;
  const Gaussian g = fit_gaussian(samples);
  // Within 4 ulps: sums of small integers and one division.
  EXPECT_DOUBLE_EQ(g.mean[0], 1.0);
  EXPECT_DOUBLE_EQ(g.covariance(0, 0), 2.0);  // ((−1)² + 1²) / (2 − 1)
}

TEST(FitGaussian, RejectsASingleSampleAndNonFiniteValues) {
  EXPECT_THROW(fit_gaussian(Eigen::MatrixXd::Ones(1, 3)), Error);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Ones(3, 2);
  bad(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fit_gaussian(bad), Error);
}

TEST(TraceSqrtProduct, MatchesAGeneralMatrixSquareRootForFullRankCovariances) {
  const Eigen::MatrixXd a = random_spd(6, 1);
  const Eigen::MatrixXd b = random_spd(6, 2);
  // Tolerance: two float64 algorithms for tr √(AB) of 6 × 6 well-conditioned matrices (an
  // eigendecomposition, and 100 Denman–Beavers steps with inverses): each within the inverses'
  // condition (≤ 10³ for these) times γ_36 of the trace (≈ 10): 1e3 · 4e-15 · 10 = 4e-11.
  EXPECT_NEAR(trace_sqrt_product(a, b), denman_beavers_trace_sqrt(a * b), 1e-9);
}

TEST(TraceSqrtProduct, IsTheTraceOfAForBEqualToA) {
  // (A A)^{1/2} = A for PSD A — here a rank-deficient one (rank 3 in 8 dimensions).
  const Eigen::MatrixXd x = random_samples(8, 3, 3);
  const Eigen::MatrixXd a = x * x.transpose();
  // Tolerance: √(A²) = A through an eigendecomposition: γ_36 times the condition, relative.
  EXPECT_NEAR(trace_sqrt_product(a, a), a.trace(), 1e-9 * a.trace());
}

TEST(FrechetDistance, OneDimensionalGaussiansGiveTheClosedForm) {
  // FID of N(μ1, σ1²) and N(μ2, σ2²) is (μ1 − μ2)² + (σ1 − σ2)².
  Gaussian a{Eigen::VectorXd::Constant(1, 1.0), Eigen::MatrixXd::Constant(1, 1, 4.0)};
  Gaussian b{Eigen::VectorXd::Constant(1, -2.0), Eigen::MatrixXd::Constant(1, 1, 9.0)};
  // Tolerance: diagonal 1 × 1 and 2 × 2 cases, a few float64 roundings at 10.
  EXPECT_NEAR(frechet_distance(a, b), 9.0 + 1.0, dancepro::test::rounding_bound(10, {8}, dancepro::test::kFloat64Roundoff));
}

TEST(FrechetDistance, DiagonalGaussiansAddUpPerDimension) {
  Gaussian a{Eigen::Vector3d(0, 1, 2), Eigen::Vector3d(1, 4, 9).asDiagonal()};
  Gaussian b{Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(4, 4, 1).asDiagonal()};
  // means: 1 + 0 + 4; roots: (1−2)² + (2−2)² + (3−1)²
  EXPECT_NEAR(frechet_distance(a, b), 5.0 + 5.0, dancepro::test::rounding_bound(10, {8}, dancepro::test::kFloat64Roundoff));
}

TEST(FrechetFeatureDistance, IsZeroForASetAgainstItself) {
  // 20 samples in 63 dimensions, as the 20 professional references: rank-deficient covariance.
  const Eigen::MatrixXd set = random_samples(20, 63, 4, 3.0, 5.0);
  for (const auto norm : {FeatureNormalisation::Reference, FeatureNormalisation::Union, FeatureNormalisation::None})
    // Tolerance: tr(Σ + Σ − 2√(Σ²)) cancels to rounding: γ_63 of tr Σ (63 unit-variance
    // dimensions after normalisation, ≤ 63 · 25 without) over the rank-deficient spectrum's
    // eigensolver (whose null eigenvalues are dropped, not rooted): 1e-8.
    EXPECT_NEAR(frechet_feature_distance(set, set, norm), 0.0, 1e-8);
}

TEST(FrechetFeatureDistance, NormalisationRemovesPerDimensionUnits) {
  const Eigen::MatrixXd generated = random_samples(30, 5, 5, 1.0, 0.5);
  const Eigen::MatrixXd reference = random_samples(25, 5, 6);
  Eigen::VectorXd units(5);
  units << 1, 10, 100, 0.01, 3;
  const Eigen::MatrixXd g_scaled = generated * units.asDiagonal();
  const Eigen::MatrixXd r_scaled = reference * units.asDiagonal();
  // Equal up to the std + 1e-10 guard, which is 1e-8 relative on the dimension in units of 0.01
  // (a squared-distance term of ≤ 100 moves by 2e-8 · 100 = 2e-6 at most; the tolerance 1e-6
  // holds as the guard's share is below half of that for these spreads).
  for (const auto norm : {FeatureNormalisation::Reference, FeatureNormalisation::Union})
    EXPECT_NEAR(frechet_feature_distance(g_scaled, r_scaled, norm), frechet_feature_distance(generated, reference, norm),
                1e-6);
  EXPECT_GT(std::abs(frechet_feature_distance(g_scaled, r_scaled, FeatureNormalisation::None) -
                     frechet_feature_distance(generated, reference, FeatureNormalisation::None)),
            1.0);
}

TEST(FrechetFeatureDistance, ReferenceNormalisationUsesTheReferenceStatistics) {
  // A generated set that is the reference shifted by 2 units has the same covariance, so only
  // the mean term remains: Σ_d (2 / s_d)² with s_d the reference's population std.
  const Eigen::MatrixXd reference = 2.0 * random_samples(50, 2, 7);
  const Eigen::MatrixXd generated = (reference.array() + 2.0).matrix();
  const Eigen::RowVectorXd mean = reference.colwise().mean();
  const Eigen::RowVectorXd std_dev =
      ((reference.rowwise() - mean).array().square().colwise().mean()).sqrt().matrix();
  const double expected = (2.0 / std_dev.array()).square().sum();
  // Tolerance: two dimensions, the same statistics computed twice: float64 roundings at the
  // distance (≈ 2), plus the guard 1e-10 over stds ≈ 2 (5e-11 relative).
  EXPECT_NEAR(frechet_feature_distance(generated, reference, FeatureNormalisation::Reference), expected,
              dancepro::test::rounding_bound(expected, {100}, dancepro::test::kFloat64Roundoff) + 2 * 1e-10 / std_dev.minCoeff() * expected);
  // Union statistics include the shifted set, whose spread widens each std: a smaller distance.
  EXPECT_LT(frechet_feature_distance(generated, reference, FeatureNormalisation::Union), expected);
}

TEST(FrechetFeatureDistance, RejectsFeaturesOfDifferentDimensions) {
  EXPECT_THROW(frechet_feature_distance(Eigen::MatrixXd::Ones(3, 2), Eigen::MatrixXd::Ones(3, 3)), Error);
}

}  // namespace
}  // namespace dancepro::eval
