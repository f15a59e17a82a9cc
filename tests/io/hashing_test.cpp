#include "dancepro/io/hashing.hpp"

#include <gtest/gtest.h>

namespace dancepro::io {
namespace {

// Reference values: splitmix64.c (Vigna) seeded with 0, and the FNV-1a test vectors.
TEST(Hashing, Splitmix64IsTheReferenceGenerator) {
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(kSplitmixGamma), 0x6e789e6aa1b965f4ULL);
  static_assert(splitmix64(0) == 0xe220a8397b1dcdafULL, "usable in constant expressions");
}

TEST(Hashing, DeriveSeedChainsTheMixOverItsParts) {
  EXPECT_EQ(derive_seed(7, {}), splitmix64(7));
  EXPECT_EQ(derive_seed(7, {3, 9}), splitmix64(splitmix64(splitmix64(7) ^ 3) ^ 9));
  EXPECT_NE(derive_seed(7, {3, 9}), derive_seed(7, {9, 3}));
}

TEST(Hashing, Fnv1a64MatchesItsTestVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

}  // namespace
}  // namespace dancepro::io
