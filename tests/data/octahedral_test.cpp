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

// The bounds are the ones measured over 10^6 directions (header comment) with a small margin.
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
  EXPECT_NEAR(e10 / e12, 4.0, 0.4);
}

TEST(Octahedral, AxesAndTheirOppositesAreExact) {
  for (const int bits : {4, 8, 11, 16}) {
    for (int axis = 0; axis < 3; ++axis) {
      for (const float sign : {1.0f, -1.0f}) {
        Eigen::Vector3f d = Eigen::Vector3f::Zero();
        d[axis] = sign;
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
    EXPECT_LE(e_search, e_round + 1e-9);
    searched += e_search;
    rounded += e_round;
  }
  EXPECT_LT(searched, 0.95 * rounded);
}

}  // namespace
}  // namespace dancepro::data
