#include "dancepro/augment/ground_truth.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "support/float_tolerance.hpp"
#include <nlohmann/json.hpp>

#include <fstream>

#include "dancepro/augment/temporal_disturbance.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/npy.hpp"
#include "support/test_paths.hpp"

namespace dancepro::augment {
namespace {

const std::vector<int> kKeys = {0, 110, 351, 479};
const std::vector<double> kKnots = {0, 157.141485, 394.731151, 479};  // amateur_val item 0

// f(t) evaluated continuously (the warp of temporal_disturbance, between integer frames too).
double warp(double t) {
  for (std::size_t n = 0; n + 1 < kKeys.size(); ++n)
    if (t <= kKeys[n + 1])
      return kKnots[n] + (t - kKeys[n]) * (kKnots[n + 1] - kKnots[n]) / (kKeys[n + 1] - kKeys[n]);
  return kKnots.back();
}

TEST(GtIndex, IsTheInverseOfTheWarp) {
  const auto g = gt_index(kKeys, kKnots, 480);
  // Tolerance: the inverse and the warp are each one piecewise-linear float64 step at frame
  // numbers < 480; the warp's slope (≤ 2 for these knots) carries the inverse's error.
  for (int j = 0; j < 480; ++j) ASSERT_NEAR(warp(g[j]), j, 3 * dancepro::test::rounding_bound(480, {8}, dancepro::test::kFloat64Roundoff)) << j;
  EXPECT_EQ(g.front(), 0);
  EXPECT_EQ(g.back(), 479);
  for (int j = 1; j < 480; ++j) ASSERT_LT(g[j - 1], g[j]);
}

TEST(GtIndex, WithoutShiftsIsTheIdentity) {
  const std::vector<double> knots(kKeys.begin(), kKeys.end());
  const auto g = gt_index(kKeys, knots, 480);
  for (int j = 0; j < 480; ++j) ASSERT_EQ(g[j], j);
}

TEST(GtIndex, MatchesTheAuthorsFilesFromTheirKeysAndShifts) {
  // The manifest prints shifts to 6 decimals, so the rebuilt knots are within 5e-7 of theirs.
  std::ifstream in(test::shared_dir() / "data/amateur_val/manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  for (const auto& item : manifest["items"]) {
    const auto keys = item["keypoints"].get<std::vector<int>>();
    const auto shifts = item["keypoint_shifts"].get<std::vector<double>>();
    const int frames = item["frames"].get<int>();
    std::vector<double> knots(keys.size());
    for (std::size_t n = 0; n < keys.size(); ++n) knots[n] = keys[n] + shifts[n];
    const auto expected =
        io::read_npy(test::shared_dir() / "data/amateur_val" / item["gt_index"].get<std::string>())
            .to<double>();
    const auto ours = gt_index(keys, knots, frames);
    const auto theirs = gt_index_authors(warp_sources(keys, knots, frames, Quirks::Authors));
    ASSERT_EQ(expected.size(), ours.size());
    // Tolerance: the knots are rebuilt from 6-decimal shifts (±0.5e-6 each); the inverse warp
    // between two knots moves by at most its slope, (k_{n+1} − k_n) / (k'_{n+1} − k'_n), per
    // knot moved, so by 2 · 0.5e-6 · the steepest segment's slope, plus float64 rounding at the
    // frame numbers (the authors' matrix route too).
    double steepest = 0;
    for (std::size_t n = 0; n + 1 < keys.size(); ++n)
      steepest = std::max(steepest, (keys[n + 1] - keys[n]) / (knots[n + 1] - knots[n]));
    const double tolerance =
        2 * 0.5e-6 * steepest + dancepro::test::rounding_bound(frames, {16}, dancepro::test::kFloat64Roundoff);
    for (int j = 0; j + 1 < frames; ++j) {
      ASSERT_NEAR(ours[j], expected[j], tolerance) << item["name"] << " frame " << j;
      ASSERT_NEAR(theirs[j], expected[j], tolerance) << item["name"] << " frame " << j;
    }
    // The last value: ours is the end; the authors' route floors it like their file does (T − 2
    // in three items) only when rounding leaves it below T − 1, which rebuilt knots may not.
    EXPECT_EQ(ours.back(), frames - 1);
    EXPECT_GE(expected.back(), frames - 2);
  }
}

TEST(GtIndexAuthors, AgreesWithTheExactInverseBeforeTheLastFrame) {
  const auto sources = warp_sources(kKeys, kKnots, 480, Quirks::Authors);
  const auto exact = gt_index(kKeys, kKnots, 480);
  bool floored = true;
  const auto authors = gt_index_authors(sources, &floored);
  // Tolerance: the authors' route (a dense matrix's weights, then their weighted mean) against
  // the direct inverse: a few float64 roundings at frame numbers < 480, times the slope (≤ 2).
  for (int j = 0; j < 479; ++j) ASSERT_NEAR(authors[j], exact[j], 3 * dancepro::test::rounding_bound(480, {16}, dancepro::test::kFloat64Roundoff)) << j;
  EXPECT_EQ(authors.back(), std::floor(authors.back()));
  EXPECT_EQ(floored, authors.back() != 479);
}

TEST(GtMatrix, RowsSumToOneAndRecoverTheIndex) {
  const auto g = gt_index(kKeys, kKnots, 480);
  const Eigen::MatrixXd m = gt_matrix(g);
  ASSERT_EQ(m.rows(), 480);
  const Eigen::VectorXd ramp = Eigen::VectorXd::LinSpaced(480, 0, 479);
  const Eigen::VectorXd recovered = m * ramp;
  for (int j = 0; j < 480; ++j) {
    // Tolerances: a row's two weights sum to 1 within 2 roundings; the ramp's weighted sum of
    // 480 terms (two non-zero) within 4 roundings at g ≤ 479.
    ASSERT_NEAR(m.row(j).sum(), 1.0, dancepro::test::rounding_bound(1.0, {2}, dancepro::test::kFloat64Roundoff)) << j;
    ASSERT_NEAR(recovered[j], g[j], dancepro::test::rounding_bound(479, {4}, dancepro::test::kFloat64Roundoff)) << j;
    ASSERT_LE((m.row(j).array() != 0).count(), 2);
  }
}

TEST(GtMatrix, RejectsAnIndexOutsideTheClip) {
  EXPECT_THROW(gt_matrix(std::vector<double>{0, 1.5, 2.5}), Error);
}

}  // namespace
}  // namespace dancepro::augment
