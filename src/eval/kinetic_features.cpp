#include "dancepro/eval/kinetic_features.hpp"

#include <algorithm>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

void check(std::span<const Eigen::Vector3d> positions, int joint_count, std::span<const int> joints,
           const KineticFeatureOptions& options) {
  if (joint_count <= 0 || positions.size() % static_cast<std::size_t>(joint_count) != 0)
    throw Error("kinetic features: " + std::to_string(positions.size()) +
                " positions are not whole frames of " + std::to_string(joint_count) + " joints");
  if (positions.size() / static_cast<std::size_t>(joint_count) < 3)
    throw Error("kinetic features: need at least 3 frames");
  if (joints.empty()) throw Error("kinetic features: no joints selected");
  for (const int j : joints)
    if (j < 0 || j >= joint_count)
      throw Error("kinetic features: joint " + std::to_string(j) + " outside " +
                  std::to_string(joint_count));
  if (!(options.frame_time > 0)) throw Error("kinetic features: frame time must be positive");
  if (options.window < 0) throw Error("kinetic features: negative window");
  if (options.up_axis < 0 || options.up_axis > 2) throw Error("kinetic features: up axis must be 0, 1 or 2");
}

}  // namespace

Eigen::VectorXd kinetic_features(std::span<const Eigen::Vector3d> positions, int joint_count,
                                 std::span<const int> joints, const KineticFeatureOptions& options) {
  check(positions, joint_count, joints, options);
  const long frames = static_cast<long>(positions.size()) / joint_count;
  const double dt = options.frame_time;
  const int up = options.up_axis;
  const long w = options.window;

  Eigen::VectorXd features(static_cast<Eigen::Index>(joints.size()) * kKineticFeaturesPerJoint);
  for (std::size_t n = 0; n < joints.size(); ++n) {
    const auto p = [&](long t) -> const Eigen::Vector3d& {
      return positions[static_cast<std::size_t>(t * joint_count + joints[n])];
    };
    double horizontal = 0;
    double vertical = 0;
    double expenditure = 0;
    for (long t = 1; t < frames; ++t) {
      // Windowed mean velocity: the terms p_{t+k} − p_{t+k−1} with both frames inside the clip.
      Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
      int velocity_terms = 0;
      for (long k = -w; k <= w; ++k) {
        if (t + k - 1 < 0 || t + k > frames - 1) continue;
        displacement += p(t + k) - p(t + k - 1);
        ++velocity_terms;
      }
      const Eigen::Vector3d velocity = displacement / (velocity_terms * dt);
      for (int axis = 0; axis < 3; ++axis)
        (axis == up ? vertical : horizontal) += velocity[axis] * velocity[axis];

      // Windowed mean acceleration: (v⁺ − v⁻)/Δt over the terms whose three frames are inside.
      Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
      int acceleration_terms = 0;
      for (long k = -w; k <= w; ++k) {
        if (t + k - 1 < 0 || t + k + 1 > frames - 1) continue;
        const Eigen::Vector3d v_plus = (p(t + k + 1) - p(t + k)) / dt;
        // The legacy term keeps the misplaced parenthesis of the unfixed public code (§6.4).
        const Eigen::Vector3d v_minus = options.legacy_energy_expenditure
                                            ? Eigen::Vector3d(p(t + k) - p(t + k - 1) / dt)
                                            : Eigen::Vector3d((p(t + k) - p(t + k - 1)) / dt);
        acceleration += (v_plus - v_minus) / dt;
        ++acceleration_terms;
      }
      // t = frames−1 with w = 0 has no term; the reference code divides by zero there (NaN),
      // which we refuse as an option error instead.
      if (acceleration_terms == 0)
        throw Error("kinetic features: window " + std::to_string(w) +
                    " leaves frame " + std::to_string(t) + " without an acceleration term");
      expenditure += (acceleration / acceleration_terms).norm();
    }
    const double steps = static_cast<double>(frames - 1);
    const auto base = static_cast<Eigen::Index>(n) * kKineticFeaturesPerJoint;
    features[base + 0] = horizontal / steps;
    features[base + 1] = vertical / steps;
    features[base + 2] = expenditure / steps;
  }
  return features;
}

}  // namespace dancepro::eval
