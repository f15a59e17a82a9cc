#include "dancepro/eval/summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "dancepro/io/error.hpp"

namespace dancepro::eval {
namespace {

TEST(Summary, GivesMeanMinMedianMaxAndCount) {
  const std::vector<double> values = {4.0, 1.0, 7.0, 2.0, 6.0};
  const Summary s = summarize(values);
  // Within 4 ulps (here and below): small binary fractions and one division or root at most.
  EXPECT_DOUBLE_EQ(s.mean, 4.0);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.median, 4.0);
  EXPECT_DOUBLE_EQ(s.max, 7.0);
  EXPECT_EQ(s.count, 5u);
}

TEST(Summary, MedianAveragesTheTwoMiddleValuesOfAnEvenCount) {
  const std::vector<double> values = {10.0, 1.0, 3.0, 4.0};
  EXPECT_DOUBLE_EQ(median(values), 3.5);
}

TEST(Summary, RejectsEmptyAndNonFiniteInput) {
  EXPECT_THROW(summarize(std::vector<double>{}), Error);
  EXPECT_THROW(summarize(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()}), Error);
  EXPECT_THROW(median(std::vector<double>{std::numeric_limits<double>::infinity()}), Error);
}

TEST(Pool, PerDanceIsThePlainMean) {
  const std::vector<double> values = {1.0, 4.0};
  const std::vector<std::int64_t> frames = {1, 3};
  EXPECT_DOUBLE_EQ(pool(values, frames, Pooling::PerDance), 2.5);
}

TEST(Pool, FramesWeighsEachDanceByItsLength) {
  // One frame of error 1 and three of error 4: the pooled mean over 4 frames is 13/4.
  const std::vector<double> values = {1.0, 4.0};
  const std::vector<std::int64_t> frames = {1, 3};
  EXPECT_DOUBLE_EQ(pool(values, frames, Pooling::Frames), 3.25);
}

TEST(Pool, RejectsMismatchedOrEmptyFrameCounts) {
  const std::vector<double> values = {1.0, 4.0};
  EXPECT_THROW(pool(values, std::vector<std::int64_t>{3}, Pooling::Frames), Error);
  EXPECT_THROW(pool(values, std::vector<std::int64_t>{3, 0}, Pooling::Frames), Error);
}

}  // namespace
}  // namespace dancepro::eval
