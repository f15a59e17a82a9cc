#include "dancepro/nn/direction_fk.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "authors_reference.hpp"
#include "dancepro/motion/bvh.hpp"
#include "dancepro/motion/forward_kinematics.hpp"
#include "support/float_tolerance.hpp"
#include "support/test_paths.hpp"

namespace dancepro::nn {
namespace {

// A chain root → 1 → 2 plus a branch root → 3.
const std::vector<int> kParents{-1, 0, 1, 0};

TEST(PositionsFromDirections, ChainsNormalisedDirectionsScaledByBoneLength) {
  // One frame: bone 1 along +x (given with length 2), bone 2 along +y, bone 3 along −z.
  const torch::Tensor directions =
      torch::tensor({2.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, -3.0f}).view({1, 9, 1});
  const torch::Tensor lengths = torch::tensor({1.5f, 2.0f, 4.0f});
  const torch::Tensor positions = positions_from_directions(directions, lengths, kParents);
  const torch::Tensor expected =
      torch::tensor({1.5f, 0.0f, 0.0f, 1.5f, 2.0f, 0.0f, 0.0f, 0.0f, -4.0f}).view({1, 9, 1});
  // Exact on any CPU: axis-aligned directions normalise to ±1 exactly (√4, √0.25, √9), and the
  // chain adds multiples of small binary fractions.
  EXPECT_TRUE(torch::equal(positions, expected));
}

TEST(PositionsFromDirections, TakesBoneLengthsPerBatchItem) {
  const torch::Tensor directions = torch::tensor({1.0f, 0.0f, 0.0f}).view({1, 3, 1}).repeat({2, 1, 1});
  const torch::Tensor lengths = torch::tensor({2.0f, 5.0f}).view({2, 1});
  const std::vector<int> parents{-1, 0};
  const torch::Tensor positions = positions_from_directions(directions, lengths, parents);
  // Exact on any CPU: a unit direction times an integer length.
  EXPECT_EQ(positions[0][0][0].item<float>(), 2.0f);
  EXPECT_EQ(positions[1][0][0].item<float>(), 5.0f);
}

TEST(PositionsFromDirections, LeavesAZeroDirectionAtItsParentWithFiniteGradients) {
  const torch::Tensor directions = torch::zeros({1, 9, 2}).requires_grad_(true);
  const torch::Tensor positions = positions_from_directions(directions, torch::ones({3}), kParents);
  EXPECT_EQ(positions.abs().max().item<double>(), 0.0);
  positions.sum().backward();
  EXPECT_TRUE(torch::isfinite(directions.grad()).all().item<bool>());
}

TEST(PositionsFromDirections, IsZeroOnPaddedFrames) {
  const torch::Tensor positions = positions_from_directions(
      torch::randn({1, 9, 5}), torch::ones({3}), kParents, testing::padding_from_lengths({3}, 5));
  EXPECT_EQ(positions.slice(2, 3, 5).abs().max().item<double>(), 0.0);
  EXPECT_GT(positions.slice(2, 0, 3).abs().max().item<double>(), 0.0);
}

TEST(PositionsFromDirections, ReproducesTheRootCentredFkOfARealDance) {
  const motion::Motion dance = motion::motion_from_bvh(
      motion::read_bvh(test::shared_dir() / "data/aistpp/bvh/gBR_sBM_cAll_d04_mBR0_ch01.bvh"));
  const auto& canonical = motion::kAistppCanonicalJoints;
  const std::vector<Eigen::Vector3d> all = motion::root_relative_positions(dance);
  const std::vector<Eigen::Vector3d> p = motion::select_canonical(all, dance.joint_count(), canonical);
  const motion::BoneLengths lengths = motion::canonical_bone_lengths(dance.skeleton, canonical);

  const std::int64_t T = 300, J = motion::kCanonicalBoneCount;
  torch::Tensor directions = torch::empty({1, 3 * J, T}, torch::kFloat64);
  torch::Tensor expected = torch::empty({1, 3 * J, T}, torch::kFloat64);
  auto d = directions.accessor<double, 3>();
  auto e = expected.accessor<double, 3>();
  for (std::int64_t t = 0; t < T; ++t)
    for (std::int64_t c = 1; c <= J; ++c) {
      const Eigen::Vector3d& joint = p[static_cast<std::size_t>(t * 21 + c)];
      const Eigen::Vector3d& parent =
          p[static_cast<std::size_t>(t * 21 + motion::kCanonicalParents[static_cast<std::size_t>(c)])];
      const Eigen::Vector3d bone = (joint - parent) / lengths[static_cast<std::size_t>(c)];
      const Eigen::Vector3d centred = joint - p[static_cast<std::size_t>(t * 21)];
      for (int a = 0; a < 3; ++a) {
        d[0][3 * (c - 1) + a][t] = bone[a];
        e[0][3 * (c - 1) + a][t] = centred[a];
      }
    }
  const torch::Tensor ell = torch::tensor(std::vector<double>(lengths.begin() + 1, lengths.end()));
  const torch::Tensor got = positions_from_directions(directions.to(torch::kFloat32), ell.to(torch::kFloat32));
  // Tolerance: each bone is a float32 direction (rounded once), normalised (a 3-term sum, a
  // root, a division) and scaled by its rounded length: about 8 roundings of its length ℓ. A
  // joint adds the bones of its chain, up to 6 from the root (kCanonicalParents), each addition
  // rounding at the partial sum, at most 6ℓ. Against the float64 FK, with ℓ the longest bone.
  const double longest = ell.max().item<double>();
  const double depth = 6;
  EXPECT_LT((got.to(torch::kFloat64) - expected).abs().max().item<double>(),
            depth * test::rounding_bound(longest, {8}) + test::rounding_bound(depth * longest, {depth}));
}

}  // namespace
}  // namespace dancepro::nn
