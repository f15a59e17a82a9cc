#include "dancepro/align/best_match.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "dancepro/io/error.hpp"
#include "golden_dtw.hpp"

namespace dancepro::align {
namespace {

TEST(BestMatch, TakesTheLeastCostRowOfEachColumn) {
  CostMatrix<double> cost(3, 4);
  cost << 0.5, 0.1, 0.9, 0.3,
          0.2, 0.8, 0.9, 0.1,
          0.7, 0.4, 0.0, 0.2;
  EXPECT_EQ(best_row_per_column(cost), (std::vector<std::int64_t>{1, 0, 2, 1}));
}

TEST(BestMatch, IsNotMonotone) {
  CostMatrix<float> cost(2, 2);
  cost << 1, 0,
          0, 1;
  EXPECT_EQ(best_row_per_column(cost), (std::vector<std::int64_t>{1, 0}));
}

TEST(BestMatch, TakesTheFirstRowOnTies) {
  const nlohmann::json golden_case = test::golden_dtw_case("int012_64x64");
  const CostMatrix<double> cost = test::golden_cost(golden_case);
  const std::vector<std::int64_t> best = best_row_per_column(cost);
  ASSERT_EQ(best.size(), 64u);
  for (Eigen::Index j = 0; j < cost.cols(); ++j) {
    Eigen::Index first = 0;
    cost.col(j).minCoeff(&first);  // Eigen also returns the first minimum
    EXPECT_EQ(best[static_cast<std::size_t>(j)], first) << j;
  }
}

TEST(BestMatch, RejectsEmptyAndNonFiniteCosts) {
  EXPECT_THROW(best_row_per_column(CostMatrix<double>(0, 3)), Error);
  CostMatrix<double> cost = CostMatrix<double>::Zero(2, 2);
  cost(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(best_row_per_column(cost), Error);
}

}  // namespace
}  // namespace dancepro::align
