// resynthesise_amateur: a copy made again from its recipe (amateur_resynthesis.hpp).
#include "dancepro/data/amateur_resynthesis.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace dancepro::data {
namespace {

// DESIGN §5.3 step 5 on one direction: pushed toward (S < 1) or away from (S > 1) the pull u,
// length kept.
Eigen::Vector3f blend(const Eigen::Vector3f& d, float weight, const Eigen::Vector3f& pull) {
  const Eigen::Vector3f v = weight * d + (1.0f - weight) * pull;
  const float norm = v.norm();
  return norm > 0.0f ? Eigen::Vector3f(v / norm) : d;  // S·d = (S − 1)·u: undefined, keep d
}

Eigen::Vector3f slerp(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float w) {
  const float angle = std::atan2(a.cross(b).norm(), a.dot(b));
  if (angle < 1e-6f) return ((1.0f - w) * a + w * b).normalized();
  const float s = std::sin(angle);
  return (std::sin((1.0f - w) * angle) / s) * a + (std::sin(w * angle) / s) * b;
}

// The blended directions of all professional frames (step 4 weights, step 5 blend).
std::vector<float> blended_directions(const ProfessionalDance& professional,
                                      const AmateurRecipe& recipe) {
  std::vector<float> out(professional.directions.size());
  const std::vector<double> keys(recipe.keys.begin(), recipe.keys.end());
  std::size_t segment = 0;
  for (int t = 0; t < professional.frames; ++t) {
    while (segment + 2 < keys.size() && t > keys[segment + 1]) ++segment;
    const float w = static_cast<float>((t - keys[segment]) / (keys[segment + 1] - keys[segment]));
    for (int b = 0; b < kBoneCount; ++b) {
      const std::size_t at = static_cast<std::size_t>(t) * kDirectionChannels + 3 * b;
      const Eigen::Map<const Eigen::Vector3f> d(&professional.directions[at]);
      const Eigen::Map<const Eigen::Vector3f> pull(recipe.pull[b].data());
      Eigen::Map<Eigen::Vector3f> result(&out[at]);
      if (pull.isZero()) {
        result = d;
        continue;
      }
      const float s0 = recipe.weights[segment * kBoneCount + b];
      const float s1 = recipe.weights[(segment + 1) * kBoneCount + b];
      result = blend(d, s0 + w * (s1 - s0), pull);
    }
  }
  return out;
}

}  // namespace

void resynthesise_amateur(const ProfessionalDance& professional, const AmateurRecipe& recipe,
                          AmateurCopy& copy) {
  const int frames = professional.frames;
  const std::vector<double> warp = warp_of(recipe, frames);
  const std::vector<float> blended = blended_directions(professional, recipe);
  copy.directions.assign(blended.size(), 0.0f);
  copy.root_positions.assign(professional.root_positions.size(), 0.0f);
  for (int t = 0; t < frames; ++t) {
    const double s = std::clamp(warp[t], 0.0, frames - 1.0);
    const int a = static_cast<int>(std::floor(s));
    const int b = static_cast<int>(std::ceil(s));
    const float w = static_cast<float>(s - a);
    for (int bone = 0; bone < kBoneCount; ++bone) {
      const Eigen::Map<const Eigen::Vector3f> da(&blended[a * kDirectionChannels + 3 * bone]);
      const Eigen::Map<const Eigen::Vector3f> db(&blended[b * kDirectionChannels + 3 * bone]);
      Eigen::Map<Eigen::Vector3f>(&copy.directions[t * kDirectionChannels + 3 * bone]) =
          a == b ? Eigen::Vector3f(da) : slerp(da, db, w);
    }
    for (int axis = 0; axis < 3; ++axis) {
      const float ra = professional.root_positions[3 * a + axis];
      const float rb = professional.root_positions[3 * b + axis];
      copy.root_positions[3 * t + axis] = ra + w * (rb - ra);
    }
  }
  copy.gt_index = gt_index_of(recipe, frames);
}

}  // namespace dancepro::data
