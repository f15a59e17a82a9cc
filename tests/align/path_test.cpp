#include "dancepro/align/path.hpp"

#include <gtest/gtest.h>

#include "support/float_tolerance.hpp"

#include "dancepro/align/dtw.hpp"
#include "dancepro/io/error.hpp"
#include "golden_dtw.hpp"

namespace dancepro::align {
namespace {

TEST(Path, AcceptsEveryGoldenPath) {
  for (const nlohmann::json& golden_case : test::golden_dtw_cases()) {
    const auto& shape = golden_case["matrix"]["shape"];
    EXPECT_NO_THROW(check_path(test::golden_path(golden_case["path"]), shape[0].get<std::int64_t>(),
                               shape[1].get<std::int64_t>()))
        << golden_case["name"];
  }
}

TEST(Path, RejectsWrongEndsAndSteps) {
  EXPECT_THROW(check_path({}, 2, 2), Error);
  EXPECT_THROW(check_path({{0, 1}, {1, 1}}, 2, 2), Error);          // does not start at (0, 0)
  EXPECT_THROW(check_path({{0, 0}, {1, 0}}, 2, 2), Error);          // does not end at (1, 1)
  EXPECT_THROW(check_path({{0, 0}, {0, 2}, {1, 2}}, 2, 3), Error);  // jumps a column
  EXPECT_THROW(check_path({{0, 0}, {0, 0}, {1, 1}}, 2, 2), Error);  // repeats a cell
  EXPECT_THROW(check_path({{0, 0}, {1, 1}, {0, 2}, {1, 2}}, 2, 3), Error);  // goes back
  EXPECT_NO_THROW(check_path({{0, 0}, {1, 1}}, 2, 2));
}

TEST(Path, IndicatorMarksThePathCells) {
  const Path path{{0, 0}, {1, 0}, {2, 1}, {2, 2}};
  const PathMatrixF p = path_matrix(path, 3, 3, PathMatrix::Indicator);
  PathMatrixF expected(3, 3);
  expected << 1, 0, 0,
              1, 0, 0,
              0, 1, 1;
  EXPECT_EQ(p, expected);
}

TEST(Path, ColumnNormalisedColumnsAverageTheirMotionFrames) {
  const Path path{{0, 0}, {1, 0}, {2, 1}, {2, 2}};
  const PathMatrixF w = path_matrix(path, 3, 3);
  PathMatrixF expected(3, 3);
  expected << 0.5f, 0, 0,
              0.5f, 0, 0,
              0,    1, 1;
  EXPECT_EQ(w, expected);
}

TEST(Path, ColumnNormalisedColumnsSumToOneOnAGoldenPath) {
  const nlohmann::json golden_case = test::golden_dtw_case("int012_300x280");
  const PathMatrixF w = path_matrix(test::golden_path(golden_case["path"]), 300, 280);
  // Tolerance: a column's count entries 1/count, each rounded once (u of 1 in all), and their
  // float32 sum (count roundings at most, at 1).
  for (Eigen::Index j = 0; j < w.cols(); ++j) {
    const double count = static_cast<double>((w.col(j).array() > 0).count());
    EXPECT_NEAR(w.col(j).sum(), 1.0f, dancepro::test::rounding_bound(1.0, {1, count})) << j;
  }
}

TEST(Path, MeanRowPerColumnIsTheMidpointOfEachColumnsRun) {
  const Path path{{0, 0}, {1, 0}, {2, 0}, {3, 1}, {3, 2}, {4, 3}};
  EXPECT_EQ(mean_row_per_column(path, 5, 4), (std::vector<double>{1.0, 3.0, 3.0, 4.0}));
}

TEST(Path, MeanRowPerColumnMatchesTheColumnNormalisedMatrix) {
  // TimeError's m̂(j) is Σ_i i · W[i, j] (DESIGN §6.2).
  const nlohmann::json golden_case = test::golden_dtw_case("rand_300x280");
  const Path path = test::golden_path(golden_case["path"]);
  const std::vector<double> mean = mean_row_per_column(path, 300, 280);
  const PathMatrixF w = path_matrix(path, 300, 280);
  for (Eigen::Index j = 0; j < w.cols(); ++j) {
    double expected = 0;
    for (Eigen::Index i = 0; i < w.rows(); ++i) expected += static_cast<double>(i) * w(i, j);
    // Tolerance: the midpoint first + (count − 1)/2 is exact; `expected` sums rows i < 300
    // times the float32 weight 1/count, rounded once (u relative), so it is the mean within
    // u · 299 (the double sum adds ~1e-14).
    EXPECT_NEAR(mean[static_cast<std::size_t>(j)], expected, dancepro::test::rounding_bound(299, {1})) << j;
  }
}

}  // namespace
}  // namespace dancepro::align
