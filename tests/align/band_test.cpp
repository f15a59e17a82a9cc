#include "dancepro/align/band.hpp"

#include <gtest/gtest.h>

#include "dancepro/io/error.hpp"
#include "golden_dtw.hpp"

namespace dancepro::align {
namespace {

TEST(Band, SquareRadiusIsSymmetric) {
  EXPECT_EQ(square_band(7), (Band{7, 7}));
  EXPECT_THROW(square_band(-1), Error);
}

TEST(Band, ReproducesLibrosasBandOnEveryGoldenBandCase) {
  int checked = 0;
  for (const nlohmann::json& golden_case : test::golden_dtw_cases()) {
    if (!golden_case.contains("band")) continue;
    SCOPED_TRACE(golden_case["name"].get<std::string>());
    const auto& shape = golden_case["matrix"]["shape"];
    const Band band = librosa_band(golden_case["band"]["librosa_band_rad"].get<double>(),
                                   shape[0].get<std::int64_t>(), shape[1].get<std::int64_t>());
    EXPECT_EQ(band, (Band{golden_case["band"]["r_below"].get<std::int64_t>(),
                          golden_case["band"]["r_above"].get<std::int64_t>()}));
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

TEST(Band, LibrosaWidensTheLongSide) {
  EXPECT_EQ(librosa_band(0.1, 70, 50), (Band{24, 4}));
  EXPECT_EQ(librosa_band(0.1, 50, 70), (Band{4, 24}));
}

TEST(Band, LibrosaRoundsHalfToEven) {
  EXPECT_EQ(librosa_band(0.125, 20, 20), (Band{1, 1}));  // R = round(2.5) = 2
  EXPECT_EQ(librosa_band(0.175, 20, 20), (Band{3, 3}));  // R = round(3.5) = 4
}

TEST(Band, LibrosaRejectsARadiusThatAllowsNothing) {
  EXPECT_THROW(librosa_band(0.01, 20, 20), Error);  // R = round(0.2) = 0
  EXPECT_THROW(librosa_band(0.0, 20, 20), Error);
  EXPECT_THROW(librosa_band(1.5, 20, 20), Error);
}

TEST(Band, MustHoldTheEndCell) {
  EXPECT_NO_THROW(check_band({0, 5}, 10, 15));
  EXPECT_THROW(check_band({0, 4}, 10, 15), Error);
  EXPECT_THROW(check_band({4, 0}, 15, 10), Error);
  EXPECT_THROW(check_band({-1, 3}, 10, 10), Error);
}

TEST(Band, GivesEachRowItsColumns) {
  const Band band{2, 3};
  EXPECT_EQ(allowed_columns(band, 0, 10).first, 0);
  EXPECT_EQ(allowed_columns(band, 0, 10).last, 3);
  EXPECT_EQ(allowed_columns(band, 5, 10).first, 3);
  EXPECT_EQ(allowed_columns(band, 5, 10).last, 8);
  EXPECT_EQ(allowed_columns(band, 9, 10).last, 9);
  // Radii far beyond the matrix mean "unbounded" and do not overflow.
  const Band huge{INT64_MAX, INT64_MAX};
  EXPECT_EQ(allowed_columns(huge, 4, 10).first, 0);
  EXPECT_EQ(allowed_columns(huge, 4, 10).last, 9);
}

}  // namespace
}  // namespace dancepro::align
