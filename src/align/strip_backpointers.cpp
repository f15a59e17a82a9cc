#include "strip_backpointers.hpp"

#include <algorithm>
#include <optional>

namespace dancepro::align::detail {
namespace {

struct StripSteps {
  std::int64_t first = 0;
  std::int64_t count = 0;
};

// Lane r of a strip reaches column `c` at step c + r; the first row starts first, the last row
// ends last, because allowed_columns never decreases with the row.
StripSteps strip_steps(std::int64_t strip, std::int64_t rows, std::int64_t cols, const Band& band) {
  const std::int64_t first_row = strip * kStripRows;
  const std::int64_t last_row = std::min(rows, first_row + kStripRows) - 1;
  const std::int64_t first = allowed_columns(band, first_row, cols).first;
  const std::int64_t end = allowed_columns(band, last_row, cols).last + (last_row - first_row) + 1;
  const std::int64_t count = (end - first + kStepsPerBlock - 1) / kStepsPerBlock * kStepsPerBlock;
  return {first, count};
}

std::int64_t strips_for(std::int64_t rows) { return (rows + kStripRows - 1) / kStripRows; }

}  // namespace

StripBackpointers::StripBackpointers(std::int64_t rows, std::int64_t cols, const Band& band)
    : rows_(rows), cols_(cols), band_(band) {
  const std::int64_t strips = strips_for(rows);
  first_step_.resize(static_cast<std::size_t>(strips));
  offset_.resize(static_cast<std::size_t>(strips) + 1);
  for (std::int64_t s = 0; s < strips; ++s) {
    const StripSteps steps = strip_steps(s, rows, cols, band);
    first_step_[static_cast<std::size_t>(s)] = steps.first;
    offset_[static_cast<std::size_t>(s) + 1] =
        offset_[static_cast<std::size_t>(s)] + static_cast<std::size_t>(steps.count);
  }
  words_.assign(offset_.back(), 0);
}

std::size_t StripBackpointers::bytes_for(std::int64_t rows, std::int64_t cols, const Band& band) {
  std::size_t words = 0;
  for (std::int64_t s = 0; s < strips_for(rows); ++s)
    words += static_cast<std::size_t>(strip_steps(s, rows, cols, band).count);
  return words * sizeof(std::uint32_t);
}

std::int64_t StripBackpointers::step_count(std::int64_t s) const {
  const auto k = static_cast<std::size_t>(s);
  return static_cast<std::int64_t>(offset_[k + 1] - offset_[k]);
}

StripBackpointers::RowCursor StripBackpointers::row_cursor(std::int64_t row) const {
  // Lane r reaches column j at step j + r.
  const auto strip = static_cast<std::size_t>(row / kStripRows);
  const std::int64_t lane = row % kStripRows;
  return {static_cast<std::int64_t>(offset_[strip]) - first_step_[strip] + lane,
          static_cast<unsigned>(lane)};
}

Predecessor StripBackpointers::get(std::int64_t row, std::int64_t col) const {
  const RowCursor cursor = row_cursor(row);
  const std::uint32_t word = words_[static_cast<std::size_t>(cursor.first_word + col)];
  if (word >> cursor.lane & 1u) return Predecessor::Diagonal;
  if (word >> (16 + cursor.lane) & 1u) return Predecessor::Left;
  return Predecessor::Up;
}

std::optional<Path> StripBackpointers::backtrack() const {
  Path path;
  path.reserve(static_cast<std::size_t>(rows_ + cols_ - 1));
  std::int64_t i = rows_ - 1;
  std::int64_t j = cols_ - 1;
  path.push_back({i, j});
  while (i > 0 || j > 0) {
    switch (get(i, j)) {
      case Predecessor::Diagonal: --i, --j; break;
      case Predecessor::Left: --j; break;
      case Predecessor::Up: --i; break;
    }
    // Where D is finite the recorded predecessor has the finite minimum, so it is an allowed cell
    // (the borders and forbidden cells are +inf). Where the accumulation overflowed to +inf they
    // tie with it and the chain can step out: that is the caller's overflow, not a path.
    if (i < 0 || j < 0) return std::nullopt;
    const ColumnRange allowed = allowed_columns(band_, i, cols_);
    if (j < allowed.first || j > allowed.last) return std::nullopt;
    path.push_back({i, j});
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace dancepro::align::detail
