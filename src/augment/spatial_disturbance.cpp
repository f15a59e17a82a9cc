// Spatial disturbance: key weights with the sign trick, their interpolation, the bone blend.
#include "dancepro/augment/spatial_disturbance.hpp"

#include <cmath>
#include <string>

#include "dancepro/io/error.hpp"

namespace dancepro::augment {
namespace {

double sign(double x) { return static_cast<double>((x > 0) - (x < 0)); }  // np.sign, 0 at 0

}  // namespace

std::vector<BoneClass> bone_classes(const motion::Skeleton& skeleton,
                                    const SpatialSettings& settings) {
  std::vector<BoneClass> classes(static_cast<std::size_t>(skeleton.joint_count()), BoneClass::Fixed);
  std::string missing;
  const auto mark = [&](const std::vector<std::string>& names, BoneClass cls) {
    for (const auto& name : names) {
      const int j = skeleton.find(name);
      if (j < 0) {
        missing += (missing.empty() ? "" : ", ") + name;
      } else if (skeleton.parents[j] < 0) {
        throw Error("spatial: the root joint '" + name + "' has no bone to blend");
      } else {
        classes[j] = cls;
      }
    }
  };
  mark(settings.limb_joints, BoneClass::Limb);
  mark(settings.spine_joints, BoneClass::Spine);
  if (!missing.empty()) throw Error("skeleton lacks the joints to blend: " + missing);
  return classes;
}

std::vector<double> draw_spatial_weights(UniformStream& stream, int joints, int keys, double alpha,
                                         double beta) {
  std::vector<double> w(static_cast<std::size_t>(joints) * keys);
  for (int j = 0; j < joints; ++j)
    for (int n = 0; n < keys; ++n) w[static_cast<std::size_t>(n) * joints + j] = stream.tanh_draw(alpha, beta);
  for (int n = 0; n < keys; ++n) {
    double votes = 0;
    for (int j = 0; j < joints; ++j) votes += sign(w[static_cast<std::size_t>(n) * joints + j] - beta);
    const double side = sign(votes);
    for (int j = 0; j < joints; ++j) {
      double& s = w[static_cast<std::size_t>(n) * joints + j];
      s = side * std::abs(s - beta) + beta;
    }
  }
  return w;
}

std::vector<double> frame_weights(std::span<const int> key_frames,
                                  std::span<const double> key_weights, int joints, int frames) {
  const std::size_t keys = key_frames.size();
  if (keys < 2 || key_frames.front() != 0 || key_frames.back() != frames - 1 ||
      key_weights.size() != keys * joints)
    throw Error("frame_weights: key frames must run from 0 to frames - 1, one weight row each");
  std::vector<double> w(static_cast<std::size_t>(frames) * joints);
  // Segment n writes frames k_n…k_{n+1} inclusive; the next segment overwrites the shared end.
  for (std::size_t n = 0; n + 1 < keys; ++n) {
    const int start = key_frames[n], length = key_frames[n + 1] - key_frames[n];
    for (int j = 0; j < joints; ++j) {
      const double s0 = key_weights[n * joints + j], s1 = key_weights[(n + 1) * joints + j];
      const double slope = (s1 - s0) / length;
      for (int t = 0; t <= length; ++t)
        w[static_cast<std::size_t>(start + t) * joints + j] = s0 + t * slope;
    }
  }
  return w;
}

std::vector<Eigen::Vector3d> blend_positions(std::span<const Eigen::Vector3d> positions,
                                             std::span<const int> parents,
                                             std::span<const double> weights,
                                             std::span<const BoneClass> classes,
                                             const Eigen::Vector3d& up) {
  const std::size_t joints = parents.size();
  if (classes.size() != joints || joints == 0 || positions.size() % joints != 0 ||
      weights.size() != positions.size())
    throw Error("blend_positions: positions, weights and classes disagree in size");
  const Eigen::Vector3d u = up.normalized();
  std::vector<Eigen::Vector3d> out(positions.size());
  for (std::size_t row = 0; row < positions.size(); row += joints) {
    const Eigen::Vector3d* x = &positions[row];
    Eigen::Vector3d* y = &out[row];
    for (std::size_t j = 0; j < joints; ++j) {
      const int p = parents[j];
      if (p < 0) {
        y[j] = x[j];
        continue;
      }
      const Eigen::Vector3d e = x[j] - x[p];
      Eigen::Vector3d bone = e;
      if (classes[j] != BoneClass::Fixed) {
        const double s = weights[row + j];
        const double length = e.norm();
        const Eigen::Vector3d direction = length * (classes[j] == BoneClass::Limb ? -u : u);
        const Eigen::Vector3d blended = s * e + (1 - s) * direction;
        const double norm = blended.norm();
        if (length > 0 && norm > 0) bone = length * (blended / norm);
      }
      y[j] = y[p] + bone;
    }
  }
  return out;
}

}  // namespace dancepro::augment
