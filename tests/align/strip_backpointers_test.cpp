#include "strip_backpointers.hpp"

#include <gtest/gtest.h>

namespace dancepro::align::detail {
namespace {

void set(StripBackpointers& store, std::int64_t row, std::int64_t col, Predecessor predecessor) {
  const StripBackpointers::RowCursor cursor = store.row_cursor(row);
  std::uint32_t& word = store.words()[cursor.first_word + col];
  if (predecessor == Predecessor::Diagonal) word |= 1u << cursor.lane;
  if (predecessor == Predecessor::Left) word |= 1u << (16 + cursor.lane);
}

TEST(StripBackpointers, StoresEveryAllowedCellApart) {
  // Every cell of a banded, rectangular layout with a partial last strip keeps its own value.
  const std::int64_t rows = 37;
  const std::int64_t cols = 45;
  const Band band{3, 12};
  StripBackpointers store(rows, cols, band);
  const auto expected = [](std::int64_t i, std::int64_t j) {
    return static_cast<Predecessor>((i * 7 + j * 3) % 3);
  };
  for (std::int64_t i = 0; i < rows; ++i) {
    const ColumnRange range = allowed_columns(band, i, cols);
    for (std::int64_t j = range.first; j <= range.last; ++j) set(store, i, j, expected(i, j));
  }
  for (std::int64_t i = 0; i < rows; ++i) {
    const ColumnRange range = allowed_columns(band, i, cols);
    for (std::int64_t j = range.first; j <= range.last; ++j)
      ASSERT_EQ(store.get(i, j), expected(i, j)) << i << ", " << j;
  }
}

TEST(StripBackpointers, StepsCoverEachStripsCellsInWholeBlocks) {
  const StripBackpointers store(100, 80, Band{99, 79});
  ASSERT_EQ(store.strip_count(), 7);
  for (std::int64_t s = 0; s < store.strip_count(); ++s) {
    EXPECT_EQ(store.first_step(s), 0);
    EXPECT_EQ(store.step_count(s) % kStepsPerBlock, 0);
    const std::int64_t lanes = std::min<std::int64_t>(kStripRows, 100 - s * kStripRows);
    EXPECT_GE(store.step_count(s), 80 + lanes - 1);  // the last lane reaches column 79
    EXPECT_LT(store.step_count(s), 80 + lanes - 1 + kStepsPerBlock);
  }
  EXPECT_EQ(store.bytes(), StripBackpointers::bytes_for(100, 80, Band{99, 79}));
}

TEST(StripBackpointers, BacktracksAlongThePredecessors) {
  StripBackpointers store(3, 4, Band{2, 3});
  // (2, 3) ← (1, 2) diagonal ← (1, 1) left ← (0, 0) diagonal.
  set(store, 2, 3, Predecessor::Diagonal);
  set(store, 1, 2, Predecessor::Left);
  set(store, 1, 1, Predecessor::Diagonal);
  EXPECT_EQ(store.backtrack(), (Path{{0, 0}, {1, 1}, {1, 2}, {2, 3}}));
}

}  // namespace
}  // namespace dancepro::align::detail
