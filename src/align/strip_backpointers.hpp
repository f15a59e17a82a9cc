// The CPU DTW's predecessors, two bits per cell, laid out in the order the AVX2 kernel makes them
// (internal to the align module).
//
// Rows are taken in strips of kStripRows. In strip s, lane r is row i = kStripRows·s + r, and at
// step t every lane holds the cell (i, t − r): one anti-diagonal of the strip, the unit the AVX2
// kernel computes at once. A step is one 32-bit word: bit r says "the predecessor of lane r is
// (i−1, j−1)", bit 16 + r "it is (i, j−1)", neither "(i−1, j)" (DESIGN §5.5 order). A strip's
// steps run from the first allowed column of its first row to past the last allowed column of its
// last row, rounded up to a multiple of kStepsPerBlock, so a band costs O(rows · band width).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "dancepro/align/band.hpp"
#include "dancepro/align/path.hpp"

namespace dancepro::align::detail {

inline constexpr std::int64_t kStripRows = 16;
inline constexpr std::int64_t kStepsPerBlock = 4;

enum class Predecessor : std::uint8_t { Diagonal, Left, Up };

class StripBackpointers {
 public:
  // `band` must have passed check_band for rows × cols. The words start zeroed.
  StripBackpointers(std::int64_t rows, std::int64_t cols, const Band& band);

  std::int64_t rows() const { return rows_; }
  std::int64_t cols() const { return cols_; }
  const Band& band() const { return band_; }
  std::int64_t strip_count() const { return static_cast<std::int64_t>(first_step_.size()); }
  // Strip s covers steps first_step(s) … first_step(s) + step_count(s) − 1.
  std::int64_t first_step(std::int64_t s) const { return first_step_[static_cast<std::size_t>(s)]; }
  std::int64_t step_count(std::int64_t s) const;
  std::uint32_t* steps(std::int64_t s) { return words_.data() + offset_[static_cast<std::size_t>(s)]; }

  // Where the portable kernel writes row `row`: cell (row, j) lives in word
  // words()[first_word + j], at bit `lane` (diagonal) and bit 16 + lane (left).
  struct RowCursor {
    std::int64_t first_word = 0;
    unsigned lane = 0;
  };
  RowCursor row_cursor(std::int64_t row) const;
  std::uint32_t* words() { return words_.data(); }

  // The recorded predecessor of an allowed cell (the diagonal bit wins over the left bit).
  Predecessor get(std::int64_t row, std::int64_t col) const;

  // The predecessor chain from (rows−1, cols−1) back to (0, 0), returned start → end; none if
  // the chain leaves the allowed cells, which only an accumulation that overflowed to +inf
  // makes it do (ties with the +inf borders and forbidden cells).
  std::optional<Path> backtrack() const;

  std::size_t bytes() const { return words_.size() * sizeof(std::uint32_t); }
  // What the constructor would allocate, without allocating it.
  static std::size_t bytes_for(std::int64_t rows, std::int64_t cols, const Band& band);

 private:
  std::int64_t rows_ = 0;
  std::int64_t cols_ = 0;
  Band band_;
  std::vector<std::int64_t> first_step_;  // per strip
  std::vector<std::size_t> offset_;       // per strip, plus the total at the end
  std::vector<std::uint32_t> words_;
};

}  // namespace dancepro::align::detail
