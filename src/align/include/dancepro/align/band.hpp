// Sakoe–Chiba bands: which cells of a rows × cols cost matrix a DTW path may visit (golden
// README, "Band"). Rows i are motion frames and columns j music frames (DESIGN §5.5); the
// radii are in frames. C++17, because nvcc compiles it too (dtw_cuda.hpp; CMake 3.25 knows no
// C++20 mode for nvcc).
#pragma once

#include <cstdint>

namespace dancepro::align {

// Cell (i, j) is allowed iff −below <= j − i <= above. Forbidden cells behave as cost +inf:
// no path visits them and their costs are never read.
struct Band {
  std::int64_t below = 0;  // how far the path may run under the diagonal (motion ahead of music)
  std::int64_t above = 0;  // how far it may run over it (music ahead of motion)

  friend bool operator==(const Band& a, const Band& b) {
    return a.below == b.below && a.above == b.above;
  }
};

// |i − j| <= radius.
Band square_band(std::int64_t radius);

// The band of librosa's `dtw(..., global_constraints=True, band_rad=band_rad)`, whose
// `fill_off_diagonal` forbids |i − j| >= R with R = round(band_rad · min(rows, cols)) (numpy's
// round-half-to-even), widened on the long side by |rows − cols|: rows < cols gives
// (R − 1, R − 1 + off), rows > cols gives (R − 1 + off, R − 1).
// Throws dancepro::Error when band_rad is not in (0, 1] or R is 0 (no cell would be allowed).
Band librosa_band(double band_rad, std::int64_t rows, std::int64_t cols);

// The band that allows every cell of a rows × cols matrix (rows, cols >= 1).
Band full_band(std::int64_t rows, std::int64_t cols);

// Throws dancepro::Error unless below, above >= 0 and the band holds the end cell
// (rows − 1, cols − 1); then every row has at least one allowed column and every allowed cell
// is reachable from (0, 0).
void check_band(const Band& band, std::int64_t rows, std::int64_t cols);

// The allowed columns of row i: [first, last], within [0, cols − 1]. Non-empty for every row of
// a band that passed check_band; `first` and `last` never decrease with i, and `last` grows by at
// most one per row.
struct ColumnRange {
  std::int64_t first = 0;
  std::int64_t last = 0;
};
ColumnRange allowed_columns(const Band& band, std::int64_t row, std::int64_t cols);

}  // namespace dancepro::align
