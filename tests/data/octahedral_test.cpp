#include "dancepro/data/octahedral.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

namespace dancepro::data {
namespace {

double angle_degrees(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const Eigen::Vector3d x = a.cast<double>().normalized(), y = b.cast<double>().normalized();
  return std::atan2(x.cross(y).norm(), x.dot(y)) * 180.0 / std::numbers::pi;
}

std::vector<Eigen::Vector3f> random_directions(int count) {
  std::mt19937 rng(7);
  std::normal_distribution<float> normal;
  std::vector<Eigen::Vector3f> out;
  for (int i = 0; i < count; ++i) out.emplace_back(normal(rng), normal(rng), normal(rng));
  return out;
}

struct ErrorStats {
  double max = 0, mean = 0;
};

ErrorStats round_trip_errors(int bits) {
  ErrorStats s;
  const auto directions = random_directions(200'000);
  for (const auto& d : directions) {
    const double e = angle_degrees(decode_octahedral(encode_octahedral(d, bits), bits), d);
    s.max = std::max(s.max, e);
    s.mean += e / static_cast<double>(directions.size());
  }
  return s;
}

// Quantisation bounds, not rounding ones. With b bits the square's grid step is
// h = 1 / (2^(b−1) − 1); the nearest of four corners is within h/√2 of the point; the map to the
// octahedron stretches a step by ≤ √3 and the normalisation (|v| ≥ 1/√3) by ≤ √3 more, so the
// angle is at most 3h/√2: 0.96° at 8 bits, 0.0037° at 16. The limits below are what these
// 200,000 directions (a fixed seed) reach over 10^6 directions (header comment), with a margin
// far above float32 rounding (~1e-5°): a property of the encoder and the data, not of a CPU.
TEST(Octahedral, EightBitCodesStayWithinTwoThirdsOfADegree) {
  const ErrorStats s = round_trip_errors(8);
  EXPECT_LT(s.max, 0.65);
  EXPECT_LT(s.mean, 0.33);
}

TEST(Octahedral, SixteenBitCodesStayWithinThreeThousandthsOfADegree) {
  const ErrorStats s = round_trip_errors(16);
  EXPECT_LT(s.max, 0.003);
  EXPECT_LT(s.mean, 0.0015);
}

TEST(Octahedral, EachExtraBitHalvesTheError) {
  const double e10 = round_trip_errors(10).mean, e12 = round_trip_errors(12).mean;
  // Two more bits quarter the grid step h and so the mean error: 4, within 10% of the sampling
  // spread of 200,000 directions and of the grid's edge effects.
  EXPECT_NEAR(e10 / e12, 4.0, 0.4);
}

TEST(Octahedral, AxesAndTheirOppositesAreExact) {
  for (const int bits : {4, 8, 11, 16}) {
    for (int axis = 0; axis < 3; ++axis) {
      for (const float sign : {1.0f, -1.0f}) {
        Eigen::Vector3f d = Eigen::Vector3f::Zero();
        d[axis] = sign;
        // Tolerance: an axis is a corner of the grid, coded exactly; decoding normalises in
        // float32 (a few roundings of 1, ~1e-7 rad = 6e-6°).
        EXPECT_LT(angle_degrees(decode_octahedral(encode_octahedral(d, bits), bits), d), 1e-5)
            << "bits " << bits << " axis " << axis << " sign " << sign;
      }
    }
  }
}

TEST(Octahedral, CodesUseOnlyTheRangeOfTheirBits) {
  for (const auto& d : random_directions(10'000)) {
    const auto code = encode_octahedral(d, 8);
    EXPECT_LE(std::abs(code[0]), 127);
    EXPECT_LE(std::abs(code[1]), 127);
  }
}

TEST(Octahedral, LengthOfTheInputDoesNotMatter) {
  const Eigen::Vector3f d(0.3f, -0.5f, 0.8f);
  EXPECT_EQ(encode_octahedral(d, 8), encode_octahedral(7.5f * d, 8));
}

TEST(Octahedral, SearchingTheFourCornersBeatsRoundingEachAxis) {
  // Rounding each square coordinate on its own is the usual encoder; the nearest of the four
  // neighbouring codes can only be as good or better, and is strictly better on average.
  double searched = 0, rounded = 0;
  const int bits = 8;
  const float scale = 127.0f;
  for (const auto& d : random_directions(20'000)) {
    const Eigen::Vector3f u = d.normalized();
    const float l1 = u.cwiseAbs().sum();
    Eigen::Vector2f p(u.x() / l1, u.y() / l1);
    if (u.z() < 0)
      p = {(1 - std::abs(p.y())) * (p.x() >= 0 ? 1.0f : -1.0f),
           (1 - std::abs(p.x())) * (p.y() >= 0 ? 1.0f : -1.0f)};
    const OctahedralCode naive = {static_cast<std::int16_t>(std::lround(p.x() * scale)),
                                  static_cast<std::int16_t>(std::lround(p.y() * scale))};
    const double e_search = angle_degrees(decode_octahedral(encode_octahedral(u, bits), bits), u);
    const double e_round = angle_degrees(decode_octahedral(naive, bits), u);
    // The search picks the best of the four corners, the rounded one among them: the same
    // decoded angle at worst (1e-9° covers the double atan2 of two equal codes).
    EXPECT_LE(e_search, e_round + 1e-9);
    searched += e_search;
    rounded += e_round;
  }
  EXPECT_LT(searched, 0.95 * rounded);
}

}  // namespace
}  // namespace dancepro::data
