#include "dancepro/data/amateur_recipe.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "dancepro/data/amateur_resynthesis.hpp"
#include "dancepro/io/error.hpp"
#include "synthetic_dances.hpp"
#include "support/float_tolerance.hpp"

namespace dancepro::data {
namespace {

Eigen::Vector3f direction(const std::vector<float>& d, int t, int bone) {
  return Eigen::Map<const Eigen::Vector3f>(&d[t * kDirectionChannels + 3 * bone]);
}

TEST(AmateurRecipe, GroundTruthInvertsTheWarp) {
  const int frames = 700;
  const AmateurRecipe r = synthetic::recipe(frames, 3);
  const auto warp = warp_of(r, frames);
  const auto gt = gt_index_of(r, frames);
  // warp: amateur frame → professional frame; gt: professional frame → amateur frame.
  for (int j = 0; j < frames; ++j) {
    const double t = gt[j];
    const int a = static_cast<int>(std::floor(t));
    const int b = std::min(a + 1, frames - 1);
    const double back = warp[a] + (t - a) * (warp[b] - warp[a]);
    // Tolerance: gt and warp are each one piecewise-linear evaluation (a division, a product,
    // two sums) in float64 at frame numbers < 700, and so is `back`; an error in gt reaches
    // `back` through the warp's slope, which the recipe's shifts (≤ 0.4 of a key interval) keep
    // below 1.8, and the gt's slope below 1 / 0.2 = 5: 16 roundings at 700, times 1.8 · 5.
    EXPECT_NEAR(back, j, 1.8 * 5 * test::rounding_bound(frames, {16}, test::kFloat64Roundoff)) << "music frame " << j;
  }
  EXPECT_EQ(gt.front(), 0.0);
  EXPECT_EQ(gt.back(), frames - 1.0);
}

TEST(AmateurRecipe, KeysLandWhereTheyWereShifted) {
  const int frames = 900;
  const AmateurRecipe r = synthetic::recipe(frames, 11);
  const auto warp = warp_of(r, frames);
  // Amateur frame k_n shows professional frame k'_n (DESIGN §5.3 step 7). Within 4 ulps: at a
  // key the polyline's weight is 0 or 1 (an exact division), so one product and sum at most.
  for (std::size_t n = 0; n < r.keys.size(); ++n) EXPECT_DOUBLE_EQ(warp[r.keys[n]], r.shifted_keys[n]);
}

TEST(AmateurRecipe, UnitWeightsAndNoShiftsGiveTheProfessionalBack) {
  const auto pro = synthetic::professional_dance("gXX_sBM_cAll_d01_mXX0_ch01", 400, 5);
  AmateurRecipe r = synthetic::recipe(400, 5);
  r.shifted_keys.assign(r.keys.begin(), r.keys.end());
  std::fill(r.weights.begin(), r.weights.end(), 1.0f);
  AmateurCopy copy;
  resynthesise_amateur(pro, r, copy);
  // Tolerance: with weight 1 the blend is d itself, renormalised in float32 (a 3-term norm, a
  // root, a division: ≤ 6 roundings of a unit vector's component, the synthetic directions'
  // own distance from unit length included).
  for (std::size_t i = 0; i < pro.directions.size(); ++i)
    ASSERT_NEAR(copy.directions[i], pro.directions[i], test::rounding_bound(1.0, {6})) << "entry " << i;
  EXPECT_EQ(copy.root_positions, pro.root_positions);
  for (int j = 0; j < 400; ++j) EXPECT_DOUBLE_EQ(copy.gt_index[j], j);
}

TEST(AmateurRecipe, ZeroWeightTurnsABoneToItsPull) {
  const auto pro = synthetic::professional_dance("gXX_sBM_cAll_d01_mXX0_ch01", 300, 8);
  AmateurRecipe r = synthetic::recipe(300, 8);
  r.shifted_keys.assign(r.keys.begin(), r.keys.end());
  std::fill(r.weights.begin(), r.weights.end(), 0.0f);
  AmateurCopy copy;
  resynthesise_amateur(pro, r, copy);
  // Exact in fact: weight 0 gives 1·pull, a unit axis vector whose norm is exactly 1.
  for (int t = 0; t < 300; t += 37) {
    EXPECT_TRUE(direction(copy.directions, t, 2).isApprox(Eigen::Vector3f(0, -1, 0), 1e-6f));  // shin
    EXPECT_TRUE(direction(copy.directions, t, 9).isApprox(Eigen::Vector3f(0, 1, 0), 1e-6f));   // spine1
    EXPECT_TRUE(direction(copy.directions, t, 0).isApprox(direction(pro.directions, t, 0)));   // hip: fixed
  }
}

TEST(AmateurRecipe, BlendKeepsDirectionsUnitAndWeightsAboveOnePushAway) {
  const auto pro = synthetic::professional_dance("gXX_sBM_cAll_d01_mXX0_ch01", 300, 9);
  AmateurRecipe r = synthetic::recipe(300, 9);
  r.shifted_keys.assign(r.keys.begin(), r.keys.end());
  std::fill(r.weights.begin(), r.weights.end(), 2.0f);
  AmateurCopy copy;
  resynthesise_amateur(pro, r, copy);
  const Eigen::Vector3f down(0, -1, 0);
  for (int t = 0; t < 300; ++t) {
    const Eigen::Vector3f before = direction(pro.directions, t, 14), after = direction(copy.directions, t, 14);
    // Tolerance: the blend's normalisation and the test's norm or dot products each round a
    // few times at magnitude 1 (3-term sums, a root, a division): 8 roundings in all.
    const float tolerance = static_cast<float>(test::rounding_bound(1.0, {8}));
    EXPECT_NEAR(after.norm(), 1.0f, tolerance);
    EXPECT_LE(after.dot(down), before.dot(down) + tolerance) << "frame " << t;  // forearm lifted
  }
}

TEST(AmateurRecipe, WarpedFramesInterpolateBetweenNeighbours) {
  const auto pro = synthetic::professional_dance("gXX_sBM_cAll_d01_mXX0_ch01", 500, 12);
  AmateurRecipe r = synthetic::recipe(500, 12);
  std::fill(r.weights.begin(), r.weights.end(), 1.0f);
  AmateurCopy copy;
  resynthesise_amateur(pro, r, copy);
  const auto warp = warp_of(r, 500);
  for (int t = 0; t < 500; t += 13) {
    const int a = static_cast<int>(std::floor(warp[t]));
    const int b = static_cast<int>(std::ceil(warp[t]));
    const Eigen::Vector3f d = direction(copy.directions, t, 4);
    const Eigen::Vector3f da = direction(pro.directions, a, 4), db = direction(pro.directions, b, 4);
    // On the great circle between its neighbours: the angles add up.
    const auto angle = [](const Eigen::Vector3f& x, const Eigen::Vector3f& y) {
      return std::atan2(x.cross(y).norm(), x.dot(y));
    };
    // Tolerance: each float32 angle rounds its dot and cross products and norm (≤ 8 roundings
    // at 1) and atan2 (an ulp of ≤ π); d comes from slerp's sines, quotients and sum (≤ 8
    // roundings of a unit vector), which moves the two angles that involve it.
    EXPECT_NEAR(angle(da, d) + angle(d, db), angle(da, db),
                3 * test::rounding_bound(std::numbers::pi, {8}) + 2 * test::rounding_bound(std::sqrt(3.0), {8}));
    const float w = static_cast<float>(warp[t] - a);
    // Tolerance: both sides interpolate two float32 root positions (a difference, a product, a
    // sum) at the magnitude of the larger.
    const double root = std::max(std::abs(pro.root_positions[3 * a]), std::abs(pro.root_positions[3 * b]));
    EXPECT_NEAR(copy.root_positions[3 * t], pro.root_positions[3 * a] + w * (pro.root_positions[3 * b] - pro.root_positions[3 * a]),
                test::reordering_bound(root, {3}));
  }
}

TEST(AmateurRecipe, RejectsBrokenRecipes) {
  const AmateurRecipe good = synthetic::recipe(400, 1);
  EXPECT_NO_THROW(validate_recipe(good, 400));
  EXPECT_THROW(validate_recipe(good, 401), Error);  // last key is not the last frame
  AmateurRecipe crossing = good;
  std::swap(crossing.shifted_keys[1], crossing.shifted_keys[2]);
  EXPECT_THROW(validate_recipe(crossing, 400), Error);
  AmateurRecipe short_weights = good;
  short_weights.weights.pop_back();
  EXPECT_THROW(validate_recipe(short_weights, 400), Error);
  AmateurRecipe moved_end = good;
  moved_end.shifted_keys.back() -= 1.0;
  EXPECT_THROW(validate_recipe(moved_end, 400), Error);
}

}  // namespace
}  // namespace dancepro::data
