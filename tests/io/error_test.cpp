#include "dancepro/io/error.hpp"

#include <gtest/gtest.h>

namespace dancepro {
namespace {

TEST(Error, FormatsFileLineAndMessage) {
  EXPECT_STREQ(Error("a.bvh", 12, "bad token").what(), "a.bvh:12: bad token");
  EXPECT_STREQ(Error("a.bvh", "cannot open").what(), "a.bvh: cannot open");
  EXPECT_STREQ(Error("just a message").what(), "just a message");
}

TEST(Error, KeepsThePartsApart) {
  const Error e("a.bvh", 3, "oops");
  EXPECT_EQ(e.file(), "a.bvh");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.message(), "oops");
}

}  // namespace
}  // namespace dancepro
