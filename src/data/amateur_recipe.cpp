#include "dancepro/data/amateur_recipe.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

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

}  // namespace dancepro::data
