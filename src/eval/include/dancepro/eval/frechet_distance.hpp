// Fréchet distance between two feature sets (DESIGN §6.4 "Distance"), as FACT's
// `calculate_frechet_feature_distance` and Bailando's `calc_fid` compute it: normalise the
// features, fit a Gaussian to each set, and take
//   FID = ‖μ_g − μ_r‖² + Tr(Σ_g + Σ_r − 2 (Σ_g Σ_r)^{1/2}).
// Feature sets are matrices with one sample per row (N × d, M × d).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace dancepro::eval {

struct Gaussian {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;  // unbiased (divides by N − 1), as numpy's np.cov
};

// Needs at least 2 rows and no non-finite value (dancepro::Error otherwise).
Gaussian fit_gaussian(const Eigen::MatrixXd& samples);

// Tr((A B)^{1/2}) for symmetric positive semi-definite A and B of the same size, computed as
// Tr((B^{1/2} A B^{1/2})^{1/2}) — see the .cpp for why the two are equal and why the second is
// the robust one.
double trace_sqrt_product(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

// The Fréchet distance between two Gaussians of the same dimension.
double frechet_distance(const Gaussian& a, const Gaussian& b);

// Which statistics z-normalise both sets before the distance is taken (§6.7 `--norm`).
enum class FeatureNormalisation {
  Reference,  // the reference set's per-dimension mean and std (ddof 0) + 1e-10: FACT, Bailando
  Union,      // the same statistics over both sets stacked
  None,       // raw features (unit-dependent)
};

// FID between `generated` (N × d) and `reference` (M × d) after `normalisation`.
double frechet_feature_distance(const Eigen::MatrixXd& generated, const Eigen::MatrixXd& reference,
                                FeatureNormalisation normalisation = FeatureNormalisation::Reference);

// The dimensions that `normalisation` cannot scale: constant in the statistics' set (std ≤ 1e−10)
// while the generated set departs from that constant by more than 1e−10. The 1e−10 guard then multiplies their difference by
// 1e10, so FID is dominated by them (≈ 1e20 · difference²) and means nothing. This happens with
// few references, e.g. a boolean FID_g relation that none of 20 professional dances shows.
// Always empty for None, and in practice for Union.
std::vector<int> unscalable_dimensions(const Eigen::MatrixXd& generated, const Eigen::MatrixXd& reference,
                                       FeatureNormalisation normalisation = FeatureNormalisation::Reference);

}  // namespace dancepro::eval
