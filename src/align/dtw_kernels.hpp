// The CPU DTW kernels behind align::dtw (internal to the align module). Each fills the
// predecessors of every allowed cell of `backpointers` and reports whether every allowed cost was
// finite; dtw.cpp validates the arguments, backtracks and sums the total.
//
// Both evaluate the recurrence of dtw.hpp with the same borders — D[−1, −1] = 0, D[−1, j] =
// D[i, −1] = +inf, forbidden cells +inf — so their D values, and hence predecessors, are
// identical: min is exact and each cell adds one C term in one rounding.
#pragma once

#include <cstdint>

#include "strip_backpointers.hpp"

namespace dancepro::align::detail {

// rows × cols costs; row i starts at data + i · row_stride.
template <class T>
struct CostRows {
  const T* data = nullptr;
  std::int64_t row_stride = 0;
  std::int64_t rows = 0;
  std::int64_t cols = 0;

  T operator()(std::int64_t i, std::int64_t j) const { return data[i * row_stride + j]; }
};

// One cell at a time, row by row, accumulating in Accumulator (float or double).
template <class Cost, class Accumulator>
bool run_portable_kernel(const CostRows<Cost>& cost, StripBackpointers& backpointers);

// 16 rows at a time along anti-diagonals with AVX2, accumulating in double. Only call when
// cpu_has_avx2() is true.
template <class Cost>
bool run_avx2_kernel(const CostRows<Cost>& cost, StripBackpointers& backpointers);

bool cpu_has_avx2();

}  // namespace dancepro::align::detail
