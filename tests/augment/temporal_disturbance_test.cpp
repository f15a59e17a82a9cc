#include "dancepro/augment/temporal_disturbance.hpp"

#include <gtest/gtest.h>

#include "support/float_tolerance.hpp"
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>

#include "dancepro/augment/spatial_disturbance.hpp"
#include "dancepro/io/error.hpp"
#include "support/test_paths.hpp"

namespace dancepro::augment {
namespace {

bool strictly_increasing(const std::vector<double>& x) {
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i - 1] < x[i])) return false;
  return true;
}

TEST(DrawShifts, NumpyStreamReproducesTheAuthorsShifts) {
  std::ifstream in(test::shared_dir() / "data/amateur_val/manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  for (const auto& item : manifest["items"]) {
    const auto keys = item["keypoints"].get<std::vector<int>>();
    auto stream = UniformStream::numpy_seeded(item["seed"].get<std::uint32_t>());
    draw_spatial_weights(stream, 27, static_cast<int>(keys.size()), 1.1, 1.3);  // drawn first
    const auto shifted = draw_shifts(stream, keys, item["frames"].get<int>(), {}, Quirks::Authors);
    EXPECT_EQ(shifted.draws, 1);
    const auto expected = item["keypoint_shifts"].get<std::vector<double>>();
    for (std::size_t n = 0; n < keys.size(); ++n)
      // Tolerance: the manifest's 6 decimals (±0.5e-6), plus float64 rounding at ≤ 1,000 frames.
      ASSERT_NEAR(shifted.knots[n] - keys[n], expected[n], 0.5e-6 + dancepro::test::rounding_bound(1000, {4}, dancepro::test::kFloat64Roundoff))
          << item["name"] << " key " << n;
  }
}

TEST(DrawShifts, DanceproRedrawsCrossingKeysInsteadOfSortingThem) {
  // Keys 5 frames apart cross on about half of the draws of ±50-frame shifts.
  const std::vector<int> keys = {0, 100, 105, 300};
  int redrawn = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    auto stream = UniformStream::seeded(seed);
    const auto shifted = draw_shifts(stream, keys, 301, {}, Quirks::Dancepro);
    ASSERT_TRUE(strictly_increasing(shifted.knots)) << seed;
    EXPECT_EQ(shifted.knots.front(), 0);
    EXPECT_EQ(shifted.knots.back(), 300);
    redrawn += shifted.draws > 1;
  }
  EXPECT_GT(redrawn, 40);
}

TEST(DrawShifts, AuthorsSortCrossingKeysAndAcceptThem) {
  const std::vector<int> keys = {0, 100, 105, 300};
  int reordered = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    auto stream = UniformStream::seeded(seed);
    const auto shifted = draw_shifts(stream, keys, 301, {}, Quirks::Authors);
    ASSERT_TRUE(strictly_increasing(shifted.knots));
    EXPECT_EQ(shifted.draws, 1);  // nothing ever fails the authors' check here
    auto replay = UniformStream::seeded(seed);
    const double d1 = replay.tanh_draw(50, 0), d2 = replay.tanh_draw(50, 0);
    reordered += 100 + d1 > 105 + d2;
  }
  EXPECT_GT(reordered, 40);
}

TEST(DrawShifts, DisabledKeepsTheKeysAndDrawsNothing) {
  auto stream = UniformStream::seeded(1);
  const std::vector<int> keys = {0, 100, 200, 300};
  TemporalSettings off;
  off.enabled = false;
  const auto shifted = draw_shifts(stream, keys, 301, off, Quirks::Dancepro);
  EXPECT_EQ(shifted.draws, 0);
  EXPECT_EQ(shifted.knots, (std::vector<double>{0, 100, 200, 300}));
}

TEST(DrawShifts, GivesUpAfterMaxDraws) {
  auto stream = UniformStream::seeded(1);
  const std::vector<int> keys = {0, 1, 2, 3};
  TemporalSettings settings;
  settings.max_draws = 50;
  EXPECT_THROW(draw_shifts(stream, keys, 4, settings, Quirks::Dancepro), Error);
}

TEST(WarpSources, UnshiftedKnotsGiveTheIdentity) {
  const std::vector<int> keys = {0, 110, 351, 479};
  const std::vector<double> knots = {0, 110, 351, 479};
  const auto s = warp_sources(keys, knots, 480, Quirks::Dancepro);
  for (int t = 0; t < 480; ++t) ASSERT_EQ(s[t], t);
}

TEST(WarpSources, PassesThroughTheKnotsAndIsLinearBetween) {
  const std::vector<int> keys = {0, 100, 200};
  const std::vector<double> knots = {0, 130.5, 200};
  const auto s = warp_sources(keys, knots, 201, Quirks::Dancepro);
  EXPECT_EQ(s[100], 130.5);
  // Within 4 ulps: one linear step between knots at binary fractions.
  EXPECT_DOUBLE_EQ(s[50], 65.25);
  EXPECT_DOUBLE_EQ(s[150], 130.5 + 0.5 * 69.5);
  EXPECT_EQ(s[200], 200);
  const auto authors = warp_sources(keys, knots, 201, Quirks::Authors);
  // Tolerance: the authors' formula for the same line, another order of 3 operations at ≤ 200.
  for (int t = 0; t <= 200; ++t) ASSERT_NEAR(authors[t], s[t], dancepro::test::reordering_bound(200, {3}, dancepro::test::kFloat64Roundoff));
}

// Two joints, three frames; joint 1 turns from 175° to −175° about z, a 10° step whose
// quaternions are nearly antipodal (as Euler angles wrapping at ±180° produce).
motion::Motion turning_motion() {
  motion::Motion m;
  m.skeleton.names = {"root", "arm"};
  m.skeleton.parents = {-1, 0};
  m.skeleton.offsets = {Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0, 0)};
  m.frames = 3;
  const auto about_z = [](double degrees) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()));
  };
  m.rotations = {about_z(0), about_z(0), about_z(0), about_z(175), about_z(0), about_z(-175)};
  m.root_positions = {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}};
  return m;
}

TEST(SampleFrames, WholeSourcesCopyFrames) {
  const auto m = turning_motion();
  const std::vector<double> sources = {2, 0, 1};
  const auto out = sample_frames(m, sources, RotationBlend::Slerp);
  EXPECT_EQ(out.frames, 3);
  EXPECT_EQ(out.rotation(0, 1).coeffs(), m.rotation(2, 1).coeffs());
  EXPECT_EQ(out.root_positions[1], m.root_positions[0]);
}

TEST(SampleFrames, SlerpTakesTheShortArcAcrossASignFlip) {
  const auto m = turning_motion();
  const std::vector<double> sources = {1.5};
  const auto out = sample_frames(m, sources, RotationBlend::Slerp);
  const Eigen::AngleAxisd halfway(out.rotation(0, 1));
  // Tolerances: slerp's few float64 roundings at 1; the angle is 2·acos(w) at w ≈ 0 (a
  // rounding δ of w moves it by 2δ rad, 115δ°); the root is a midpoint of 1 and 3.
  EXPECT_NEAR(halfway.angle() * 180 / std::numbers::pi, 180.0, 115 * dancepro::test::rounding_bound(1.0, {16}, dancepro::test::kFloat64Roundoff));
  EXPECT_NEAR(out.rotation(0, 1).norm(), 1.0, dancepro::test::rounding_bound(1.0, {16}, dancepro::test::kFloat64Roundoff));
  EXPECT_NEAR(out.root_positions[0].x(), 2.0, dancepro::test::rounding_bound(3, {2}, dancepro::test::kFloat64Roundoff));
}

TEST(SampleFrames, LerpBlendsRawComponentsAsTheAuthors) {
  const auto m = turning_motion();
  const std::vector<double> sources = {1.5};
  const auto out = sample_frames(m, sources, RotationBlend::Lerp);
  const Eigen::Vector4d expected = 0.5 * m.rotation(1, 1).coeffs() + 0.5 * m.rotation(2, 1).coeffs();
  // Tolerance: the same halves and sum, another order: 2 roundings at 1.
  EXPECT_LT((out.rotation(0, 1).coeffs() - expected).norm(), dancepro::test::reordering_bound(1.0, {2}, dancepro::test::kFloat64Roundoff));
  EXPECT_LT(out.rotation(0, 1).norm(), 0.2);  // the antipodal blend collapses toward zero
}

TEST(SampleFrames, RejectsSourcesOutsideTheClip) {
  const auto m = turning_motion();
  EXPECT_THROW(sample_frames(m, std::vector<double>{2.5}, RotationBlend::Slerp), Error);
}

TEST(CountHemisphereFlips, CountsFramesBlendedAcrossOppositeSigns) {
  const auto m = turning_motion();
  EXPECT_EQ(count_hemisphere_flips(m, std::vector<double>{0.5, 1.0, 1.5, 1.25, 2.0}), 2);
}

}  // namespace
}  // namespace dancepro::augment
