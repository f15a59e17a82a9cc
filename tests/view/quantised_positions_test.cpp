#include "dancepro/view/quantised_positions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "dancepro/io/gzip.hpp"
#include "dancepro/view/dance_points.hpp"
#include "view_fixtures.hpp"

namespace dancepro::view {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

DancePoints val_points() { return dance_points(motion::read_bvh(test::val_dance())); }

TEST(QuantisedPositions, ErrorStaysWithinHalfAStepOnARealDance) {
  const DancePoints points = val_points();
  const QuantisedPositions q = quantise_positions(points.positions, points.point_count());
  const std::vector<Eigen::Vector3d> back = dequantise_positions(q);
  ASSERT_EQ(back.size(), points.positions.size());
  // Rounding to the grid: ≤ scale / 2. The float64 arithmetic on either side (p − origin, the
  // division, origin + scale · q) adds a few roundings of the largest coordinate M.
  const double bound = q.error_bound() + 4 * kEps * test::largest_coordinate(points.positions);
  double worst = 0;
  for (std::size_t i = 0; i < back.size(); ++i) worst = std::max(worst, (back[i] - points.positions[i]).cwiseAbs().maxCoeff());
  EXPECT_LE(worst, bound);
  // …and the grid is used: the worst error is most of half a step, not far below it.
  EXPECT_GT(worst, 0.9 * q.error_bound());
}

TEST(QuantisedPositions, TheWidestAxisFillsTheInt16Range) {
  const DancePoints points = val_points();
  const QuantisedPositions q = quantise_positions(points.positions, points.point_count());
  const auto [low, high] = std::minmax_element(q.steps.begin(), q.steps.end());
  EXPECT_EQ(*low, -32767);
  EXPECT_EQ(*high, 32767);
  EXPECT_EQ(q.frames, 480);
  EXPECT_EQ(q.points, 32);
}

TEST(QuantisedPositions, PackedStepsSurviveDifferencesThatWrapAround) {
  // A point that jumps between the ends of the box each frame: its differences (±65534) do not
  // fit in int16 and wrap; unpacking must undo that exactly.
  std::vector<Eigen::Vector3d> positions;
  for (int t = 0; t < 6; ++t) positions.emplace_back(t % 2 ? 10.0 : -10.0, t % 3 ? -4.0 : 4.0, 0.5 * t);
  const QuantisedPositions q = quantise_positions(positions, 1);
  const std::vector<std::uint8_t> packed = pack_steps(q);
  EXPECT_EQ(packed.size(), 6u * 6u);
  EXPECT_EQ(unpack_steps(packed, 6, 1), q.steps);
}

TEST(QuantisedPositions, PackingMakesARealDanceCompressBetter) {
  const DancePoints points = val_points();
  const QuantisedPositions q = quantise_positions(points.positions, points.point_count());
  const std::vector<std::uint8_t> packed = pack_steps(q);
  EXPECT_EQ(packed.size(), static_cast<std::size_t>(480 * 32 * 6));
  // The same steps as plain int16, frame by frame, for comparison.
  std::vector<std::uint8_t> plain(q.steps.size() * 2);
  for (std::size_t i = 0; i < q.steps.size(); ++i) {
    const auto v = static_cast<std::uint16_t>(q.steps[i]);
    plain[2 * i] = static_cast<std::uint8_t>(v & 0xff);
    plain[2 * i + 1] = static_cast<std::uint8_t>(v >> 8);
  }
  const std::size_t with_packing = io::gzip_compress(packed).size();
  const std::size_t without = io::gzip_compress(plain).size();
  // At least half as much again: what lets an 80-second dance and its song fit one page.
  EXPECT_LT(3 * with_packing, 2 * without);
  EXPECT_LT(with_packing, q.steps.size());  // under one byte per coordinate
}

TEST(QuantisedPositions, AMotionlessPointIsExact) {
  const std::vector<Eigen::Vector3d> still(5, Eigen::Vector3d(1.25, -3, 7));
  const QuantisedPositions q = quantise_positions(still, 1);
  for (const Eigen::Vector3d& p : dequantise_positions(q)) EXPECT_EQ(p, still[0]);
}

TEST(QuantisedPositions, RejectsPartialFramesAndNonFiniteValues) {
  const std::vector<Eigen::Vector3d> three(3, Eigen::Vector3d::Zero());
  EXPECT_THROW(quantise_positions(three, 2), std::invalid_argument);
  EXPECT_THROW(quantise_positions(three, 0), std::invalid_argument);
  std::vector<Eigen::Vector3d> bad = three;
  bad[1].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(quantise_positions(bad, 1), std::invalid_argument);
  EXPECT_THROW(unpack_steps(std::vector<std::uint8_t>(7), 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace dancepro::view
