#include "dancepro/augment/spatial_disturbance.hpp"

#include <gtest/gtest.h>

#include "support/float_tolerance.hpp"
#include <nlohmann/json.hpp>

#include <fstream>

#include "dancepro/io/error.hpp"
#include "shared_inputs.hpp"
#include "support/test_paths.hpp"

namespace dancepro::augment {
namespace {

// The blend's few float64 operations per bone (a blend, a norm, a division, a product, sums along
// a 3-bone chain) at the chain's positions, ≤ 13 units: 16 roundings at 13.
constexpr double kBlendTolerance = dancepro::test::rounding_bound(13, {16}, dancepro::test::kFloat64Roundoff);

TEST(DrawSpatialWeights, NumpyStreamReproducesTheAuthorsKeyWeights) {
  const auto manifest = amateur_val_manifest();
  ASSERT_EQ(manifest["items"].size(), 80u);
  for (const auto& item : manifest["items"]) {
    auto stream = UniformStream::numpy_seeded(item["seed"].get<std::uint32_t>());
    const auto& expected = item["keypoint_weights"];
    const int keys = static_cast<int>(expected.size());
    const auto w = draw_spatial_weights(stream, 27, keys, 1.1, 1.3);
    for (int n = 0; n < keys; ++n)
      for (int j = 0; j < 27; ++j)
        // Tolerance: the manifest's 6 decimals, plus float64 rounding at 2.4.
        ASSERT_NEAR(w[n * 27 + j], expected[n][j].get<double>(), 0.5e-6 + dancepro::test::rounding_bound(2.4, {4}, dancepro::test::kFloat64Roundoff))
            << item["name"] << " key " << n << " joint " << j;
  }
}

TEST(DrawSpatialWeights, EveryJointOfAKeyLiesOnTheSameSideOfBeta) {
  auto stream = UniformStream::seeded(3);
  const int joints = 27, keys = 200;
  const auto w = draw_spatial_weights(stream, joints, keys, 1.1, 1.3);
  int low = 0;
  for (int n = 0; n < keys; ++n) {
    const bool below = w[n * joints] < 1.3;
    low += below;
    for (int j = 0; j < joints; ++j) {
      ASSERT_EQ(w[n * joints + j] < 1.3, below) << n;
      ASSERT_GT(w[n * joints + j], 1.3 - 1.1);
      ASSERT_LT(w[n * joints + j], 1.3 + 1.1);
    }
  }
  EXPECT_GT(low, 60);  // a fair coin per key: 200 keys give ~100 ± 7 on each side
  EXPECT_LT(low, 140);
}

TEST(DrawSpatialWeights, ZeroAlphaAndUnitBetaGiveTheIdentity) {
  auto stream = UniformStream::seeded(3);
  for (double w : draw_spatial_weights(stream, 27, 4, 0.0, 1.0)) ASSERT_EQ(w, 1.0);
}

TEST(FrameWeights, InterpolateLinearlyBetweenKeys) {
  const std::vector<int> keys = {0, 10, 30};
  const std::vector<double> key_weights = {1.0, 2.0,   // key 0: joints 0, 1
                                           3.0, 0.0,   // key 1
                                           1.0, 1.0};  // key 2
  const auto w = frame_weights(keys, key_weights, 2, 31);
  ASSERT_EQ(w.size(), 62u);
  // Within 4 ulps: linear interpolation of small integers at binary fractions.
  EXPECT_DOUBLE_EQ(w[0 * 2 + 0], 1.0);
  EXPECT_DOUBLE_EQ(w[5 * 2 + 0], 2.0);
  EXPECT_DOUBLE_EQ(w[5 * 2 + 1], 1.0);
  EXPECT_DOUBLE_EQ(w[10 * 2 + 0], 3.0);
  EXPECT_DOUBLE_EQ(w[20 * 2 + 0], 2.0);
  EXPECT_DOUBLE_EQ(w[20 * 2 + 1], 0.5);
  EXPECT_DOUBLE_EQ(w[30 * 2 + 1], 1.0);
}

TEST(FrameWeights, RejectKeysThatDoNotCoverTheClip) {
  EXPECT_THROW(frame_weights(std::vector<int>{0, 10}, std::vector<double>{1, 1}, 1, 20), Error);
}

// A chain root → hip → knee → ankle, plus a hand hanging off the root, one frame.
struct Chain {
  std::vector<int> parents = {-1, 0, 1, 2, 0};
  std::vector<BoneClass> classes = {BoneClass::Fixed, BoneClass::Fixed, BoneClass::Limb,
                                    BoneClass::Limb, BoneClass::Spine};
  std::vector<Eigen::Vector3d> x = {{0, 10, 0}, {1, 9, 0}, {1, 9, 4}, {4, 9, 4}, {0, 12, 0}};
};

TEST(BlendPositions, UnitWeightsKeepThePositions) {
  const Chain c;
  const std::vector<double> w(5, 1.0);
  const auto y = blend_positions(c.x, c.parents, w, c.classes, Eigen::Vector3d::UnitY());
  for (int j = 0; j < 5; ++j) EXPECT_LT((y[j] - c.x[j]).norm(), kBlendTolerance) << j;
}

TEST(BlendPositions, ZeroWeightMakesALimbHangStraightDownAtItsLength) {
  const Chain c;
  const std::vector<double> w = {1, 1, 0, 1, 1};  // only the knee's bone (hip → knee)
  const auto y = blend_positions(c.x, c.parents, w, c.classes, Eigen::Vector3d::UnitY());
  EXPECT_LT((y[2] - Eigen::Vector3d(1, 5, 0)).norm(), kBlendTolerance);
  // The ankle's subtree moves rigidly: its own bone vector is kept (weight 1).
  EXPECT_LT(((y[3] - y[2]) - (c.x[3] - c.x[2])).norm(), kBlendTolerance);
  EXPECT_LT((y[4] - c.x[4]).norm(), kBlendTolerance);  // another branch is untouched
}

TEST(BlendPositions, WeightAboveOnePushesAwayFromVerticalAndKeepsLength) {
  const Chain c;
  const std::vector<double> w = {1, 1, 1, 2.0, 1};
  const Eigen::Vector3d e = c.x[3] - c.x[2];  // horizontal bone: 2e − ℓ(−y), renormalised
  const Eigen::Vector3d expected = e.norm() * (2.0 * e + e.norm() * Eigen::Vector3d::UnitY()).normalized();
  const auto y = blend_positions(c.x, c.parents, w, c.classes, Eigen::Vector3d::UnitY());
  EXPECT_LT(((y[3] - y[2]) - expected).norm(), kBlendTolerance);
  EXPECT_NEAR((y[3] - y[2]).norm(), e.norm(), kBlendTolerance);
}

TEST(BlendPositions, SpineBonesBlendTowardUp) {
  Chain c;
  c.x[4] = {3, 10, 0};  // the spine bone lies flat
  const std::vector<double> w = {1, 1, 1, 1, 0};
  const auto y = blend_positions(c.x, c.parents, w, c.classes, Eigen::Vector3d::UnitY());
  EXPECT_LT((y[4] - Eigen::Vector3d(0, 13, 0)).norm(), kBlendTolerance);
}

TEST(BlendPositions, FixedBonesKeepTheirGlobalVector) {
  const Chain c;
  const std::vector<double> w(5, 0.0);
  const auto y = blend_positions(c.x, c.parents, w, c.classes, Eigen::Vector3d::UnitY());
  EXPECT_LT((y[1] - c.x[1]).norm(), kBlendTolerance);
}

}  // namespace
}  // namespace dancepro::augment
