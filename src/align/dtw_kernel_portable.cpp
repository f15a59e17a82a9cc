// The portable DTW kernel: the recurrence of dtw.hpp one cell at a time, row by row.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "dtw_kernels.hpp"

namespace dancepro::align::detail {

template <class Cost, class Accumulator>
bool run_portable_kernel(const CostRows<Cost>& cost, StripBackpointers& backpointers) {
  constexpr Accumulator kInf = std::numeric_limits<Accumulator>::infinity();
  // previous[j + 1] = D[i − 1, j], current[j + 1] = D[i, j]; index 0 is column −1.
  std::vector<Accumulator> previous(static_cast<std::size_t>(cost.cols) + 2, kInf);
  std::vector<Accumulator> current(previous.size(), kInf);
  previous[0] = 0;  // D[−1, −1]: makes D[0, 0] = C[0, 0]
  bool finite = true;
  for (std::int64_t i = 0; i < cost.rows; ++i) {
    const ColumnRange range = allowed_columns(backpointers.band(), i, cost.cols);
    // Row i reads row i − 1 at columns first − 1 … last; row i − 1 wrote its own range and set
    // the column on either side to +inf, which covers it (ranges shift right by at most one).
    current[static_cast<std::size_t>(range.first)] = kInf;
    const StripBackpointers::RowCursor cursor = backpointers.row_cursor(i);
    std::uint32_t* words = backpointers.words();
    const std::uint32_t diagonal_bit = 1u << cursor.lane;
    const std::uint32_t left_bit = 1u << (16 + cursor.lane);
    for (std::int64_t j = range.first; j <= range.last; ++j) {
      const auto k = static_cast<std::size_t>(j);
      const Cost c = cost(i, j);
      finite &= std::isfinite(c);
      const Accumulator diagonal = previous[k];
      const Accumulator left = current[k];
      const Accumulator up = previous[k + 1];
      const Accumulator m = std::min(std::min(diagonal, left), up);
      current[k + 1] = m + static_cast<Accumulator>(c);
      // Diagonal, else left, else up (StripBackpointers' encoding; neither bit means up).
      words[cursor.first_word + j] |= m == diagonal ? diagonal_bit : m == left ? left_bit : 0u;
    }
    current[static_cast<std::size_t>(range.last) + 2] = kInf;
    std::swap(previous, current);
  }
  return finite;
}

template bool run_portable_kernel<double, double>(const CostRows<double>&, StripBackpointers&);
template bool run_portable_kernel<double, float>(const CostRows<double>&, StripBackpointers&);
template bool run_portable_kernel<float, double>(const CostRows<float>&, StripBackpointers&);
template bool run_portable_kernel<float, float>(const CostRows<float>&, StripBackpointers&);

}  // namespace dancepro::align::detail
