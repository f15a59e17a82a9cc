// Ground truth: the exact inverse warp, the authors' anti_target route, and the matrix form.
#include "dancepro/augment/ground_truth.hpp"

#include <cmath>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::augment {

std::vector<double> gt_index(std::span<const int> key_frames, std::span<const double> knots,
                             int frames) {
  if (key_frames.size() < 2 || knots.size() != key_frames.size() || knots.front() != 0 ||
      knots.back() != frames - 1)
    throw Error("gt_index: knots must run from 0 to frames - 1, one per key frame");
  std::vector<double> g(static_cast<std::size_t>(frames));
  std::size_t n = 0;  // segment [k'_n, k'_{n+1}] holding j
  for (int j = 0; j < frames; ++j) {
    while (n + 2 < knots.size() && j > knots[n + 1]) ++n;
    const double slope = (key_frames[n + 1] - key_frames[n]) / (knots[n + 1] - knots[n]);
    g[j] = key_frames[n] + (j - knots[n]) * slope;
  }
  g.front() = 0;
  g.back() = frames - 1;
  return g;
}

std::vector<double> gt_index_authors(std::span<const double> sources, bool* floor_changed_last) {
  const int frames = static_cast<int>(sources.size());
  std::vector<double> target(sources.size());
  for (int t = 0; t < frames; ++t) {
    const double s = sources[t], a = std::floor(s), b = std::ceil(s);
    target[t] = a == b ? a : a * (b - s) + b * (s - a);
  }
  std::vector<double> g(sources.size());
  int i = 0;
  for (int j = 0; j < frames; ++j) {
    while (i < frames - 1 && !(j >= target[i] && j <= target[i + 1])) ++i;
    g[j] = i >= frames - 1 ? j
                           : (1 / (target[i + 1] - target[i])) *
                                 ((j - target[i]) * (i + 1) + (target[i + 1] - j) * i);
  }
  if (g.empty()) return g;
  const double last = std::floor(g.back());
  if (floor_changed_last) *floor_changed_last = last != g.back();
  g.back() = last;
  return g;
}

Eigen::MatrixXd gt_matrix(std::span<const double> gt_index) {
  const auto frames = static_cast<Eigen::Index>(gt_index.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(frames, frames);
  for (Eigen::Index j = 0; j < frames; ++j) {
    const double g = gt_index[j];
    if (!(g >= 0 && g <= frames - 1))
      throw Error("gt_matrix: gt_index[" + std::to_string(j) + "] = " + std::to_string(g) +
                  " outside 0.." + std::to_string(frames - 1));
    const auto lo = static_cast<Eigen::Index>(std::floor(g));
    const auto hi = static_cast<Eigen::Index>(std::ceil(g));
    if (lo == hi) {
      m(j, lo) = 1;
    } else {
      m(j, lo) = hi - g;
      m(j, hi) = g - lo;
    }
  }
  return m;
}

}  // namespace dancepro::augment
