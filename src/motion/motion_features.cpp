// The MotionEnc features: normalised absolute per-axis speed and its change.
#include "dancepro/motion/motion_features.hpp"

#include <algorithm>
#include <cmath>

#include "dancepro/io/error.hpp"

namespace dancepro::motion {

std::vector<double> motion_features(std::span<const Eigen::Vector3d> global_positions) {
  constexpr int J = kCanonicalJointCount;
  if (global_positions.size() % J != 0 || global_positions.size() < 2 * J) {
    throw Error("motion_features: needs at least 2 whole frames of 21 canonical positions, got " +
                std::to_string(global_positions.size()) + " positions");
  }
  const std::size_t frames = global_positions.size() / J;
  std::vector<double> features(frames * kMotionFeatureChannels);
  // First the raw V and A into their channels; track the maxima; then divide.
  double max_v = 0, max_a = 0;
  for (std::size_t t = 1; t < frames; ++t) {
    double* row = features.data() + t * kMotionFeatureChannels;
    const double* previous_row = row - kMotionFeatureChannels;
    for (int j = 0; j < J; ++j) {
      const Eigen::Vector3d step = global_positions[t * J + j] - global_positions[(t - 1) * J + j];
      for (int a = 0; a < 3; ++a) {
        const int channel = 6 * j + 2 * a;
        row[channel] = std::abs(step[a]);
        max_v = std::max(max_v, row[channel]);
      }
    }
    if (t == 1) continue;  // A_1 = |V_1 − V_0| = 0 since V_0 = V_1
    for (int channel = 0; channel < kMotionFeatureChannels; channel += 2) {
      row[channel + 1] = std::abs(row[channel] - previous_row[channel]);
      max_a = std::max(max_a, row[channel + 1]);
    }
  }
  // V_0 = V_1, A_0 = A_1 = 0.
  std::copy_n(features.begin() + kMotionFeatureChannels, kMotionFeatureChannels, features.begin());
  for (int channel = 1; channel < kMotionFeatureChannels; channel += 2) features[channel] = 0;
  for (std::size_t i = 0; i < features.size(); i += 2) {
    features[i] = max_v > 0 ? features[i] / max_v : 0;
    features[i + 1] = max_a > 0 ? features[i + 1] / max_a : 0;
  }
  return features;
}

}  // namespace dancepro::motion
