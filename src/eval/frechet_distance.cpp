#include "dancepro/eval/frechet_distance.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

// DESIGN §6.4 / Bailando: std + 1e-10, so that a constant dimension maps to 0 instead of NaN.
constexpr double kStdEpsilon = 1e-10;
// DESIGN §6.4: when the square root fails, retry with 1e-6·I added to both covariances.
constexpr double kCovarianceJitter = 1e-6;

void check_finite(const Eigen::MatrixXd& m, const char* what) {
  if (!m.allFinite()) throw Error(std::string("Fréchet distance: non-finite value in the ") + what);
}

// The square roots of a PSD matrix's eigenvalues, with those at round-off level set to 0. A
// covariance of N samples in d > N dimensions has d − N + 1 exact zeros, which an eigensolver
// returns as ±n·ε·λ_max; their roots (√ε ≈ 1e−8 each) would add up to a bias of order 1e−6.
// Negative ones would give imaginary roots: scipy's sqrtm returns those, and the reference code
// keeps the real part, i.e. 0 as well.
Eigen::VectorXd eigenvalue_roots(const Eigen::VectorXd& eigenvalues) {
  const double largest = eigenvalues.cwiseAbs().maxCoeff();
  const double round_off = static_cast<double>(eigenvalues.size()) * std::numeric_limits<double>::epsilon() * largest;
  return eigenvalues.unaryExpr([round_off](double v) { return v > round_off ? std::sqrt(v) : 0.0; });
}

// Σ_k sqrt(λ_k) of the symmetric matrix S = B^{1/2} A B^{1/2}, or nothing if an eigensolver
// fails to converge.
std::optional<double> try_trace_sqrt_product(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> b_eigen(b);
  if (b_eigen.info() != Eigen::Success) return std::nullopt;
  const Eigen::MatrixXd& v = b_eigen.eigenvectors();
  const Eigen::MatrixXd b_half = v * eigenvalue_roots(b_eigen.eigenvalues()).asDiagonal() * v.transpose();
  const Eigen::MatrixXd s = b_half * a * b_half;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> s_eigen(0.5 * (s + s.transpose()), Eigen::EigenvaluesOnly);
  if (s_eigen.info() != Eigen::Success) return std::nullopt;
  const double trace = eigenvalue_roots(s_eigen.eigenvalues()).sum();
  if (!std::isfinite(trace)) return std::nullopt;
  return trace;
}

}  // namespace

Gaussian fit_gaussian(const Eigen::MatrixXd& samples) {
  if (samples.rows() < 2) throw Error("Fréchet distance: a feature set needs at least 2 samples");
  if (samples.cols() < 1) throw Error("Fréchet distance: features have no dimension");
  check_finite(samples, "features");
  Gaussian g;
  g.mean = samples.colwise().mean().transpose();
  const Eigen::MatrixXd centred = samples.rowwise() - g.mean.transpose();
  g.covariance = centred.transpose() * centred / static_cast<double>(samples.rows() - 1);
  return g;
}

// Why not sqrtm(A B) as scipy does: A B is not symmetric, and with the few samples FID sees here
// (20 references in 63 dimensions: rank ≤ 19) it is singular, so a general matrix square root is
// ill-conditioned and may be complex. But with C = B^{1/2} (the PSD root), A B = A C C and
// C A C = C (A C) share their nonzero eigenvalues (X Y and Y X always do), and C A C is symmetric
// PSD, so its eigenvalues λ_k are real and ≥ 0. The principal root of A B has eigenvalues
// sqrt(λ_k), and a trace is the sum of the eigenvalues:
//   Tr((A B)^{1/2}) = Σ_k sqrt(λ_k) = Tr((B^{1/2} A B^{1/2})^{1/2}).
// Both steps are symmetric eigendecompositions, which are backward stable.
double trace_sqrt_product(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != a.cols() || b.rows() != b.cols() || a.rows() != b.rows())
    throw Error("Fréchet distance: covariances of different shapes");
  check_finite(a, "covariance");
  check_finite(b, "covariance");
  if (const auto trace = try_trace_sqrt_product(a, b)) return *trace;
  const Eigen::MatrixXd jitter = kCovarianceJitter * Eigen::MatrixXd::Identity(a.rows(), a.cols());
  if (const auto trace = try_trace_sqrt_product(a + jitter, b + jitter)) return *trace;
  throw Error("Fréchet distance: the covariance square root did not converge");
}

double frechet_distance(const Gaussian& a, const Gaussian& b) {
  if (a.mean.size() != b.mean.size()) throw Error("Fréchet distance: features of different dimensions");
  const double mean_term = (a.mean - b.mean).squaredNorm();
  return mean_term + a.covariance.trace() + b.covariance.trace() -
         2.0 * trace_sqrt_product(a.covariance, b.covariance);
}

namespace {

// Per-dimension mean and population std (numpy's default ddof = 0, as the reference code's
// normalize()) of the set that `normalisation` names.
struct Statistics {
  Eigen::RowVectorXd mean;
  Eigen::RowVectorXd std_dev;
};

Statistics normalisation_statistics(const Eigen::MatrixXd& generated, const Eigen::MatrixXd& reference,
                                    FeatureNormalisation normalisation) {
  if (generated.cols() != reference.cols())
    throw Error("Fréchet distance: " + std::to_string(generated.cols()) + "-dim features against " +
                std::to_string(reference.cols()) + "-dim");
  check_finite(generated, "generated features");
  check_finite(reference, "reference features");
  Eigen::MatrixXd basis = reference;
  if (normalisation == FeatureNormalisation::Union) {
    basis.resize(generated.rows() + reference.rows(), reference.cols());
    basis << generated, reference;
  }
  if (basis.rows() < 1) throw Error("Fréchet distance: empty feature set");
  Statistics s;
  s.mean = basis.colwise().mean();
  s.std_dev = ((basis.rowwise() - s.mean).array().square().colwise().mean()).sqrt().matrix();
  return s;
}

}  // namespace

double frechet_feature_distance(const Eigen::MatrixXd& generated, const Eigen::MatrixXd& reference,
                                FeatureNormalisation normalisation) {
  const Statistics s = normalisation_statistics(generated, reference, normalisation);
  if (normalisation == FeatureNormalisation::None)
    return frechet_distance(fit_gaussian(generated), fit_gaussian(reference));
  const Eigen::RowVectorXd scale = (s.std_dev.array() + kStdEpsilon).matrix();
  const auto normalise = [&](const Eigen::MatrixXd& x) -> Eigen::MatrixXd {
    return ((x.rowwise() - s.mean).array().rowwise() / scale.array()).matrix();
  };
  return frechet_distance(fit_gaussian(normalise(generated)), fit_gaussian(normalise(reference)));
}

std::vector<int> unscalable_dimensions(const Eigen::MatrixXd& generated, const Eigen::MatrixXd& reference,
                                       FeatureNormalisation normalisation) {
  const Statistics s = normalisation_statistics(generated, reference, normalisation);
  std::vector<int> dimensions;
  if (normalisation == FeatureNormalisation::None) return dimensions;
  for (Eigen::Index d = 0; d < s.std_dev.size(); ++d)
    // The guard dominates a std at or below it; a constant column's std is 0 up to round-off.
    if (s.std_dev[d] <= kStdEpsilon && ((generated.col(d).array() - s.mean[d]).abs() > kStdEpsilon).any())
      dimensions.push_back(static_cast<int>(d));
  return dimensions;
}

}  // namespace dancepro::eval
