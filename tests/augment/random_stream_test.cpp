#include "dancepro/augment/random_stream.hpp"

#include <gtest/gtest.h>

#include "support/float_tolerance.hpp"

#include <set>

namespace dancepro::augment {
namespace {

TEST(UniformStream, NumpySeededDrawsAreTheAuthorsFirstSpatialValues) {
  // ../shared/data/amateur_val/manifest.json, item gLH_sBM_cAll_d17_mLH4_ch01_1 (seed 1000):
  // its first key point's weights start 0.500714 (joint 0) and 0.224907 (joint 1), i.e. draws 0
  // and 4 of a [27, 4] array; both are on the "low" side, so S = 1.3 − 1.1·|tanh z|.
  auto stream = UniformStream::numpy_seeded(1000);
  std::vector<double> s(27 * 4);
  for (double& v : s) v = stream.tanh_draw(1.1, 1.3);
  // Tolerance: the manifest's 6 decimals (±0.5e-6), plus a few float64 roundings at 2.4.
  const double printed = 0.5e-6 + dancepro::test::rounding_bound(2.4, {4}, dancepro::test::kFloat64Roundoff);
  EXPECT_NEAR(1.3 - std::abs(s[0] - 1.3), 0.500714, printed);
  EXPECT_NEAR(1.3 - std::abs(s[4] - 1.3), 0.224907, printed);
}

TEST(UniformStream, UniformLiesInTheHalfOpenRange) {
  auto stream = UniformStream::seeded(7);
  for (int i = 0; i < 10000; ++i) {
    const double u = stream.uniform(-3, 3);
    ASSERT_GE(u, -3);
    ASSERT_LT(u, 3);
  }
}

TEST(UniformStream, SameSeedSameStream) {
  auto a = UniformStream::seeded(0x123456789abcdefULL), b = UniformStream::seeded(0x123456789abcdefULL);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.uniform(), b.uniform());
}

TEST(UniformStream, HighSeedBitsChangeTheStream) {
  auto a = UniformStream::seeded(5), b = UniformStream::seeded(5 + (1ULL << 32));
  EXPECT_NE(a.uniform(), b.uniform());
}

TEST(CopySeed, NumpyRuleIsTheAmateurValRule) {
  EXPECT_EQ(copy_seed(RngStream::Numpy, 0, "any", 0, 1), 1000u);
  EXPECT_EQ(copy_seed(RngStream::Numpy, 0, "any", 19, 4), 4019u);
  EXPECT_EQ(copy_seed(RngStream::Numpy, 5, "any", 19, 4), 4024u);
}

TEST(CopySeed, DanceproSeedsDependOnSeedNameAndCopyOnly) {
  const auto s = copy_seed(RngStream::Dancepro, 1, "gBR_sBM_cAll_d04_mBR0_ch01", 0, 1);
  EXPECT_EQ(s, copy_seed(RngStream::Dancepro, 1, "gBR_sBM_cAll_d04_mBR0_ch01", 17, 1));
  std::set<std::uint64_t> distinct = {
      s, copy_seed(RngStream::Dancepro, 2, "gBR_sBM_cAll_d04_mBR0_ch01", 0, 1),
      copy_seed(RngStream::Dancepro, 1, "gBR_sBM_cAll_d05_mBR0_ch01", 0, 1),
      copy_seed(RngStream::Dancepro, 1, "gBR_sBM_cAll_d04_mBR0_ch01", 0, 2)};
  EXPECT_EQ(distinct.size(), 4u);
}

}  // namespace
}  // namespace dancepro::augment
