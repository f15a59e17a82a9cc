// Motion beats: the authors' velocity-direction reversals, thinned by the minimum gap.
#include "dancepro/augment/motion_beats.hpp"

#include <limits>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::augment {
namespace {

// The smallest cosine of the turn at frame t + 1 over all joints; NaN where a joint does not
// move on one of the two steps (numpy's 0/0 and its NaN-propagating min, which no comparison
// with the threshold accepts).
double min_turn_cosine(std::span<const Eigen::Vector3d> x, int joints, int t) {
  double m = std::numeric_limits<double>::infinity();
  for (int j = 0; j < joints; ++j) {
    const Eigen::Vector3d a = x[static_cast<std::size_t>(t + 1) * joints + j] -
                              x[static_cast<std::size_t>(t) * joints + j];
    const Eigen::Vector3d b = x[static_cast<std::size_t>(t + 2) * joints + j] -
                              x[static_cast<std::size_t>(t + 1) * joints + j];
    const double na = a.norm(), nb = b.norm();
    if (na == 0 || nb == 0) return std::numeric_limits<double>::quiet_NaN();
    m = std::min(m, (b / nb).dot(a / na));
  }
  return m;
}

}  // namespace

std::vector<int> motion_beats(std::span<const Eigen::Vector3d> positions, int frames, int joints,
                              const BeatSettings& settings) {
  if (frames < 4)
    throw Error(std::to_string(frames) + " frames: motion beats need at least 4");
  if (positions.size() != static_cast<std::size_t>(frames) * joints)
    throw Error("motion_beats: positions do not hold frames x joints values");
  std::vector<double> m(static_cast<std::size_t>(frames - 2));
  for (int t = 0; t + 2 < frames; ++t) m[t] = min_turn_cosine(positions, joints, t);
  const auto shifted = [&](int t) { return m[(t + frames - 4) % (frames - 2)]; };  // m'_t

  std::vector<int> beats = {0};
  for (int t = 1; t <= frames - 2; ++t)
    if (shifted(t) < settings.threshold && t - beats.back() > settings.min_gap) beats.push_back(t);
  if ((frames - 1) - beats.back() < settings.min_gap) beats.pop_back();
  if (beats.empty() || beats.back() != frames - 1) beats.push_back(frames - 1);
  return beats;
}

}  // namespace dancepro::augment
