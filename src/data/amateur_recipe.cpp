#include "dancepro/data/amateur_recipe.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "dancepro/data/dance_set.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::data {
namespace {

// y at x on the polyline through (xs[n], ys[n]); xs strictly increasing, x inside [xs.front(),
// xs.back()]. `segment` is a search hint that only moves forward (x is visited in order).
double piecewise_linear(double x, std::span<const double> xs, std::span<const double> ys,
                        std::size_t& segment) {
  while (segment + 2 < xs.size() && x > xs[segment + 1]) ++segment;
  const double w = (x - xs[segment]) / (xs[segment + 1] - xs[segment]);
  return ys[segment] + w * (ys[segment + 1] - ys[segment]);
}

// The polyline through (xs[n], ys[n]) at x = 0, 1, …, frames − 1.
std::vector<double> polyline_at_frames(std::span<const double> xs, std::span<const double> ys, int frames) {
  std::vector<double> out(static_cast<std::size_t>(frames));
  std::size_t segment = 0;
  for (int x = 0; x < frames; ++x) out[static_cast<std::size_t>(x)] = piecewise_linear(x, xs, ys, segment);
  return out;
}

std::vector<double> as_doubles(std::span<const int> values) {
  return {values.begin(), values.end()};
}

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
  const auto keys = as_doubles(recipe.keys);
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

void validate_recipe(const AmateurRecipe& recipe, int frames) {
  const auto fail = [](const std::string& message) { throw Error("amateur recipe: " + message); };
  const std::size_t k = recipe.keys.size();
  if (frames < 2) fail("a dance needs at least 2 frames");
  if (k < 2) fail("needs at least 2 key frames, got " + std::to_string(k));
  if (recipe.shifted_keys.size() != k) fail("keys and shifted keys differ in count");
  if (recipe.weights.size() != k * kRecipeBones)
    fail("expected " + std::to_string(k * kRecipeBones) + " weights, got " +
         std::to_string(recipe.weights.size()));
  if (recipe.keys.front() != 0 || recipe.keys.back() != frames - 1)
    fail("key frames must run from 0 to " + std::to_string(frames - 1));
  if (recipe.shifted_keys.front() != 0.0 || recipe.shifted_keys.back() != frames - 1.0)
    fail("shifted keys must keep the first and last frame");
  for (std::size_t n = 1; n < k; ++n) {
    if (recipe.keys[n] <= recipe.keys[n - 1]) fail("key frames are not strictly increasing");
    if (!(recipe.shifted_keys[n] > recipe.shifted_keys[n - 1]))
      fail("shifted keys are not strictly increasing");
  }
  for (const float w : recipe.weights)
    if (!std::isfinite(w)) fail("a spatial weight is not finite");
}

std::vector<double> warp_of(const AmateurRecipe& recipe, int frames) {
  validate_recipe(recipe, frames);
  return polyline_at_frames(as_doubles(recipe.keys), recipe.shifted_keys, frames);
}

std::vector<double> gt_index_of(const AmateurRecipe& recipe, int frames) {
  validate_recipe(recipe, frames);
  return polyline_at_frames(recipe.shifted_keys, as_doubles(recipe.keys), frames);
}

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
