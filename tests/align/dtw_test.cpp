#include "dancepro/align/dtw.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>

#include "dancepro/io/error.hpp"
#include "golden_dtw.hpp"

namespace dancepro::align {
namespace {

using test::golden_cost;
using test::golden_dtw_case;
using test::golden_dtw_cases;
using test::golden_path;

std::string kernel_name(DtwKernel kernel) {
  switch (kernel) {
    case DtwKernel::Automatic: return "Automatic";
    case DtwKernel::Portable: return "Portable";
    case DtwKernel::Avx2: return "Avx2";
  }
  return "?";
}

}  // namespace

// Names the kernel in gtest's messages.
void PrintTo(DtwKernel kernel, std::ostream* out);
void PrintTo(DtwKernel kernel, std::ostream* out) { *out << kernel_name(kernel); }

namespace {

// The two kernels, each run on the goldens; the AVX2 one skips on a CPU without AVX2.
class DtwKernels : public ::testing::TestWithParam<DtwKernel> {
 protected:
  void SetUp() override {
    if (GetParam() == DtwKernel::Avx2 && !avx2_kernel_available())
      GTEST_SKIP() << "this CPU has no AVX2/FMA";
  }
  DtwOptions options(const nlohmann::json& golden_case) const {
    DtwOptions o;
    o.kernel = GetParam();
    if (golden_case.contains("band"))
      o.band = Band{golden_case["band"]["r_below"].get<std::int64_t>(),
                    golden_case["band"]["r_above"].get<std::int64_t>()};
    return o;
  }
};

TEST_P(DtwKernels, MatchesEveryGoldenPathAndTotalCost) {
  for (const nlohmann::json& golden_case : golden_dtw_cases()) {
    const std::string name = golden_case["name"];
    SCOPED_TRACE(name);
    const DtwResult result = dtw(golden_cost(golden_case), options(golden_case));
    EXPECT_EQ(result.path, golden_path(golden_case["path"]));
    const double expected = golden_case["total_cost"];
    // The issue asks for 1e-9 relative; the sums are the same additions as numpy's, so they agree
    // to the last bit.
    EXPECT_EQ(result.total_cost, expected);
  }
}

TEST_P(DtwKernels, AccumulatesFloat32CostsInFloat64) {
  const nlohmann::json golden_case = golden_dtw_case("f32_rand_300x300");
  const DtwResult result = dtw(test::golden_cost_f32(golden_case), options(golden_case));
  EXPECT_EQ(result.path, golden_path(golden_case["path"]));
  EXPECT_EQ(result.total_cost, golden_case["total_cost"].get<double>());
}

TEST_P(DtwKernels, BreaksRoundingTiesLikeTheAuthorsNotLikeLibrosa) {
  // At (1, 2) the diagonal predecessor 1 + 2^-52 and the horizontal 1.0 differ, but both + 1
  // round to 2.0: the authors compare before adding and take the horizontal one.
  const nlohmann::json golden_case = golden_dtw_case("fp_rounding_tie_2x3");
  const DtwResult result = dtw(golden_cost(golden_case), options(golden_case));
  EXPECT_EQ(result.path, (Path{{0, 0}, {1, 1}, {1, 2}}));
  EXPECT_NE(result.path, golden_path(golden_case["path_librosa"]));
}

TEST_P(DtwKernels, PrefersDiagonalThenLeftThenUpOnTies) {
  CostMatrix<double> zeros = CostMatrix<double>::Zero(3, 4);
  DtwOptions o;
  o.kernel = GetParam();
  // All-zero: every comparison ties; the diagonal wins while it can, then left.
  EXPECT_EQ(dtw(zeros, o).path, (Path{{0, 0}, {0, 1}, {1, 2}, {2, 3}}));
  CostMatrix<double> tall = CostMatrix<double>::Zero(4, 2);
  EXPECT_EQ(dtw(tall, o).path, (Path{{0, 0}, {1, 0}, {2, 0}, {3, 1}}));
}

// The recurrence of dtw.hpp written out literally over the whole D matrix (the golden README's
// loops, with forbidden cells at +inf), as an independent reference for odd shapes and bands.
DtwResult literal_dtw(const CostMatrix<double>& cost, const std::optional<Band>& band) {
  const Eigen::Index rows = cost.rows();
  const Eigen::Index cols = cost.cols();
  const double inf = std::numeric_limits<double>::infinity();
  const auto allowed = [&](Eigen::Index i, Eigen::Index j) {
    return !band || (j - i >= -band->below && j - i <= band->above);
  };
  CostMatrix<double> d(rows, cols);
  CostMatrix<int> from(rows, cols);  // 0 diagonal, 1 left, 2 up
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) {
      const double c = allowed(i, j) ? cost(i, j) : inf;
      if (i == 0 && j == 0) {
        d(i, j) = c;
      } else if (i == 0) {
        d(i, j) = d(i, j - 1) + c, from(i, j) = 1;
      } else if (j == 0) {
        d(i, j) = d(i - 1, j) + c, from(i, j) = 2;
      } else {
        const double m = std::min({d(i - 1, j - 1), d(i, j - 1), d(i - 1, j)});
        d(i, j) = m + c;
        from(i, j) = m == d(i - 1, j - 1) ? 0 : m == d(i, j - 1) ? 1 : 2;
      }
    }
  }
  Path path{{rows - 1, cols - 1}};
  for (Eigen::Index i = rows - 1, j = cols - 1; i > 0 || j > 0;) {
    const int f = from(i, j);
    if (f != 1) --i;
    if (f != 2) --j;
    path.insert(path.begin(), {i, j});
  }
  return {d(rows - 1, cols - 1), path};
}

TEST_P(DtwKernels, FollowTheLiteralRecurrenceOnOddShapesAndBands) {
  // Sizes around the 16-row strips and 4-step blocks, bands of every width, ties from int costs.
  std::mt19937_64 random(20261214);
  const std::int64_t sizes[] = {1, 2, 3, 4, 5, 15, 16, 17, 31, 32, 33, 47, 64, 65};
  for (std::int64_t rows : sizes) {
    for (std::int64_t cols : sizes) {
      CostMatrix<double> cost(rows, cols);
      std::uniform_int_distribution<int> ties(0, 2);
      std::uniform_real_distribution<double> uniform(-1.0, 1.0);
      const bool with_ties = (rows + cols) % 2 == 0;
      for (std::int64_t i = 0; i < rows; ++i)
        for (std::int64_t j = 0; j < cols; ++j) cost(i, j) = with_ties ? ties(random) : uniform(random);
      std::vector<std::optional<Band>> bands = {std::nullopt};
      for (std::int64_t extra : {0, 1, 3, 20}) {
        const std::int64_t off = cols - rows;
        bands.push_back(Band{std::max<std::int64_t>(0, -off) + extra, std::max<std::int64_t>(0, off) + extra});
      }
      for (const auto& band : bands) {
        SCOPED_TRACE(std::to_string(rows) + " x " + std::to_string(cols) +
                     (band ? " band " + std::to_string(band->below) + "/" + std::to_string(band->above) : ""));
        DtwOptions o;
        o.kernel = GetParam();
        o.band = band;
        const DtwResult expected = literal_dtw(cost, band);
        const DtwResult result = dtw(cost, o);
        EXPECT_EQ(result.path, expected.path);
        EXPECT_EQ(result.total_cost, expected.total_cost);
      }
    }
  }
}

TEST_P(DtwKernels, RunsOnABlockOfAPaddedMatrix) {
  // A batch padded to T̄ hands over its L × L block; the row stride is T̄, not L.
  const nlohmann::json golden_case = golden_dtw_case("rand_64x64");
  CostMatrix<double> padded = CostMatrix<double>::Constant(80, 90, std::nan(""));
  padded.topLeftCorner(64, 64) = golden_cost(golden_case);
  DtwOptions o;
  o.kernel = GetParam();
  const DtwResult result = dtw(padded.topLeftCorner(64, 64), o);
  EXPECT_EQ(result.path, golden_path(golden_case["path"]));
  EXPECT_EQ(result.total_cost, golden_case["total_cost"].get<double>());
}

TEST_P(DtwKernels, NeverReadsCostsOutsideTheBand) {
  const nlohmann::json golden_case = golden_dtw_case("band_int012_64x64_r4");
  CostMatrix<double> cost = golden_cost(golden_case);
  for (std::int64_t i = 0; i < cost.rows(); ++i)
    for (std::int64_t j = 0; j < cost.cols(); ++j)
      if (std::abs(j - i) > 4) cost(i, j) = std::numeric_limits<double>::quiet_NaN();
  const DtwResult result = dtw(cost, options(golden_case));
  EXPECT_EQ(result.path, golden_path(golden_case["path"]));
}

TEST_P(DtwKernels, RejectsNaNAndInfinityWithTheirCell) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    CostMatrix<double> cost = CostMatrix<double>::Ones(40, 37);
    cost(21, 30) = bad;
    DtwOptions o;
    o.kernel = GetParam();
    try {
      dtw(cost, o);
      ADD_FAILURE() << "no error for " << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("cost[21, 30]"), std::string::npos) << e.what();
    }
  }
}

TEST_P(DtwKernels, ReportsAnAccumulationThatOverflowsAsAnError) {
  // Issue 16, defect 2: 1e308 everywhere overflows D to +inf from the second step, where +inf
  // ties with the borders; backtracking left the matrix ("internal error", exit 1). Wide, tall
  // and banded shapes, and an overflow in one corner only.
  struct Case {
    std::int64_t rows, cols;
    std::optional<Band> band;
  };
  for (const Case& c : {Case{3, 3, {}}, Case{20, 30, {}}, Case{70, 40, {}}, Case{64, 64, square_band(5)}}) {
    SCOPED_TRACE(std::to_string(c.rows) + " x " + std::to_string(c.cols));
    DtwOptions o;
    o.kernel = GetParam();
    o.band = c.band;
    try {
      dtw(CostMatrix<double>::Constant(c.rows, c.cols, 1e308), o);
      FAIL() << "no error";
    } catch (const Error& e) {
      EXPECT_NE(e.message().find("overflows float64"), std::string::npos) << e.what();
    }
  }
  CostMatrix<double> corner = CostMatrix<double>::Ones(30, 30);
  corner.bottomRightCorner(3, 3).setConstant(1e308);
  DtwOptions o;
  o.kernel = GetParam();
  EXPECT_THROW(dtw(corner, o), Error);
}

std::string kernel_test_name(const ::testing::TestParamInfo<DtwKernel>& kernel) {
  return kernel_name(kernel.param);
}

INSTANTIATE_TEST_SUITE_P(, DtwKernels, ::testing::Values(DtwKernel::Portable, DtwKernel::Avx2),
                         kernel_test_name);

TEST(Dtw, AccumulatesInFloat32LikeTheAuthors) {
  const nlohmann::json golden_case = golden_dtw_case("f32_rand_300x300");
  DtwOptions o;
  o.accumulation = Accumulation::Float32;
  const DtwResult result = dtw(test::golden_cost_f32(golden_case), o);
  const nlohmann::json& f32 = golden_case["float32_accumulation"];
  EXPECT_EQ(result.path, golden_path(f32["path"]));
  EXPECT_EQ(result.total_cost, f32["total_cost_f32"].get<double>());
}

TEST(Dtw, RejectsAnEmptyMatrix) {
  EXPECT_THROW(dtw(CostMatrix<double>(0, 5)), Error);
  EXPECT_THROW(dtw(CostMatrix<float>(3, 0)), Error);
}

TEST(Dtw, RejectsABandThatExcludesTheEndCell) {
  const CostMatrix<double> cost = CostMatrix<double>::Ones(10, 20);
  DtwOptions o;
  o.band = square_band(5);  // the end cell has j − i = 10
  EXPECT_THROW(dtw(cost, o), Error);
  o.band = Band{0, 10};
  EXPECT_EQ(dtw(cost, o).path.back(), (PathStep{9, 19}));
}

TEST(Dtw, RejectsAnOverflowingTotal) {
  const CostMatrix<double> cost = CostMatrix<double>::Constant(3, 3, 1e308);
  EXPECT_THROW(dtw(cost), Error);
}

TEST(Dtw, ReportsAFloat32AccumulationThatOverflowsAsAnError) {
  // 1e308 is finite as a double cost but +inf once added in float32.
  DtwOptions o;
  o.accumulation = Accumulation::Float32;
  try {
    dtw(CostMatrix<double>::Constant(20, 30, 1e308), o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("overflows float32"), std::string::npos) << e.what();
  }
}

TEST(Dtw, RejectsFloat32AccumulationOnTheAvx2Kernel) {
  DtwOptions o;
  o.kernel = DtwKernel::Avx2;
  o.accumulation = Accumulation::Float32;
  EXPECT_THROW(dtw(CostMatrix<double>::Ones(4, 4), o), Error);
}

TEST(Dtw, NeedsAtMostTwoBitsPerCellPlusTwoRows) {
  // Issue: a 3,000 × 3,000 DTW needs no more than ~12 MB beyond its cost matrix. Two bits per
  // cell of 188 strips of 16 rows × (3,000 + 15 skew, rounded to 4) steps, and two rows of D.
  const std::size_t full = dtw_working_bytes(3000, 3000);
  EXPECT_LE(full, 188u * 16u * 3016u / 4u + 2u * 3002u * 8u);
  EXPECT_LT(full, 12'000'000u);
}

TEST(Dtw, NeedsMemoryProportionalToTheBandWidth) {
  // A strip's steps span the band width of its 16 rows, plus 15 rows of band drift, plus 15 of
  // skew, rounded up to 4: two bits per cell of that.
  const std::size_t rows_of_d = 2u * 3002u * 8u;
  const std::size_t narrow = dtw_working_bytes(3000, 3000, square_band(10)) - rows_of_d;
  const std::size_t wide = dtw_working_bytes(3000, 3000, square_band(100)) - rows_of_d;
  EXPECT_LE(narrow, 188u * 4u * (21u + 30u + 3u));
  EXPECT_LE(wide, 188u * 4u * (201u + 30u + 3u));
  EXPECT_GT(wide, 4 * narrow);
}

}  // namespace
}  // namespace dancepro::align
